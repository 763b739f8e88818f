//! The training panel: how the run stands (epoch, rate, ETA, done / cancelled / failed; what
//! it does before its epochs), the rows, the latest and best RMSEs, and the chart
//! (`chart.rs`) of the training and checking RMSE. Before any run, the loaded model's own
//! training curve as its file stores it.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget, Wrap};

use super::chart;
use crate::tui::app::{App, TrainStatus, Training};
use crate::tui::theme::Theme;

/// How the run stands, in a word; and what came of it, when there is more to say.
fn status(t: &Training) -> (&'static str, Option<String>) {
    match &t.status {
        TrainStatus::Running => ("running", None),
        TrainStatus::Done => ("done", None),
        TrainStatus::Cancelled { kept: Some(e) } => {
            ("cancelled", Some(format!("kept its best, epoch {e}")))
        }
        TrainStatus::Cancelled { kept: None } => ("cancelled", Some("discarded".into())),
        TrainStatus::Failed(e) => ("failed", Some(e.clone())),
    }
}

/// `parts` joined by ` · ` into rows of at most `room` characters where they allow it (a part
/// longer than the room has a row of its own); no part is split. At least one row.
fn wrap_parts(parts: &[String], room: usize) -> Vec<String> {
    let mut rows: Vec<String> = Vec::new();
    for p in parts {
        match rows.last_mut() {
            Some(r) if r.chars().count() + 3 + p.chars().count() <= room => {
                r.push_str(" · ");
                r.push_str(p);
            }
            _ => rows.push(p.clone()),
        }
    }
    if rows.is_empty() {
        rows.push(String::new());
    }
    rows
}

/// The lines above the chart for an inner width of `width` columns (the 30 of an 80 x 24
/// panel): epoch and status (or what the run does before its epochs), rate, ETA and rows, the
/// latest RMSEs and the best checking RMSE (on a line of its own when they do not fit one),
/// and the legend.
pub fn lines<'a>(t: &Training, theme: &Theme, width: u16) -> Vec<Line<'a>> {
    let (word, more) = status(t);
    let Some(e) = t.history.last() else {
        let doing = more
            .or(t.phase.clone())
            .unwrap_or_else(|| "starting".into());
        return vec![
            Line::styled(format!("{word} · {:.0} s", t.elapsed_s), theme.value),
            Line::styled(doing, theme.label),
        ];
    };
    let mut out = vec![Line::styled(
        format!("epoch {}/{} · {word}", e.epoch, e.epochs),
        theme.value,
    )];
    let mut pace: Vec<String> = more.into_iter().collect();
    if let Some(r) = t.rate() {
        pace.push(format!("{r:.1} ep/s"));
    }
    if let Some(s) = t.estimate_s() {
        pace.push(format!("ETA {s:.0} s"));
    }
    for row in wrap_parts(&pace, usize::from(width)) {
        out.push(Line::styled(row, theme.label));
    }
    if let Some((train, check)) = t.rows {
        out.push(Line::styled(
            format!("rows {train} train, {check} check"),
            theme.label,
        ));
    }
    let best = t.best_check().map(|(_, v)| format!("best check {v:.4}"));
    let now = match e.rmse_check {
        Some(c) => format!("train {:.4} check {c:.4}", e.rmse_train),
        None => format!("train {:.4} (no checking data)", e.rmse_train),
    };
    // The best on the same line when it fits, else on its own: never cut at the border.
    match best {
        Some(b) if now.chars().count() + 3 + b.chars().count() <= usize::from(width) => {
            out.push(Line::styled(format!("{now} · {b}"), theme.value));
        }
        Some(b) => {
            out.push(Line::styled(now, theme.value));
            out.push(Line::styled(b, theme.value));
        }
        None => out.push(Line::styled(now, theme.value)),
    }
    out.push(chart::legend(theme, t.best_check()));
    out
}

pub fn render(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer, focused: bool) {
    let block = super::block("training (rmse)".into(), focused, theme);
    let inner = block.inner(area);
    block.render(area, buf);
    let Some(t) = app.training().progress() else {
        let stored = app.model().get().and_then(|m| m.training.as_ref());
        match stored.filter(|m| !m.rmse_train.is_empty()) {
            Some(meta) => stored_curve(meta, theme, inner, buf),
            None => Paragraph::new("no training yet: t sets one up")
                .style(theme.dim)
                .wrap(Wrap { trim: true })
                .render(inner, buf),
        }
        return;
    };
    let head = lines(t, theme, inner.width);
    let n = (head.len() as u16).min(inner.height);
    Paragraph::new(head).render(Rect { height: n, ..inner }, buf);
    let plot = Rect {
        y: inner.y + n,
        height: inner.height - n,
        ..inner
    };
    let h = &t.history;
    let at = |k: usize| (h[k].epoch, h[k].rmse_train, h[k].rmse_check);
    chart::draw(h.len(), &at, t.best_check(), theme, plot, buf);
}

/// The best (epoch, value) of `values` (1-based epochs), the first of equals.
fn best_of(values: &[f64]) -> Option<(usize, f64)> {
    crate::tui::train::best(values.iter().enumerate().map(|(k, &v)| (k + 1, v)))
}

/// The loaded model's stored curve: how it was trained, its best epoch's RMSEs and the chart.
fn stored_curve(meta: &crate::anfis::TrainingMeta, theme: &Theme, inner: Rect, buf: &mut Buffer) {
    let best_check = best_of(&meta.rmse_check);
    let at_best = |v: &[f64]| v.get(meta.best_epoch.saturating_sub(1)).copied();
    let mut now = match at_best(&meta.rmse_train) {
        Some(t) => format!("train {t:.4}"),
        None => String::new(),
    };
    if let Some(c) = at_best(&meta.rmse_check) {
        now.push_str(&format!(" check {c:.4}"));
    }
    let head = vec![
        Line::styled(
            format!("stored: {} epochs, {}", meta.epochs_run, meta.method),
            theme.label,
        ),
        Line::styled(
            format!("best epoch {} · {now}", meta.best_epoch),
            theme.value,
        ),
        chart::legend(theme, best_check),
    ];
    let n = (head.len() as u16).min(inner.height);
    Paragraph::new(head)
        .wrap(Wrap { trim: true })
        .render(Rect { height: n, ..inner }, buf);
    let plot = Rect {
        y: inner.y + n,
        height: inner.height - n,
        ..inner
    };
    let (train, check) = (&meta.rmse_train, &meta.rmse_check);
    let at = |k: usize| (k + 1, train[k], check.get(k).copied());
    chart::draw(train.len(), &at, best_check, theme, plot, buf);
}
