//! Why an experiment could not run.

use std::path::PathBuf;

use super::core::preset::PresetError;
use crate::base::FieldErrors;
use crate::nav::NavError;

/// An experiment (episode, batch, data generation, statistics) that cannot run.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// A preset file could not be read or is malformed.
    #[error(transparent)]
    Preset(#[from] PresetError),
    /// Values out of range; `name` says whose (a preset, with its start; a request).
    #[error("{}", .errors.with_context(.name))]
    Invalid {
        /// Whose values.
        name: String,
        /// Every range error.
        errors: FieldErrors,
    },
    /// A navigator cannot be built for a preset.
    #[error("{preset}: navigator {navigator}: {source}")]
    Navigator {
        /// The preset's name.
        preset: String,
        /// The navigator's name.
        navigator: String,
        /// Why.
        source: NavError,
    },
    /// A `--shard K/N` that is not one.
    #[error("shard `{given}`: {why}")]
    BadShard {
        /// What was given.
        given: String,
        /// What is wrong.
        why: &'static str,
    },
    /// A parameter sweep (`--set`, a sweep file) that cannot be expanded.
    #[error("sweep {what}")]
    BadSweep {
        /// The argument or file and what is wrong.
        what: String,
    },
    /// A sweep too large to run: `what` says which counts multiply to what.
    #[error("{what}")]
    TooLarge {
        /// The counts and their product, or where it overflowed.
        what: String,
    },
    /// A shard file that cannot be merged: unreadable, or not of the sweep its fellows are of.
    #[error("{file}{}: {what}", .line.map_or(String::new(), |l| format!(":{l}")))]
    Shard {
        /// The file.
        file: String,
        /// 1-based line, when one is at fault.
        line: Option<usize>,
        /// What is wrong.
        what: String,
    },
    /// A set of shards that does not make a whole sweep (one missing, one twice).
    #[error("{what}")]
    Merge {
        /// What is wrong, naming the shards.
        what: String,
    },
    /// A file could not be written or read.
    #[error("{}: {source}", .path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        source: std::io::Error,
    },
}

impl ExperimentError {
    /// Range errors of `name`.
    pub fn invalid(name: impl Into<String>, errors: FieldErrors) -> Self {
        ExperimentError::Invalid {
            name: name.into(),
            errors,
        }
    }
}
