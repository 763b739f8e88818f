//! The ANFIS navigator (the paper's section II.D): a plume finder until the first detection
//! (the paper's zigzag, or infotaxis where the model's file names it: [`Finder`]), then the
//! heading command a trained model gives for its input row, wrapped into [-pi, pi]. Phase
//! `anfis`. The row is the one the model's file names ([`InputRow::for_model`]: the paper's six
//! inputs u_x, u_y, rho, x, y, psi with psi in [0, 2 pi), or any of the inputs of
//! `nav::inputs`), built every step by a [`RowBuilder`] so that the inputs that remember see
//! the whole search.

use std::sync::Arc;

use super::features::{RowBuilder, T_LAST_CAP_S};
use super::infotaxis::{Infotaxis, InfotaxisParams};
use super::inputs::InputRow;
use super::zigzag::{Zigzag, ZigzagParams};
use super::{Decision, MapView, NavContext, NavError, Navigator, Phase};
use crate::anfis::Model;
use crate::base::Checked;
use crate::sim::Readings;
use crate::sim::angle::wrap;

/// How the ANFIS navigator searches before its first detection, when the model has nothing
/// to go on. A model file names it (`finder`); a model without one takes the paper's zigzag.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Finder {
    /// The paper's zigzag across the wind (`nav::zigzag`).
    #[default]
    Zigzag,
    /// The infotaxis navigator (`nav::infotaxis`): its zigzag for `zigzag_max_s`, then
    /// infotaxis on the non-detections, so a zigzag that misses the plume does not end the
    /// search. It watches every step, the model's included, and takes over again whenever
    /// nothing has been detected for [`REFIND_AFTER_S`], until the next detection.
    Infotaxis,
}

impl Finder {
    /// Every finder.
    pub const ALL: [Finder; 2] = [Finder::Zigzag, Finder::Infotaxis];

    /// The name a model file gives it.
    pub fn name(self) -> &'static str {
        match self {
            Finder::Zigzag => "zigzag",
            Finder::Infotaxis => "infotaxis",
        }
    }

    /// The finder of this name, or an error listing the names.
    pub fn from_name(name: &str) -> Result<Finder, NavError> {
        Self::ALL
            .into_iter()
            .find(|f| f.name() == name)
            .ok_or_else(|| NavError::UnknownFinder(name.to_string()))
    }

    /// The finder a model's file names (the zigzag if it names none): the model's
    /// navigation tag ([`Model::navigator`]) is a finder's name.
    pub fn for_model(model: &Model) -> Result<Finder, NavError> {
        model
            .navigator
            .as_deref()
            .map_or(Ok(Finder::Zigzag), Self::from_name)
    }

    /// Records this finder in `model` (its file names it from then on).
    pub fn record(self, model: &mut Model) {
        model.navigator = Some(self.name().to_string());
    }
}

/// With the infotaxis finder, the model hands the search back to it after this long without
/// a detection (s): the time since the last detection (`t_last`) saturates there, so the
/// model cannot tell a plume lost a minute ago from one lost for good.
pub const REFIND_AFTER_S: f64 = T_LAST_CAP_S;

/// The finder: before the first detection, and with infotaxis after a lost plume too.
enum Finding {
    Zigzag(Zigzag),
    Infotaxis(Box<Infotaxis>),
}

/// Drives the robot by a trained ANFIS model.
pub struct AnfisNav {
    model: Arc<Model>,
    rows: RowBuilder,
    finding: Finding,
    detected_once: bool,
}

/// Whether the ANFIS navigator can drive `model`: it builds every input the model names and
/// has the finder it names (the error says which is missing).
pub fn check_model(model: &Model) -> Result<(), NavError> {
    InputRow::for_model(model)?;
    Finder::for_model(model)?;
    Ok(())
}

