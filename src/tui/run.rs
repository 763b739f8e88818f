//! The dashboard's loop: one task owns the terminal and selects over the crossterm event
//! stream, the fixed-step simulation clock, the training channel, the frame deadline (about
//! 30 fps), a watched log's polls, a background warm-up's end, and SIGTERM/SIGHUP/SIGTSTP. It
//! draws only when something changed and drains every pending training message before
//! drawing. The simulation's share of a frame is bounded by wall time, checked after every
//! step. Paused and idle, nothing wakes it but events.

use std::path::Path;
use std::time::{Duration, Instant};

use crossterm::event::{Event, EventStream, KeyEventKind};
use futures_util::StreamExt;
use tokio::signal::unix::{SignalKind, signal};
use tokio::time::sleep_until;

use super::app::{App, Mode};
use super::error::TuiError;
use super::input::{handle_key, handle_mouse};
use super::keymap::Key;
use super::model::Model;
use super::render::Ui;
use super::terminal::{self, Guard};
use super::train::{Job, JobMsg};
use super::watch::POLL;

/// Frame period: the screen is redrawn at most this often.
pub const FRAME: Duration = Duration::from_millis(33);
/// Wall time the simulation may use per frame; the rest is for drawing and keys.
pub const SIM_BUDGET: Duration = Duration::from_millis(12);
/// At "max" the simulation runs in slices this long, 1 ms apart, so keys and frames get in
/// between.
pub const MAX_SLICE: Duration = Duration::from_millis(4);

async fn next_job_msg(job: &mut Option<Job<Model>>) -> Option<JobMsg<Model>> {
    match job {
        Some(j) => j.recv().await,
        None => std::future::pending().await,
    }
}

/// Steps the simulation for `wall` seconds of wall time at the clock's speed, within
/// `budget` of wall time (checked after every step: a step's cost is bounded by the preset's
/// cost check). Returns whether anything moved.
pub fn advance_by_clock(app: &mut App, wall: f64, budget: Duration) -> bool {
    let dt = app.preset.episode.dt;
    let owed = app.clock.owed_steps(wall, dt, 100_000);
    let start = Instant::now();
    let mut left = owed;
    let mut moved = false;
    while left > 0 && app.running() {
        let n = app.advance(1);
        moved |= n > 0;
        left = left.saturating_sub(n.max(1));
        if start.elapsed() >= budget {
            app.clock.clear();
            break;
        }
    }
    moved
}

/// On SIGHUP: a training run in progress is cancelled and its best model so far saved to
/// `path` (waiting up to 5 s for the current epoch to end).
pub async fn save_on_hangup(app: &mut App, path: &Path) {
    let model = match app.job.as_mut() {
        Some(job) => {
            job.cancel();
            let deadline = tokio::time::sleep(Duration::from_secs(5));
            tokio::pin!(deadline);
            loop {
                tokio::select! {
                    msg = job.recv() => match msg {
                        Some(JobMsg::Finished(Ok(m))) => break Some(m),
                        Some(JobMsg::Finished(Err(_))) | None => break None,
                        Some(JobMsg::Epoch(_, snapshot)) => {
                            if snapshot.is_some() {
                                app.snapshot = snapshot;
                            }
                        }
                        Some(JobMsg::Status(_) | JobMsg::Rows { .. }) => {}
                    },
                    _ = &mut deadline => break app.snapshot.take(),
                }
            }
        }
        None => None,
    };
    if let Some(m) = model
        && let Err(e) = super::model::save(&m, path)
    {
        eprintln!("{}: autosave failed: {e}", path.display());
    }
}

