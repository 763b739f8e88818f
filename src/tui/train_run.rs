//! The dashboard's training run: the job, what the panel shows of it, the latest epoch's
//! model, whether a cancel keeps the best model so far, how many runs started, and the last
//! set-up `t` offers again. Changed only through its methods; what a run's end does to the
//! rest of the dashboard (the model taken, the messages) is `trainer.rs`.

use std::time::Duration;

use super::messages::Level;
use super::model::Model;
use super::train::{Job, JobMsg, TrainStatus, Training};
use super::train_cost::{Measured, epoch_estimate};
use super::train_setup::TrainSetup;
use crate::anfis::TrainParams;

/// What an ended run leaves for the dashboard.
pub enum RunEnd {
    /// No model: this message says why.
    Said(Level, String),
    /// A model, named `name`, from epoch `best` (of a cancelled run that keeps it, or a done
    /// one).
    Model {
        model: Box<Model>,
        name: String,
        cancelled: bool,
        best: usize,
    },
}

/// The training run, if one started.
#[derive(Default)]
pub struct TrainRun {
    /// What the training panel shows.
    progress: Option<Training>,
    /// The last training set-up, offered again by `t`.
    last_setup: Option<TrainSetup>,
    job: Option<Job<Model>>,
    /// The latest epoch's model of the running job (drawn, and saved on SIGHUP).
    snapshot: Option<Model>,
    /// A cancelled job keeps its best model so far.
    keep_on_cancel: bool,
    /// Runs started so far (a trained model is named by its run's number).
    runs: usize,
    /// The inputs and parameters of the latest run, to weigh its epochs' times.
    plan: Option<(usize, TrainParams)>,
}

impl TrainRun {
    /// What the training panel shows, once a run started.
    pub fn progress(&self) -> Option<&Training> {
        self.progress.as_ref()
    }
    /// The last set-up.
    pub fn last_setup(&self) -> Option<&TrainSetup> {
        self.last_setup.as_ref()
    }
    /// Whether a job is running.
    pub fn running(&self) -> bool {
        self.job.is_some()
    }
    /// The running job, to take its messages.
    pub fn job_mut(&mut self) -> Option<&mut Job<Model>> {
        self.job.as_mut()
    }
    /// The latest epoch's model of the running job.
    pub fn snapshot(&self) -> Option<&Model> {
        self.snapshot.as_ref()
    }

    /// Keeps the latest run's inputs and parameters, for [`TrainRun::measured`].
    pub fn set_plan(&mut self, inputs: usize, params: TrainParams) {
        self.plan = Some((inputs, params));
    }
    /// The mean wall time of the latest run's last 20 epochs on this machine, and what the
    /// unit costs estimate for that run (its rows as trained), once it has epochs; `None`
    /// after a subclust run (no estimate before its rules were found).
    pub fn measured(&self) -> Option<Measured> {
        let t = self.progress.as_ref()?;
        let (inputs, p) = self.plan.as_ref()?;
        let (rows, _) = t.rows?;
        let recent = &t.history[t.history.len().saturating_sub(20)..];
        if recent.is_empty() {
            return None;
        }
        let epoch_s = recent.iter().map(|r| r.seconds).sum::<f64>() / recent.len() as f64;
        Some(Measured {
            epoch_s,
            estimated_s: epoch_estimate(rows, *inputs, p)?,
        })
    }

    /// Shows `t` in the training panel (the job aside: tests, [`super::Headless`]).
    pub fn show(&mut self, t: Training) {
        self.progress = Some(t);
    }
    /// Shows `m` as the latest epoch's model (tests).
    #[cfg(test)]
    pub fn set_snapshot(&mut self, m: Model) {
        self.snapshot = Some(m);
    }
    /// Keeps `setup` for the next `t`.
    pub fn remember(&mut self, setup: TrainSetup) {
        self.last_setup = Some(setup);
    }
    /// The loop's wall clock: the panel's elapsed time is at least `s` seconds.
    pub fn elapsed_at_least(&mut self, s: f64) {
        if let Some(t) = &mut self.progress {
            t.elapsed_s = t.elapsed_s.max(s);
        }
    }

