//! The help overlay (`?`): every action with its keys, generated from the keymap, then the
//! keys of the dialogs; it scrolls (up/down, pgup/pgdn, home/end) and says what it hides.

use super::centered;
use super::dialogs::scrolled;
use crate::tui::app::App;
use crate::tui::keymap::Keymap;
use crate::tui::theme::Theme;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

/// The keys of the dialogs, after the keymap's actions.
pub const DIALOG_KEYS: [&str; 8] = [
    "Text fields: left/right, home/end (ctrl-a/e), ctrl-u / ctrl-k delete to the",
    "  start / the end, ctrl-w the word before; tab completes a file name.",
    "Preset form, training set-up: up/down (tab) move, pgup/pgdn jump a group,",
    "  left/right or space change a choice, enter applies, esc leaves as it was.",
    "Cancel (x): d discards the run, k keeps its best model so far, esc goes on.",
    "Watch view (v): q or esc goes back to the dashboard.",
    "Help, message log: up/down, pgup/pgdn, home/end scroll; q or other keys close.",
    "Zoomed (z): esc, z or q goes back. ctrl-c quits from every view.",
];

pub fn lines<'a>(keymap: &Keymap, theme: &Theme) -> Vec<Line<'a>> {
    let mut out: Vec<Line<'_>> = keymap
        .bindings()
        .iter()
        .map(|(a, _)| {
            Line::from(vec![
                Span::styled(format!("{:>14}  ", keymap.keys_text(*a)), theme.title),
                Span::styled(a.describe(), theme.value),
            ])
        })
        .collect();
    out.push(Line::raw(""));
    out.extend(DIALOG_KEYS.iter().map(|l| Line::styled(*l, theme.dim)));
    out
}

pub fn render(app: &App, scroll: usize, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let lines = lines(app.keymap(), theme);
    let popup = centered(area, 92, lines.len() as u16 + 2);
    let title = |first: usize, last: usize, n: usize| match (first - 1, n - last) {
        (0, 0) => " help: keys ".to_string(),
        (a, b) => format!(" help: keys · ↑ {a} more · ↓ {b} more (up/down) "),
    };
    scrolled(app, lines, scroll, title, popup, theme, buf);
}
