//! One search episode: warm the plume up, then sense, decide and step until the robot reaches
//! the source or the time runs out.

use serde::Serialize;

use super::preset::Preset;
use super::trace::TraceRow;
use crate::nav::{Navigator, Phase};
use crate::sim::{FieldError, World};

/// How an episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// The robot came within the success radius of the source.
    Found,
    /// The time limit passed first.
    TimeLimit,
}

/// The result of one episode.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeResult {
    pub navigator: String,
    pub seed: u64,
    pub success: bool,
    pub outcome: Outcome,
    /// Search time: to success, or to the end (s).
    pub time_s: f64,
    /// Time of the first detection, if any (s).
    pub first_detection_s: Option<f64>,
    /// Distance travelled (m).
    pub path_length_m: f64,
    pub final_x: f64,
    pub final_y: f64,
    /// Control steps taken.
    pub steps: usize,
    /// One row per control step, when asked for.
    #[serde(skip)]
    pub trace: Vec<TraceRow>,
}

/// Runs `nav` in the preset's world with `seed`. With `keep_trace`, every step is recorded.
pub fn run_episode(
    preset: &Preset,
    nav: &mut dyn Navigator,
    seed: u64,
    keep_trace: bool,
) -> Result<EpisodeResult, Vec<FieldError>> {
    let mut world = World::new(preset.world_config(), seed)?;
    world.warm_up(preset.episode.warmup_s);
    let ep = &preset.episode;
    let max_steps = (ep.time_limit_s / ep.dt).round() as usize;
    let mut trace = Vec::new();
    let mut first_detection_s = None;
    let mut path = 0.0;
    let mut outcome = Outcome::TimeLimit;
    let mut steps = 0;
    while steps < max_steps {
        if world.distance_to_source() <= ep.success_radius_m {
            outcome = Outcome::Found;
            break;
        }
        let r = world.sense();
        if r.detected && first_detection_s.is_none() {
            first_detection_s = Some(r.t);
        }
        let d = nav.decide(&r);
        if keep_trace {
            trace.push(TraceRow::new(&r, d.psi_c, d.phase));
        }
        path += world.step(d.psi_c);
        steps += 1;
    }
    if outcome == Outcome::TimeLimit && world.distance_to_source() <= ep.success_radius_m {
        outcome = Outcome::Found;
    }
    if keep_trace {
        let r = world.sense();
        trace.push(TraceRow::new(
            &r,
            0.0,
            trace.last().map_or(Phase::Zigzag, |t: &TraceRow| t.phase),
        ));
    }
    let robot = world.robot();
    Ok(EpisodeResult {
        navigator: nav.name().to_string(),
        seed,
        success: outcome == Outcome::Found,
        outcome,
        time_s: world.time_s(),
        first_detection_s,
        path_length_m: path,
        final_x: robot.x,
        final_y: robot.y,
        steps,
        trace,
    })
}
