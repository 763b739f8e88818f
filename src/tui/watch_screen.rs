//! `anfis-osl watch LOG.csv`: the watch view (`watch.rs`) as a screen of its own on the shared
//! event loop (`event_loop.rs`), until `q`, `esc` or `ctrl-c`; without a terminal to draw on
//! (standard output not one, or `TERM=dumb`), plain lines (`watch_lines.rs`).

use std::path::PathBuf;

use ratatui::Frame;

use super::error::TuiError;
use super::event_loop::{self, Screen, Stop, on_terminal};
use super::keys::{Key, KeyCode};
use super::render::watch as draw;
use super::terminal;
use super::theme::{Colors, Theme};
use super::watch::{POLL, WatchView};

/// How `anfis-osl watch` is opened.
#[derive(Debug, Clone)]
pub struct WatchOptions {
    /// The log file (it may not exist yet).
    pub log: PathBuf,
    /// The run's epochs, for the ETA.
    pub epochs: Option<usize>,
    /// Colours.
    pub colors: Colors,
}

/// The watch view as the event loop's screen.
struct Watch {
    view: WatchView,
    theme: Theme,
    tick: tokio::time::Interval,
    quit: bool,
    suspend: bool,
}

impl Screen for Watch {
    fn done(&self) -> bool {
        self.quit
    }

    fn take_suspend(&mut self) -> bool {
        std::mem::take(&mut self.suspend)
    }

    fn draw(&mut self, f: &mut Frame<'_>) {
        draw::render(&self.view, &self.theme, f.area(), f.buffer_mut(), "q quits");
    }

    fn key(&mut self, key: Key) {
        match key.code {
            KeyCode::Char('q') | KeyCode::Esc => self.quit = true,
            KeyCode::Char('c') if key.ctrl => self.quit = true,
            KeyCode::Char('z') if key.ctrl => self.suspend = true,
            _ => {}
        }
    }

    /// The file's polls.
    async fn wake(&mut self) -> bool {
        self.tick.tick().await;
        self.view.poll() || self.view.idle_s().is_some()
    }
}

/// Runs the watch screen until `q`; the terminal is restored on every way out (SIGINT and
/// SIGQUIT then end it with [`TuiError::Signal`]).
pub fn run(opts: WatchOptions) -> Result<(), TuiError> {
    let view = WatchView::new(&opts.log, opts.epochs);
    // A pipe, a file or a terminal that cannot draw: plain lines until the run is done.
    let dumb = std::env::var_os("TERM").is_some_and(|t| t == "dumb");
    if dumb || !std::io::IsTerminal::is_terminal(&std::io::stdout()) {
        return super::watch_lines::run(view, &mut std::io::stdout().lock());
    }
    if !terminal::is_terminal() {
        return Err(TuiError::NoTerminal);
    }
    let theme = Theme::new(opts.colors);
    let stop = on_terminal(false, async |guard| {
        let mut screen = Watch {
            view,
            theme,
            tick: tokio::time::interval(POLL),
            quit: false,
            suspend: false,
        };
        event_loop::run(guard, &mut screen).await
    })?;
    Stop::outcome(stop)
}
