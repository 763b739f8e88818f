//! The terminal's set-up and its restoration on every way out: normal quit, error (a guard's
//! drop), panic in any thread (a hook that restores first, then prints the panic and ends the
//! process, in the manner of bottom), SIGTERM/SIGHUP (handled by the loop in `run.rs`), and
//! suspension (ctrl-z, SIGTSTP: restored, stopped, entered again on SIGCONT). Nothing is
//! touched without a terminal on both standard input and output.

use std::io::{self, IsTerminal, Stdout, Write};
use std::sync::atomic::{AtomicBool, Ordering};

use crossterm::cursor::{Hide, Show};
use crossterm::event::{DisableMouseCapture, EnableMouseCapture};
use crossterm::execute;
use crossterm::terminal::{
    EnterAlternateScreen, LeaveAlternateScreen, disable_raw_mode, enable_raw_mode,
};
use ratatui::Terminal;

use super::backend::AnsiBackend;

/// Whether the terminal is in the dashboard's state (raw mode, alternate screen).
static ACTIVE: AtomicBool = AtomicBool::new(false);

/// Restores the terminal when dropped.
pub struct Guard {
    pub terminal: Terminal<AnsiBackend<Stdout>>,
    mouse: bool,
}

/// Whether standard input and output are both terminals (`ssh host cmd` without `-t` gives
/// pipes).
pub fn is_terminal() -> bool {
    io::stdin().is_terminal() && io::stdout().is_terminal()
}

impl Drop for Guard {
    fn drop(&mut self) {
        restore();
    }
}

/// Raw mode, alternate screen, hidden cursor (and mouse reports with `mouse`).
fn enter(mouse: bool) -> io::Result<()> {
    enable_raw_mode()?;
    ACTIVE.store(true, Ordering::SeqCst);
    let mut out = io::stdout();
    let entered = execute!(out, EnterAlternateScreen, Hide).and_then(|()| {
        if mouse {
            execute!(out, EnableMouseCapture)
        } else {
            Ok(())
        }
    });
    if let Err(e) = entered {
        restore();
        return Err(e);
    }
    Ok(())
}

/// Sets the terminal up for the dashboard; the panic hook is installed first.
pub fn setup(mouse: bool) -> io::Result<Guard> {
    install_panic_hook();
    enter(mouse)?;
    match Terminal::new(AnsiBackend::new(io::stdout())) {
        Ok(terminal) => Ok(Guard { terminal, mouse }),
        Err(e) => {
            restore();
            Err(e)
        }
    }
}

/// Suspends to the shell: the terminal restored, the process stopped (as SIGTSTP would), and
/// on SIGCONT (`fg`) the terminal entered again and the screen redrawn whole.
pub fn suspend(guard: &mut Guard) -> io::Result<()> {
    restore();
    // SAFETY: raise has no preconditions; SIGSTOP stops this process until SIGCONT.
    unsafe {
        libc::raise(libc::SIGSTOP);
    }
    enter(guard.mouse)?;
    guard.terminal.clear()
}

/// Puts the terminal back (idempotent; safe from a panic hook).
pub fn restore() {
    if ACTIVE.swap(false, Ordering::SeqCst) {
        let mut out = io::stdout();
        let _ = execute!(out, DisableMouseCapture, LeaveAlternateScreen, Show);
        let _ = disable_raw_mode();
        let _ = out.flush();
    }
}

fn install_panic_hook() {
    static INSTALLED: AtomicBool = AtomicBool::new(false);
    if INSTALLED.swap(true, Ordering::SeqCst) {
        return;
    }
    let previous = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let was_active = ACTIVE.load(Ordering::SeqCst);
        restore();
        previous(info);
        if was_active {
            // A panic in any thread (the training worker included) ends the dashboard: the
            // terminal is already restored and the message printed on the normal screen.
            std::process::exit(101);
        }
    }));
}
