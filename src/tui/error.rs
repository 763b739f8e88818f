//! Why the dashboard could not open, or an action in it failed. The message of each is what
//! the user reads: on the normal screen before the dashboard opens, in the status panel after.
//! A cause is either in the message or in the chain ([`std::error::Error::source`]), never
//! both: the status panel and the message log show only messages, so the causes of the
//! dashboard's own variants are in their messages and not chained, and so are those of the
//! wrapped errors that chain theirs (the engine's, the experiment's: [`chain`] writes them
//! into the message once); the other wrapped errors (`transparent`) have no chain.

use std::path::PathBuf;

use crate::anfis::AnfisError;
use crate::experiment::{ExperimentError, NavigatorKind, PresetError};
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
    /// A model file could not be read or written, or training failed (its causes in the
    /// message).
    #[error("{}", chain(.0))]
    Anfis(AnfisError),
    /// A navigator could not be built.
    #[error(transparent)]
    Navigator(#[from] NavError),
    /// An experiment (generating training data, building an episode) could not run (its
    /// causes in the message: a navigator's or a file's reason is chained by
    /// [`ExperimentError`]).
    #[error("{}", chain(.0))]
    Experiment(ExperimentError),
    /// A file could not be written or its folder made.
    #[error("{}: {cause}", .path.display())]
    File {
        /// The file or folder.
        path: PathBuf,
        /// Why (in the message, not chained).
        cause: std::io::Error,
    },
    /// A file could not be read: missing, not a regular file, too large, not text.
    #[error("{}: {cause}", .path.display())]
    Read {
        /// The file.
        path: PathBuf,
        /// Why (in the message, not chained).
        cause: std::io::Error,
    },
    /// What the user asked for cannot be done now (the message says why).
    #[error(transparent)]
    Refused(#[from] Refusal),
    /// A flag's value could not be used (each line: the flag, the field, what is wrong).
    #[error("{0}")]
    Flag(String),
    /// Standard input or output is not a terminal (`ssh host anfis-osl` without `-t`).
    #[error("the dashboard needs a terminal: use ssh -t (or a subcommand: anfis-osl --help)")]
    NoTerminal,
    /// `TERM=dumb`: the terminal says it cannot move the cursor or draw.
    #[error(
        "TERM=dumb: this terminal cannot draw the dashboard (set TERM to your terminal's, or use a subcommand: anfis-osl --help)"
    )]
    DumbTerminal,
    /// A signal ended the dashboard (SIGINT, SIGQUIT): the process exits with `code`.
    #[error("stopped by {name}")]
    Signal {
        /// The signal's name.
        name: &'static str,
        /// The exit status (128 + the signal's number).
        code: i32,
    },
    /// The training run could not be autosaved on the way out (the cause in the message).
    #[error("autosave failed: {0}")]
    Autosave(Box<TuiError>),
    /// The terminal could not be set up or drawn to (the cause in the message).
    #[error("terminal: {0}")]
    Terminal(std::io::Error),
}

impl From<AnfisError> for TuiError {
    fn from(e: AnfisError) -> Self {
        TuiError::Anfis(e)
    }
}

impl From<ExperimentError> for TuiError {
    fn from(e: ExperimentError) -> Self {
        TuiError::Experiment(e)
    }
}

impl From<std::io::Error> for TuiError {
    fn from(e: std::io::Error) -> Self {
        TuiError::Terminal(e)
    }
}

/// What the dashboard refuses to do, and why.
#[derive(Debug, thiserror::Error)]
pub enum Refusal {
    /// The preset costs more than the dashboard can bear with the navigator (`cost.rs`'s
    /// words), or cannot run with it.
    #[error("{0}")]
    CannotRun(String),
    /// `--seed` at or above 2^63.
    #[error("--seed {0}: the dashboard's seeds are below 2^63 (training searches use those above)")]
    SeedTooLarge(u64),
    /// `--navigator` names one that cannot run now.
    #[error("--navigator {kind}: {why}")]
    Navigator {
        /// The navigator asked for.
        kind: NavigatorKind,
        /// Why it cannot run.
        why: String,
    },
    /// A training run was cancelled before its data was made.
    #[error("cancelled while generating the data")]
    CancelledGenerating,
    /// A training set-up with no searches.
    #[error("no searches to run")]
    NoSearches,
    /// The instructor never found the source: nothing to learn from.
    #[error("{instructor} found the source in none of {searches} searches: no rows to learn from")]
    NoRows {
        /// The instructor navigator.
        instructor: NavigatorKind,
        /// Searches run.
        searches: usize,
    },
    /// The training thread could not be started (the cause in the message).
    #[error("cannot start the training thread: {0}")]
    NoThread(std::io::Error),
    /// Saving a model with none loaded.
    #[error("no model to save")]
    NoModel,
    /// The worker building the next episode is gone.
    #[error("the episode builder stopped")]
    BuilderStopped,
    /// Every backup number of the file is taken.
    #[error("{}: no free backup number", .0.display())]
    NoBackupNumber(PathBuf),
    /// Every autosave number of the folder is taken.
    #[error("{}: no free autosave number", .0.display())]
    NoAutosaveNumber(PathBuf),
    /// A key name that is not one ([`super::Headless::press`]).
    #[error("{0}")]
    UnknownKey(super::keys::UnknownKey),
    /// The test terminal of [`super::Headless`] failed (the cause in the message).
    #[error("test terminal: {0}")]
    TestTerminal(String),
}

/// An error with its causes, each once (a chained I/O error's own message names only the
/// file, a chained navigator error's only the navigator).
fn chain(e: &dyn std::error::Error) -> String {
    let mut s = e.to_string();
    let mut src = e.source();
    while let Some(c) = src {
        s.push_str(&format!(": {c}"));
        src = c.source();
    }
    s
}

#[cfg(test)]
mod tests {
    use std::error::Error as _;

    use super::*;

    /// What the message log shows of `e`, and what a printer walking the chain shows.
    fn shown(e: &TuiError) -> (String, String) {
        let mut walked = e.to_string();
        let mut at = e.source();
        while let Some(c) = at {
            walked.push_str(&format!(": {c}"));
            at = c.source();
        }
        (format!("training failed: {e}"), walked)
    }

    #[test]
    fn an_experiment_error_shows_its_whole_chain_once() {
        let io = ExperimentError::Io {
            path: PathBuf::from("data.csv"),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"),
        };
        let nav = ExperimentError::Navigator {
            preset: "p".into(),
            navigator: "anfis".into(),
            source: NavError::NoModel,
        };
        for (e, cause) in [(io, "no such file"), (nav, "needs a trained model")] {
            let e = TuiError::from(e);
            let (log, walked) = shown(&e);
            assert_eq!(log.matches(cause).count(), 1, "{log}");
            assert_eq!(walked.matches(cause).count(), 1, "{walked}");
        }
        let e = TuiError::from(ExperimentError::Io {
            path: PathBuf::from("data.csv"),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, "no such file"),
        });
        assert_eq!(e.to_string(), "data.csv: no such file");
    }

    #[test]
    fn a_cause_its_wrapper_shows_and_chains_is_shown_once() {
        let mut fields = crate::base::FieldErrors::new();
        fields.push("moth.surge_s", "must be positive");
        let e = TuiError::from(ExperimentError::Navigator {
            preset: "p".into(),
            navigator: "moth".into(),
            source: NavError::Params(fields),
        });
        let text = e.to_string();
        assert_eq!(text.matches("must be positive").count(), 1, "{text}");
        assert!(text.starts_with("p: navigator moth: "), "{text}");
    }
}
