//! Series colours and the legend box that names what each colour, line style or mark means.

use super::item::{Anchor, Stroke};
use super::svg::Svg;

/// A palette of distinguishable colours for series (cycled).
pub(crate) const SERIES: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2",
];

/// What a legend entry shows beside its text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Swatch {
    /// A short line in the stroke.
    Line(Stroke),
    /// A filled box.
    Box(&'static str),
    /// A filled dot.
    Dot(&'static str),
    /// An open circle outlined in the colour.
    Ring(&'static str),
}

/// Draws a legend box with its top-left corner at (x, y); nothing without entries.
pub(crate) fn legend(svg: &mut Svg, x: f64, y: f64, entries: &[(Swatch, String)]) {
    if entries.is_empty() {
        return;
    }
    let row = 16.0;
    let longest = entries
        .iter()
        .map(|(_, t)| t.chars().count())
        .max()
        .unwrap_or(0);
    // Wide enough for the longest text at about 0.6 em per character of 11 px text.
    let w = 34.0 + 6.5 * longest as f64;
    let h = row * entries.len() as f64 + 8.0;
    svg.legend_box(x, y, w, h, |svg| {
        for (k, (swatch, text)) in entries.iter().enumerate() {
            let cy = y + 4.0 + row * (k as f64 + 0.5);
            match *swatch {
                Swatch::Line(s) => svg.line(x + 6.0, cy, x + 24.0, cy, s),
                Swatch::Box(fill) => svg.rect(x + 8.0, cy - 5.0, 14.0, 10.0, fill),
                Swatch::Dot(fill) => svg.circle(x + 15.0, cy, 4.0, fill, None),
                Swatch::Ring(color) => {
                    svg.circle(x + 15.0, cy, 4.0, "white", Some(Stroke::solid(color, 1.2)))
                }
            }
            svg.text(x + 30.0, cy + 4.0, 11.0, Anchor::Start, text);
        }
    });
}
