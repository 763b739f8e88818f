//! Errors of the ANFIS engine: one enum, each variant naming where the problem is
//! (file, line, column or field) and what is wrong.

use std::path::PathBuf;

/// Everything the ANFIS engine can refuse or fail at.
#[derive(Debug, thiserror::Error)]
pub enum AnfisError {
    /// A file could not be read or written.
    #[error("{}", path.display())]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    /// A CSV data file is malformed; `line` is 1-based, `column` 1-based when known.
    #[error("{}: line {line}{}: {message}", path.display(), column.map(|c| format!(", column {c}")).unwrap_or_default())]
    Csv {
        path: PathBuf,
        line: u64,
        column: Option<usize>,
        message: String,
    },
    /// A model file is malformed or holds an invalid value; `field` is a path such as
    /// `inputs[2].mfs[0].params[0]`.
    #[error("{}: {field}: {message}", path.display())]
    ModelFile {
        path: PathBuf,
        field: String,
        message: String,
    },
    /// A MATLAB .fis file is malformed or holds what a first-order Sugeno ANFIS cannot
    /// represent; `section` is `[System]`, `[Input2]`, ...; `line` is 1-based.
    #[error("{}: line {line} ({section}): {message}", path.display())]
    Fis {
        path: PathBuf,
        section: String,
        line: usize,
        message: String,
    },
    /// A model (built in memory or loaded) is inconsistent; `field` names the part.
    #[error("invalid model: {field}: {message}")]
    InvalidModel { field: String, message: String },
    /// A training parameter is out of range.
    #[error("invalid training parameter {field}: {message}")]
    InvalidParam { field: String, message: String },
    /// Data does not fit the model or the training request.
    #[error("invalid data: {0}")]
    InvalidData(String),
    /// An input column is constant, so no grid partition can cover it.
    #[error("input column {column} ('{name}') is constant ({value}): it cannot be partitioned")]
    DegenerateInput {
        /// 1-based column number.
        column: usize,
        name: String,
        value: f64,
    },
    /// The numbers went bad (singular system, non-finite parameters).
    #[error("numerical failure: {0}")]
    Numerical(String),
}

/// Result alias of the engine.
pub type Result<T> = std::result::Result<T, AnfisError>;

pub(crate) fn invalid_param(field: &str, message: impl Into<String>) -> AnfisError {
    AnfisError::InvalidParam {
        field: field.to_string(),
        message: message.into(),
    }
}

pub(crate) fn invalid_model(field: impl Into<String>, message: impl Into<String>) -> AnfisError {
    AnfisError::InvalidModel {
        field: field.into(),
        message: message.into(),
    }
}
