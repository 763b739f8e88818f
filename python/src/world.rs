//! One world of the environments: an [`Episode`] whose decisions come from outside
//! ([`Episode::step_with`]), its seed chain, and what an action, an observation, a reward and
//! an `info` are. `worlds.rs` steps many of them.

use anfis_osl::base::Checked;
use anfis_osl::experiment::{Episode, Outcome, Preset};
use anfis_osl::nav::{Decision, Navigator, Phase, command_toward};
use anfis_osl::sim::{Point2, Readings, angle};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Observation components, in order (docs/python.md, "Observation").
pub const OBS: [&str; 8] = [
    "x_m", "y_m", "psi_rad", "rho", "u_x_m_s", "u_y_m_s", "detected", "t_s",
];

/// What an action is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ActionKind {
    /// `[psi_c]`: the heading command (rad, positive clockwise), as the navigators give it.
    Heading,
    /// `[psi_c, declare, x, y]`: with `declare >= 0.5`, the source is declared at (x, y) (m).
    Declare,
    /// An integer k < n: head toward 2 pi k / n (rad, counter-clockwise from +x).
    Discrete(usize),
}

impl ActionKind {
    /// Components of one action.
    pub fn width(self) -> usize {
        match self {
            ActionKind::Heading | ActionKind::Discrete(_) => 1,
            ActionKind::Declare => 4,
        }
    }

    /// The decision action `a` makes on readings `r`, or why it is refused.
    pub fn decision(
        self,
        a: &[f64],
        r: &Readings,
    ) -> Result<(Decision, Option<Point2<f64>>), String> {
        if let Some((k, v)) = a.iter().enumerate().find(|(_, v)| !v.is_finite()) {
            return Err(format!(
                "action component {k} is {v}: expected a finite number"
            ));
        }
        let heading = |psi_c: f64| Decision {
            psi_c: angle::wrap(psi_c),
            phase: Phase::Zigzag,
        };
        Ok(match self {
            ActionKind::Heading => (heading(a[0]), None),
            ActionKind::Declare if a[1] >= 0.5 => (
                Decision {
                    psi_c: angle::wrap(a[0]),
                    phase: Phase::Declared,
                },
                Some(Point2::new(a[2], a[3])),
            ),
            ActionKind::Declare => (heading(a[0]), None),
            ActionKind::Discrete(n) => {
                let k = a[0];
                if k.fract() != 0.0 || k < 0.0 || k >= n as f64 {
                    return Err(format!("action {k}: expected an integer in 0..{n}"));
                }
                let toward = std::f64::consts::TAU * k / n as f64;
                (heading(command_toward(r.psi, angle::wrap(toward))), None)
            }
        })
    }
}

/// The reward: `success_bonus` on finding the source, minus `time_penalty_per_s` (1/s) for
/// every second of search.
#[derive(Debug, Clone, Copy)]
pub struct Reward {
    /// Added at the step that finds the source.
    pub success_bonus: f64,
    /// Taken per second of search (per step: this x dt).
    pub time_penalty_per_s: f64,
}

/// The next seed after `seed` (splitmix64): a world reset without a seed continues here.
pub fn next_seed(seed: u64) -> u64 {
    let mut z = seed.wrapping_add(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// The navigator of a world driven from outside: never asked (its decisions come with the
/// steps); it names the episode's decider in results.
struct Agent;

impl Navigator for Agent {
    fn name(&self) -> &str {
        "agent"
    }
    fn decide(&mut self, _: &Readings) -> Decision {
        Decision {
            psi_c: 0.0,
            phase: Phase::Zigzag,
        }
    }
}

/// One world: its episode, and the seed its next reset without a seed takes.
pub struct Slot {
    /// The episode, once reset.
    pub episode: Option<Episode>,
    /// The seed a reset without one takes.
    pub next_seed: u64,
    /// Ended at the last step: the vector environment resets it at the next (autoreset).
    pub ended: bool,
}

/// Fills `info` for episode `ep`: `source` (m), `time_s`, `first_detection_s` (None before
/// it), `success` and `seed`; with `ended`, the rest of `run --json`'s keys (`navigator`,
/// `outcome`, `path_length_m`, `final_x`, `final_y`, `steps`).
pub fn fill_info(info: &Bound<'_, PyDict>, ep: &Episode, ended: bool) -> PyResult<()> {
    let src = ep.world().config().source.position;
    let r = ep.result();
    info.set_item("source", (src.x, src.y))?;
    info.set_item("time_s", r.time_s)?;
    info.set_item("first_detection_s", r.first_detection_s)?;
    info.set_item("success", r.success)?;
    info.set_item("seed", r.seed)?;
    if ended {
        info.set_item("navigator", &r.navigator)?;
        info.set_item("outcome", r.outcome.name())?;
        info.set_item("path_length_m", r.path_length_m)?;
        info.set_item("final_x", r.final_x)?;
        info.set_item("final_y", r.final_y)?;
        info.set_item("steps", r.steps)?;
    }
    Ok(())
}

/// Observation of readings `r` into `out`.
pub fn observe(r: &Readings, out: &mut [f64]) {
    out.copy_from_slice(&[
        r.position.x,
        r.position.y,
        r.psi,
        r.rho,
        r.wind.x,
        r.wind.y,
        if r.detected { 1.0 } else { 0.0 },
        r.t,
    ]);
}

/// The readings an observation holds (the inverse of [`observe`]).
pub fn readings(obs: &[f64]) -> Readings {
    let mut r = Readings::at(obs[7], obs[0], obs[1], obs[2], obs[4], obs[5]);
    r.rho = obs[3];
    r.detected = obs[6] >= 0.5;
    r
}

/// What one step gave a world.
#[derive(Default, Clone, Copy)]
pub struct Stepped {
    /// The step's reward.
    pub reward: f64,
    /// The source was found or wrongly declared.
    pub terminated: bool,
    /// The time limit passed.
    pub truncated: bool,
}

impl Slot {
    /// Starts the episode of `seed` on `preset`.
    pub fn start(&mut self, preset: &Checked<Preset>, seed: u64, keep_trace: bool) {
        self.episode = Some(Episode::new(preset, Box::new(Agent), seed, keep_trace));
        self.next_seed = next_seed(seed);
        self.ended = false;
    }

    /// One step with action `a`, or why it is refused.
    pub fn step(&mut self, a: &[f64], kind: ActionKind, reward: Reward) -> Result<Stepped, String> {
        let Some(ep) = self.episode.as_mut() else {
            return Err("the environment has not been reset: call reset() first".into());
        };
        if ep.outcome().is_some() {
            return Err("the episode has ended: call reset() before stepping again".into());
        }
        let (d, estimate) = kind.decision(a, &ep.readings())?;
        let dt = ep.world().config().dt;
        let outcome = ep.step_with(d, estimate);
        let mut s = Stepped {
            reward: -reward.time_penalty_per_s * dt,
            ..Stepped::default()
        };
        match outcome {
            Some(Outcome::Found) => {
                s.reward += reward.success_bonus;
                s.terminated = true;
            }
            Some(Outcome::WrongDeclaration) => s.terminated = true,
            Some(Outcome::TimeLimit) => s.truncated = true,
            None => {}
        }
        self.ended = outcome.is_some();
        Ok(s)
    }
}
