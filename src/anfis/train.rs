//! Training: hybrid learning in MATLAB's order (least squares for the consequents,
//! epoch RMSE, best models, error goal, normalised gradient step on the premises,
//! step-size rules) and backprop-only; parameters -> `check()` -> `fit()`; every epoch
//! reported through a callback that can cancel between epochs.

use super::data::TrainData;
use super::error::{AnfisError, Result, invalid_param};
use super::grad;
use super::lsq;
use super::mf::MfKind;
use super::model::{Model, TrainingMeta};
use super::step::StepSize;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::Sender;
use std::time::Instant;

/// Largest number of consequent parameters trained (A^T A is this squared, in f64,
/// with copies for the ridge and the Cholesky factor: 3 MFs on 6 inputs, 5103
/// consequents, peaked at 1.0 GB).
pub const MAX_CONSEQUENTS: usize = 6000;

/// Learning method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Least squares for the consequents, gradient descent for the premises.
    Hybrid,
    /// Gradient descent for all parameters (consequents start at 0).
    Backprop,
}

impl Method {
    pub fn name(self) -> &'static str {
        match self {
            Method::Hybrid => "hybrid",
            Method::Backprop => "backprop",
        }
    }
}

/// Training parameters; defaults are MATLAB's (10 epochs, error goal 0, step 0.01,
/// decrease 0.9, increase 1.1, hybrid) except 2 gaussmf per input.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainParams {
    /// MFs per input: one value for every input, or one per input.
    pub mfs: Vec<usize>,
    pub mf_kind: MfKind,
    pub epochs: usize,
    /// Stop when the training RMSE is <= this (output units).
    pub error_goal: f64,
    pub initial_step: f64,
    pub step_decrease: f64,
    pub step_increase: f64,
    pub method: Method,
}

impl Default for TrainParams {
    fn default() -> Self {
        TrainParams {
            mfs: vec![2],
            mf_kind: MfKind::Gauss,
            epochs: 10,
            error_goal: 0.0,
            initial_step: 0.01,
            step_decrease: 0.9,
            step_increase: 1.1,
            method: Method::Hybrid,
        }
    }
}

/// Parameters that passed `TrainParams::check`.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidParams(TrainParams);

/// One epoch's figures, as MATLAB reports them.
#[derive(Debug, Clone, PartialEq)]
pub struct EpochReport {
    /// 1-based epoch.
    pub epoch: usize,
    pub epochs: usize,
    /// RMSE after this epoch's least squares, before its gradient step (output units).
    pub rmse_train: f64,
    pub rmse_check: Option<f64>,
    /// Step size used for this epoch's gradient step.
    pub step: f64,
    /// Wall seconds of this epoch.
    pub seconds: f64,
}

/// What the callback wants after an epoch.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Control {
    Continue,
    Cancel,
}

/// Why training stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    Epochs,
    ErrorGoal,
    Cancelled,
}

impl StopReason {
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
    pub history: Vec<EpochReport>,
    pub stop: StopReason,
    pub final_step: f64,
    pub times: PhaseTimes,
}

/// A callback that forwards every report to `tx` and cancels once `cancel` is set
/// (or the receiver is gone): for a dashboard thread.
pub fn channel_callback(
    tx: Sender<EpochReport>,
    cancel: Arc<AtomicBool>,
) -> impl FnMut(&EpochReport) -> Control {
    move |r| {
        if tx.send(r.clone()).is_err() || cancel.load(Ordering::Relaxed) {
            Control::Cancel
        } else {
            Control::Continue
        }
    }
}

impl TrainParams {
    /// Validate every field; the error names the field.
    pub fn check(self) -> Result<ValidParams> {
        if self.mfs.is_empty() || self.mfs.contains(&0) {
            return Err(invalid_param("mfs", "need at least 1 MF per input"));
        }
        if self.mfs.iter().product::<usize>() > 1 << 16 {
            return Err(invalid_param("mfs", "more than 65536 rules"));
        }
        if self.epochs == 0 {
            return Err(invalid_param("epochs", "must be at least 1"));
        }
        if !(self.error_goal >= 0.0 && self.error_goal.is_finite()) {
            return Err(invalid_param("error_goal", "must be finite and >= 0"));
        }
        if !(self.initial_step > 0.0 && self.initial_step.is_finite()) {
            return Err(invalid_param("initial_step", "must be finite and > 0"));
        }
        if !(self.step_decrease > 0.0 && self.step_decrease < 1.0) {
            return Err(invalid_param("step_decrease", "must be in (0, 1)"));
        }
        if !(self.step_increase > 1.0 && self.step_increase.is_finite()) {
            return Err(invalid_param("step_increase", "must be finite and > 1"));
        }
        Ok(ValidParams(self))
    }
}

impl ValidParams {
    pub fn params(&self) -> &TrainParams {
        &self.0
    }

    /// Grid-partition initial model for `train` (MF counts from the parameters).
    pub fn initial_model(&self, train: &TrainData) -> Result<Model> {
        train.validate()?;
        let n = train.n_inputs();
        let mfs = match self.0.mfs.len() {
            1 => vec![self.0.mfs[0]; n],
            k if k == n => self.0.mfs.clone(),
            k => {
                return Err(invalid_param(
                    "mfs",
                    format!("{k} MF counts given for {n} inputs"),
                ));
            }
        };
        if train.rows() == 0 {
            return Err(AnfisError::InvalidData("no training rows".into()));
        }
        Model::grid(
            &train.input_names,
            &train.input_ranges(),
            &mfs,
            self.0.mf_kind,
            &train.output_name,
            train.output_range(),
        )
    }

