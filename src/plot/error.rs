//! [`PlotError`]: why a figure could not be made, each variant carrying the file (and line)
//! at fault. An underlying error (I/O, JSON, the ANFIS engine's) is kept as the source rather
//! than repeated in the message, so `{:#}` (anyhow's chain) reads `file: what: why` once.

use std::path::PathBuf;

use crate::anfis::AnfisError;
use crate::base::FieldErrors;

/// Why a figure could not be made; the message names the file (and line) at fault.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// An input file could not be read.
    #[error("{}: cannot read", crate::base::text::path(path))]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The figure could not be written.
    #[error("{}: cannot write the figure", crate::base::text::path(path))]
    Write {
        /// The figure's file.
        path: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// A line of an input file is malformed (a wrong field count, a missing column, a value
    /// that is not a number or not a known name).
    #[error("{file}:{line}: {message}")]
    Parse {
        /// The file, as given.
        file: String,
        /// The file's physical line, 1-based.
        line: u64,
        /// What is wrong.
        message: String,
    },
    /// An `eval --json` file is not the JSON array `eval` prints.
    #[error("{file}:{line}:{column}")]
    Json {
        /// The file, as given.
        file: String,
        /// 1-based line of the error.
        line: usize,
        /// 1-based column of the error.
        column: usize,
        /// What the JSON reader found.
        #[source]
        source: serde_json::Error,
    },
    /// An input file is well-formed but holds nothing to draw, or values out of range.
    #[error("{file}: {message}")]
    Invalid {
        /// The file, as given.
        file: String,
        /// What is wrong.
        message: String,
    },
    /// The output file's extension is neither `.svg` nor `.png`.
    #[error(
        "{}: unknown figure format `.{extension}`; use .svg or .png",
        crate::base::text::path(path)
    )]
    UnknownFormat {
        /// The output file.
        path: PathBuf,
        /// Its extension, lower-cased.
        extension: String,
    },
    /// The output file has no extension to tell the format.
    #[error(
        "{}: no extension; name the figure FILE.svg or FILE.png",
        crate::base::text::path(path)
    )]
    NoExtension {
        /// The output file.
        path: PathBuf,
    },
    /// The preset's world could not be made (its fields are out of range), one line per field.
    #[error("{}", errors.with_context("preset"))]
    World {
        /// Every field at fault.
        errors: FieldErrors,
    },
    /// A model file could not be read (the ANFIS engine's error, unchanged).
    #[error(transparent)]
    Model(#[from] AnfisError),
    /// The figure is too large (or empty) for a raster image.
    #[error("cannot make a {width} x {height} pixel image")]
    Canvas {
        /// Requested width in pixels.
        width: u32,
        /// Requested height in pixels.
        height: u32,
    },
    /// The PNG encoder failed.
    #[error("cannot encode the PNG")]
    Encode(#[source] Box<dyn std::error::Error + Send + Sync>),
}

/// The plot layer's result.
pub type Result<T> = std::result::Result<T, PlotError>;
