//! Navigators: from the robot's sensor readings (and their own memory) to a heading command
//! and the phase they are in. The zigzag plume finder, the two instructors (moth-inspired and
//! Bayesian) and the ANFIS navigator all implement [`Navigator`].

pub mod anfis;
pub mod bayes;
pub mod bayes_map;
pub mod moth;
pub mod shadow;
pub mod zigzag;

use serde::{Deserialize, Serialize};

use crate::sim::{Area, Readings};

pub use anfis::AnfisNav;
pub use bayes::{Bayes, BayesParams};
pub use moth::{Moth, MothParams};
pub use shadow::Shadowed;
pub use zigzag::{Zigzag, ZigzagParams};

/// What a navigator is doing, for traces and drawing.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Phase {
    /// Plume finding: crosswind legs before the first detection.
    Zigzag,
    /// Moth: upwind while detecting.
    Surge,
    /// Moth: crosswind legs after losing the plume.
    Cast,
    /// Bayesian: heading to the most probable source cell.
    Bayes,
    /// Heading from a trained ANFIS model.
    Anfis,
    /// The navigator has declared the source.
    Declared,
}

impl Phase {
    pub fn name(self) -> &'static str {
        match self {
            Phase::Zigzag => "zigzag",
            Phase::Surge => "surge",
            Phase::Cast => "cast",
            Phase::Bayes => "bayes",
            Phase::Anfis => "anfis",
            Phase::Declared => "declared",
        }
    }
}

/// One control decision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decision {
    /// Heading command psi_c (rad, in [-pi, pi], positive = clockwise; see `sim::robot`).
    pub psi_c: f64,
    pub phase: Phase,
}

/// What every navigator knows of the task before it starts: the search area and the control
/// step.
#[derive(Debug, Clone, PartialEq)]
pub struct NavContext {
    pub area: Area,
    /// Control step (s).
    pub dt: f64,
}

/// A grid of values over the area, for drawing a navigator's internal state (the Bayesian
/// source probability map). Cell (i, j) spans x_min + i w .. x_min + (i+1) w (likewise y);
/// `values` is row-major by y, row 0 at y_min.
#[derive(Debug, Clone, Copy)]
pub struct MapView<'a> {
    pub x_min: f64,
    pub x_max: f64,
    pub y_min: f64,
    pub y_max: f64,
    pub nx: usize,
    pub ny: usize,
    pub values: &'a [f64],
}

/// A navigation strategy. Called once per control step with the current readings.
pub trait Navigator: Send {
    /// Short name as given on the command line (`zigzag`, `moth`, ...).
    fn name(&self) -> &'static str;
    fn decide(&mut self, readings: &Readings) -> Decision;
    /// Internal state worth drawing, if any (the Bayesian map).
    fn map(&self) -> Option<MapView<'_>> {
        None
    }
    /// Where the navigator believes the source is, if it has an estimate (m).
    fn estimate(&self) -> Option<(f64, f64)> {
        None
    }
}

/// The heading command that turns heading `psi` toward `target` (rad, positive clockwise).
pub fn command_toward(psi: f64, target: f64) -> f64 {
    crate::sim::angle::wrap(psi - target)
}
