//! Why a navigator could not be built.

use crate::base::FieldErrors;

/// A navigator that cannot be built: its parameters or its model do not fit.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum NavError {
    /// Parameters out of range, each field named.
    #[error("{0}")]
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
    /// The ANFIS navigator was asked for without a model.
    #[error("the anfis navigator needs a trained model (--model FILE.ron)")]
    NoModel,
}
