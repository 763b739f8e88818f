//! One search episode: warm the plume up, then sense, decide and step until the robot reaches
//! the source or the time runs out. [`Episode`] steps one control step at a time (the
//! dashboard drives it); [`run_episode`] runs one to the end.

use nalgebra::Point2;
use serde::Serialize;

use super::preset::Preset;
use super::trace::TraceRow;
use crate::base::Checked;
use crate::nav::{Decision, Navigator, Phase};
use crate::sim::geom::distance;
use crate::sim::{Readings, World};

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

impl Outcome {
    /// The name in reports (`found`, `time_limit`, `wrong_declaration`).
    pub fn name(self) -> &'static str {
        match self {
            Outcome::Found => "found",
            Outcome::TimeLimit => "time_limit",
            Outcome::WrongDeclaration => "wrong_declaration",
        }
    }
}

/// The result of one episode (its JSON form is what `run --json` prints).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EpisodeResult {
    /// The navigator's name.
    pub navigator: String,
    /// The seed of the wind and plume noise.
    pub seed: u64,
    /// Whether the source was found.
    pub success: bool,
    /// How the episode ended.
    pub outcome: Outcome,
    /// Search time: to success, or to the end (s).
    pub time_s: f64,
    /// Time of the first detection, if any (s).
    pub first_detection_s: Option<f64>,
    /// Distance travelled (m).
    pub path_length_m: f64,
    /// Final position, x (m).
    pub final_x: f64,
    /// Final position, y (m).
    pub final_y: f64,
    /// Control steps taken.
    pub steps: usize,
    /// One row per control step and the final state, when asked for.
    #[serde(skip)]
    pub trace: Vec<TraceRow>,
}

impl EpisodeResult {
    /// Where the robot ended (m).
    pub fn final_position(&self) -> Point2<f64> {
        Point2::new(self.final_x, self.final_y)
    }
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
    /// Builds the world for `seed` (with the seed's layout, if the preset draws one), warms it
    /// up, and places the robot at its start.
    pub fn new(
        preset: &Checked<Preset>,
        nav: Box<dyn Navigator>,
        seed: u64,
        keep_trace: bool,
    ) -> Self {
        // A preset with a `layout` draws its source and start from the seed.
        let preset = preset.for_seed(seed);
        let mut world = World::new(preset.world(), seed);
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
        e
    }

    /// The world.
    pub fn world(&self) -> &World {
        &self.world
    }
    /// The navigator.
    pub fn navigator(&self) -> &dyn Navigator {
        self.nav.as_ref()
    }
    /// The readings and the decision of the latest step.
    pub fn last(&self) -> Option<&(Readings, Decision)> {
        self.last.as_ref()
    }
    /// Every step so far, when the trace is kept.
    pub fn trace(&self) -> &[TraceRow] {
        &self.trace
    }
    /// `Some` once the episode has ended.
    pub fn outcome(&self) -> Option<Outcome> {
        self.outcome
    }
    /// Time of the first detection (s).
    pub fn first_detection_s(&self) -> Option<f64> {
        self.first_detection_s
    }
    /// Distance travelled so far (m).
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
            self.trace.push(TraceRow {
                readings: r,
                psi_c: d.psi_c,
                phase: d.phase,
                estimate: self.nav.estimate(),
            });
        }
        self.last = Some((r, d));
        if d.phase == Phase::Declared
            && let Some(at) = self.nav.estimate()
        {
            let hit = distance(&at, &self.world.config().source.position) <= self.success_radius_m;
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
            self.trace.push(TraceRow {
                readings: self.world.sense(),
                psi_c: 0.0,
                phase,
                estimate: self.nav.estimate(),
            });
        }
        let outcome = self.outcome.unwrap_or(Outcome::TimeLimit);
        let at = self.world.robot().position;
        EpisodeResult {
            navigator: self.nav.name().to_string(),
            seed: self.seed,
            success: outcome == Outcome::Found,
            outcome,
            time_s: self.world.time_s(),
            first_detection_s: self.first_detection_s,
            path_length_m: self.path_length_m,
            final_x: at.x,
            final_y: at.y,
            steps: self.steps,
            trace: self.trace,
        }
    }
}

/// Runs `nav` in the preset's world with `seed` to the end. With `keep_trace`, every step is
/// recorded.
pub fn run_episode(
    preset: &Checked<Preset>,
    nav: Box<dyn Navigator>,
    seed: u64,
    keep_trace: bool,
) -> EpisodeResult {
    Episode::new(preset, nav, seed, keep_trace).finish()
}
