//! `anfis-osl replay`'s screen on the shared event loop: the replays (`replay.rs`) with one
//! cursor moved by keys, and play at a speed. `q`, `esc` or `ctrl-c` quit.

use std::time::Duration;

use ratatui::Frame;

use super::error::TuiError;
use super::event_loop::{self, Screen, Stop, on_terminal};
use super::keys::{Key, KeyCode};
use super::render::field::FieldScratch;
use super::replay::{ReplayView, SPEEDS, render};
use super::terminal;
use super::theme::{Colors, Theme};
use crate::experiment::Replay;

/// How often play moves the cursor.
const TICK: Duration = Duration::from_millis(50);

/// The keys, as the screen's last line says them.
pub const HINTS: &str = "←/→ step  pgup/pgdn 10 s  home/end  space play  +/- speed  q quits";

/// What a key did to a replay.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum KeyDid {
    /// Moved, played or changed speed (or nothing).
    Handled,
    /// `q`, `esc` or `ctrl-c`: close the replay.
    Close,
    /// `ctrl-z`.
    Suspend,
}

/// Replays with one cursor, moved by keys and by play at a speed: `anfis-osl replay`'s
/// screen, and a trace opened in the dashboard (`o`).
#[derive(Debug, Clone)]
pub struct ReplayPlayer {
    /// The longest trace first; every one at the same step (or its last).
    pub replays: Vec<Replay>,
    pub view: ReplayView,
    /// Trace time owed to play (s), carried between ticks.
    owed_s: f64,
}

impl ReplayPlayer {
    /// `replays` (not empty: the longest first) shown as `view` says.
    pub fn new(replays: Vec<Replay>, view: ReplayView) -> Self {
        Self {
            replays,
            view,
            owed_s: 0.0,
        }
    }
    fn main(&self) -> &Replay {
        &self.replays[0]
    }
    fn dt(&self) -> f64 {
        self.main().world().config().dt
    }
    fn steps_of(&self, seconds: f64) -> usize {
        (seconds / self.dt()).round() as usize
    }
    fn seek(&mut self, k: usize) {
        for r in &mut self.replays {
            r.seek(k);
        }
    }
    fn last(&self) -> usize {
        self.main().rows().len() - 1
    }
    fn speed(&mut self, up: bool) {
        let i = SPEEDS
            .iter()
            .position(|&s| s == self.view.speed)
            .unwrap_or(2);
        let j = if up {
            (i + 1).min(SPEEDS.len() - 1)
        } else {
            i.saturating_sub(1)
        };
        self.view.speed = SPEEDS[j];
    }

    /// One key.
    pub fn key(&mut self, key: Key) -> KeyDid {
        let at = self.main().at();
        let ten = self.steps_of(10.0);
        match key.code {
            KeyCode::Char('q') | KeyCode::Esc => return KeyDid::Close,
            KeyCode::Char('c') if key.ctrl => return KeyDid::Close,
            KeyCode::Char('z') if key.ctrl => return KeyDid::Suspend,
            KeyCode::Right => self.seek((at + 1).min(self.last())),
            KeyCode::Left => self.seek(at.saturating_sub(1)),
            KeyCode::PageDown => self.seek((at + ten).min(self.last())),
            KeyCode::PageUp => self.seek(at.saturating_sub(ten)),
            KeyCode::Home => self.seek(0),
            KeyCode::End => self.seek(self.last()),
            KeyCode::Char(' ') => {
                // Play from the start again once at the end.
                if !self.view.playing && at == self.last() {
                    self.seek(0);
                }
                self.view.playing = !self.view.playing;
                self.owed_s = 0.0;
            }
            KeyCode::Char('+') | KeyCode::Char('=') => self.speed(true),
            KeyCode::Char('-') => self.speed(false),
            _ => {}
        }
        KeyDid::Handled
    }

    /// Play for `wall_s` seconds of wall time; whether the cursor moved.
    pub fn play(&mut self, wall_s: f64) -> bool {
        if !self.view.playing {
            return false;
        }
        self.owed_s += wall_s * self.view.speed;
        let steps = self.steps_of(self.owed_s);
        if steps == 0 {
            return false;
        }
        self.owed_s -= steps as f64 * self.dt();
        let at = self.main().at();
        self.seek((at + steps).min(self.last()));
        if self.main().at() == self.last() {
            self.view.playing = false;
        }
        true
    }
}

/// Two players are alike when they show the same traces at the same step, playing alike.
impl PartialEq for ReplayPlayer {
    fn eq(&self, o: &Self) -> bool {
        let at = |p: &Self| p.replays.iter().map(Replay::at).collect::<Vec<_>>();
        self.view.files == o.view.files
            && (self.view.playing, self.view.speed) == (o.view.playing, o.view.speed)
            && at(self) == at(o)
    }
}

struct ReplayScreen {
    player: ReplayPlayer,
    theme: Theme,
    scratch: FieldScratch,
    tick: tokio::time::Interval,
    quit: bool,
    suspend: bool,
}

impl Screen for ReplayScreen {
    fn done(&self) -> bool {
        self.quit
    }

    fn take_suspend(&mut self) -> bool {
        std::mem::take(&mut self.suspend)
    }

    fn draw(&mut self, f: &mut Frame<'_>) {
        let area = f.area();
        render(
            &self.player.replays,
            &self.player.view,
            &self.theme,
            &mut self.scratch,
            area,
            f.buffer_mut(),
            HINTS,
        );
    }

    fn key(&mut self, key: Key) {
        match self.player.key(key) {
            KeyDid::Close => self.quit = true,
            KeyDid::Suspend => self.suspend = true,
            KeyDid::Handled => {}
        }
    }

    /// Play's ticks.
    async fn wake(&mut self) -> bool {
        self.tick.tick().await;
        self.player.play(TICK.as_secs_f64())
    }
}

/// Runs the replay screen until `q` (`replays`: the longest trace first, see
/// [`ReplayView`]); the terminal is restored on every way out.
pub fn run(replays: Vec<Replay>, view: ReplayView, colors: Colors) -> Result<(), TuiError> {
    if replays.is_empty() {
        return Ok(());
    }
    if !terminal::is_terminal() || std::env::var_os("TERM").is_some_and(|t| t == "dumb") {
        return Err(TuiError::NoTerminal);
    }
    let theme = Theme::new(colors);
    let stop = on_terminal(false, async |guard| {
        let mut screen = ReplayScreen {
            player: ReplayPlayer::new(replays, view),
            theme,
            scratch: FieldScratch::default(),
            tick: tokio::time::interval(TICK),
            quit: false,
            suspend: false,
        };
        event_loop::run(guard, &mut screen).await
    })?;
    Stop::outcome(stop)
}
