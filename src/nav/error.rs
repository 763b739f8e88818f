//! Why a navigator could not be built.

use crate::base::FieldErrors;

/// A navigator that cannot be built: its parameters or its model do not fit.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NavError {
    /// Parameters out of range, each field named (shown as the field errors themselves, not
    /// chained again).
    #[error(transparent)]
    Params(#[from] FieldErrors),
    /// The model takes another number of inputs than the navigator gives it.
    #[error(
        "the model has {} inputs ({}); the ANFIS navigator needs {}: {}",
        .found.len(), .found.join(", "), .expected.len(), .expected.join(", ")
    )]
    InputCount {
        /// The model's input names.
        found: Vec<String>,
        /// The inputs the navigator builds.
        expected: Vec<String>,
    },
    /// The model's inputs are named otherwise or in another order.
    #[error(
        "the model's inputs are {}; the ANFIS navigator needs {}, in that order",
        .found.join(", "), .expected.join(", ")
    )]
    InputNames {
        /// The model's input names.
        found: Vec<String>,
        /// The inputs the navigator builds.
        expected: Vec<String>,
    },
    /// A model input the navigator cannot build.
    #[error("the model takes the input `{name}`, which the ANFIS navigator cannot build (it builds: {})", .known.join(", "))]
    UnknownInput {
        /// The model's input name.
        name: String,
        /// The inputs the navigator can build.
        known: Vec<String>,
    },
    /// An input listed twice in a row.
    #[error("the input `{0}` is listed twice")]
    RepeatedInput(String),
    /// A row with no inputs or too many.
    #[error("a row takes 1 to {max} inputs, got {count} ({})", .found.join(", "))]
    RowSize {
        /// How many inputs were asked for.
        count: usize,
        /// The first of them (at most a dozen).
        found: Vec<String>,
        /// The most a row may have.
        max: usize,
    },
    /// A model file names a plume finder the ANFIS navigator does not have.
    #[error("the model's finder `{0}` is unknown (the ANFIS navigator has: zigzag, infotaxis)")]
    UnknownFinder(String),
    /// The ANFIS navigator was asked for without a model.
    #[error("the anfis navigator needs a trained model (--model FILE.ron)")]
    NoModel,
}
