//! The training panel: live RMSE curves (training and checking) on a log scale made by hand,
//! epoch, step size, elapsed time and the estimate of what is left.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::{Block, Borders, Paragraph, Widget, Wrap};

use super::dots::Dots;
use crate::tui::app::{TrainStatus, Training};
use crate::tui::theme::Theme;

/// The header line: epoch, step, elapsed, estimate, status.
pub fn header(t: &Training) -> String {
    let status = match &t.status {
        TrainStatus::Running => "running".to_string(),
        TrainStatus::Done => "done".to_string(),
        TrainStatus::Cancelled => "cancelled".to_string(),
        TrainStatus::Failed(e) => format!("failed: {e}"),
    };
    match t.history.last() {
        Some(e) => {
            let left = t
                .estimate_s()
                .map_or(String::new(), |s| format!(" ~{s:.0} s left"));
            format!(
                "epoch {}/{} step {:.4} {:.1} s{left} {status}",
                e.epoch, e.epochs, e.step, t.elapsed_s
            )
        }
        None => format!("starting... {:.1} s {status}", t.elapsed_s),
    }
}

pub fn render(
    training: Option<&Training>,
    note: &str,
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) {
    let block = Block::default()
        .borders(Borders::ALL)
        .title(" training (rmse, log) ")
        .title_style(theme.title);
    let inner = block.inner(area);
    block.render(area, buf);
    let Some(t) = training else {
        Paragraph::new(note.to_string())
            .style(theme.dim)
            .wrap(Wrap { trim: true })
            .render(inner, buf);
        return;
    };
    if inner.height == 0 || inner.width == 0 {
        return;
    }
    buf.set_stringn(
        inner.x,
        inner.y,
        header(t),
        inner.width as usize,
        theme.value,
    );
    let last = t.history.last();
    let tail = match last {
        Some(e) => match e.rmse_check {
            Some(c) => format!("train {:.4} check {c:.4}", e.rmse_train),
            None => format!("train {:.4}", e.rmse_train),
        },
        None => String::new(),
    };
    if inner.height >= 2 {
        buf.set_stringn(
            inner.x,
            inner.y + 1,
            tail,
            inner.width as usize,
            theme.train,
        );
    }
    let label_w = 8u16.min(inner.width);
    let plot = Rect {
        x: inner.x + label_w,
        y: inner.y + 2,
        width: inner.width - label_w,
        height: inner.height.saturating_sub(2),
    };
    if plot.height == 0 || plot.width == 0 || t.history.is_empty() {
        return;
    }
    // Log scale by hand: the curves are log10 of the RMSE between the decades around them.
    let logs = t
        .history
        .iter()
        .flat_map(|e| [Some(e.rmse_train), e.rmse_check])
        .flatten()
        .filter(|v| *v > 0.0 && v.is_finite())
        .map(f64::log10);
    let (mut lo, mut hi) = logs.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
        (a.min(v), b.max(v))
    });
    if !lo.is_finite() {
        return;
    }
    lo = lo.floor();
    hi = hi.ceil().max(lo + 1.0);
    let n = t.history.len();
    let mut dots = Dots::new(plot.width as usize, plot.height as usize);
    let at = |tt: f64, f: &dyn Fn(usize) -> Option<f64>| {
        let k = ((tt * (n - 1) as f64).round() as usize).min(n - 1);
        f(k).filter(|v| *v > 0.0)
            .map(|v| (v.log10() - lo) / (hi - lo))
    };
    let check = |k: usize| t.history[k].rmse_check;
    let train = |k: usize| Some(t.history[k].rmse_train);
    dots.plot(|tt| at(tt, &check), theme.check);
    dots.plot(|tt| at(tt, &train), theme.train);
    dots.write(plot, buf);
    let fmt = |e: f64| format!("{:.0e}", 10f64.powf(e));
    buf.set_stringn(inner.x, plot.y, fmt(hi), label_w as usize - 1, theme.dim);
    buf.set_stringn(
        inner.x,
        plot.y + plot.height - 1,
        fmt(lo),
        label_w as usize - 1,
        theme.dim,
    );
}
