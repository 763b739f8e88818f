//! Errors of the ANFIS engine: one enum, each variant naming where the problem is
//! (file, line, column or field) and what is wrong.

use std::path::PathBuf;

use crate::base::{FieldError, FieldErrors};

/// Everything the ANFIS engine can refuse or fail at.
#[derive(Debug, thiserror::Error)]
pub enum AnfisError {
    /// A file could not be read or written.
    #[error("{}", crate::base::text::path(path))]
    Io {
        /// The file.
        path: PathBuf,
        /// What the operating system said.
        #[source]
        source: std::io::Error,
    },
    /// A CSV data file is malformed; `line` is 1-based, `column` 1-based when known.
    #[error("{}: line {line}{}: {message}", crate::base::text::path(path), column.map(|c| format!(", column {c}")).unwrap_or_default())]
    Csv {
        /// The file (or the name given to parsed text).
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// 1-based column (field), when one field is at fault.
        column: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// A value of a training log (`log`) that is not a number (or, in column 1, not an
    /// epoch); `line` and `column` are 1-based, `column` one of
    /// [`log::COLUMNS`](super::log::COLUMNS).
    #[error("{}: line {line}, column {column}: '{value}' is not {}", crate::base::text::path(path), log_value_kind(*column))]
    LogValue {
        /// The log (or the name given to parsed text).
        path: PathBuf,
        /// 1-based line.
        line: u64,
        /// 1-based column.
        column: usize,
        /// The field as found.
        value: String,
    },
    /// A model file is malformed or holds an invalid value; `field` is a path such as
    /// `inputs[2].mfs[0].params[0]`.
    #[error("{}: {field}: {message}", crate::base::text::path(path))]
    ModelFile {
        /// The file (or the name given to parsed text).
        path: PathBuf,
        /// Path of the field at fault, or `line L, column C` for a syntax error.
        field: String,
        /// What is wrong.
        message: String,
    },
    /// A MATLAB .fis file is malformed or holds what a first-order Sugeno ANFIS cannot
    /// represent; `section` is `[System]`, `[Input2]`, ...; `line` is 1-based.
    #[error(
        "{}: line {line} ({section}): {message}",
        crate::base::text::path(path)
    )]
    Fis {
        /// The file (or the name given to parsed text).
        path: PathBuf,
        /// The section at fault, with its brackets.
        section: String,
        /// 1-based line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// A model (built in memory or loaded) is inconsistent; `field` names the part.
    #[error("invalid model: {field}: {message}")]
    InvalidModel {
        /// The part of the model at fault (`inputs[1].mfs`, `consequents`, ...).
        field: String,
        /// What is wrong.
        message: String,
    },
    /// Training parameters are out of range: `field` and `message` are the first field at
    /// fault, `errors` every one (one line each in the message).
    #[error("invalid training parameter {field}: {message}{}", further(errors))]
    InvalidParam {
        /// The field of [`TrainParams`](super::TrainParams) at fault (the first).
        field: String,
        /// What is wrong with it.
        message: String,
        /// Every field at fault, the first included.
        errors: FieldErrors,
    },
    /// Data does not fit the model or the training request.
    #[error("invalid data: {0}")]
    InvalidData(String),
    /// Data sets to join have different columns.
    #[error("{set}: columns {columns} differ from {first}'s {expected}")]
    ColumnsDiffer {
        /// The set refused (a file, or a label).
        set: String,
        /// Its column names, comma-separated.
        columns: String,
        /// The set it was to join.
        first: String,
        /// That set's column names, comma-separated.
        expected: String,
    },
    /// A checking set whose number of columns is not the training set's.
    #[error("{set}: {columns} columns, the training data has {expected}")]
    ColumnCount {
        /// The checking set (its file).
        set: String,
        /// Its number of columns (inputs and the output).
        columns: usize,
        /// The training set's.
        expected: usize,
    },
    /// An input column is constant, so no grid partition can cover it.
    #[error("input column {column} ('{name}') is constant ({value}): it cannot be partitioned")]
    DegenerateInput {
        /// 1-based column number.
        column: usize,
        /// The column's name.
        name: String,
        /// Its only value.
        value: f64,
    },
    /// The numbers went bad (singular system, non-finite parameters).
    #[error("numerical failure: {0}")]
    Numerical(String),
}

/// Result alias of the engine.
pub type Result<T> = std::result::Result<T, AnfisError>;

pub(crate) fn invalid_param(field: &str, message: impl Into<String>) -> AnfisError {
    let message = message.into();
    AnfisError::InvalidParam {
        field: field.to_string(),
        errors: FieldErrors::from(FieldError::new(field, message.clone())),
        message,
    }
}

/// Every field at fault as one error (the first named, all kept); `None` if there is none.
pub(crate) fn invalid_params(errors: FieldErrors) -> Option<AnfisError> {
    let first = errors.iter().next()?.clone();
    Some(AnfisError::InvalidParam {
        field: first.path,
        message: first.message,
        errors,
    })
}

/// The lines of every parameter error after the first.
fn further(errors: &FieldErrors) -> String {
    errors
        .iter()
        .skip(1)
        .map(|e| format!("\ninvalid training parameter {}: {}", e.path, e.message))
        .collect()
}

pub(crate) fn invalid_model(field: impl Into<String>, message: impl Into<String>) -> AnfisError {
    AnfisError::InvalidModel {
        field: field.into(),
        message: message.into(),
    }
}

/// What a training log's `column` (1-based, [`log::COLUMNS`](super::log::COLUMNS)) must
/// hold, as errors word it.
pub(crate) fn log_value_kind(column: usize) -> &'static str {
    match column {
        1 => "an epoch",
        5 => "a count of epochs no less than the epoch",
        _ => "a number",
    }
}
