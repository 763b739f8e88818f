//! `anfis-osl watch LOG.csv`: the watch view (`watch.rs`) as a screen of its own, until `q`.

use std::path::PathBuf;

use crossterm::event::{Event, EventStream, KeyEventKind};
use futures_util::StreamExt;
use tokio::signal::unix::{SignalKind, signal};

use super::error::TuiError;
use super::keys::{Key, KeyCode};
use super::render::watch as draw;
use super::run::Stop;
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

/// Runs the watch screen until `q`; the terminal is restored on every way out (SIGINT and
/// SIGQUIT then end it with [`TuiError::Signal`]).
pub fn run(opts: WatchOptions) -> Result<(), TuiError> {
    if !terminal::is_terminal() {
        return Err(TuiError::NoTerminal);
    }
    let mut view = WatchView::new(&opts.log, opts.epochs);
    let theme = Theme::new(opts.colors);
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let mut guard = terminal::setup(false)?;
    let result = rt.block_on(async {
        let mut events = EventStream::new();
        let mut sigterm = signal(SignalKind::terminate())?;
        let mut sighup = signal(SignalKind::hangup())?;
        let mut sigtstp = signal(SignalKind::from_raw(libc::SIGTSTP))?;
        let mut sigint = signal(SignalKind::interrupt())?;
        let mut sigquit = signal(SignalKind::quit())?;
        let mut tick = tokio::time::interval(POLL);
        let mut dirty = true;
        loop {
            if dirty {
                guard
                    .terminal
                    .draw(|f| draw::render(&view, &theme, f.area(), f.buffer_mut(), "q quits"))?;
                dirty = false;
            }
            tokio::select! {
                ev = events.next() => match ev {
                    Some(Ok(Event::Key(k))) if k.kind != KeyEventKind::Release => {
                        let key = Key::from_event(&k);
                        match key.code {
                            KeyCode::Char('q') | KeyCode::Esc => break,
                            KeyCode::Char('c') if key.ctrl => break,
                            KeyCode::Char('z') if key.ctrl => {
                                terminal::suspend(&mut guard)?;
                                dirty = true;
                            }
                            _ => {}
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
                _ = tick.tick() => dirty |= view.poll() || view.idle_s().is_some(),
                _ = sigtstp.recv() => {
                    terminal::suspend(&mut guard)?;
                    dirty = true;
                }
                _ = sigterm.recv() => break,
                _ = sighup.recv() => break,
                _ = sigint.recv() => return Ok(Some(Stop::Interrupt)),
                _ = sigquit.recv() => return Ok(Some(Stop::Quit)),
            }
        }
        Ok(None)
    });
    drop(guard);
    match result? {
        Some(s) => Err(TuiError::Signal {
            name: s.name(),
            code: s.exit_code(),
        }),
        None => Ok(()),
    }
}
