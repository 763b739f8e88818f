//! The dashboard's loop: one task owns the terminal and selects over the crossterm event
//! stream, the fixed-step simulation clock, the training channel, the frame deadline (about
//! 30 fps), a watched log's polls, a background warm-up's end, and the signals: SIGTERM,
//! SIGHUP and SIGINT end it with the training run autosaved (when one runs or ran unsaved),
//! SIGQUIT ends it at once, SIGTSTP suspends. It draws only when something changed and drains
//! every pending training message before drawing. The simulation's share of a frame is bounded by wall time, checked after every
//! step. Paused and idle, nothing wakes it but events.

use std::path::{Path, PathBuf};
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
use super::save;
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

/// A signal that ended the dashboard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stop {
    Term,
    Hangup,
    Interrupt,
    Quit,
}

impl Stop {
    /// Its name, `SIGTERM`.
    pub fn name(self) -> &'static str {
        match self {
            Stop::Term => "SIGTERM",
            Stop::Hangup => "SIGHUP",
            Stop::Interrupt => "SIGINT",
            Stop::Quit => "SIGQUIT",
        }
    }
    /// The exit status it ends the process with: SIGTERM and SIGHUP are asked-for ends (0);
    /// SIGINT and SIGQUIT interrupt, 128 + the signal's number as a shell reports it.
    pub fn exit_code(self) -> i32 {
        match self {
            Stop::Term | Stop::Hangup => 0,
            Stop::Interrupt => 128 + libc::SIGINT,
            Stop::Quit => 128 + libc::SIGQUIT,
        }
    }
    /// Whether the training run is autosaved first (SIGQUIT asks to stop at once).
    fn saves(self) -> bool {
        self != Stop::Quit
    }
}

/// How the loop ended: the signal, if one, and the autosave, if one was made (its path, or
/// why it failed), for the normal screen once the terminal is restored.
#[derive(Debug, Default)]
pub struct Ending {
    pub signal: Option<Stop>,
    pub autosave: Option<Result<PathBuf, TuiError>>,
}

/// The model a training run leaves: a run in progress is cancelled and its best model so far
/// taken (waiting up to 5 s for the current epoch to end; else the latest epoch's); a run
/// that ended unsaved gives the dashboard's model.
async fn run_model(app: &mut App) -> Option<Model> {
    let Some(job) = app.job.as_mut() else {
        return app
            .unsaved_run
            .then(|| app.model.as_deref().cloned())
            .flatten();
    };
    job.cancel();
    let deadline = tokio::time::sleep(Duration::from_secs(5));
    tokio::pin!(deadline);
    loop {
        tokio::select! {
            msg = job.recv() => match msg {
                Some(JobMsg::Finished(Ok(m))) => break Some(m),
                Some(JobMsg::Finished(Err(_))) | None => break app.snapshot.take(),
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

/// Saves the training run's model (see [`run_model`]) to the next free
/// `dir/autosave-N.ron`; `None` when there is nothing to save.
pub async fn autosave(app: &mut App, dir: &Path) -> Option<Result<PathBuf, TuiError>> {
    let model = run_model(app).await?;
    Some(save::reserve_autosave(dir).and_then(|path| {
        match super::model::save(&model, &path) {
            Ok(()) => {
                app.unsaved_run = false;
                Ok(path)
            }
            Err(e) => {
                // The reserved empty file is not an autosave.
                let _ = std::fs::remove_file(&path);
                Err(e)
            }
        }
    }))
}

/// Runs until the user quits, the input ends or a signal arrives.
pub async fn run(
    guard: &mut Guard,
    app: &mut App,
    ui: &mut Ui,
    autosave_dir: &Path,
) -> Result<Ending, TuiError> {
    let mut events = EventStream::new();
    let mut sigterm = signal(SignalKind::terminate())?;
    let mut sighup = signal(SignalKind::hangup())?;
    // Raw mode turns ctrl-c into a key; these come from another shell (kill -INT, -QUIT).
    let mut sigint = signal(SignalKind::interrupt())?;
    let mut sigquit = signal(SignalKind::quit())?;
    let mut stop = None;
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
            _ = sigterm.recv() => stop = Some(Stop::Term),
            _ = sighup.recv() => stop = Some(Stop::Hangup),
            _ = sigint.recv() => stop = Some(Stop::Interrupt),
            _ = sigquit.recv() => stop = Some(Stop::Quit),
        }
        if stop.is_some() {
            break;
        }
    }
    let save = match stop {
        Some(s) => s.saves(),
        None => app.save_on_quit,
    };
    let mut ending = Ending {
        signal: stop,
        autosave: None,
    };
    if save {
        ending.autosave = autosave(app, autosave_dir).await;
    }
    if let Some(job) = &app.job {
        job.cancel();
    }
    Ok(ending)
}
