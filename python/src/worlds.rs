//! `Worlds`: N simulated searches stepped in one call, across threads, with the GIL released:
//! the native core of `PlumeSearch-v0` (N = 1) and of its vector environment. Each world is an
//! [`Episode`] whose decisions come from outside ([`Episode::step_with`]), so a world driven
//! by a navigator's own decisions is the episode `anfis-osl run` runs.
//!
//! Seeds: a reset given a seed starts that episode; a reset without one takes the world's
//! next seed, [`next_seed`] of the last, so N single environments reset with seeds s .. s+N-1
//! and a vector environment reset with seed s give the same episodes.

use std::sync::Mutex;

use anfis_osl::sim::Point2;
use numpy::{PyArray1, PyArray2, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;
use rayon::prelude::*;

use crate::error::{IntoPy, value_error};
use crate::preset::PyPreset;
use crate::world::{ActionKind, OBS, Reward, Slot, Stepped, fill_info, observe};

/// N worlds of one preset, stepped together (see the module's documentation).
#[pyclass(module = "anfis_osl._native")]
pub struct Worlds {
    preset: PyPreset,
    slots: Mutex<Vec<Slot>>,
    kind: ActionKind,
    reward: Reward,
    keep_trace: bool,
    pool: Option<rayon::ThreadPool>,
}

/// The step's arrays: observations (N x 8), rewards, terminated, truncated, and the JSON
/// result (`run --json`'s object) of each world whose episode ended.
type StepOut<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<bool>>,
    Bound<'py, PyArray1<bool>>,
    Vec<(usize, String)>,
);

/// One step of one world: its observation, reward, terminated, truncated and `info`.
type OneStep<'py> = (
    Bound<'py, PyArray1<f64>>,
    f64,
    bool,
    bool,
    Bound<'py, PyDict>,
);

impl Worlds {
    fn observations<'py>(py: Python<'py>, slots: &[Slot]) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let mut obs = vec![0.0; slots.len() * OBS.len()];
        for (s, out) in slots.iter().zip(obs.chunks_mut(OBS.len())) {
            if let Some(ep) = &s.episode {
                observe(&ep.readings(), out);
            }
        }
        let n = slots.len();
        PyArray1::from_vec(py, obs).reshape([n, OBS.len()])
    }

    /// Runs `f` on every world (with its index), in parallel when there is a pool.
    fn each<T: Send>(
        pool: Option<&rayon::ThreadPool>,
        slots: &mut [Slot],
        f: impl Fn(usize, &mut Slot) -> T + Sync,
    ) -> Vec<T> {
        match pool {
            Some(pool) if slots.len() > 1 => pool.install(|| {
                slots
                    .par_iter_mut()
                    .enumerate()
                    .map(|(i, s)| f(i, s))
                    .collect()
            }),
            _ => slots.iter_mut().enumerate().map(|(i, s)| f(i, s)).collect(),
        }
    }

    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, Vec<Slot>>> {
        self.slots
            .lock()
            .map_err(|_| value_error("the worlds were left inconsistent by an earlier failure"))
    }
}

