//! Figures as SVG or PNG, drawn by hand with no system font or display dependency: search
//! trajectories over the mean plume ([`trajectory`]), training RMSE curves ([`rmse`]), a model's
//! membership functions ([`mfs`]), a chart of `eval` summaries ([`eval_chart`]) and one of
//! ANFIS epoch times against their floating-point bound ([`epoch_chart`]). Inputs are
//! read here too (trace and log CSV, eval JSON), with errors ([`PlotError`]) that name the file
//! and line. Imports the simulator, the ANFIS engine and the experiment layer; no UI code.
//!
//! Each figure module's `draw` returns an [`Svg`]: the figure's display list, from which
//! [`encode`] writes SVG or PNG bytes and [`write_figure`] a file.

#![warn(missing_docs)]

pub mod epoch_chart;
pub mod eval_chart;
pub mod mfs;
pub mod rmse;
pub mod svg;
pub mod trajectory;

mod axes;
mod error;
mod input;
mod item;
mod legend;
mod markup;
mod png;

use std::path::Path;

pub use error::{PlotError, Result};
pub use png::rgb;
pub use svg::Svg;

/// Output formats, chosen by the output file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    /// SVG text (`.svg`).
    Svg,
    /// A PNG raster of the same drawing at twice the SVG's pixel size (`.png`).
    Png,
}

impl Format {
    /// The format of `path` from its extension: `.svg` or `.png` (any case).
    pub fn from_path(path: &Path) -> Result<Format> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match ext.as_deref() {
            Some("svg") => Ok(Format::Svg),
            Some("png") => Ok(Format::Png),
            Some(other) => Err(PlotError::UnknownFormat {
                path: path.to_path_buf(),
                extension: other.to_string(),
            }),
            None => Err(PlotError::NoExtension {
                path: path.to_path_buf(),
            }),
        }
    }
}

/// The figure's bytes in `format`.
pub fn encode(svg: &Svg, format: Format) -> Result<Vec<u8>> {
    match format {
        Format::Svg => Ok(svg.finish().into_bytes()),
        Format::Png => png::render(svg),
    }
}

/// Writes a finished figure to `path` atomically, in the format its extension names; returns
/// the number of bytes written.
pub fn write_figure(path: &Path, svg: &Svg) -> Result<usize> {
    let bytes = encode(svg, Format::from_path(path)?)?;
    crate::base::write_atomic_bytes(path, &bytes).map_err(|source| PlotError::Write {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(bytes.len())
}
