//! The bottom command bar, generated from the keymap (the mode's own keys in forms and prompts).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::tui::app::{App, Mode};
use crate::tui::theme::Theme;

/// The bar's items that fit in `width` columns, whole.
pub fn spans<'a>(app: &App, theme: &Theme, width: u16) -> Vec<Span<'a>> {
    let items: Vec<(String, String)> = match &app.mode {
        Mode::Normal | Mode::Help => app
            .keymap
            .bindings()
            .iter()
            .filter(|(a, keys)| a.in_bar() && !keys.is_empty())
            .map(|(a, keys)| (keys[0].to_string(), a.label().to_string()))
            .collect(),
        Mode::Form(_) => vec![
            ("enter".into(), "apply".into()),
            ("tab".into(), "next".into()),
            ("esc".into(), "cancel".into()),
        ],
        Mode::Prompt(_) => vec![
            ("enter".into(), "ok".into()),
            ("esc".into(), "cancel".into()),
        ],
    };
    let mut out = Vec::new();
    let mut used = 0usize;
    for (k, label) in items {
        let (key, text) = (format!(" {k} "), format!("{label} "));
        used += key.chars().count() + text.chars().count();
        if used > width as usize {
            break;
        }
        out.push(Span::styled(key, theme.key));
        out.push(Span::styled(text, theme.label));
    }
    out
}

pub fn render(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
    Line::from(spans(app, theme, area.width)).render(area, buf);
}