impl AnfisNav {
    /// Refuses a model whose inputs the navigator cannot build (an error names the input) or
    /// whose finder it does not know. `infotaxis` parametrises the infotaxis finder.
    pub fn new(
        model: Arc<Model>,
        zigzag: Checked<ZigzagParams>,
        infotaxis: Checked<InfotaxisParams>,
        ctx: NavContext,
    ) -> Result<Self, NavError> {
        let rows = RowBuilder::for_model(&model)?;
        let finding = match Finder::for_model(&model)? {
            Finder::Zigzag => Finding::Zigzag(Zigzag::new(zigzag, ctx)),
            Finder::Infotaxis => {
                Finding::Infotaxis(Box::new(Infotaxis::new(infotaxis, zigzag, ctx)))
            }
        };
        Ok(Self {
            model,
            rows,
            finding,
            detected_once: false,
        })
    }

    /// The model driving.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// The inputs the model is given.
    pub fn inputs(&self) -> InputRow {
        self.rows.inputs()
    }

    /// The row the model was given at the latest step (the latest readings' row before the
    /// first detection, when the model is not yet asked).
    pub fn row(&self) -> &[f64] {
        self.rows.row()
    }
}

impl Navigator for AnfisNav {
    fn name(&self) -> &str {
        "anfis"
    }

    fn decide(&mut self, r: &Readings) -> Decision {
        // Every step, so that the inputs that remember see the whole search.
        self.rows.observe(r);
        self.detected_once |= r.detected;
        let lost = self.rows.memory().t_since_detection(r.t) >= REFIND_AFTER_S;
        let found = match &mut self.finding {
            Finding::Zigzag(z) if !self.detected_once => Some(z.decide(r)),
            Finding::Zigzag(_) => None,
            // Every step, so that its belief learns from the model's path too.
            Finding::Infotaxis(i) => {
                let d = i.decide(r);
                (!self.detected_once || lost).then_some(d)
            }
        };
        if let Some(d) = found {
            return d;
        }
        // A model that cannot evaluate this row (it never can: the row is the model's) goes
        // straight.
        let psi_c = self.model.eval(self.rows.row()).map(wrap).unwrap_or(0.0);
        Decision {
            psi_c: if psi_c.is_finite() { psi_c } else { 0.0 },
            phase: Phase::Anfis,
        }
    }

    fn model_row(&self) -> Option<(&Model, &[f64])> {
        Some((&self.model, self.rows.row()))
    }

