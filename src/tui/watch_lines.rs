//! `anfis-osl watch` without a terminal (a pipe, a file, `TERM=dumb`): the watch view as
//! plain lines, like `tail -f`: one line per epoch as it arrives, a line when the file's state
//! changes or a line is malformed, and a final `done` line with the best epochs when the
//! training that writes the log has ended (then it exits 0).

use std::io::Write;

use super::error::TuiError;
use super::watch::{POLL, WatchView};
use crate::anfis::log::{LogRow, TailState};
use crate::base::text;

/// One epoch's line: `epoch 12/100  train 0.2563  check 0.2811  step 0.0121  ETA 3 s`.
fn epoch_line(v: &WatchView, r: &LogRow) -> String {
    let mut s = match v.planned_epochs() {
        Some(n) => format!("epoch {}/{n}", r.epoch),
        None => format!("epoch {}", r.epoch),
    };
    s.push_str(&format!("  train {:.4}", r.rmse_train));
    if let Some(c) = r.rmse_check {
        s.push_str(&format!("  check {c:.4}"));
    }
    s.push_str(&format!("  step {:.4}", r.step));
    if let Some(eta) = v.eta_s() {
        s.push_str(&format!("  ETA {eta:.0} s"));
    }
    s
}

/// The final line: `done: 100 epochs · best train 0.2501 @97 · best check 0.2740 @1`.
fn done_line(v: &WatchView) -> String {
    let mut s = format!("done: {} epochs", v.rows().len());
    if let Some((e, x)) = v.best_train() {
        s.push_str(&format!(" · best train {x:.4} @{e}"));
    }
    if let Some((e, x)) = v.best_check() {
        s.push_str(&format!(" · best check {x:.4} @{e}"));
    }
    s
}

/// What the file's state says when it changes (`None`: reading, nothing to say).
fn state_line(v: &WatchView) -> Option<String> {
    let path = text::path(v.tail.path());
    match v.tail.state() {
        TailState::Waiting => Some(format!("waiting for {path} (it does not exist yet)")),
        TailState::NotRegular => Some(format!("{path} is not a regular file: not read")),
        TailState::Error(e) => Some(format!("{path}: {}", text::message(e))),
        TailState::Reading => None,
    }
}

/// Follows `view`'s log, writing lines to `out`, until the training that writes it is done.
pub fn run(mut view: WatchView, out: &mut impl Write) -> Result<(), TuiError> {
    let stdout = |e| TuiError::File {
        path: "standard output".into(),
        cause: e,
    };
    let (mut printed, mut restarts, mut malformed) = (0, 0, 0);
    let mut said: Option<String> = None;
    loop {
        if view.tail.restarts() != restarts {
            restarts = view.tail.restarts();
            printed = 0;
            writeln!(out, "the log started over (a new run)").map_err(stdout)?;
        }
        let state = state_line(&view);
        if state.is_some() && state != said {
            writeln!(out, "{}", state.as_deref().unwrap_or_default()).map_err(stdout)?;
        }
        said = state;
        for r in view.rows().iter().skip(printed) {
            writeln!(out, "{}", epoch_line(&view, r)).map_err(stdout)?;
        }
        printed = view.rows().len();
        let bad = view.tail.malformed_count();
        if bad > malformed {
            if let Some(m) = view.tail.malformed().last() {
                writeln!(out, "malformed: {m}").map_err(stdout)?;
            }
            malformed = bad;
        }
        if view.done() {
            writeln!(out, "{}", done_line(&view)).map_err(stdout)?;
            return out.flush().map_err(stdout);
        }
        out.flush().map_err(stdout)?;
        std::thread::sleep(POLL);
        view.poll();
    }
}
