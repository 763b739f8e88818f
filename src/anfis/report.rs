//! What training tells its caller: an [`EpochReport`] (with the epoch's model) to the
//! callback after every epoch, the callback's [`Control`] answer, and the [`TrainOutcome`]
//! at the end (best models, history, why it stopped, where the time went).

use super::model::Model;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::Sender;

/// One epoch's figures, as MATLAB reports them.
#[derive(Debug, Clone, PartialEq)]
pub struct EpochReport {
    /// 1-based epoch.
    pub epoch: usize,
    /// The maximum number of epochs of the run.
    pub epochs: usize,
    /// RMSE after this epoch's least squares, before its gradient step (output units).
    pub rmse_train: f64,
    /// Checking RMSE with the same parameters (output units); `None` without checking data.
    pub rmse_check: Option<f64>,
    /// Step size used for this epoch's gradient step (premise parameter units).
    pub step: f64,
    /// Wall seconds of this epoch.
    pub seconds: f64,
}

/// What the callback wants after an epoch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    /// Go on with the next epoch.
    Continue,
    /// Stop now (before this epoch's gradient step); the outcome says `Cancelled`.
    Cancel,
}

/// Why training stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    /// Every epoch asked for was run.
    Epochs,
    /// The training RMSE reached the error goal.
    ErrorGoal,
    /// The callback answered [`Control::Cancel`].
    Cancelled,
}

impl StopReason {
    /// The name stored in model files: `epochs`, `error_goal` or `cancelled`.
    pub fn name(self) -> &'static str {
        match self {
            StopReason::Epochs => "epochs",
            StopReason::ErrorGoal => "error_goal",
            StopReason::Cancelled => "cancelled",
        }
    }
}

/// Wall seconds spent in each phase over the whole run.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhaseTimes {
    /// Forward pass and forming A^T A, A^T y (fused).
    pub form: f64,
    /// Cholesky (or QR) solve.
    pub solve: f64,
    /// Forward pass, error and gradient.
    pub gradient: f64,
    /// Checking-data RMSE.
    pub check: f64,
}

/// The result of training.
#[derive(Debug, Clone)]
pub struct TrainOutcome {
    /// The model of the lowest training RMSE, with `training` metadata filled in.
    pub model: Model,
    /// The model of the lowest checking RMSE (with checking data only).
    pub best_check: Option<Model>,
    /// Every epoch's report, in order (the models are not kept: see the callback).
    pub history: Vec<EpochReport>,
    /// Why training stopped.
    pub stop: StopReason,
    /// Step size after the last epoch's step-size update.
    pub final_step: f64,
    /// Where the time went.
    pub times: PhaseTimes,
}

/// A training callback that sends every report with its epoch's model to `tx` (a model
/// is a few kilobytes: a dashboard can draw its MFs live or keep it) and cancels once
/// `cancel` is set or the receiver is gone: for a dashboard thread.
pub fn channel_callback(
    tx: Sender<(EpochReport, Model)>,
    cancel: Arc<AtomicBool>,
) -> impl FnMut(&EpochReport, &Model) -> Control {
    move |r, m| {
        if tx.send((r.clone(), m.clone())).is_err() || cancel.load(Ordering::Relaxed) {
            Control::Cancel
        } else {
            Control::Continue
        }
    }
}
