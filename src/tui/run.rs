//! The dashboard on the shared event loop (`event_loop.rs`, which also runs `watch`): its
//! own wake-ups are the fixed-step simulation clock, the training channel, a watched log's
//! polls and a background warm-up's end. SIGTERM, SIGHUP and SIGINT end it with the training
//! run autosaved (when one runs or ran unsaved), SIGQUIT ends it at once. Every pending
//! training message is drained before drawing. The simulation's share of a frame is bounded
//! by wall time, checked after every step. Paused and idle, nothing wakes it but events.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crossterm::event::MouseEvent;
use ratatui::Frame;
use tokio::time::sleep_until;

use super::app::{App, Mode};
use super::error::TuiError;
use super::event_loop::{self, FRAME, Screen, Stop};
use super::input::{handle_key, handle_mouse};
use super::keymap::Key;
use super::model::Model;
use super::render::Ui;
use super::save;
use super::terminal::Guard;
use super::watch::POLL;

/// Wall time the simulation may use per frame; the rest is for drawing and keys.
pub const SIM_BUDGET: Duration = Duration::from_millis(12);
/// At "max" the simulation runs in slices this long, 1 ms apart, so keys and frames get in
/// between.
pub const MAX_SLICE: Duration = Duration::from_millis(4);

/// Steps the simulation for `wall` seconds of wall time at the clock's speed, within
/// `budget` of wall time (checked after every step: a step's cost is bounded by the preset's
/// cost check). Returns whether anything moved.
pub fn advance_by_clock(app: &mut App, wall: f64, budget: Duration) -> bool {
    let dt = app.preset().get().episode.dt;
    let owed = app.episode_mut().clock_mut().owed_steps(wall, dt, 100_000);
    let start = Instant::now();
    let running = app.running();
    let mut left = owed;
    let (mut moved, mut stepped) = (false, 0usize);
    while left > 0 && app.running() {
        let n = app.advance(1);
        moved |= n > 0;
        stepped += n;
        left = left.saturating_sub(n.max(1));
        if start.elapsed() >= budget {
            app.episode_mut().clock_mut().clear();
            break;
        }
    }
    if running {
        // What the turn achieved, for the status when it lags the asked speed.
        app.episode_mut()
            .clock_mut()
            .record(wall, stepped as f64 * dt);
    }
    moved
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
    if app.training().running() {
        return app.training_mut().stop_for_model().await;
    }
    app.model()
        .unsaved_run()
        .then(|| app.model().get().map(|m| Model::clone(m)))
        .flatten()
}

/// Saves the training run's model (see [`run_model`]) to the next free
/// `dir/autosave-N.ron`; `None` when there is nothing to save.
pub async fn autosave(app: &mut App, dir: &Path) -> Option<Result<PathBuf, TuiError>> {
    let model = run_model(app).await?;
    Some(save::reserve_autosave(dir).and_then(|path| {
        match super::model::save(&model, &path) {
            Ok(()) => {
                app.model_mut().saved(None);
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

/// The dashboard as the event loop's screen: the app, its drawing, and the loop's timers.
struct Dashboard<'a> {
    app: &'a mut App,
    ui: &'a mut Ui,
    /// When the simulation last advanced (or was last not running).
    last_sim: Instant,
    next_tick: Instant,
    next_second: Instant,
    next_poll: Instant,
    train_started: Option<Instant>,
}

impl Screen for Dashboard<'_> {
    fn settle(&mut self) -> bool {
        let mut changed = false;
        while let Some(msg) = self.app.training_mut().job_mut().and_then(|j| j.try_recv()) {
            self.app.on_job_msg(msg);
            changed = true;
        }
        changed
    }

    fn done(&self) -> bool {
        self.app.quit()
    }

    fn take_suspend(&mut self) -> bool {
        self.app.take_suspend()
    }

    fn resumed(&mut self) {
        self.last_sim = Instant::now();
    }

    fn draw(&mut self, frame: &mut Frame<'_>) {
        self.ui.draw(frame, self.app);
    }

    fn key(&mut self, key: Key) {
        handle_key(self.app, key);
    }

    fn mouse(&mut self, ev: &MouseEvent) -> bool {
        handle_mouse(self.app, ev);
        true
    }

    /// The simulation's tick, the training channel and its clock, a watched log's polls and a
    /// background warm-up.
    async fn wake(&mut self) -> bool {
        let now = Instant::now();
        let running = self.app.running();
        if !running {
            self.last_sim = now;
        }
        let training = self.app.training().running();
        if training {
            self.train_started.get_or_insert(now);
        } else {
            self.train_started = None;
        }
        // A watched log is polled, a background warm-up looked at, while there is one.
        let replaying = matches!(&self.app.mode, Mode::Replay(p) if p.view.playing);
        let polling = matches!(self.app.mode, Mode::Watch(_))
            || self.app.episode().building().is_some()
            || replaying;
        tokio::select! {
            msg = self.app.training_mut().next_msg() => {
                match msg {
                    Some(m) => self.app.on_job_msg(m),
                    None => self.app.training_mut().lost(),
                }
                true
            }
            _ = sleep_until(self.next_tick.into()), if running => {
                let now = Instant::now();
                let wall = now.duration_since(self.last_sim).as_secs_f64();
                self.last_sim = now;
                let max = self.app.episode().clock().factor().is_none();
                let (budget, period) = if max {
                    (MAX_SLICE, Duration::from_millis(1))
                } else {
                    (SIM_BUDGET, FRAME)
                };
                let moved = advance_by_clock(self.app, wall, budget);
                self.next_tick = (self.next_tick + period).max(Instant::now());
                moved
            }
            _ = sleep_until(self.next_poll.into()), if polling => {
                let app = &mut *self.app;
                let fast = app.episode().building().is_some() || replaying;
                self.next_poll = Instant::now() + if fast { FRAME } else { POLL };
                let mut changed = false;
                if let Mode::Watch(v) = &mut app.mode {
                    changed |= v.poll() || v.idle_s().is_some();
                }
                if let Mode::Replay(p) = &mut app.mode {
                    changed |= p.play(FRAME.as_secs_f64());
                }
                changed | app.poll_building()
            }
            _ = sleep_until(self.next_second.into()), if training => {
                self.next_second = Instant::now() + Duration::from_secs(1);
                if let Some(s) = self.train_started {
                    self.app.training_mut().elapsed_at_least(s.elapsed().as_secs_f64());
                }
                true
            }
        }
    }
}

/// Runs until the user quits, the input ends or a signal arrives (the shared loop,
/// `event_loop.rs`); then autosaves the training run when the quit dialog or the signal asks.
pub async fn run(
    guard: &mut Guard,
    app: &mut App,
    ui: &mut Ui,
    autosave_dir: &Path,
) -> Result<Ending, TuiError> {
    let now = Instant::now();
    let mut screen = Dashboard {
        app,
        ui,
        last_sim: now,
        next_tick: now + FRAME,
        next_second: now + Duration::from_secs(1),
        next_poll: now + POLL,
        train_started: None,
    };
    let stop = event_loop::run(guard, &mut screen).await?;
    let app = screen.app;
    let save = match stop {
        Some(s) => s.saves(),
        None => app.save_on_quit(),
    };
    let mut ending = Ending {
        signal: stop,
        autosave: None,
    };
    if save {
        ending.autosave = autosave(app, autosave_dir).await;
    }
    app.training().stop();
    Ok(ending)
}
