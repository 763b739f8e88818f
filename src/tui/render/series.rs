//! The concentration time series: rho over the last seconds of the episode (the maximum of the
//! steps in each pixel column, so short detections show), on a log scale from a hundredth of
//! the detection threshold to the sensor's maximum, with the threshold as a dashed line.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::{Paragraph, Widget, Wrap};

use super::dots::Dots;
use crate::tui::app::App;
use crate::tui::theme::Theme;

/// Seconds shown at most.
const WINDOW_S: f64 = 120.0;

pub fn render(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer, focused: bool) {
    let sensor = &app.preset().get().sensor;
    let trace = app.episode().get().trace();
    let dt = app.preset().get().episode.dt;
    let steps = ((WINDOW_S / dt).round() as usize).max(1);
    let shown = &trace[trace.len().saturating_sub(steps)..];
    let secs = shown.len() as f64 * dt;
    let title = format!("rho(t) · last {secs:.0} s · thr {}", sensor.threshold);
    let block = super::block(title, focused, theme);
    let inner = block.inner(area);
    block.render(area, buf);
    if shown.is_empty() {
        Paragraph::new("rho over time appears here once the robot moves")
            .style(theme.dim)
            .wrap(Wrap { trim: true })
            .render(inner, buf);
        return;
    }
    let label_w = 6u16.min(inner.width / 3);
    let plot = Rect {
        x: inner.x + label_w,
        width: inner.width - label_w,
        ..inner
    };
    if plot.width == 0 || plot.height == 0 {
        return;
    }
    let lo = (sensor.threshold / 100.0).max(1e-9).log10();
    let hi = sensor.max_reading.max(sensor.threshold * 10.0).log10();
    let scale = |v: f64| (v.max(1e-12).log10() - lo) / (hi - lo);
    let mut dots = Dots::new(plot.width as usize, plot.height as usize);
    let pw = dots.px_w();
    let n = shown.len();
    // The threshold, dashed.
    let thr = scale(sensor.threshold);
    let row = ((1.0 - thr.clamp(0.0, 1.0)) * (dots.px_h() - 1) as f64).round() as usize;
    for x in (0..pw).filter(|x| x % 4 < 2) {
        dots.set(x, row, theme.bad);
    }
    dots.plot(
        |t| {
            // The steps of this pixel column, the largest reading among them.
            let a = ((t * n as f64) as usize).min(n - 1);
            let b = (((t + 1.0 / pw as f64) * n as f64) as usize).clamp(a + 1, n);
            let top = shown[a..b]
                .iter()
                .map(|r| r.readings.rho)
                .fold(0.0, f64::max);
            Some(scale(top))
        },
        theme.train,
    );
    dots.write(plot, buf);
    let fmt = |v: f64| {
        let s = format!("{v}");
        s.chars().take(label_w as usize - 1).collect::<String>()
    };
    buf.set_stringn(
        inner.x,
        plot.y,
        fmt(10f64.powf(hi)),
        label_w as usize,
        theme.dim,
    );
    let thr_cell = plot.y + (row / 4) as u16;
    buf.set_stringn(inner.x, thr_cell, "thr", label_w as usize, theme.bad);
    if plot.height > 1 {
        buf.set_stringn(
            inner.x,
            plot.y + plot.height - 1,
            fmt(10f64.powf(lo)),
            label_w as usize,
            theme.dim,
        );
    }
}
