//! Why a plume movie cannot be used: each refusal names the file, the field, attribute or
//! chunk at fault and what is wrong.

use std::path::Path;

use crate::base::TooCostly;

/// A plume movie refused.
#[derive(Debug, thiserror::Error)]
pub enum MovieError {
    /// A value, attribute, shape or chunk that is not what the format promises.
    #[error("{file}: {field}: {what}")]
    Invalid {
        /// The file or dataset.
        file: String,
        /// The attribute, field, array or chunk at fault (`attrs.fps`, `concentration[t=12]`).
        field: String,
        /// What is wrong.
        what: String,
    },
    /// A sidecar that is not valid YAML of the sidecar's schema, located in its text.
    #[error("{file}:{line}:{col}: {what}")]
    Sidecar {
        /// The sidecar file.
        file: String,
        /// 1-based line (0 when unknown).
        line: usize,
        /// 1-based column (0 when unknown).
        col: usize,
        /// What is wrong.
        what: String,
    },
    /// A file that could not be read.
    #[error("{file}: cannot read {what}")]
    Io {
        /// The file.
        file: String,
        /// What was being read.
        what: String,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The movie, or the reading of it, costs more than the ceilings.
    #[error(transparent)]
    TooCostly(#[from] TooCostly),
}

impl MovieError {
    /// `file: field: what`.
    pub(crate) fn invalid(file: &Path, field: impl Into<String>, what: impl Into<String>) -> Self {
        Self::Invalid {
            file: crate::base::text::path(file),
            field: field.into(),
            what: what.into(),
        }
    }

    /// `file: cannot read what`, caused by `source`.
    pub(crate) fn io(file: &Path, what: impl Into<String>, source: std::io::Error) -> Self {
        Self::Io {
            file: crate::base::text::path(file),
            what: what.into(),
            source,
        }
    }
}
