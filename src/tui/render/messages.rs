//! The message line above the command bar (the latest message, whole: it takes up to three
//! rows when long) and the message log overlay (`L`: every kept message, wrapped, scrollable).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;
use ratatui::text::{Line, Span};

use crate::tui::app::App;
use crate::tui::messages::{Level, Message};
use crate::tui::theme::Theme;

/// Rows of message line at most.
const MAX_ROWS: u16 = 3;

fn style(m: &Message, theme: &Theme) -> Style {
    match m.level {
        Level::Episode => theme.label,
        Level::Info => theme.value,
        Level::Warn => theme.title,
        Level::Error => theme.bad,
    }
}

fn text(m: &Message) -> String {
    format!("[{}] {}", m.number, m.text)
}

/// `s` wrapped at spaces into rows of at most `width` characters (a longer word is cut).
pub fn rows_of(s: &str, width: usize) -> Vec<String> {
    let width = width.max(1);
    let mut rows = vec![String::new()];
    for word in s.split(' ') {
        let mut word: Vec<char> = word.chars().collect();
        loop {
            let row = rows.last_mut().map_or(0, |r| r.chars().count());
            let sep = usize::from(row > 0);
            if row + sep + word.len() <= width {
                if let Some(r) = rows.last_mut() {
                    if sep == 1 {
                        r.push(' ');
                    }
                    r.extend(word.iter());
                }
                break;
            }
            if row > 0 {
                rows.push(String::new());
                continue;
            }
            // A word longer than a row: cut it.
            let rest = word.split_off(width);
            if let Some(r) = rows.last_mut() {
                r.extend(word.iter());
            }
            rows.push(String::new());
            word = rest;
        }
    }
    while rows.len() > 1 && rows.last().is_some_and(String::is_empty) {
        rows.pop();
    }
    rows
}

/// Rows the message line takes at `width`: the message shown (`Messages::shown`) whole, up
/// to three rows.
pub fn rows(app: &App, width: u16) -> u16 {
    let n = app
        .messages()
        .shown()
        .map_or(1, |m| rows_of(&text(m), width as usize).len());
    (n as u16).clamp(1, MAX_ROWS)
}

pub fn render_line(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let Some(m) = app.messages().shown() else {
        buf.set_stringn(
            area.x,
            area.y,
            "messages appear here · L shows them all",
            area.width as usize,
            theme.dim,
        );
        return;
    };
    let mut rows = rows_of(&text(m), area.width as usize);
    if rows.len() > area.height as usize {
        rows.truncate(area.height as usize);
        if let Some(last) = rows.last_mut() {
            let keep = last.chars().count().saturating_sub(10);
            *last = last.chars().take(keep).collect::<String>() + "… (L: log)";
        }
    }
    for (k, r) in rows.iter().enumerate() {
        buf.set_stringn(
            area.x,
            area.y + k as u16,
            r,
            area.width as usize,
            style(m, theme),
        );
    }
}

/// The log overlay from line `scroll` (clamped: opened at the newest).
pub fn render_log(app: &App, scroll: usize, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let popup = super::centered(
        area,
        area.width.saturating_sub(4),
        area.height.saturating_sub(2),
    );
    let inner_w = popup.width.saturating_sub(2) as usize;
    let mut lines: Vec<Line<'_>> = Vec::new();
    for m in app.messages().iter() {
        for r in rows_of(&text(m), inner_w) {
            lines.push(Line::from(Span::styled(r, style(m, theme))));
        }
    }
    if lines.is_empty() {
        lines.push(Line::styled("no messages yet", theme.dim));
    }
    let title = |first, last, n| {
        format!(" messages: lines {first}-{last} of {n} · up/down scroll · other keys close ")
    };
    super::dialogs::scrolled(app, lines, scroll, title, popup, theme, buf);
}
