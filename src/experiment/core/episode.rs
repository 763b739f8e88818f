//! One search episode: warm the plume up, then sense, decide and step until the robot reaches
//! the source or the time runs out. [`Episode`] steps one control step at a time (the
//! dashboard drives it); [`run_episode`] runs one to the end.

use nalgebra::Point2;
use serde::Serialize;

use super::preset::Preset;
use super::search::Search;
use super::trace::TraceRow;
use crate::base::Checked;
use crate::nav::{Decision, Navigator};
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
    /// Every outcome.
    pub const ALL: [Outcome; 3] = [
        Outcome::Found,
        Outcome::TimeLimit,
        Outcome::WrongDeclaration,
    ];

    /// The outcome named `name` in reports.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|o| o.name() == name)
    }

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
    search: Search,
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
        let search = Search::new(&preset, nav, seed, keep_trace, world.distance_to_source());
        Self { world, search }
    }

    /// The world.
    pub fn world(&self) -> &World {
        &self.world
    }
    /// The navigator.
    pub fn navigator(&self) -> &dyn Navigator {
        self.search.navigator()
    }
    /// The readings and the decision of the latest step.
    pub fn last(&self) -> Option<&(Readings, Decision)> {
        self.search.last()
    }
    /// Every step so far, when the trace is kept.
    pub fn trace(&self) -> &[TraceRow] {
        self.search.trace()
    }
    /// `Some` once the episode has ended.
    pub fn outcome(&self) -> Option<Outcome> {
        self.search.outcome()
    }
    /// Time of the first detection (s).
    pub fn first_detection_s(&self) -> Option<f64> {
        self.search.first_detection_s()
    }
    /// Distance travelled so far (m).
    pub fn path_length_m(&self) -> f64 {
        self.search.path_length_m()
    }

    /// One control step: sense, decide, move. Does nothing once the episode has ended;
    /// returns the outcome when it has.
    pub fn step(&mut self) -> Option<Outcome> {
        if self.search.outcome().is_none()
            && let Some(psi_c) = self.search.decide(self.world.sense())
        {
            let moved = self.world.step(psi_c);
            self.search.moved(moved, self.world.distance_to_source());
        }
        self.search.outcome()
    }

    /// Runs to the end and returns the result.
    pub fn finish(mut self) -> EpisodeResult {
        while self.step().is_none() {}
        let world = &self.world;
        self.search
            .finish(|| world.sense(), world.robot().position, world.time_s())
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