    /// Takes over a started job: a new run, its panel fresh.
    pub fn begin(&mut self, job: Job<Model>) {
        self.runs += 1;
        self.job = Some(job);
        self.snapshot = None;
        self.keep_on_cancel = false;
        self.progress = Some(Training::default());
    }
    /// Asks the job to stop after its current epoch, keeping its best model so far or not;
    /// false when none runs.
    pub fn cancel(&mut self, keep: bool) -> bool {
        let Some(job) = &self.job else {
            return false;
        };
        job.cancel();
        self.keep_on_cancel = keep;
        true
    }
    /// Asks the job, if any, to stop (the dashboard is closing).
    pub fn stop(&self) {
        if let Some(job) = &self.job {
            job.cancel();
        }
    }
    /// The job's channel closed without a last message.
    pub fn lost(&mut self) {
        self.job = None;
    }

    /// One message from the job; what its end leaves, when it ended.
    pub fn on_msg(&mut self, msg: JobMsg<Model>) -> Option<RunEnd> {
        let t = self.progress.as_mut()?;
        let result = match msg {
            JobMsg::Epoch(info, snapshot) => {
                t.elapsed_s = t.elapsed_s.max(info.seconds);
                t.phase = None;
                t.history.push(info);
                if snapshot.is_some() {
                    self.snapshot = snapshot;
                }
                return None;
            }
            JobMsg::Status(text) => {
                t.phase = Some(text);
                return None;
            }
            JobMsg::Rows { train, check } => {
                t.rows = Some((train, check));
                return None;
            }
            JobMsg::Finished(result) => result,
        };
        let cancelled = self.job.as_ref().is_some_and(|j| j.is_cancelled());
        self.job = None;
        self.snapshot = None;
        Some(match result {
            Ok(_) if cancelled && !self.keep_on_cancel => {
                t.status = TrainStatus::Cancelled { kept: None };
                RunEnd::Said(
                    Level::Info,
                    "training cancelled: its model is discarded".into(),
                )
            }
            Ok(model) => {
                let best = model.training.as_ref().map_or(0, |x| x.best_epoch);
                t.status = if cancelled {
                    TrainStatus::Cancelled { kept: Some(best) }
                } else {
                    TrainStatus::Done
                };
                RunEnd::Model {
                    model: Box::new(model),
                    name: format!("trained #{} (not saved)", self.runs),
                    cancelled,
                    best,
                }
            }
            Err(e) if cancelled => {
                t.status = TrainStatus::Cancelled { kept: None };
                RunEnd::Said(Level::Info, format!("training cancelled: {e}"))
            }
            Err(e) => {
                t.status = TrainStatus::Failed(e.to_string());
                RunEnd::Said(Level::Error, format!("training failed: {e}"))
            }
        })
    }

    /// The running job's model, stopping it: its best model so far, waiting up to 5 s for
    /// the current epoch to end, else the latest epoch's; `None` when no job runs.
    pub async fn stop_for_model(&mut self) -> Option<Model> {
        let job = self.job.as_mut()?;
        job.cancel();
        let deadline = tokio::time::sleep(Duration::from_secs(5));
        tokio::pin!(deadline);
        loop {
            tokio::select! {
                msg = job.recv() => match msg {
                    Some(JobMsg::Finished(Ok(m))) => break Some(m),
                    Some(JobMsg::Finished(Err(_))) | None => break self.snapshot.take(),
                    Some(JobMsg::Epoch(_, snapshot)) => {
                        if snapshot.is_some() {
                            self.snapshot = snapshot;
                        }
                    }
                    Some(JobMsg::Status(_) | JobMsg::Rows { .. }) => {}
                },
                _ = &mut deadline => break self.snapshot.take(),
            }
        }
    }

    /// The job's next message; never, when no job runs.
    pub async fn next_msg(&mut self) -> Option<JobMsg<Model>> {
        match &mut self.job {
            Some(j) => j.recv().await,
            None => std::future::pending().await,
        }
    }
}
