//! What an exported frame's figure is drawn from, and the writer the binary hands the
//! dashboard to draw it (the figure layer, `plot`, which the dashboard does not import).

use std::path::Path;
use std::sync::Arc;

use crate::experiment::{Preset, TraceRow};
use crate::sim::World;

/// What a frame's figure shows.
pub struct FrameFigure<'a> {
    /// The preset in use (its area and source).
    pub preset: &'a Preset,
    /// The world at the frame's time (the plume drawn is its concentration now).
    pub world: &'a World,
    /// Every robot's path so far, with its name (the episode's first).
    pub paths: Vec<(String, &'a [TraceRow])>,
    /// `paper-test2.ron · anfis vs moth · seed 2 · t = 61.8 s`.
    pub title: String,
}

/// Writes a frame's figure as SVG to a path (atomically); an error in words.
pub type DrawFigure = dyn Fn(&FrameFigure<'_>, &Path) -> Result<(), String> + Send + Sync;

/// What draws exported frames' figures.
#[derive(Clone)]
pub struct FigureWriter(pub Arc<DrawFigure>);

impl std::fmt::Debug for FigureWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("FigureWriter")
    }
}
