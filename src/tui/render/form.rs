//! The preset form, drawn as a popup: the fields under their group headers, scrolled so the
//! selected one is in view (with how many rows are above and below), fields found wrong
//! marked, the errors and the turbulence-rule note below.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};

use super::dialogs::{dialog_width, edit_line, popup, wrap};
use crate::tui::form::{Form, unit};
use crate::tui::theme::Theme;

pub fn render_form(form: &Form, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let w = dialog_width(area, 76, 120);
    let label_w = 26usize;
    let value_w = (w as usize).saturating_sub(label_w + 4);
    // Rows: a header before each group, then its fields; `at[k]` is field k's row.
    let mut rows: Vec<Line<'_>> = Vec::new();
    let mut at = Vec::with_capacity(form.fields.len());
    let mut group: Option<&str> = None;
    for (k, f) in form.fields.iter().enumerate() {
        if group != Some(f.leaf.group.as_str()) {
            group = Some(f.leaf.group.as_str());
            let name = if f.leaf.group.is_empty() {
                "preset"
            } else {
                &f.leaf.group
            };
            rows.push(Line::styled(format!("{name}:"), theme.title));
        }
        at.push(rows.len());
        let path = f.leaf.path();
        let u = unit(&path);
        let label = if u.is_empty() {
            f.leaf.name.clone()
        } else {
            format!("{} ({u})", f.leaf.name)
        };
        let label_style = if f.bad { theme.bad } else { theme.label };
        let mark = if f.bad { "!" } else { " " };
        let mut spans = vec![Span::styled(
            format!("{mark}{label:>w$}  ", w = label_w - 1),
            label_style,
        )];
        spans.extend(edit_line(&f.edit, value_w, theme, k == form.selected));
        rows.push(Line::from(spans));
    }
    let mut tail: Vec<Line<'_>> = form
        .errors
        .iter()
        .flat_map(|e| wrap(e, (w as usize).saturating_sub(2)))
        .map(|e| Line::styled(e, theme.bad))
        .collect();
    if form.turbulence_rule {
        tail.push(Line::styled(
            "U0 keeps the turbulence rule: gain = 0.6 |U0|, sigma = 0.5 sqrt |U0|",
            theme.dim,
        ));
    }
    tail.push(Line::styled(
        "enter applies (checked as a file) · up/down · pgup/pgdn group · esc",
        theme.dim,
    ));
    let h = area.height.min(rows.len() as u16 + tail.len() as u16 + 2);
    let room = (h as usize).saturating_sub(2 + tail.len()).max(1);
    let sel = at.get(form.selected).copied().unwrap_or(0);
    let start = (sel + 2)
        .saturating_sub(room)
        .min(rows.len().saturating_sub(room));
    let end = (start + room).min(rows.len());
    let title = format!(
        " preset: every field · ↑ {} ↓ {} rows ",
        start,
        rows.len() - end
    );
    let mut lines: Vec<Line<'_>> = rows[start..end].to_vec();
    lines.extend(tail);
    popup(lines, title, (w, h), theme, area, buf);
}
