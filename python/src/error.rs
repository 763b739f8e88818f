//! Rust errors as Python exceptions, with the message the command line prints (`error: ...`
//! without the prefix): the error and its causes, each said once. A missing file is a
//! `FileNotFoundError`, another failed read or write an `OSError` of its kind; anything wrong
//! with what was given is a `ValueError`.

use std::error::Error;
use std::io::ErrorKind;

use anfis_osl::experiment::PresetError;
use pyo3::PyErr;
use pyo3::exceptions::{
    PyFileNotFoundError, PyIsADirectoryError, PyOSError, PyPermissionError, PyValueError,
};

/// The error and its causes, joined by `: `, a cause already in the text said once.
pub fn message(e: &(dyn Error + 'static)) -> String {
    let mut text = e.to_string();
    let mut cause = e.source();
    while let Some(c) = cause {
        let t = c.to_string();
        if !text.contains(&t) {
            text.push_str(": ");
            text.push_str(&t);
        }
        cause = c.source();
    }
    text
}

/// The first I/O error in the chain, if any.
fn io_kind(e: &(dyn Error + 'static)) -> Option<ErrorKind> {
    let mut at: Option<&(dyn Error + 'static)> = Some(e);
    while let Some(c) = at {
        if let Some(io) = c.downcast_ref::<std::io::Error>() {
            return Some(io.kind());
        }
        // A preset's read error is in its message, not chained.
        if let Some(PresetError::Io { error, .. }) = c.downcast_ref::<PresetError>() {
            return Some(error.kind());
        }
        at = c.source();
    }
    None
}

/// The Python exception for `e`.
pub fn to_py(e: &(dyn Error + 'static)) -> PyErr {
    let text = message(e);
    match io_kind(e) {
        Some(ErrorKind::NotFound) => PyFileNotFoundError::new_err(text),
        Some(ErrorKind::PermissionDenied) => PyPermissionError::new_err(text),
        Some(ErrorKind::IsADirectory) => PyIsADirectoryError::new_err(text),
        Some(
            ErrorKind::InvalidData
            | ErrorKind::InvalidInput
            | ErrorKind::UnexpectedEof
            | ErrorKind::FileTooLarge,
        ) => PyValueError::new_err(text),
        Some(_) => PyOSError::new_err(text),
        None => PyValueError::new_err(text),
    }
}

/// `Result` with the error turned into its Python exception.
pub trait IntoPy<T> {
    /// The value, or the error as a Python exception.
    fn py(self) -> Result<T, PyErr>;
}

impl<T, E: Error + 'static> IntoPy<T> for Result<T, E> {
    fn py(self) -> Result<T, PyErr> {
        self.map_err(|e| to_py(&e))
    }
}

/// A `ValueError` with this message.
pub fn value_error(text: impl Into<String>) -> PyErr {
    PyValueError::new_err(text.into())
}
