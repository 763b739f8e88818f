//! The watch view, full screen: the file and how it stands, epoch, rate, ETA (or done), the
//! latest and best RMSEs, the chart, and the malformed lines (the latest of them, located).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Block, Borders, Paragraph, Widget};

use super::chart;
use crate::anfis::log::TailState;
use crate::tui::theme::Theme;
use crate::tui::watch::WatchView;

/// The lines above the chart.
pub fn lines<'a>(v: &WatchView, theme: &Theme) -> Vec<Line<'a>> {
    let path = v.tail.path().display().to_string();
    let rows = v.rows();
    let state = match v.tail.state() {
        TailState::Waiting => format!("waiting for {path} (it does not exist yet)"),
        TailState::NotRegular => format!("{path} is not a regular file: not read"),
        TailState::Error(e) => format!("{path}: {e}"),
        TailState::Reading => {
            let partial = if v.tail.has_partial_line() {
                " · partial last line"
            } else {
                ""
            };
            format!("reading {path} · {} epochs{partial}", rows.len())
        }
    };
    let mut out = vec![Line::styled(state, theme.value)];
    let Some(last) = rows.last() else {
        return out;
    };
    let planned = v.planned_epochs();
    let mut pace = vec![match planned {
        Some(n) => format!("epoch {}/{n}", last.epoch),
        None => format!("epoch {}", last.epoch),
    }];
    if v.done() {
        // No training writes the log any more: no rate, ETA or idle time to speak of.
        pace.push("done".into());
    } else {
        match v.rate() {
            Some(r) => pace.push(format!("{r:.2} epochs/s")),
            None => pace.push("rate: once epochs arrive".into()),
        }
        match (v.eta_s(), planned) {
            (Some(s), _) => pace.push(format!("ETA {s:.0} s")),
            // A log written before the `epochs` column does not say how long the run is.
            (None, None) => pace.push("ETA: give --epochs N".into()),
            _ => {}
        }
        if let Some(s) = v.idle_s().filter(|s| *s >= 5.0) {
            pace.push(format!("no new epoch for {s:.0} s"));
        }
    }
    out.push(Line::styled(pace.join(" · "), theme.label));
    let best =
        |b: Option<(usize, f64)>| b.map_or(String::new(), |(e, x)| format!(" (best {x:.4} @{e})"));
    let mut now = format!("train {:.4}{}", last.rmse_train, best(v.best_train()));
    if let Some(c) = last.rmse_check {
        now.push_str(&format!(" · check {c:.4}{}", best(v.best_check())));
    }
    out.push(Line::styled(now, theme.value));
    out.push(chart::legend(theme, v.best_check()));
    out
}

pub fn render(v: &WatchView, theme: &Theme, area: Rect, buf: &mut Buffer, hint: &str) {
    let block = Block::default()
        .borders(Borders::ALL)
        .title(" watch: a training log ")
        .title_style(theme.title)
        .title_bottom(Line::styled(format!(" {hint} "), theme.key));
    let inner = block.inner(area);
    block.render(area, buf);
    let head = lines(v, theme);
    let n = (head.len() as u16).min(inner.height);
    Paragraph::new(head).render(Rect { height: n, ..inner }, buf);
    let mut bad: Vec<Line<'_>> = Vec::new();
    if v.tail.malformed_count() > 0 {
        bad.push(Line::styled(
            match v.tail.malformed_count() {
                1 => "1 malformed line:".to_string(),
                n => format!("{n} malformed lines, the latest:"),
            },
            theme.bad,
        ));
        for m in v.tail.malformed().iter().rev().take(2) {
            bad.push(Line::styled(m.clone(), theme.bad));
        }
    }
    let bad_h = (bad.len() as u16).min(inner.height.saturating_sub(n));
    let plot = Rect {
        y: inner.y + n,
        height: inner.height.saturating_sub(n + bad_h),
        ..inner
    };
    let rows = v.rows();
    let at = |k: usize| (rows[k].epoch, rows[k].rmse_train, rows[k].rmse_check);
    chart::draw(rows.len(), &at, v.best_check(), theme, plot, buf);
    Paragraph::new(bad).render(
        Rect {
            y: plot.y + plot.height,
            height: bad_h,
            ..inner
        },
        buf,
    );
}
