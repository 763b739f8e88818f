//! The RMSE chart of the training panel and the watch view: training RMSE as a solid braille
//! line, checking RMSE dotted (the two tell apart without colour), the best checking epoch
//! marked by a `┆` column, on an axis scaled to the values shown (linear; logarithmic when they
//! span more than a decade), labelled with the digits their span needs, epochs along the bottom.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use super::dots::Dots;
use crate::tui::theme::Theme;

/// One epoch of a curve: (epoch, training RMSE, checking RMSE).
pub type Point = (usize, f64, Option<f64>);

/// The legend line: which line is which, and the best checking epoch.
pub fn legend<'a>(theme: &Theme, best_check: Option<(usize, f64)>) -> Line<'a> {
    let mut spans = vec![
        Span::styled("⠒⠒train", theme.train),
        Span::raw(" "),
        Span::styled("⠂⠂check", theme.check),
    ];
    if let Some((e, _)) = best_check {
        spans.push(Span::raw(" "));
        spans.push(Span::styled(format!("┆best@{e}"), theme.good));
    }
    Line::from(spans)
}

/// Numbers with as many decimals as telling `span` apart needs (2 significant digits of it).
pub fn label(v: f64, span: f64) -> String {
    let decimals = if span > 0.0 {
        (1.0 - span.log10().floor()).clamp(0.0, 9.0) as usize
    } else {
        4
    };
    if v.abs() >= 1e5 || (v != 0.0 && v.abs() < 1e-4 && decimals > 8) {
        format!("{v:.2e}")
    } else {
        format!("{v:.decimals$}")
    }
}

/// Draws `n` points, `at(k)` the k-th, in `area` (labels on the left, epochs at the bottom).
pub fn draw(
    n: usize,
    at: &dyn Fn(usize) -> Point,
    best_check: Option<(usize, f64)>,
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) {
    if n == 0 || area.height < 2 || area.width < 12 {
        return;
    }
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..n {
        let (_, t, c) = at(k);
        for v in [Some(t), c].into_iter().flatten().filter(|v| v.is_finite()) {
            lo = lo.min(v);
            hi = hi.max(v);
        }
    }
    if !lo.is_finite() {
        return;
    }
    let log = lo > 0.0 && hi / lo > 10.0;
    type Map = fn(f64) -> f64;
    let (f, inv): (Map, Map) = if log {
        (f64::log10, |x| 10f64.powf(x))
    } else {
        (|x| x, |x| x)
    };
    let (mut a, mut b) = (f(lo), f(hi));
    let pad = if b > a {
        0.05 * (b - a)
    } else {
        0.01 * a.abs().max(1e-12)
    };
    a -= pad;
    b += pad;
    let (top, bottom) = (inv(b), inv(a));
    let span = top - bottom;
    let (top_s, bottom_s) = (label(top, span), label(bottom, span));
    let label_w = (top_s.len().max(bottom_s.len()) + 1).min(area.width as usize / 2) as u16;
    let plot = Rect {
        x: area.x + label_w,
        y: area.y,
        width: area.width - label_w,
        height: area.height - 1,
    };
    let mut dots = Dots::new(plot.width as usize, plot.height as usize);
    let pw = dots.px_w();
    let index = |t: f64| ((t * (n - 1) as f64).round() as usize).min(n - 1);
    let scale = |v: f64| (f(v) - a) / (b - a);
    // Checking: every third pixel column, a dotted line.
    let dotted = |t: f64| ((t * (pw.max(1) - 1) as f64).round() as usize).is_multiple_of(3);
    dots.plot(
        |t| {
            let v = at(index(t)).2.filter(|v| v.is_finite())?;
            dotted(t).then(|| scale(v))
        },
        theme.check,
    );
    dots.plot(|t| Some(scale(at(index(t)).1)), theme.train);
    dots.write(plot, buf);
    if let Some((e, _)) = best_check {
        let first = at(0).0;
        let last = at(n - 1).0;
        if last > first && e >= first {
            let frac = (e - first) as f64 / (last - first) as f64;
            let cx = plot.x + ((frac * (pw.max(1) - 1) as f64) as u16 / 2).min(plot.width - 1);
            for y in plot.y..plot.y + plot.height {
                if let Some(c) = buf.cell_mut((cx, y))
                    && c.symbol() == " "
                {
                    c.set_char('┆').set_style(theme.good);
                }
            }
        }
    }
    buf.set_stringn(area.x, plot.y, &top_s, label_w as usize, theme.dim);
    buf.set_stringn(
        area.x,
        plot.y + plot.height.saturating_sub(1),
        &bottom_s,
        label_w as usize,
        theme.dim,
    );
    let (e0, e1) = (at(0).0.to_string(), format!("epoch {}", at(n - 1).0));
    let y = area.y + area.height - 1;
    buf.set_stringn(plot.x, y, &e0, e0.len(), theme.dim);
    let x = (plot.x + plot.width).saturating_sub(e1.len() as u16);
    buf.set_stringn(
        x.max(plot.x + e0.len() as u16 + 1),
        y,
        &e1,
        e1.len(),
        theme.dim,
    );
    if log {
        Span::styled("log", theme.dim).render(
            Rect {
                x: area.x,
                y: plot.y + plot.height / 2,
                width: label_w,
                height: 1,
            },
            buf,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn labels_have_the_digits_the_span_needs() {
        assert_eq!(label(0.3527, 0.0009), "0.35270");
        assert_eq!(label(0.3518, 0.0009), "0.35180");
        assert_eq!(label(12.5, 40.0), "12");
        assert_eq!(label(3.0, 800.0), "3");
    }
}
