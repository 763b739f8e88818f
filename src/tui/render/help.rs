//! The help overlay (`?`): every action with its keys, generated from the keymap.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Widget};

use super::centered;
use crate::tui::keymap::Keymap;
use crate::tui::theme::Theme;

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
    out.push(Line::styled(
        "In the form and the file prompt: type, tab/up/down to move, enter to apply, esc to leave.",
        theme.dim,
    ));
    out.push(Line::styled("Any key closes this help.", theme.dim));
    out
}

pub fn render(keymap: &Keymap, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let lines = lines(keymap, theme);
    let h = lines.len() as u16 + 2;
    let popup = centered(area, 92, h);
    Clear.render(popup, buf);
    Paragraph::new(lines)
        .block(
            Block::default()
                .borders(Borders::ALL)
                .title(" help: keys ")
                .title_style(theme.title),
        )
        .render(popup, buf);
}
