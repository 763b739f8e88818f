//! `anfis_osl.navigators`' policies: a built-in navigator driven by the environment's
//! observations. Its `act` reads the observation back into the readings the navigator
//! decides on, so a `PlumeSearch-v0` episode driven by it is the episode `anfis-osl run`
//! runs for that navigator and seed.

use std::sync::Mutex;

use anfis_osl::experiment::{NavigatorKind, build_navigator};
use anfis_osl::nav::{Navigator, Phase};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;

use crate::error::{IntoPy, value_error};
use crate::model::PyModel;
use crate::preset::PyPreset;
use crate::world::{ActionKind, OBS, readings};

/// A navigator as a policy: `act(obs)` gives the action for `PlumeSearch-v0`.
#[pyclass(module = "anfis_osl._native")]
pub struct Policy {
    kind: NavigatorKind,
    preset: PyPreset,
    model: Option<PyModel>,
    action: ActionKind,
    state: Mutex<State>,
}

struct State {
    nav: Box<dyn Navigator>,
    /// Time of the last observation (s): an earlier one starts a new episode.
    last_t_s: f64,
}

impl Policy {
    fn build(&self) -> PyResult<Box<dyn Navigator>> {
        build_navigator(
            self.kind,
            &self.preset.preset,
            self.model.as_ref().map(|m| &m.model),
        )
        .py()
    }
}

#[pymethods]
impl Policy {
    /// The navigator `name` (zigzag, moth, bayes, infotaxis, anfis) with `preset`'s
    /// parameters; `model` drives anfis. With `declare`, its actions are the `"declare"`
    /// environment's (a navigator's declaration of the source ends the episode, as in
    /// `anfis-osl run`); without, the `"heading"` environment's.
    #[new]
    #[pyo3(signature = (name, preset, model = None, declare = true))]
    fn new(
        name: &str,
        preset: &Bound<'_, PyAny>,
        model: Option<&Bound<'_, PyAny>>,
        declare: bool,
    ) -> PyResult<Self> {
        let kind: NavigatorKind = name.parse().py()?;
        let preset = PyPreset::resolve(preset)?;
        let model = model.map(PyModel::resolve).transpose()?;
        if let Some(m) = &model {
            anfis_osl::nav::check_model(&m.model)
                .map_err(|e| value_error(format!("{}: cannot drive the robot: {e}", m.name)))?;
        }
        let nav = build_navigator(kind, &preset.preset, model.as_ref().map(|m| &m.model)).py()?;
        Ok(Self {
            kind,
            preset,
            model,
            action: if declare {
                ActionKind::Declare
            } else {
                ActionKind::Heading
            },
            state: Mutex::new(State {
                nav,
                last_t_s: f64::NEG_INFINITY,
            }),
        })
    }

    /// The navigator's name.
    #[getter]
    fn name(&self) -> &'static str {
        self.kind.name()
    }

    /// Whether the actions declare the source (the `"declare"` environment's).
    #[getter]
    fn declare(&self) -> bool {
        self.action == ActionKind::Declare
    }

    /// Forgets the episode: the next `act` starts a new one. (An observation earlier than
    /// the last one does so too.)
    fn reset(&self) -> PyResult<()> {
        let nav = self.build()?;
        let mut st = self
            .state
            .lock()
            .map_err(|_| value_error("policy state poisoned"))?;
        st.nav = nav;
        st.last_t_s = f64::NEG_INFINITY;
        Ok(())
    }

    /// The action for observation `obs` (8 components: x, y, psi, rho, u_x, u_y, detected,
    /// t).
    fn act<'py>(
        &self,
        py: Python<'py>,
        obs: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let o = obs.as_slice().map_err(|e| value_error(e.to_string()))?;
        if o.len() != OBS.len() {
            return Err(value_error(format!(
                "observation of shape ({},): expected ({},)",
                o.len(),
                OBS.len()
            )));
        }
        if let Some(k) = o.iter().position(|v| !v.is_finite()) {
            return Err(value_error(format!(
                "observation component {k} ({}) is {}",
                OBS[k], o[k]
            )));
        }
        let r = readings(o);
        let fresh = {
            let st = self
                .state
                .lock()
                .map_err(|_| value_error("policy state poisoned"))?;
            r.t <= st.last_t_s
        };
        if fresh {
            self.reset()?;
        }
        let mut st = self
            .state
            .lock()
            .map_err(|_| value_error("policy state poisoned"))?;
        st.last_t_s = r.t;
        let d = st.nav.decide(&r);
        let est = st.nav.estimate();
        let a = match (self.action, est) {
            (ActionKind::Declare, Some(e)) if d.phase == Phase::Declared => {
                vec![d.psi_c, 1.0, e.x, e.y]
            }
            (ActionKind::Declare, _) => vec![d.psi_c, 0.0, 0.0, 0.0],
            _ => vec![d.psi_c],
        };
        Ok(PyArray1::from_vec(py, a))
    }

    /// The navigator's phase names, in the order a legend lists them.
    #[getter]
    fn phases(&self) -> Vec<&'static str> {
        self.kind.phases().iter().map(|p| p.name()).collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "Policy({:?}, preset={:?})",
            self.kind.name(),
            self.preset.name
        )
    }
}

/// The built-in navigators' names.
#[pyfunction]
pub fn navigator_names() -> Vec<&'static str> {
    NavigatorKind::ALL.iter().map(|k| k.name()).collect()
}
