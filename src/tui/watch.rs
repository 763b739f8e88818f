//! The watch view: a training log (`train --log`) followed as it grows, full screen: curves,
//! epoch, best epochs, rate and ETA (`anfis-osl watch LOG.csv`, or `v` in the dashboard). The
//! file is read by `anfis::log::LogTail` (a bounded read per poll; partial and malformed lines
//! never fatal); the rate comes from when new epochs arrive. `watch_screen.rs` is the standalone screen.

use std::collections::VecDeque;
use std::path::Path;
use std::time::{Duration, Instant};

use super::train::best;
use crate::anfis::log::{LogRow, LogTail};

/// How often the file is looked at.
pub const POLL: Duration = Duration::from_millis(250);
/// Bytes read per poll at most, so a huge log is read over several frames.
pub const READ_PER_POLL: usize = 1 << 20;
/// The rate is measured over this much recent wall time (s).
const RATE_WINDOW_S: f64 = 60.0;

/// The view's state.
#[derive(Debug, Clone, PartialEq)]
pub struct WatchView {
    pub tail: LogTail,
    /// The run's epochs given on the command line (`--epochs`), over what the log says.
    pub epochs: Option<usize>,
    opened: Instant,
    /// (wall seconds since opening, epochs read) whenever epochs arrived after the first read.
    arrivals: VecDeque<(f64, usize)>,
    /// Wall seconds since opening of the last arrival.
    last_arrival: Option<f64>,
}

impl WatchView {
    /// A view of `path`, nothing read yet.
    pub fn new(path: &Path, epochs: Option<usize>) -> Self {
        let mut v = Self {
            tail: LogTail::new(path),
            epochs,
            opened: Instant::now(),
            arrivals: VecDeque::new(),
            last_arrival: None,
        };
        v.poll();
        v
    }

    /// Reads what was appended; true when something changed.
    pub fn poll(&mut self) -> bool {
        let before = (
            self.tail.rows().len(),
            self.tail.malformed_count(),
            self.tail.state().clone(),
        );
        let restarts = self.tail.restarts();
        let added = self.tail.poll(READ_PER_POLL);
        let now = self.opened.elapsed().as_secs_f64();
        if self.tail.restarts() != restarts {
            self.arrivals.clear();
        }
        if added > 0 {
            // The first read of a file already written is no measure of the rate.
            self.arrivals.push_back((now, self.tail.rows().len()));
            self.last_arrival = Some(now);
            while self.arrivals.len() > 2
                && self
                    .arrivals
                    .front()
                    .is_some_and(|(t, _)| now - t > RATE_WINDOW_S)
            {
                self.arrivals.pop_front();
            }
        }
        before
            != (
                self.tail.rows().len(),
                self.tail.malformed_count(),
                self.tail.state().clone(),
            )
    }

    /// The rows read.
    pub fn rows(&self) -> &[LogRow] {
        self.tail.rows()
    }
    /// Epochs per wall second while watching, once epochs arrived twice.
    pub fn rate(&self) -> Option<f64> {
        let (t0, n0) = *self.arrivals.front()?;
        let (t1, n1) = *self.arrivals.back()?;
        (t1 > t0 && n1 > n0).then(|| (n1 - n0) as f64 / (t1 - t0))
    }
    /// The run's planned epochs: `--epochs` if given, else the log's `epochs` column (a log
    /// written before it has none).
    pub fn planned_epochs(&self) -> Option<usize> {
        self.epochs.or_else(|| self.rows().last()?.epochs)
    }
    /// Seconds left, with the planned epochs and a rate.
    pub fn eta_s(&self) -> Option<f64> {
        let total = self.planned_epochs()?;
        let last = self.rows().last()?.epoch;
        Some(total.saturating_sub(last) as f64 / self.rate()?)
    }
    /// Seconds since the last epoch arrived.
    pub fn idle_s(&self) -> Option<f64> {
        Some(self.opened.elapsed().as_secs_f64() - self.last_arrival?)
    }
    /// Whether the run is over: its rows read to the end of a log no training writes any
    /// more (the in-progress `LOG.part` gone, or never there: a finished log).
    pub fn done(&self) -> bool {
        self.tail.state() == &crate::anfis::log::TailState::Reading
            && !self.tail.live()
            && !self.tail.has_partial_line()
            && !self.rows().is_empty()
    }
    /// (epoch, value) of the lowest training RMSE.
    pub fn best_train(&self) -> Option<(usize, f64)> {
        best(self.rows().iter().map(|r| (r.epoch, r.rmse_train)))
    }
    /// (epoch, value) of the lowest checking RMSE.
    pub fn best_check(&self) -> Option<(usize, f64)> {
        best(
            self.rows()
                .iter()
                .filter_map(|r| Some((r.epoch, r.rmse_check?))),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_planned_epochs_come_from_the_log_unless_given() {
        let dir = tempfile::tempdir().unwrap();
        let (new, old) = (dir.path().join("new.csv"), dir.path().join("old.csv"));
        let head = "epoch,rmse_train,rmse_check,step";
        std::fs::write(
            &new,
            format!("{head},epochs\n1,0.5,,0.01,30\n2,0.4,,0.01,30\n"),
        )
        .unwrap();
        std::fs::write(&old, format!("{head}\n1,0.5,,0.01\n")).unwrap();
        assert_eq!(WatchView::new(&new, None).planned_epochs(), Some(30));
        assert_eq!(WatchView::new(&new, Some(50)).planned_epochs(), Some(50));
        assert_eq!(WatchView::new(&old, None).planned_epochs(), None);
        assert!(WatchView::new(&new, None).done(), "no training writes it");
    }
}