    /// The infotaxis finder's belief.
    fn map(&self) -> Option<MapView<'_>> {
        match &self.finding {
            Finding::Infotaxis(i) => i.map(),
            Finding::Zigzag(_) => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::anfis::MfKind;
    use crate::base::Validate;

    fn model(names: &[&str]) -> Model {
        let n = names.len();
        let names: Vec<String> = names.iter().map(|s| s.to_string()).collect();
        let all = [
            [-2.0, 2.0],
            [-2.0, 2.0],
            [0.0, 10.0],
            [0.0, 100.0],
            [-50.0, 50.0],
            [-3.2, 3.2],
        ];
        let ranges: Vec<[f64; 2]> = (0..n).map(|k| all[k % 6]).collect();
        Model::grid(
            &names,
            &ranges,
            &vec![2; n],
            MfKind::Gauss,
            "psi_c",
            [-3.0, 3.0],
        )
        .expect("grid")
    }

    fn ctx() -> NavContext {
        NavContext::default()
    }

    fn zz() -> Checked<ZigzagParams> {
        ZigzagParams::default().check().unwrap()
    }

    fn it() -> Checked<InfotaxisParams> {
        InfotaxisParams::default().check().unwrap()
    }

    const INPUTS: [&str; 6] = ["u_x", "u_y", "rho", "x", "y", "psi"];

    #[test]
    fn refuses_models_with_the_wrong_inputs() {
        let e = AnfisNav::new(Arc::new(model(&["u_x", "b"])), zz(), it(), ctx())
            .err()
            .expect("refused");
        let e = e.to_string();
        assert!(e.contains("`b`") && e.contains("wind_rel"), "{e}");
        // Any order and subset of the known inputs is a row.
        let nav = AnfisNav::new(
            Arc::new(model(&["u_y", "u_x", "rho", "t_last"])),
            zz(),
            it(),
            ctx(),
        )
        .expect("known inputs");
        assert_eq!(nav.inputs().names(), ["u_y", "u_x", "rho", "t_last"]);
        assert!(AnfisNav::new(Arc::new(model(&INPUTS)), zz(), it(), ctx()).is_ok());
        assert!(
            AnfisNav::new(
                Arc::new(model(&["x1", "x2", "x3", "x4", "x5", "x6"])),
                zz(),
                it(),
                ctx()
            )
            .is_ok()
        );
    }

    #[test]
    fn zigzag_then_the_models_wrapped_command() {
        let mut m = model(&INPUTS);
        // Constant output 4.0 rad in every rule: the command must wrap to 4 - 2 pi.
        let c: Vec<f64> = (0..m.n_rules())
            .flat_map(|_| [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 4.0])
            .collect();
        m.set_consequents(c).expect("consequents");
        let mut nav = AnfisNav::new(Arc::new(m), zz(), it(), ctx()).expect("valid");
        let mut r = Readings::at(0.0, 60.0, -40.0, 0.0, 1.0, 0.0);
        assert_eq!(nav.decide(&r).phase, Phase::Zigzag);
        r.detected = true;
        let d = nav.decide(&r);
        assert_eq!(d.phase, Phase::Anfis);
        assert!(
            (d.psi_c - (4.0 - std::f64::consts::TAU)).abs() < 1e-9,
            "{}",
            d.psi_c
        );
        r.detected = false;
        assert_eq!(
            nav.decide(&r).phase,
            Phase::Anfis,
            "stays with the model after the first detection"
        );
    }

    #[test]
    fn the_infotaxis_finder_searches_first_and_again_when_the_plume_is_lost() {
        let mut m = model(&INPUTS);
        m.navigator = Some("spiral".into());
        let e = AnfisNav::new(Arc::new(m.clone()), zz(), it(), ctx())
            .err()
            .expect("refused");
        assert_eq!(e, NavError::UnknownFinder("spiral".into()));
        m.navigator = Some("infotaxis".into());
        let mut nav = AnfisNav::new(Arc::new(m), zz(), it(), ctx()).expect("valid");
        assert!(nav.map().is_some(), "the finder's belief is drawn");
        let mut r = Readings::at(0.0, 60.0, -40.0, 0.0, 1.0, 0.0);
        // Its zigzag first, then infotaxis on the non-detections (after zigzag_max_s).
        assert_eq!(nav.decide(&r).phase, Phase::Zigzag);
        let step = |nav: &mut AnfisNav, r: &mut Readings, detected: bool| {
            r.t += 0.1;
            r.detected = detected;
            nav.decide(r).phase
        };
        let mut phase = Phase::Zigzag;
        while r.t < it().zigzag_max_s + 1.0 {
            phase = step(&mut nav, &mut r, false);
        }
        assert_eq!(phase, Phase::Infotaxis);
        assert_eq!(step(&mut nav, &mut r, true), Phase::Anfis);
        // The model drives until nothing has been detected for REFIND_AFTER_S.
        let found_at = r.t;
        while r.t < found_at + REFIND_AFTER_S - 0.5 {
            assert_eq!(step(&mut nav, &mut r, false), Phase::Anfis, "t {}", r.t);
        }
        while r.t < found_at + REFIND_AFTER_S + 0.5 {
            phase = step(&mut nav, &mut r, false);
        }
        assert_eq!(phase, Phase::Infotaxis);
        assert_eq!(step(&mut nav, &mut r, true), Phase::Anfis);
    }
}