#[pymethods]
impl Worlds {
    /// `n` worlds of `preset`; `action` is `"heading"`, `"declare"` or `"discrete"` (with
    /// `n_headings`); `threads` worker threads step them (default: one per core; results do
    /// not depend on it). `keep_trace` keeps every step for rendering.
    #[new]
    #[pyo3(signature = (preset, n, *, action = "heading", n_headings = 8, success_bonus = 1.0, time_penalty_per_s = 0.01, threads = None, keep_trace = false, allow_long = false))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        preset: &Bound<'_, PyAny>,
        n: usize,
        action: &str,
        n_headings: usize,
        success_bonus: f64,
        time_penalty_per_s: f64,
        threads: Option<usize>,
        keep_trace: bool,
        allow_long: bool,
    ) -> PyResult<Self> {
        let preset = PyPreset::resolve(preset)?;
        const MAX_WORLDS: usize = 4096;
        if n == 0 || n > MAX_WORLDS {
            return Err(value_error(format!(
                "num_envs: {n}: expected 1 to {MAX_WORLDS} worlds"
            )));
        }
        // An episode in every world, with its trace when kept: the cost model's estimate.
        let one = anfis_osl::experiment::cost::episode(
            &preset.preset,
            anfis_osl::experiment::cost::NavCost {
                kind: anfis_osl::experiment::NavigatorKind::Zigzag,
                model: None,
            },
            keep_trace,
        );
        let all = anfis_osl::base::Estimate::new(one.cpu_s * n as f64, one.bytes * n as f64);
        anfis_osl::base::cost::check(
            format!("{n} worlds of {}", preset.name),
            all,
            || {
                format!(
                    "an episode of each (episode.warmup_s + episode.time_limit_s over episode.dt, the wind grid, the puffs){}",
                    if keep_trace { ", its trace kept (keep_trace)" } else { "" }
                )
            },
            anfis_osl::base::Allow::keyword(allow_long),
        )
        .map_err(|e| value_error(e.to_string()))?;
        let kind = match action {
            "heading" => ActionKind::Heading,
            "declare" => ActionKind::Declare,
            "discrete" if (2..=360).contains(&n_headings) => ActionKind::Discrete(n_headings),
            "discrete" => {
                return Err(value_error(format!(
                    "n_headings: {n_headings}: expected 2 to 360 headings"
                )));
            }
            other => {
                return Err(value_error(format!(
                    "action: `{other}`: expected \"heading\", \"declare\" or \"discrete\""
                )));
            }
        };
        for (name, v) in [
            ("success_bonus", success_bonus),
            ("time_penalty_per_s", time_penalty_per_s),
        ] {
            if !v.is_finite() {
                return Err(value_error(format!(
                    "{name}: {v}: expected a finite number"
                )));
            }
        }
        let threads = match anfis_osl::base::check_threads(threads) {
            Ok(0) => rayon::current_num_threads(),
            Ok(t) => t,
            Err(e) => return Err(value_error(format!("threads: {e}"))),
        };
        let pool = if n > 1 && threads > 1 {
            Some(
                rayon::ThreadPoolBuilder::new()
                    .num_threads(threads.min(n))
                    .build()
                    .map_err(|e| value_error(format!("threads: {e}")))?,
            )
        } else {
            None
        };
        let slots = (0..n)
            .map(|_| Slot {
                episode: None,
                next_seed: 0,
                ended: false,
            })
            .collect();
        Ok(Self {
            preset,
            slots: Mutex::new(slots),
            kind,
            reward: Reward {
                success_bonus,
                time_penalty_per_s,
            },
            keep_trace,
            pool,
        })
    }

    /// Number of worlds.
    #[getter]
    fn n(&self) -> PyResult<usize> {
        Ok(self.lock()?.len())
    }

    /// Components of one action.
    #[getter]
    fn action_width(&self) -> usize {
        self.kind.width()
    }

    /// The preset the worlds run.
    #[getter]
    fn preset(&self) -> PyPreset {
        self.preset.clone()
    }

    /// Starts a new episode in world `i`: with `seed`, or the world's next seed; with the
    /// source and the start moved when given (m). Returns its first observation.
    #[pyo3(signature = (i, seed = None, source = None, start = None))]
    fn reset<'py>(
        &self,
        py: Python<'py>,
        i: usize,
        seed: Option<u64>,
        source: Option<(f64, f64)>,
        start: Option<(f64, f64)>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let mut placed = self.preset.preset.clone();
        let name = &self.preset.name;
        let refused = |e: anfis_osl::base::FieldErrors| value_error(format!("{name}: {e}"));
        if let Some((x, y)) = source {
            placed = placed.with_source(Point2::new(x, y)).map_err(refused)?;
        }
        if let Some((x, y)) = start {
            placed = placed.with_start(Point2::new(x, y)).map_err(refused)?;
        }
        let mut slots = self.lock()?;
        let n = slots.len();
        let slot = slots
            .get_mut(i)
            .ok_or_else(|| value_error(format!("world {i}: there are {n}")))?;
        let seed = seed.unwrap_or(slot.next_seed);
        let keep = self.keep_trace;
        py.detach(|| slot.start(&placed, seed, keep));
        let mut obs = [0.0; 8];
        if let Some(ep) = &slot.episode {
            observe(&ep.readings(), &mut obs);
        }
        Ok(PyArray1::from_slice(py, &obs))
    }

    /// One step of world 0 with `action` (the single environment's fast path): the
    /// observation, the reward, terminated, truncated and the step's `info`.
    fn step_one<'py>(
        &self,
        py: Python<'py>,
        action: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<OneStep<'py>> {
        let a = action.as_slice().map_err(|e| value_error(e.to_string()))?;
        if a.len() != self.kind.width() {
            return Err(value_error(format!(
                "action of shape ({},): expected shape ({},)",
                a.len(),
                self.kind.width()
            )));
        }
        let mut slots = self.lock()?;
        let Some(slot) = slots.first_mut() else {
            return Err(value_error("no world"));
        };
        let s = slot.step(a, self.kind, self.reward).map_err(value_error)?;
        let mut obs = [0.0; 8];
        let info = PyDict::new(py);
        if let Some(ep) = &slot.episode {
            observe(&ep.readings(), &mut obs);
            fill_info(&info, ep, slot.ended)?;
        }
        Ok((
            PyArray1::from_slice(py, &obs),
            s.reward,
            s.terminated,
            s.truncated,
            info,
        ))
    }

    /// World `i`'s `info`: the source, the time, the first detection and success; once its
    /// episode has ended, every key of `run --json` with its value.
    fn info<'py>(&self, py: Python<'py>, i: usize) -> PyResult<Bound<'py, PyDict>> {
        let slots = self.lock()?;
        let s = slots
            .get(i)
            .ok_or_else(|| value_error(format!("world {i}: there are {}", slots.len())))?;
        let info = PyDict::new(py);
        if let Some(ep) = &s.episode {
            fill_info(&info, ep, s.ended)?;
        }
        Ok(info)
    }

    /// One step of every world with `actions` (N x width), the GIL released. With
    /// `autoreset`, a world whose episode ended at the previous step starts its next episode
    /// instead (its action is ignored; reward 0, neither terminated nor truncated), Gymnasium's
    /// next-step autoreset.
    #[pyo3(signature = (actions, autoreset = true))]
    fn step<'py>(
        &self,
        py: Python<'py>,
        actions: PyReadonlyArray2<'py, f64>,
        autoreset: bool,
    ) -> PyResult<StepOut<'py>> {
        let view = actions.as_array();
        let mut slots = self.lock()?;
        let (n, width) = (slots.len(), self.kind.width());
        if view.shape() != [n, width] {
            return Err(value_error(format!(
                "actions of shape {:?}: expected ({n}, {width})",
                view.shape()
            )));
        }
        let a: Vec<f64> = view.iter().copied().collect();
        // Refuse a bad action, or a world that cannot step, before any world moves.
        for (i, (s, row)) in slots.iter().zip(a.chunks(width)).enumerate() {
            if autoreset && s.ended {
                continue;
            }
            let Some(ep) = &s.episode else {
                return Err(value_error(format!(
                    "world {i} has not been reset: call reset() first"
                )));
            };
            if s.ended {
                return Err(value_error(format!(
                    "world {i}: the episode has ended: call reset() before stepping again"
                )));
            }
            self.kind
                .decision(row, &ep.readings())
                .map_err(|e| value_error(format!("world {i}: {e}")))?;
        }
        let (kind, reward, keep) = (self.kind, self.reward, self.keep_trace);
        let preset = &self.preset.preset;
        let pool = self.pool.as_ref();
        let list: &mut [Slot] = &mut slots;
        let out: Vec<Result<Stepped, String>> = py.detach(|| {
            Self::each(pool, list, |i, s| {
                if autoreset && s.ended {
                    let seed = s.next_seed;
                    s.start(preset, seed, keep);
                    return Ok(Stepped::default());
                }
                s.step(&a[i * width..(i + 1) * width], kind, reward)
            })
        });
        let mut stepped = Vec::with_capacity(n);
        for (i, r) in out.into_iter().enumerate() {
            stepped.push(r.map_err(|e| value_error(format!("world {i}: {e}")))?);
        }
        let mut finals = Vec::new();
        for (i, s) in slots.iter().enumerate() {
            if let (true, Some(ep)) = (s.ended, &s.episode) {
                let json =
                    serde_json::to_string(&ep.result()).map_err(|e| value_error(e.to_string()))?;
                finals.push((i, json));
            }
        }
        Ok((
            Self::observations(py, &slots)?,
            PyArray1::from_vec(py, stepped.iter().map(|s| s.reward).collect()),
            PyArray1::from_vec(py, stepped.iter().map(|s| s.terminated).collect()),
            PyArray1::from_vec(py, stepped.iter().map(|s| s.truncated).collect()),
            finals,
        ))
    }

    /// Every world's observation (N x 8).
    fn observe<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        Self::observations(py, &self.lock()?)
    }

    /// Every world's state for the vector `info`: source (N x 2), time (s), first detection
    /// (s, NaN before it), success, episode seed.
    #[allow(clippy::type_complexity)]
    fn statuses<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(
        Bound<'py, PyArray2<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<bool>>,
        Bound<'py, PyArray1<u64>>,
    )> {
        let slots = self.lock()?;
        let mut src = Vec::with_capacity(slots.len());
        let (mut t, mut fd, mut ok, mut seeds) = (vec![], vec![], vec![], vec![]);
        for s in slots.iter() {
            match &s.episode {
                Some(ep) => {
                    let p = ep.world().config().source.position;
                    let r = ep.result();
                    src.push(vec![p.x, p.y]);
                    t.push(r.time_s);
                    fd.push(r.first_detection_s.unwrap_or(f64::NAN));
                    ok.push(r.success);
                    seeds.push(r.seed);
                }
                None => {
                    src.push(vec![f64::NAN, f64::NAN]);
                    t.push(f64::NAN);
                    fd.push(f64::NAN);
                    ok.push(false);
                    seeds.push(0);
                }
            }
        }
        Ok((
            PyArray2::from_vec2(py, &src).map_err(|e| value_error(e.to_string()))?,
            PyArray1::from_vec(py, t),
            PyArray1::from_vec(py, fd),
            PyArray1::from_vec(py, ok),
            PyArray1::from_vec(py, seeds),
        ))
    }

    /// World `i` drawn as an RGB image (height x width x 3, uint8): the figure layer's
    /// picture of the plume, the path and the source.
    fn render_rgb<'py>(
        &self,
        py: Python<'py>,
        i: usize,
    ) -> PyResult<Bound<'py, numpy::PyArray3<u8>>> {
        let slots = self.lock()?;
        let ep = slots
            .get(i)
            .and_then(|s| s.episode.as_ref())
            .ok_or_else(|| value_error(format!("world {i} has not been reset")))?;
        crate::render::rgb(py, &self.preset.preset, ep)
    }

    /// World `i` as the dashboard's character picture, `width` x `height` characters.
    #[pyo3(signature = (i, width = 80, height = 24))]
    fn render_text(&self, i: usize, width: u16, height: u16) -> PyResult<String> {
        let slots = self.lock()?;
        let ep = slots
            .get(i)
            .and_then(|s| s.episode.as_ref())
            .ok_or_else(|| value_error(format!("world {i} has not been reset")))?;
        crate::render::text(&self.preset.name, ep, width, height).py()
    }
}
