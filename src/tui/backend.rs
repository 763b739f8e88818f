//! The terminal backend: crossterm's, except that colours are written as the 16-colour SGR
//! codes (30-37, 90-97 and their backgrounds) that every terminal knows. crossterm writes even
//! the named colours as 256-colour codes (`38;5;9`), which a terminal without 256 colours
//! misreads; here `38;5;n` appears only for the 256-colour theme's own colours. It also never
//! asks the terminal where its cursor is (see [`AnsiBackend::get_cursor_position`]).

use std::io::{self, Write};

use crossterm::cursor::MoveTo;
use crossterm::queue;
use ratatui::backend::{Backend, ClearType, CrosstermBackend, WindowSize};
use ratatui::buffer::Cell;
use ratatui::layout::{Position, Size};
use ratatui::style::{Color, Modifier};

/// crossterm's backend with 16-colour SGR codes.
pub struct AnsiBackend<W: Write> {
    inner: CrosstermBackend<W>,
    /// Where the cursor was last put (ratatui's draws and clears move it only through us).
    cursor: Position,
}

impl<W: Write> AnsiBackend<W> {
    /// Writes to `out`.
    pub fn new(out: W) -> Self {
        Self {
            inner: CrosstermBackend::new(out),
            cursor: Position::ORIGIN,
        }
    }
}

/// The SGR parameters of a foreground colour (a background adds 10 to the 16 colours).
fn sgr(c: Color, background: bool) -> String {
    let base = |n: u8| (if background { n + 10 } else { n }).to_string();
    let indexed =
        |prefix: u8, rest: String| format!("{};{rest}", prefix + u8::from(background) * 10);
    match c {
        Color::Reset => base(39),
        Color::Black => base(30),
        Color::Red => base(31),
        Color::Green => base(32),
        Color::Yellow => base(33),
        Color::Blue => base(34),
        Color::Magenta => base(35),
        Color::Cyan => base(36),
        Color::Gray => base(37),
        Color::DarkGray => base(90),
        Color::LightRed => base(91),
        Color::LightGreen => base(92),
        Color::LightYellow => base(93),
        Color::LightBlue => base(94),
        Color::LightMagenta => base(95),
        Color::LightCyan => base(96),
        Color::White => base(97),
        Color::Indexed(n) => indexed(38, format!("5;{n}")),
        Color::Rgb(r, g, b) => indexed(38, format!("2;{r};{g};{b}")),
    }
}

/// The SGR parameters that turn on `m`.
fn modifiers(m: Modifier) -> String {
    const CODES: [(Modifier, &str); 9] = [
        (Modifier::BOLD, "1"),
        (Modifier::DIM, "2"),
        (Modifier::ITALIC, "3"),
        (Modifier::UNDERLINED, "4"),
        (Modifier::SLOW_BLINK, "5"),
        (Modifier::RAPID_BLINK, "6"),
        (Modifier::REVERSED, "7"),
        (Modifier::HIDDEN, "8"),
        (Modifier::CROSSED_OUT, "9"),
    ];
    let on: Vec<&str> = CODES
        .iter()
        .filter(|(k, _)| m.contains(*k))
        .map(|(_, c)| *c)
        .collect();
    on.join(";")
}

impl<W: Write> Backend for AnsiBackend<W> {
    type Error = io::Error;

    fn draw<'a, I>(&mut self, content: I) -> io::Result<()>
    where
        I: Iterator<Item = (u16, u16, &'a Cell)>,
    {
        let out = &mut self.inner;
        // What the terminal has now; `None`: unknown (after a reset).
        let (mut fg, mut bg) = (Some(Color::Reset), Some(Color::Reset));
        let mut modifier = Modifier::empty();
        let mut last: Option<(u16, u16)> = None;
        for (x, y, cell) in content {
            if !matches!(last, Some((lx, ly)) if x == lx + 1 && y == ly) {
                queue!(out, MoveTo(x, y))?;
            }
            last = Some((x, y));
            if cell.modifier != modifier {
                // Turning one off has no portable code of its own: reset, then set what is on.
                write!(out, "\x1b[0m")?;
                if !cell.modifier.is_empty() {
                    write!(out, "\x1b[{}m", modifiers(cell.modifier))?;
                }
                modifier = cell.modifier;
                (fg, bg) = (None, None);
            }
            if fg != Some(cell.fg) {
                write!(out, "\x1b[{}m", sgr(cell.fg, false))?;
                fg = Some(cell.fg);
            }
            if bg != Some(cell.bg) {
                write!(out, "\x1b[{}m", sgr(cell.bg, true))?;
                bg = Some(cell.bg);
            }
            out.write_all(cell.symbol().as_bytes())?;
        }
        if let Some((x, y)) = last {
            // (Past the last cell written; a wide symbol is ignored: the cursor is hidden.)
            self.cursor = Position::new(x.saturating_add(1), y);
        }
        write!(out, "\x1b[0m")
    }

    fn hide_cursor(&mut self) -> io::Result<()> {
        self.inner.hide_cursor()
    }
    fn show_cursor(&mut self) -> io::Result<()> {
        self.inner.show_cursor()
    }
    /// Where this backend last put the cursor, not asked of the terminal: the full-screen
    /// dashboard hides its cursor and needs no answer, and asking (ratatui's `clear`, on a
    /// resize or after a suspension) waits for a reply that crossterm's event stream, blocked
    /// in its own read, can keep from it: after an external SIGTSTP and `fg` the dashboard
    /// ended with "the cursor position could not be read".
    fn get_cursor_position(&mut self) -> io::Result<Position> {
        Ok(self.cursor)
    }
    fn set_cursor_position<P: Into<Position>>(&mut self, position: P) -> io::Result<()> {
        let position = position.into();
        self.inner.set_cursor_position(position)?;
        self.cursor = position;
        Ok(())
    }
    fn clear(&mut self) -> io::Result<()> {
        self.inner.clear()
    }
    fn clear_region(&mut self, clear_type: ClearType) -> io::Result<()> {
        self.inner.clear_region(clear_type)
    }
    fn size(&self) -> io::Result<Size> {
        self.inner.size()
    }
    fn window_size(&mut self) -> io::Result<WindowSize> {
        self.inner.window_size()
    }
    fn flush(&mut self) -> io::Result<()> {
        Backend::flush(&mut self.inner)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ratatui::style::Style;

    #[test]
    fn named_colours_are_written_as_16_colour_codes() {
        let mut out = Vec::new();
        let mut cells = [Cell::default(), Cell::default(), Cell::default()];
        cells[0]
            .set_symbol("a")
            .set_style(Style::new().fg(Color::LightRed));
        cells[1]
            .set_symbol("b")
            .set_style(Style::new().fg(Color::DarkGray).bg(Color::Blue));
        cells[2].set_symbol("c").set_style(
            Style::new()
                .fg(Color::Indexed(208))
                .add_modifier(Modifier::BOLD),
        );
        let content = cells.iter().enumerate().map(|(i, c)| (i as u16, 0, c));
        AnsiBackend::new(&mut out).draw(content).unwrap();
        let s = String::from_utf8(out).unwrap();
        assert!(s.contains("\x1b[91ma"), "{s:?}");
        assert!(s.contains("\x1b[90m\x1b[44mb"), "{s:?}");
        assert!(s.contains("\x1b[1m\x1b[38;5;208m"), "{s:?}");
        assert!(!s.contains("38;5;9") && !s.contains("38;5;8"), "{s:?}");
    }
}
