//! Membership-function figures: one small panel per model input, each MF's grade drawn over
//! the input's range (the training data's), labelled with the MF's name.

use super::axes::Frame;
use super::item::{Anchor, Stroke};
use super::legend::SERIES;
use super::svg::Svg;
use crate::anfis::Model;

/// Samples per curve.
const SAMPLES: usize = 161;

/// Panels per row.
const COLUMNS: usize = 3;

/// Draws the model's MFs, one panel per input.
pub fn draw(model: &Model, title: Option<&str>) -> Svg {
    let (pw, ph) = (230.0, 130.0);
    let (gap_x, gap_y) = (80.0, 84.0);
    let n = model.inputs.len().max(1);
    let rows = n.div_ceil(COLUMNS);
    let cols = n.min(COLUMNS);
    let top = if title.is_some() { 40.0 } else { 20.0 };
    let left = 64.0;
    let mut svg = Svg::new(
        left + cols as f64 * (pw + gap_x) - gap_x + 24.0,
        top + rows as f64 * (ph + gap_y) - gap_y + 56.0,
    );
    if let Some(t) = title {
        svg.text(svg.width() / 2.0, 22.0, 14.0, Anchor::Middle, t);
    }
    for (k, input) in model.inputs.iter().enumerate() {
        let (r, c) = (k / COLUMNS, k % COLUMNS);
        let [mut lo, mut hi] = input.range;
        if !(lo.is_finite() && hi.is_finite()) {
            (lo, hi) = (0.0, 1.0);
        }
        if hi <= lo {
            (lo, hi) = (lo - 0.5, lo + 0.5);
        }
        let frame = Frame {
            left: left + c as f64 * (pw + gap_x),
            top: top + r as f64 * (ph + gap_y),
            width: pw,
            height: ph,
            x0: lo,
            x1: hi,
            y0: 0.0,
            y1: 1.0,
        };
        frame.y_grid(&mut svg);
        svg.group("input", &[("data-name", &input.name)], |svg| {
            for (m, mf) in input.mfs.iter().enumerate() {
                let color = SERIES[m % SERIES.len()];
                let mut peak = (lo, f64::NEG_INFINITY);
                let pts: Vec<(f64, f64)> = (0..SAMPLES)
                    .map(|s| {
                        let x = lo + (hi - lo) * s as f64 / (SAMPLES - 1) as f64;
                        let g = mf.eval(x);
                        let g = if g.is_finite() {
                            g.clamp(0.0, 1.0)
                        } else {
                            0.0
                        };
                        if g > peak.1 {
                            peak = (x, g);
                        }
                        frame.point(x, g)
                    })
                    .collect();
                svg.polyline(&pts, Stroke::solid(color, 1.6));
                let label = input.labels.get(m).map_or("", String::as_str);
                let (px, py) = frame.point(peak.0, peak.1);
                let anchor = if px < frame.left + 30.0 {
                    Anchor::Start
                } else if px > frame.left + pw - 30.0 {
                    Anchor::End
                } else {
                    Anchor::Middle
                };
                svg.text(px, (py - 5.0).max(frame.top + 10.0), 10.0, anchor, label);
            }
        });
        frame.axes(&mut svg, &input.name, "grade");
    }
    svg
}
