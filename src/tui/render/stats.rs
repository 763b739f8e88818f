//! The statistics panel: per (preset, navigator, start) the episodes, successes, the success
//! rate with its 95% interval, and the mean and median search time of the successes.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget};

use crate::tui::app::App;
use crate::tui::stats::describe;
use crate::tui::theme::Theme;

pub fn render(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer, focused: bool) {
    let block = super::block("stats · c exports CSV".into(), focused, theme);
    let inner = block.inner(area);
    let mut lines: Vec<Line<'_>> = Vec::new();
    if app.stats().summary().is_empty() {
        lines.push(Line::styled(
            "no episode has ended yet: each ended episode is counted here, per preset and navigator",
            theme.dim,
        ));
    }
    // The newest groups first: the one running now is the one wanted.
    for s in app.stats().summary().iter().rev() {
        let [group, rate, times] = describe(s);
        lines.push(Line::styled(group, theme.title));
        lines.push(Line::styled(rate, theme.value));
        lines.push(Line::styled(times, theme.label));
    }
    let lines = super::fit(lines, inner.height as usize, theme);
    Paragraph::new(lines)
        .wrap(ratatui::widgets::Wrap { trim: true })
        .block(block)
        .render(area, buf);
}
