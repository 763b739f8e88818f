//! The preset form and the file prompt, drawn as centred popups.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Widget, Wrap};

use super::centered;
use crate::tui::form::{Form, LABELS};
use crate::tui::prompt::Prompt;
use crate::tui::theme::Theme;

pub fn render_form(form: &Form, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let mut lines: Vec<Line<'_>> = LABELS
        .iter()
        .zip(&form.texts)
        .enumerate()
        .map(|(i, (label, text))| {
            let style = if i == form.selected {
                theme.highlight
            } else {
                theme.value
            };
            let cursor = if i == form.selected { "_" } else { "" };
            Line::from(vec![
                Span::styled(format!("{label:>16}  "), theme.label),
                Span::styled(format!("{text}{cursor}"), style),
            ])
        })
        .collect();
    lines.push(Line::raw(""));
    for e in &form.errors {
        lines.push(Line::styled(e.clone(), theme.bad));
    }
    lines.push(Line::styled(
        "enter apply & reset · tab/up/down move · esc cancel",
        theme.dim,
    ));
    let h = lines.len() as u16 + 2;
    popup(lines, " preset ".into(), (60, h), theme, area, buf);
}

pub fn render_prompt(prompt: &Prompt, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let mut lines = vec![Line::styled(format!("{}_", prompt.text), theme.highlight)];
    if prompt.confirm {
        lines.push(Line::styled(
            "the file exists: enter again to overwrite it, esc to keep it",
            theme.bad,
        ));
    }
    if let Some(e) = &prompt.error {
        lines.push(Line::styled(e.clone(), theme.bad));
    }
    lines.push(Line::styled("enter ok · esc cancel", theme.dim));
    let h = lines.len() as u16 + 4;
    let title = format!(" {} ", prompt.purpose.title());
    popup(lines, title, (70, h), theme, area, buf);
}

/// `lines` in a bordered box of at most `size` (w, h) cells, centred over `area`.
fn popup(
    lines: Vec<Line<'_>>,
    title: String,
    size: (u16, u16),
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) {
    let rect = centered(area, size.0, size.1);
    Clear.render(rect, buf);
    Paragraph::new(lines)
        .wrap(Wrap { trim: false })
        .block(
            Block::default()
                .borders(Borders::ALL)
                .title(title)
                .title_style(theme.title),
        )
        .render(rect, buf);
}
