//! Background jobs (after gitui's asyncjob): work runs on its own thread, reports progress
//! through a channel the dashboard's loop selects over, and stops between steps when its cancel
//! flag is set. Generic over what the job produces, so it is tested without the ANFIS engine.
//! Also the training panel's state ([`Training`]): curves, best epochs, rows, rate, ETA.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

use tokio::sync::mpsc;

use super::error::TuiError;
use crate::anfis::EpochReport;

/// What a job says.
#[derive(Debug)]
pub enum JobMsg<M> {
    /// An epoch ended; `snapshot` is the model of that epoch, when the job offers one (drawn
    /// live, and kept for the autosave on SIGHUP).
    Epoch(EpochReport, Option<M>),
    /// What the job is doing before its epochs start ("generating: 3/20 searches").
    Status(String),
    /// The rows it trains and checks on.
    Rows { train: usize, check: usize },
    /// The job ended: its result (a cancelled job ends with the best model so far, or an error).
    Finished(Result<M, TuiError>),
}

/// The job's side: report epochs, notice cancellation.
pub struct Progress<M> {
    tx: mpsc::UnboundedSender<JobMsg<M>>,
    cancel: Arc<AtomicBool>,
}

impl<M> Progress<M> {
    /// Sends one epoch's report; returns false when the job should stop.
    pub fn report(&self, info: EpochReport, snapshot: Option<M>) -> bool {
        let _ = self.tx.send(JobMsg::Epoch(info, snapshot));
        !self.cancelled()
    }
    /// Whether the dashboard asked the job to stop.
    pub fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }
    /// Says what the job is doing.
    pub fn status(&self, text: String) {
        let _ = self.tx.send(JobMsg::Status(text));
    }
    /// Says how many rows it trains and checks on.
    pub fn rows(&self, train: usize, check: usize) {
        let _ = self.tx.send(JobMsg::Rows { train, check });
    }
}

/// The dashboard's side of a running job.
pub struct Job<M> {
    rx: mpsc::UnboundedReceiver<JobMsg<M>>,
    cancel: Arc<AtomicBool>,
    finished: bool,
}

impl<M: Send + 'static> Job<M> {
    /// Starts `work` on a new thread named `name`.
    pub fn spawn(
        name: &str,
        work: impl FnOnce(&Progress<M>) -> Result<M, TuiError> + Send + 'static,
    ) -> std::io::Result<Job<M>> {
        let (tx, rx) = mpsc::unbounded_channel();
        let cancel = Arc::new(AtomicBool::new(false));
        let progress = Progress {
            tx,
            cancel: Arc::clone(&cancel),
        };
        std::thread::Builder::new()
            .name(name.to_string())
            .spawn(move || {
                let result = work(&progress);
                let _ = progress.tx.send(JobMsg::Finished(result));
            })?;
        Ok(Job {
            rx,
            cancel,
            finished: false,
        })
    }
}

impl<M> Job<M> {
    /// Asks the job to stop after its current step.
    pub fn cancel(&self) {
        self.cancel.store(true, Ordering::Relaxed);
    }
    /// Whether [`cancel`](Self::cancel) was called.
    pub fn is_cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }

    /// A pending message, without waiting.
    pub fn try_recv(&mut self) -> Option<JobMsg<M>> {
        let msg = self.rx.try_recv().ok();
        self.note(&msg);
        msg
    }

    /// Waits for the next message; `None` once the job has finished and everything was read.
    pub async fn recv(&mut self) -> Option<JobMsg<M>> {
        if self.finished {
            return None;
        }
        let msg = self.rx.recv().await;
        if msg.is_none() {
            self.finished = true;
        }
        self.note(&msg);
        msg
    }

    fn note(&mut self, msg: &Option<JobMsg<M>>) {
        if matches!(msg, Some(JobMsg::Finished(_))) {
            self.finished = true;
        }
    }
}

/// How the latest training run stands.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum TrainStatus {
    #[default]
    Running,
    Done,
    /// Cancelled; the best model so far was kept (with its epoch) or discarded.
    Cancelled {
        kept: Option<usize>,
    },
    Failed(String),
}

/// The training panel's state: the curves so far and how the run stands.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Training {
    /// Every epoch's report so far.
    pub history: Vec<EpochReport>,
    /// How the run stands.
    pub status: TrainStatus,
    /// Wall seconds since the start, updated by the loop while running.
    pub elapsed_s: f64,
    /// What the job said it is doing, before the epochs start.
    pub phase: Option<String>,
    /// Rows trained and checked on, once known.
    pub rows: Option<(usize, usize)>,
}

impl Training {
    /// Seconds left, from the mean wall time per epoch so far.
    pub fn estimate_s(&self) -> Option<f64> {
        let last = self.history.last()?;
        if self.status != TrainStatus::Running {
            return None;
        }
        let rate = self.rate()?;
        Some(last.epochs.saturating_sub(last.epoch) as f64 / rate)
    }
    /// Epochs per wall second so far.
    pub fn rate(&self) -> Option<f64> {
        let s: f64 = self.history.iter().map(|r| r.seconds).sum();
        (s > 0.0).then(|| self.history.len() as f64 / s)
    }
    /// The epoch (1-based) and value of the lowest checking RMSE so far.
    pub fn best_check(&self) -> Option<(usize, f64)> {
        best(
            self.history
                .iter()
                .filter_map(|r| Some((r.epoch, r.rmse_check?))),
        )
    }
    /// The epoch and value of the lowest training RMSE so far.
    pub fn best_train(&self) -> Option<(usize, f64)> {
        best(self.history.iter().map(|r| (r.epoch, r.rmse_train)))
    }
}

/// The (epoch, value) of the lowest value; the first of equals.
pub fn best(it: impl Iterator<Item = (usize, f64)>) -> Option<(usize, f64)> {
    it.fold(None, |b: Option<(usize, f64)>, (e, v)| match b {
        Some((_, bv)) if v.partial_cmp(&bv) != Some(std::cmp::Ordering::Less) => b,
        _ => Some((e, v)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn info(epoch: usize) -> EpochReport {
        EpochReport {
            epoch,
            epochs: 1000,
            rmse_train: 1.0 / epoch as f64,
            rmse_check: None,
            step: 0.01,
            seconds: 0.0,
        }
    }

    #[test]
    fn a_job_reports_and_finishes() {
        let mut job = Job::spawn("test-job", |p: &Progress<u32>| {
            for e in 1..=3 {
                p.report(info(e), None);
            }
            Ok(7)
        })
        .unwrap();
        let mut epochs = 0;
        loop {
            match job.rx.blocking_recv() {
                Some(JobMsg::Epoch(..)) => epochs += 1,
                Some(JobMsg::Finished(r)) => {
                    assert_eq!(r.ok(), Some(7));
                    break;
                }
                Some(_) => {}
                None => panic!("channel closed early"),
            }
        }
        assert_eq!(epochs, 3);
    }

    #[test]
    fn a_job_stops_when_cancelled() {
        let job = Job::spawn("test-job", |p: &Progress<usize>| {
            let mut e = 0;
            while p.report(info(e + 1), None) {
                e += 1;
                std::thread::sleep(std::time::Duration::from_millis(1));
            }
            Ok(e)
        })
        .unwrap();
        job.cancel();
        let mut job = job;
        let result = loop {
            if let Some(JobMsg::Finished(r)) = job.rx.blocking_recv() {
                break r;
            }
        };
        assert!(result.is_ok());
        assert!(job.is_cancelled());
    }
}