    /// Grid-initialise and train.
    pub fn fit(
        &self,
        train: &TrainData,
        check: Option<&TrainData>,
        on_epoch: impl FnMut(&EpochReport) -> Control,
    ) -> Result<TrainOutcome> {
        let init = self.initial_model(train)?;
        self.fit_from(init, train, check, on_epoch)
    }

    /// Train starting from `model` (its premises; hybrid recomputes the consequents).
    pub fn fit_from(
        &self,
        mut model: Model,
        train: &TrainData,
        check: Option<&TrainData>,
        mut on_epoch: impl FnMut(&EpochReport) -> Control,
    ) -> Result<TrainOutcome> {
        let p = &self.0;
        model.validate()?;
        let n_cons = model.consequents().len();
        if n_cons > MAX_CONSEQUENTS {
            return Err(invalid_param(
                "mfs",
                format!(
                    "{} rules x {} = {n_cons} consequents; at most {MAX_CONSEQUENTS} are supported \
                     (the normal equations grow with the square)",
                    model.n_rules(),
                    model.n_inputs() + 1
                ),
            ));
        }
        for (what, d) in std::iter::once(("training", train)).chain(check.map(|c| ("checking", c)))
        {
            d.validate()?;
            if d.n_inputs() != model.n_inputs() || d.rows() == 0 {
                return Err(AnfisError::InvalidData(format!(
                    "{what} data has {} inputs and {} rows; the model takes {} inputs",
                    d.n_inputs(),
                    d.rows(),
                    model.n_inputs()
                )));
            }
        }
        let rows = train.rows() as f64;
        let mut step = StepSize::new(p.initial_step, p.step_decrease, p.step_increase);
        let mut history: Vec<EpochReport> = Vec::new();
        let mut rmse_hist: Vec<f64> = Vec::new();
        let mut best: (f64, Model, usize) = (f64::INFINITY, model.clone(), 0);
        let mut best_chk: Option<(f64, Model, usize)> = None;
        let mut times = PhaseTimes::default();
        let mut stop = StopReason::Epochs;
        for epoch in 1..=p.epochs {
            let t0 = Instant::now();
            if p.method == Method::Hybrid {
                let ne = lsq::normal_equations(&model, &train.x, &train.y);
                let t1 = Instant::now();
                times.form += (t1 - t0).as_secs_f64();
                let (theta, _) = lsq::solve(&model, &train.x, &train.y, &ne)?;
                model.set_consequents(theta)?;
                times.solve += t1.elapsed().as_secs_f64();
            }
            let t2 = Instant::now();
            let g = grad::pass(&model, &train.x, &train.y, p.method == Method::Backprop);
            times.gradient += t2.elapsed().as_secs_f64();
            let rmse = (g.sse / rows).sqrt();
            if !rmse.is_finite() {
                return Err(AnfisError::Numerical(format!(
                    "training RMSE is not finite at epoch {epoch}"
                )));
            }
            let t3 = Instant::now();
            let rmse_check =
                check.map(|c| (grad::sse(&model, &c.x, &c.y) / c.rows() as f64).sqrt());
            times.check += t3.elapsed().as_secs_f64();
            rmse_hist.push(rmse);
            if rmse < best.0 {
                best = (rmse, model.clone(), epoch);
            }
            if let Some(rc) = rmse_check
                && best_chk.as_ref().is_none_or(|b| rc < b.0)
            {
                best_chk = Some((rc, model.clone(), epoch));
            }
            let report = EpochReport {
                epoch,
                epochs: p.epochs,
                rmse_train: rmse,
                rmse_check,
                step: step.k,
                seconds: t0.elapsed().as_secs_f64(),
            };
            let control = on_epoch(&report);
            history.push(report);
            if rmse <= p.error_goal {
                stop = StopReason::ErrorGoal;
                break;
            }
            if control == Control::Cancel {
                stop = StopReason::Cancelled;
                break;
            }
            apply_step(&mut model, &g, step.k)?;
            step.update(&rmse_hist);
        }
        let meta = |best_epoch: usize| TrainingMeta {
            method: p.method.name().into(),
            epochs_run: history.len(),
            best_epoch,
            initial_step: p.initial_step,
            final_step: step.k,
            rmse_train: history.iter().map(|r| r.rmse_train).collect(),
            rmse_check: history.iter().filter_map(|r| r.rmse_check).collect(),
            stop_reason: stop.name().into(),
        };
        let mut out_model = best.1;
        out_model.training = Some(meta(best.2));
        let best_check = best_chk.map(|(_, mut m, e)| {
            m.training = Some(meta(e));
            m
        });
        Ok(TrainOutcome {
            model: out_model,
            best_check,
            history,
            stop,
            final_step: step.k,
            times,
        })
    }
}

/// p -= k g / ||g|| over every parameter being learned (skipped when ||g|| = 0);
/// widths are clamped to stay positive.
fn apply_step(model: &mut Model, g: &grad::Pass, k: f64) -> Result<()> {
    let norm = g
        .premise
        .iter()
        .chain(&g.consequent)
        .map(|v| v * v)
        .sum::<f64>()
        .sqrt();
    if !norm.is_finite() {
        return Err(AnfisError::Numerical("gradient is not finite".into()));
    }
    if norm == 0.0 {
        return Ok(());
    }
    let scale = k / norm;
    let mut off = 0;
    for v in &mut model.inputs {
        for mf in &mut v.mfs {
            let np = mf.kind().n_params();
            let d: Vec<f64> = g.premise[off..off + np].iter().map(|x| x * scale).collect();
            mf.step(&d);
            off += np;
        }
    }
    if !g.consequent.is_empty() {
        let c: Vec<f64> = model
            .consequents()
            .iter()
            .zip(&g.consequent)
            .map(|(c, d)| c - scale * d)
            .collect();
        model.set_consequents(c)?;
    }
    Ok(())
}
