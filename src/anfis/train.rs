//! Training: hybrid learning in MATLAB's order (least squares for the consequents,
//! epoch RMSE, best models, error goal, normalised gradient step on the premises,
//! step-size rules) and backprop-only; every epoch reported, with its model, through a
//! callback that can cancel between epochs.

use super::error::{AnfisError, Result, invalid_param};
use super::grad;
use super::model::{Model, TrainingMeta};
use super::params::{MAX_CONSEQUENTS, Method, ValidParams};
use super::report::{Control, EpochReport, PhaseTimes, StopReason, TrainOutcome};
use super::solve;
use super::step::StepSize;
use super::train_data::TrainData;
use std::time::Instant;

impl ValidParams {
    /// Grid-initialise ([`ValidParams::initial_model`]) and train on `train`, with the
    /// checking RMSE on `check` if given. After every epoch `on_epoch` gets the epoch's
    /// report and the model whose RMSE it reports (this epoch's premises with this
    /// epoch's least-squares consequents; its `training` is `None`), and answers whether
    /// to go on. See the [module documentation](crate::anfis) for an example.
    pub fn fit(
        &self,
        train: &TrainData,
        check: Option<&TrainData>,
        on_epoch: impl FnMut(&EpochReport, &Model) -> Control,
    ) -> Result<TrainOutcome> {
        let init = self.initial_model(train)?;
        self.fit_from(init, train, check, on_epoch)
    }

    /// Train starting from `model` (its premises; hybrid recomputes the consequents,
    /// backprop starts from its consequents); otherwise as [`ValidParams::fit`].
    pub fn fit_from(
        &self,
        mut model: Model,
        train: &TrainData,
        check: Option<&TrainData>,
        mut on_epoch: impl FnMut(&EpochReport, &Model) -> Control,
    ) -> Result<TrainOutcome> {
        let p = self.params();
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
                let mut form = 0.0;
                let (theta, _) = solve::by_size(&model, &train.x, &train.y, &mut form)?;
                model.set_consequents(theta)?;
                times.form += form;
                times.solve += t0.elapsed().as_secs_f64() - form;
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
            // `model` is exactly what this epoch's RMSE was computed with.
            let control = on_epoch(&report, &model);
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
