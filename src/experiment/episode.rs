//! One search episode: warm the plume up, then sense, decide and step until the robot reaches
//! the source or the time runs out. [`Episode`] steps one control step at a time (the
//! dashboard drives it); [`run_episode`] runs one to the end.

use serde::Serialize;

use super::preset::Preset;
use super::trace::TraceRow;
use crate::nav::{Decision, Navigator, Phase};
use crate::sim::{FieldError, Readings, World};

/// How an episode ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Outcome {
    /// The robot came within the success radius of the source.
    Found,
    /// The time limit passed first.
    TimeLimit,
    /// The navigator declared a source position farther than the success radius from the
    /// source. (A declaration within it counts as `Found`: a vision system would confirm it.)
    WrongDeclaration,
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
    /// One row per control step and the final state, when asked for.
    #[serde(skip)]
    pub trace: Vec<TraceRow>,
}

/// An episode in progress: the world, the navigator and what has happened so far.
pub struct Episode {
    world: World,
    nav: Box<dyn Navigator>,
    seed: u64,
    success_radius_m: f64,
    max_steps: usize,
    keep_trace: bool,
    trace: Vec<TraceRow>,
    first_detection_s: Option<f64>,
    path_length_m: f64,
    steps: usize,
    last: Option<(Readings, Decision)>,
    outcome: Option<Outcome>,
}

impl Episode {
    /// Builds the world for `seed`, warms it up, and places the robot at its start.
    pub fn new(
        preset: &Preset,
        nav: Box<dyn Navigator>,
        seed: u64,
        keep_trace: bool,
    ) -> Result<Self, Vec<FieldError>> {
        let mut world = World::new(preset.world_config(), seed)?;
        world.warm_up(preset.episode.warmup_s);
        let ep = &preset.episode;
        let mut e = Self {
            world,
            nav,
            seed,
            success_radius_m: ep.success_radius_m,
            max_steps: (ep.time_limit_s / ep.dt).round() as usize,
            keep_trace,
            trace: Vec::new(),
            first_detection_s: None,
            path_length_m: 0.0,
            steps: 0,
            last: None,
            outcome: None,
        };
        e.check_end();
        Ok(e)
    }

    pub fn world(&self) -> &World {
        &self.world
    }
    pub fn navigator(&self) -> &dyn Navigator {
        self.nav.as_ref()
    }
    /// The readings and the decision of the latest step.
    pub fn last(&self) -> Option<&(Readings, Decision)> {
        self.last.as_ref()
    }
    pub fn trace(&self) -> &[TraceRow] {
        &self.trace
    }
    /// `Some` once the episode has ended.
    pub fn outcome(&self) -> Option<Outcome> {
        self.outcome
    }
    pub fn first_detection_s(&self) -> Option<f64> {
        self.first_detection_s
    }
    pub fn path_length_m(&self) -> f64 {
        self.path_length_m
    }

    fn check_end(&mut self) {
        if self.world.distance_to_source() <= self.success_radius_m {
            self.outcome = Some(Outcome::Found);
        } else if self.steps >= self.max_steps {
            self.outcome = Some(Outcome::TimeLimit);
        }
    }

    /// One control step: sense, decide, move. Does nothing once the episode has ended;
    /// returns the outcome when it has.
    pub fn step(&mut self) -> Option<Outcome> {
        if self.outcome.is_some() {
            return self.outcome;
        }
        let r = self.world.sense();
        if r.detected && self.first_detection_s.is_none() {
            self.first_detection_s = Some(r.t);
        }
        let d = self.nav.decide(&r);
        if self.keep_trace {
            self.trace
                .push(TraceRow::new(&r, d.psi_c, d.phase, self.nav.estimate()));
        }
        self.last = Some((r, d));
        if d.phase == Phase::Declared
            && let Some((x, y)) = self.nav.estimate()
        {
            let src = &self.world.config().source;
            let hit = (x - src.x).hypot(y - src.y) <= self.success_radius_m;
            self.outcome = Some(if hit {
                Outcome::Found
            } else {
                Outcome::WrongDeclaration
            });
            return self.outcome;
        }
        self.path_length_m += self.world.step(d.psi_c);
        self.steps += 1;
        self.check_end();
        self.outcome
    }

    /// Runs to the end and returns the result.
    pub fn finish(mut self) -> EpisodeResult {
        while self.step().is_none() {}
        if self.keep_trace {
            let phase = self.last.map_or(Phase::Zigzag, |(_, d)| d.phase);
            self.trace.push(TraceRow::new(
                &self.world.sense(),
                0.0,
                phase,
                self.nav.estimate(),
            ));
        }
        let outcome = self.outcome.unwrap_or(Outcome::TimeLimit);
        let robot = self.world.robot();
        EpisodeResult {
            navigator: self.nav.name().to_string(),
            seed: self.seed,
            success: outcome == Outcome::Found,
            outcome,
            time_s: self.world.time_s(),
            first_detection_s: self.first_detection_s,
            path_length_m: self.path_length_m,
            final_x: robot.x,
            final_y: robot.y,
            steps: self.steps,
            trace: self.trace,
        }
    }
}

/// Runs `nav` in the preset's world with `seed` to the end. With `keep_trace`, every step is
/// recorded.
pub fn run_episode(
    preset: &Preset,
    nav: Box<dyn Navigator>,
    seed: u64,
    keep_trace: bool,
) -> Result<EpisodeResult, Vec<FieldError>> {
    Ok(Episode::new(preset, nav, seed, keep_trace)?.finish())
}
