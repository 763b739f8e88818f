//! The one event loop that the dashboard (`run.rs`) and the `watch` screen
//! (`watch_screen.rs`) share: a task owning the terminal selects over the crossterm event
//! stream, the screen's own wake-ups (its timers and channels), the frame deadline and the
//! signals. SIGTERM, SIGHUP, SIGINT and SIGQUIT end it (the caller decides what each saves);
//! SIGTSTP and the screen's ctrl-z suspend it (the terminal restored first, see
//! `terminal::suspend`). It draws only when something changed, at most once a frame, but a key
//! press at once. The terminal is restored on every way out by the caller's [`Guard`] and the
//! panic hook (`terminal.rs`).

use std::time::{Duration, Instant};

use crossterm::event::{Event, EventStream, KeyEventKind, MouseEvent};
use futures_util::StreamExt;
use ratatui::Frame;
use tokio::signal::unix::{SignalKind, signal};
use tokio::time::sleep_until;

use super::error::TuiError;
use super::keys::Key;
use super::terminal::{self, Guard};

/// Frame period: the screen is redrawn at most this often.
pub const FRAME: Duration = Duration::from_millis(33);

/// A signal that ended the loop.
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
    /// Whether a training run is autosaved first (SIGQUIT asks to stop at once).
    pub fn saves(self) -> bool {
        self != Stop::Quit
    }
    /// How a screen that `stop` ended returns, once the terminal is restored: an interrupt
    /// as [`TuiError::Signal`] (its exit status), an asked-for end or none as `Ok`.
    pub fn outcome(stop: Option<Stop>) -> Result<(), TuiError> {
        match stop {
            Some(s) if s.exit_code() != 0 => Err(TuiError::Signal {
                name: s.name(),
                code: s.exit_code(),
            }),
            _ => Ok(()),
        }
    }
}

/// What the loop drives: the dashboard or the watch screen.
pub(crate) trait Screen {
    /// Work due before drawing (pending messages taken in); true when the screen changed.
    fn settle(&mut self) -> bool {
        false
    }
    /// Whether the screen is done (the user quit).
    fn done(&self) -> bool;
    /// Whether the screen asked to be suspended (ctrl-z); asking clears it.
    fn take_suspend(&mut self) -> bool;
    /// The terminal is back after a suspension (the process was stopped for a while).
    fn resumed(&mut self) {}
    /// Draws the whole screen.
    fn draw(&mut self, frame: &mut Frame<'_>);
    /// A key press.
    fn key(&mut self, key: Key);
    /// A mouse report; true when the screen changed.
    fn mouse(&mut self, _ev: &MouseEvent) -> bool {
        false
    }
    /// The screen's own next wake-up (timers, channels, polls); true when it changed. Dropped
    /// unfinished when another event comes first, so it must be cancel-safe.
    fn wake(&mut self) -> impl Future<Output = bool>;
}

/// Runs `screen` until it is done, the input ends or a signal ends it; the signal, if one.
pub(crate) async fn run<S: Screen>(
    guard: &mut Guard,
    screen: &mut S,
) -> Result<Option<Stop>, TuiError> {
    let mut events = EventStream::new();
    let mut sigterm = signal(SignalKind::terminate())?;
    let mut sighup = signal(SignalKind::hangup())?;
    // Raw mode turns ctrl-c into a key; these come from another shell (kill -INT, -QUIT).
    let mut sigint = signal(SignalKind::interrupt())?;
    let mut sigquit = signal(SignalKind::quit())?;
    // Caught, so the terminal is restored before the process stops (see terminal::suspend).
    let mut sigtstp = signal(SignalKind::from_raw(libc::SIGTSTP))?;
    let mut stop = None;
    let mut suspend = false;
    let mut dirty = true;
    // A key press is drawn at once, past the frame cap: keys are rare, latency matters.
    let mut urgent = false;
    let mut next_frame = Instant::now();
    loop {
        dirty |= screen.settle();
        if screen.done() {
            break;
        }
        if std::mem::take(&mut suspend) | screen.take_suspend() {
            terminal::suspend(guard)?;
            screen.resumed();
            dirty = true;
            urgent = true;
        }
        let now = Instant::now();
        if dirty && (urgent || now >= next_frame) {
            guard.terminal.draw(|f| screen.draw(f))?;
            dirty = false;
            urgent = false;
            next_frame = now + FRAME;
        }
        tokio::select! {
            ev = events.next() => match ev {
                Some(Ok(Event::Key(k))) if k.kind != KeyEventKind::Release => {
                    screen.key(Key::from_event(&k));
                    dirty = true;
                    urgent = true;
                }
                Some(Ok(Event::Mouse(m))) => {
                    if screen.mouse(&m) {
                        dirty = true;
                        urgent = true;
                    }
                }
                Some(Ok(Event::Resize(..))) => {
                    guard.terminal.autoresize()?;
                    dirty = true;
                }
                Some(Ok(_)) => {}
                Some(Err(e)) => return Err(TuiError::Terminal(e)),
                None => break,
            },
            changed = screen.wake() => dirty |= changed,
            _ = sleep_until(next_frame.into()), if dirty => {}
            _ = sigtstp.recv() => suspend = true,
            _ = sigterm.recv() => stop = Some(Stop::Term),
            _ = sighup.recv() => stop = Some(Stop::Hangup),
            _ = sigint.recv() => stop = Some(Stop::Interrupt),
            _ = sigquit.recv() => stop = Some(Stop::Quit),
        }
        if stop.is_some() {
            break;
        }
    }
    Ok(stop)
}

/// Runs `body` with the terminal set up (mouse reports with `mouse`) on a current-thread
/// runtime; the terminal is restored when it returns or fails, and by the panic hook.
pub(crate) fn on_terminal<T>(
    mouse: bool,
    body: impl AsyncFnOnce(&mut Guard) -> Result<T, TuiError>,
) -> Result<T, TuiError> {
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let mut guard = terminal::setup(mouse)?;
    let result = rt.block_on(body(&mut guard));
    drop(guard);
    result
}