/// Runs until the user quits, the input ends or a signal arrives.
pub async fn run(
    guard: &mut Guard,
    app: &mut App,
    ui: &mut Ui,
    autosave: &Path,
) -> Result<(), TuiError> {
    let mut events = EventStream::new();
    let mut sigterm = signal(SignalKind::terminate())?;
    let mut sighup = signal(SignalKind::hangup())?;
    // Caught, so the terminal is restored before the process stops (see terminal::suspend).
    let mut sigtstp = signal(SignalKind::from_raw(libc::SIGTSTP))?;
    let mut dirty = true;
    // A key press is drawn at once, past the frame cap: keys are rare, latency matters.
    let mut urgent = false;
    let mut next_frame = Instant::now();
    let mut last_sim = Instant::now();
    let mut next_tick = Instant::now() + FRAME;
    let mut next_second = Instant::now() + Duration::from_secs(1);
    let mut next_poll = Instant::now() + POLL;
    let mut train_started: Option<Instant> = None;
    loop {
        while let Some(msg) = app.job.as_mut().and_then(|j| j.try_recv()) {
            app.on_job_msg(msg);
            dirty = true;
        }
        if app.quit {
            break;
        }
        if std::mem::take(&mut app.suspend) {
            terminal::suspend(guard)?;
            dirty = true;
            urgent = true;
            last_sim = Instant::now();
        }
        let now = Instant::now();
        if dirty && (urgent || now >= next_frame) {
            guard.terminal.draw(|f| ui.draw(f, app))?;
            dirty = false;
            urgent = false;
            next_frame = now + FRAME;
        }
        let running = app.running();
        if !running {
            last_sim = now;
        }
        let training = app.job.is_some();
        if training {
            train_started.get_or_insert(now);
        } else {
            train_started = None;
        }
        // A watched log is polled, a background warm-up looked at, while there is one.
        let polling = matches!(app.mode, Mode::Watch(_)) || app.building.is_some();
        tokio::select! {
            ev = events.next() => match ev {
                Some(Ok(Event::Key(k))) if k.kind != KeyEventKind::Release => {
                    handle_key(app, Key::from_event(&k));
                    dirty = true;
                    urgent = true;
                }
                Some(Ok(Event::Mouse(m))) => {
                    handle_mouse(app, &m);
                    dirty = true;
                    urgent = true;
                }
                Some(Ok(Event::Resize(..))) => {
                    guard.terminal.autoresize()?;
                    dirty = true;
                }
                Some(Ok(_)) => {}
                Some(Err(e)) => return Err(TuiError::Terminal(e)),
                None => break,
            },
            msg = next_job_msg(&mut app.job) => {
                match msg {
                    Some(m) => app.on_job_msg(m),
                    None => app.job = None,
                }
                dirty = true;
            }
            _ = sleep_until(next_tick.into()), if running => {
                let now = Instant::now();
                let wall = now.duration_since(last_sim).as_secs_f64();
                last_sim = now;
                let max = app.clock.factor().is_none();
                let (budget, period) = if max {
                    (MAX_SLICE, Duration::from_millis(1))
                } else {
                    (SIM_BUDGET, FRAME)
                };
                dirty |= advance_by_clock(app, wall, budget);
                next_tick = (next_tick + period).max(Instant::now());
            }
            _ = sleep_until(next_frame.into()), if dirty => {}
            _ = sleep_until(next_poll.into()), if polling => {
                next_poll = Instant::now() + if app.building.is_some() { FRAME } else { POLL };
                if let Mode::Watch(v) = &mut app.mode {
                    dirty |= v.poll() || v.idle_s().is_some();
                }
                dirty |= app.poll_building();
            }
            _ = sleep_until(next_second.into()), if training => {
                next_second = Instant::now() + Duration::from_secs(1);
                if let (Some(t), Some(s)) = (&mut app.training, train_started) {
                    t.elapsed_s = t.elapsed_s.max(s.elapsed().as_secs_f64());
                }
                dirty = true;
            }
            _ = sigtstp.recv() => app.suspend = true,
            _ = sigterm.recv() => break,
            _ = sighup.recv() => {
                save_on_hangup(app, autosave).await;
                break;
            }
        }
    }
    if let Some(job) = &app.job {
        job.cancel();
    }
    Ok(())
}
