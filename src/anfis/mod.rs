//! The ANFIS engine: membership functions, the first-order Sugeno model, hybrid learning
//! in MATLAB's order, CSV data and RON model files. No simulator, navigator or UI code.
//!
//! Typical use: [`read_csv`] -> [`Dataset::into_train_data`] -> [`TrainParams::check`]
//! -> [`ValidParams::fit`] (callback per epoch) -> [`save_model`]; later [`load_model`]
//! -> [`Model::eval`].

// Documented on the anfis branch being merged; until then, no missing_docs warnings here.
#![allow(missing_docs)]
pub mod data;
pub mod error;
pub mod eval;
pub mod file;
pub mod fis;
mod fis_read;
pub mod grad;
pub mod lsq;
pub mod mf;
pub mod model;
mod simd;
pub mod solve;
pub mod step;
pub mod synth;
pub mod train;

pub use data::{Dataset, TrainData, parse_csv, read_csv};
pub use error::{AnfisError, Result};
pub use eval::Evaluator;
pub use file::{load_model, save_model};
pub use fis::{parse_fis, read_fis, to_fis};
pub use mf::{Mf, MfKind};
pub use model::{InputVar, Model, TrainingMeta};
pub use step::{StepChange, StepSize};
pub use train::{
    Control, EpochReport, Method, PhaseTimes, StopReason, TrainOutcome, TrainParams, ValidParams,
    channel_callback,
};
