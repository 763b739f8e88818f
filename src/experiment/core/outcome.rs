//! How a search ended and what it measured: the result one episode gives, whether it ran in
//! its own world ([`Episode`](super::episode::Episode)) or beside others in a shared one.

use nalgebra::Point2;
use serde::Serialize;

use super::trace::TraceRow;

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
