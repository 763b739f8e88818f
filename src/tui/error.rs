//! Why the dashboard could not open, or an action in it failed. The message of each is what
//! the user reads: on the normal screen before the dashboard opens, in the status panel after.

use std::path::PathBuf;

use crate::anfis::AnfisError;
use crate::experiment::{ExperimentError, PresetError};
use crate::nav::NavError;

/// A dashboard error.
#[derive(Debug, thiserror::Error)]
pub enum TuiError {
    /// A preset file could not be used.
    #[error(transparent)]
    Preset(#[from] PresetError),
    /// The keymap file could not be used.
    #[error(transparent)]
    Keymap(#[from] super::keymap::KeymapError),
    /// A model file could not be read or written, or training failed.
    #[error("{}", describe(.0))]
    Anfis(#[from] AnfisError),
    /// A navigator could not be built.
    #[error(transparent)]
    Navigator(#[from] NavError),
    /// An experiment (generating training data) could not run.
    #[error(transparent)]
    Experiment(#[from] ExperimentError),
    /// A file could not be written or its folder made.
    #[error("{}: {source}", .path.display())]
    File {
        /// The file or folder.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// A file could not be read: missing, not a regular file, too large, not text.
    #[error("{}: {source}", .path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why.
        source: super::read::ReadError,
    },
    /// What the user asked for cannot be done now (the message says why).
    #[error("{0}")]
    Refused(String),
    /// Standard input or output is not a terminal (`ssh host anfis-osl` without `-t`).
    #[error("the dashboard needs a terminal: use ssh -t (or a subcommand: anfis-osl --help)")]
    NoTerminal,
    /// A signal ended the dashboard (SIGINT, SIGQUIT): the process exits with `code`.
    #[error("stopped by {name}")]
    Signal {
        /// The signal's name.
        name: &'static str,
        /// The exit status (128 + the signal's number).
        code: i32,
    },
    /// The terminal could not be set up or drawn to.
    #[error("terminal: {0}")]
    Terminal(#[from] std::io::Error),
}

/// An engine error with its causes (an I/O error's own message names only the file).
fn describe(e: &AnfisError) -> String {
    let mut s = e.to_string();
    let mut src = std::error::Error::source(e);
    while let Some(c) = src {
        s.push_str(&format!(": {c}"));
        src = c.source();
    }
    s
}
