//! The seam to the ANFIS engine: loading and saving models, what the membership-function panel
//! draws, and the training job. Everything else in the dashboard works without the engine;
//! until it is merged into this branch, these functions say so instead of doing it.

use std::path::Path;

use crate::experiment::Preset;
use crate::sim::Readings;

use super::train::Job;

/// Said wherever the dashboard needs the engine and this build has none.
pub const NOT_YET: &str = "the ANFIS engine is not in this build yet";

/// Whether this build can load, save and train models.
pub const AVAILABLE: bool = false;

/// A trained ANFIS model (empty until the engine lands: never constructed).
#[derive(Debug, Clone)]
pub enum Model {}

/// One membership function's shape, as the panel evaluates it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MfShape {
    /// MATLAB gaussmf [sigma c].
    Gauss { sigma: f64, c: f64 },
    /// MATLAB gbellmf [a b c].
    Bell { a: f64, b: f64, c: f64 },
}

impl MfShape {
    pub fn grade(&self, x: f64) -> f64 {
        match *self {
            MfShape::Gauss { sigma, c } => {
                let z = (x - c) / sigma;
                (-0.5 * z * z).exp()
            }
            MfShape::Bell { a, b, c } => 1.0 / (1.0 + ((x - c) / a).abs().powf(2.0 * b)),
        }
    }
}

/// One input as the panel shows it.
#[derive(Debug, Clone, PartialEq)]
pub struct InputView {
    pub name: String,
    pub range: [f64; 2],
    pub mfs: Vec<MfShape>,
    /// The input's current value, when the robot is sensing.
    pub value: Option<f64>,
}

/// What the membership-function panel draws.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MfView {
    pub inputs: Vec<InputView>,
    /// The strongest rules now: label (`in1=mf2 & ...`) and normalised firing strength.
    pub rules: Vec<(String, f64)>,
}

/// Reads a model file.
pub fn load(path: &Path) -> Result<Model, String> {
    Err(format!("{}: cannot load: {NOT_YET}", path.display()))
}

/// Writes a model file atomically.
pub fn save(model: &Model, _path: &Path) -> Result<(), String> {
    match *model {}
}

/// The panel's view of `model` at the current readings.
pub fn mf_view(model: &Model, _readings: Option<&Readings>) -> MfView {
    match *model {}
}

/// Starts training in the background on data generated now from the preset's instructor.
pub fn start_training(_preset: &Preset) -> Result<Job<Model>, String> {
    Err(format!("cannot train: {NOT_YET}"))
}
