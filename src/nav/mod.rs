//! Navigators: from the robot's sensor readings (and their own memory) to a heading command
//! and the phase they are in. The zigzag plume finder, the two instructors (moth-inspired and
//! Bayesian), infotaxis and the ANFIS navigator all implement [`Navigator`]; so can a user's
//! own.
//!
//! ```
//! use anfis_osl::base::Validate;
//! use anfis_osl::nav::{Moth, MothParams, NavContext, Navigator, Phase, ZigzagParams};
//! use anfis_osl::sim::Readings;
//!
//! let mut moth = Moth::new(
//!     MothParams::default().check()?,
//!     ZigzagParams::default().check()?,
//!     NavContext::default(),
//! );
//! // Wind toward +x (upwind is -x), facing upwind, in the plume: the moth surges upwind,
//! // 20 deg off the wind line (its alternating surge offset).
//! let mut r = Readings::at(0.0, 50.0, 0.0, std::f64::consts::PI, 1.0, 0.0);
//! r.detected = true;
//! let d = moth.decide(&r);
//! assert_eq!(d.phase, Phase::Surge);
//! assert!((d.psi_c.abs().to_degrees() - 20.0).abs() < 1e-9);
//! # Ok::<(), anfis_osl::base::FieldErrors>(())
//! ```

pub mod anfis;
mod bayes;
mod bayes_map;
pub mod cells;
pub mod cost;
mod error;
pub mod features;
mod infotaxis;
mod infotaxis_belief;
pub mod inputs;
mod labels;
mod ln_1p;
mod memory;
mod moth;
mod shadow;
mod zigzag;

use nalgebra::Point2;
use serde::{Deserialize, Serialize};

use crate::sim::{Area, PictureGrid, Readings};

pub use anfis::{AnfisNav, Finder, check_model};
pub use bayes::{Bayes, BayesParams};
pub use bayes_map::SourceMap;
pub use error::NavError;
pub use features::{Memory, RowBuilder};
pub use infotaxis::{Infotaxis, InfotaxisParams, Objective};
pub use infotaxis_belief::{Belief, Outcomes, PlumeLikelihood};
pub use inputs::{Input, InputRow};
pub use labels::{has_paper_inputs, name_paper_sets};
pub use moth::{Moth, MothParams};
pub use shadow::{Labels, Shadowed};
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
    /// Infotaxis: the heading that minimises the belief's expected entropy.
    Infotaxis,
    /// The navigator has declared the source.
    Declared,
}

impl Phase {
    /// Every phase, in the order above.
    pub const ALL: [Phase; 7] = [
        Phase::Zigzag,
        Phase::Surge,
        Phase::Cast,
        Phase::Bayes,
        Phase::Anfis,
        Phase::Infotaxis,
        Phase::Declared,
    ];

    /// The name traces use (`zigzag`, `surge`, ...).
    pub fn name(self) -> &'static str {
        match self {
            Phase::Zigzag => "zigzag",
            Phase::Surge => "surge",
            Phase::Cast => "cast",
            Phase::Bayes => "bayes",
            Phase::Anfis => "anfis",
            Phase::Declared => "declared",
            Phase::Infotaxis => "infotaxis",
        }
    }

    /// The phase of a trace's name for it.
    pub fn from_name(name: &str) -> Option<Phase> {
        Phase::ALL.into_iter().find(|p| p.name() == name)
    }
}

/// One control decision.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Decision {
    /// Heading command psi_c (rad, in [-pi, pi], positive = clockwise; see `sim::Robot`).
    pub psi_c: f64,
    /// What the navigator is doing.
    pub phase: Phase,
}

/// What every navigator knows of the task before it starts: the search area and the control
/// step. The default is the area and step of `presets/default.ron`.
#[derive(Debug, Clone, PartialEq)]
pub struct NavContext {
    /// The search area (m).
    pub area: Area,
    /// Control step (s).
    pub dt: f64,
}

impl Default for NavContext {
    fn default() -> Self {
        Self {
            area: Area::default(),
            dt: 0.1,
        }
    }
}

/// A grid of values over the area, for drawing a navigator's internal state (the Bayesian
/// source probability map); `values` is row-major by y, row 0 at the grid's y_min.
#[derive(Debug, Clone, Copy)]
pub struct MapView<'a> {
    /// The cells.
    pub grid: PictureGrid,
    /// One value per cell.
    pub values: &'a [f64],
}

/// A navigation strategy. Called once per control step with the current readings.
pub trait Navigator: Send {
    /// Short name as given on the command line (`zigzag`, `moth`, ...).
    fn name(&self) -> &str;
    /// The heading command for these readings, and the phase it belongs to.
    fn decide(&mut self, readings: &Readings) -> Decision;
    /// Internal state worth drawing, if any (the Bayesian map, the infotaxis belief).
    fn map(&self) -> Option<MapView<'_>> {
        None
    }
    /// Where the navigator believes the source is, if it has an estimate (m).
    fn estimate(&self) -> Option<Point2<f64>> {
        None
    }
    /// The model driving and the input row it was given at the latest step, memory
    /// included (the ANFIS navigator).
    fn model_row(&self) -> Option<(&crate::anfis::Model, &[f64])> {
        None
    }
}

/// The heading command that turns heading `psi` toward `target` (rad, positive clockwise).
pub fn command_toward(psi: f64, target: f64) -> f64 {
    crate::sim::angle::wrap(psi - target)
}

/// The command toward a point `to` from the readings' position and heading (rad).
pub fn command_to_point(r: &Readings, to: &Point2<f64>) -> f64 {
    command_toward(r.psi, crate::sim::geom::bearing(&r.position, to))
}
