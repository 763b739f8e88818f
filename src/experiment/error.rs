//! Why an experiment could not run. A wrapped cause is the error's `source`, never also pasted
//! into its message: the binary prints the chain (`outer: cause`), so the cause reads once.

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
    /// A plume movie could not be read or written.
    #[error(transparent)]
    Movie(#[from] crate::sim::movie::MovieError),
    /// Values out of range; `name` says whose (a preset, with its start; a request).
    #[error("{}", .errors.with_context(.name))]
    Invalid {
        /// Whose values.
        name: String,
        /// Every range error.
        errors: FieldErrors,
    },
    /// A navigator cannot be built for a preset (why is the source, not in the message).
    #[error("{preset}: navigator {navigator}")]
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
    /// A trace file that cannot be replayed: unreadable, malformed, or not a search of the
    /// preset and seed given.
    #[error("{file}{}: {what}", .line.map_or(String::new(), |l| format!(":{l}")))]
    Trace {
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
    /// A file could not be written or read (why is the source, not in the message).
    #[error("{}", crate::base::text::path(.path))]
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

#[cfg(test)]
mod tests {
    use super::*;
    use std::error::Error as _;

    /// The message with every cause after it, as the binary prints an error.
    fn chain(e: &dyn std::error::Error) -> String {
        let mut s = e.to_string();
        let mut at = e.source();
        while let Some(c) = at {
            s.push_str(&format!(": {c}"));
            at = c.source();
        }
        s
    }

    #[test]
    fn a_wrapped_cause_reads_once_in_the_chain() {
        let io = ExperimentError::Io {
            path: PathBuf::from("shard.csv"),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"),
        };
        let nav = ExperimentError::Navigator {
            preset: "p".into(),
            navigator: "anfis".into(),
            source: NavError::NoModel,
        };
        for (e, cause) in [(&io, "no such file"), (&nav, "needs a trained model")] {
            let text = chain(e);
            assert_eq!(text.matches(cause).count(), 1, "{text}");
            assert!(e.source().is_some(), "{text}");
        }
        assert_eq!(chain(&io), "shard.csv: no such file");
    }
}
