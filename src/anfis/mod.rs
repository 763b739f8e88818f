//! The ANFIS engine: membership functions, the first-order Sugeno model, hybrid learning
//! in MATLAB's order, CSV data, RON model files, MATLAB .fis files and training logs. No
//! simulator, navigator or UI code.
//!
//! Typical use: [`read_csv`] -> [`Dataset::into_train_data`] -> [`TrainParams::check`]
//! -> [`ValidParams::fit`] (a callback per epoch gets the [`EpochReport`] and that
//! epoch's [`Model`]) -> [`save_model`]; later [`load_model`] -> [`Model::eval`] or an
//! [`Evaluator`]. A [`Dataset`] is a data file's table (read, written, concatenated, split);
//! a [`Recipe`] (a data set, its checking rows, the parameters) is what `anfis-osl train` and
//! the dashboard follow: [`Recipe::prepare`] -> [`Prepared::fit`]. [`bench`](mod@bench)
//! measures the engine's speed; [`log`] owns the training-log format and its one reader;
//! [`file`](mod@file) the RON text of model files.
//!
//! ```
//! use anfis_osl::anfis::{self, Control, TrainData, TrainParams};
//!
//! // y = x1 x2 on a 12 x 12 grid over [0, 1]^2.
//! let (mut x, mut y) = (Vec::new(), Vec::new());
//! for i in 0..12 {
//!     for j in 0..12 {
//!         let (a, b) = (i as f64 / 11.0, j as f64 / 11.0);
//!         x.extend([a, b]);
//!         y.push(a * b);
//!     }
//! }
//! let data = TrainData::new(x, y, 2)?;
//! let params = TrainParams { mfs: vec![2], epochs: 20, initial_step: 0.05, ..TrainParams::default() };
//! let mut curve = Vec::new();
//! let outcome = params.check()?.fit(&data, None, |report, model| {
//!     // `model` is the one whose RMSE `report` gives.
//!     assert_eq!(model.n_rules(), 4);
//!     curve.push(report.rmse_train);
//!     Control::Continue
//! })?;
//! assert_eq!(curve.len(), 20);
//! // Least squares alone (epoch 1) fits x1 x2 closely; the premise steps do far better,
//! // and the model returned is the best-training one.
//! let best = curve.iter().copied().fold(f64::INFINITY, f64::min);
//! assert!(curve[0] < 1e-2 && best < curve[0] / 10.0, "{curve:?}");
//! let model = outcome.model;
//! let meta = model.training.as_ref().ok_or("no training record")?;
//! assert_eq!(curve[meta.best_epoch - 1], best);
//! assert!((model.eval(&[0.5, 0.5])? - 0.25).abs() < 1e-4);
//!
//! let dir = tempfile::tempdir()?;
//! let path = dir.path().join("xy.ron");
//! anfis::save_model(&model, &path)?;
//! assert_eq!(anfis::load_model(&path)?, model);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

#![warn(missing_docs)]

pub mod bench;
pub mod bound;
mod cholesky;
mod chunks;
pub mod cluster;
pub mod cost;
pub mod cost_cluster;
mod data;
mod dataset;
mod dual;
mod error;
mod eval;
pub mod file;
mod fis;
mod fis_lex;
mod fis_read;
mod genfis;
mod grad;
mod kron;
mod lanes;
pub mod log;
mod lsq;
mod lsq_list;
mod lsq_wide;
mod mf;
mod model;
mod output;
mod params;
mod recipe;
mod report;
mod rule_base;
mod rules;
mod scaling;
mod simd;
mod solve;
mod step;
mod synth;
mod train;
mod train_data;

#[cfg(test)]
mod tests;

pub use cost::{EpochCost, epoch_cost};
pub use data::{parse_csv, read_csv};
pub use dataset::Dataset;
pub(crate) use error::log_value_kind;
pub use error::{AnfisError, Result};
pub use eval::Evaluator;
pub use file::{load_model, save_model};
pub use fis::{parse_fis, read_fis, to_fis};
pub use genfis::{Genfis, MAX_CLUSTER_ROWS};
pub use mf::{MAX_PARAMS, MIN_WIDTH, Mf, MfKind};
pub use model::{InputVar, Model, TrainingMeta};
pub use output::OutputKind;
pub use params::{MAX_CONSEQUENTS, MAX_RULES, Method, TrainParams, ValidParams};
pub use recipe::{Checking, Prepared, Recipe};
pub use report::{Control, EpochReport, PhaseTimes, StopReason, TrainOutcome, channel_callback};
pub use rule_base::RuleBase;
pub use step::{StepChange, StepSize};
pub use train_data::TrainData;
