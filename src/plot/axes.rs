//! Plot frames: a pixel rectangle that shows a data rectangle, with its axes ("nice" ticks,
//! tick labels, axis labels) and grid lines, and the rounding that picks axis ranges.

use super::item::{Anchor, Stroke};
use super::svg::Svg;

/// A plot frame: a pixel rectangle showing the data rectangle [x0, x1] x [y0, y1], y up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Frame {
    /// Pixel rectangle: left, top, width, height.
    pub(crate) left: f64,
    pub(crate) top: f64,
    pub(crate) width: f64,
    pub(crate) height: f64,
    /// Data rectangle.
    pub(crate) x0: f64,
    pub(crate) x1: f64,
    pub(crate) y0: f64,
    pub(crate) y1: f64,
}

impl Frame {
    /// Pixel x of data x.
    pub(crate) fn px(&self, x: f64) -> f64 {
        self.left + (x - self.x0) / (self.x1 - self.x0) * self.width
    }

    /// Pixel y of data y (y grows upwards in data, downwards in pixels).
    pub(crate) fn py(&self, y: f64) -> f64 {
        self.top + (self.y1 - y) / (self.y1 - self.y0) * self.height
    }

    /// Pixel point of a data point.
    pub(crate) fn point(&self, x: f64, y: f64) -> (f64, f64) {
        (self.px(x), self.py(y))
    }

    /// Draws the frame's border, ticks with their values and the axis labels.
    pub(crate) fn axes(&self, svg: &mut Svg, x_label: &str, y_label: &str) {
        let axis = Stroke::solid("black", 1.0);
        let bottom = self.top + self.height;
        for t in nice_ticks(self.x0, self.x1, 6) {
            let x = self.px(t);
            svg.line(x, bottom, x, bottom + 4.0, axis);
            svg.text(x, bottom + 16.0, 11.0, Anchor::Middle, &tick_label(t));
        }
        svg.text(
            self.left + self.width / 2.0,
            bottom + 34.0,
            12.0,
            Anchor::Middle,
            x_label,
        );
        self.y_axis(svg, y_label);
    }

    /// Draws the border, the y ticks with their values and the y label (no x ticks).
    pub(crate) fn y_axis(&self, svg: &mut Svg, y_label: &str) {
        let axis = Stroke::solid("black", 1.0);
        for t in nice_ticks(self.y0, self.y1, 6) {
            let y = self.py(t);
            svg.line(self.left - 4.0, y, self.left, y, axis);
            svg.text(self.left - 6.0, y + 4.0, 11.0, Anchor::End, &tick_label(t));
        }
        svg.rect_outline(self.left, self.top, self.width, self.height);
        svg.text_vertical(
            self.left - 42.0,
            self.top + self.height / 2.0,
            12.0,
            y_label,
        );
    }

    /// Horizontal grid lines at the y ticks.
    pub(crate) fn y_grid(&self, svg: &mut Svg) {
        let grid = Stroke::solid("#dddddd", 0.5);
        for t in nice_ticks(self.y0, self.y1, 6) {
            let y = self.py(t);
            svg.line(self.left, y, self.left + self.width, y, grid);
        }
    }
}

/// About `target` round tick values covering [lo, hi] (steps of 1, 2 or 5 x 10^k).
pub(crate) fn nice_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo || target == 0 {
        return Vec::new();
    }
    let raw = (hi - lo) / target as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick value without trailing zeros ("0.25", "10", "-40").
pub(crate) fn tick_label(v: f64) -> String {
    let v = if v.abs() < 1e-12 { 0.0 } else { v };
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// A rough upper bound that makes a nice axis: the smallest 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6 or
/// 8 x 10^k >= v.
pub(crate) fn nice_ceil(v: f64) -> f64 {
    if !(v.is_finite() && v > 0.0) {
        return 1.0;
    }
    let mag = 10f64.powf(v.log10().floor());
    [1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= v * (1.0 - 1e-12))
        .unwrap_or(10.0 * mag)
}
