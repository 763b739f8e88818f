//! A chart of `anfis-osl bench anfis --json` measurements: the seconds of one hybrid epoch
//! against the rows of data, on log-log axes, one colour per rule count, with the
//! floating-point bound of the same least-squares work beside each (dashed) and the ratio
//! epoch / bound written at each point.

use std::path::Path;

use serde::Deserialize;

use super::axes::{Frame, tick_label};
use super::input::read_text;
use super::item::{Anchor, Stroke};
use super::legend::{SERIES, Swatch, legend};
use super::svg::Svg;
use super::{PlotError, Result};

/// The fields of one `bench anfis --json` measurement that the chart uses.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct EpochRow {
    /// Rows of training data.
    pub rows: usize,
    /// Rules of the grid (MFs ^ inputs).
    pub rules: usize,
    /// Wall seconds of one hybrid epoch (s).
    pub seconds_per_epoch: f64,
    /// The floating-point bound of the epoch's least-squares work (s).
    pub bound_seconds: f64,
}

/// Parses `bench anfis --json` output: one measurement (what one run prints) or an array of
/// them; `file` names it in errors.
pub fn parse_epochs(text: &str, file: &str) -> Result<Vec<EpochRow>> {
    // Parsed as a value first, so that a syntax error keeps its line and column, then as
    // rows, whose error names the missing or wrong field.
    let json = |source: serde_json::Error| PlotError::Json {
        file: file.to_string(),
        line: source.line(),
        column: source.column(),
        source,
    };
    let value: serde_json::Value = serde_json::from_str(text).map_err(json)?;
    let rows = match value {
        serde_json::Value::Array(_) => serde_json::from_value::<Vec<EpochRow>>(value),
        _ => serde_json::from_value::<EpochRow>(value).map(|r| vec![r]),
    };
    let rows = rows.map_err(|e| invalid(file, format!("not `bench anfis --json` output: {e}")))?;
    if rows.is_empty() {
        return Err(invalid(file, "an empty array".to_string()));
    }
    for (k, r) in rows.iter().enumerate() {
        let positive = |v: f64| v.is_finite() && v > 0.0;
        if r.rows == 0 || r.rules == 0 || !positive(r.seconds_per_epoch) {
            return Err(invalid(
                file,
                format!(
                    "measurement {}: rows, rules and seconds_per_epoch must be positive",
                    k + 1
                ),
            ));
        }
        if !positive(r.bound_seconds) {
            return Err(invalid(
                file,
                format!(
                    "measurement {}: bound_seconds {} is not a positive time",
                    k + 1,
                    r.bound_seconds
                ),
            ));
        }
    }
    Ok(rows)
}

/// Reads a file of `bench anfis --json` output.
pub fn read_epochs(path: &Path) -> Result<Vec<EpochRow>> {
    parse_epochs(&read_text(path)?, &path.display().to_string())
}

/// Draws the measurements: per rule count, the epoch (solid, dots) and its bound (dashed,
/// rings) against the rows, each dot labelled with epoch / bound.
pub fn draw(rows: &[EpochRow], title: Option<&str>) -> Svg {
    let mut rules: Vec<usize> = rows.iter().map(|r| r.rules).collect();
    rules.sort_unstable();
    rules.dedup();
    let log = |v: f64| v.log10();
    let decades = |it: &mut dyn Iterator<Item = f64>| {
        let (lo, hi) = it.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(log(v)), hi.max(log(v)))
        });
        let (lo, hi) = (lo.floor(), hi.ceil());
        if hi > lo { (lo, hi) } else { (lo, lo + 1.0) }
    };
    let (x0, x1) = decades(&mut rows.iter().map(|r| r.rows as f64));
    let (y0, y1) = decades(
        &mut rows
            .iter()
            .flat_map(|r| [r.seconds_per_epoch, r.bound_seconds]),
    );
    let top = if title.is_some() { 34.0 } else { 16.0 };
    let frame = Frame {
        left: 70.0,
        top,
        width: 520.0,
        height: 340.0,
        x0,
        x1,
        y0,
        y1,
    };
    let mut svg = Svg::new(70.0 + 520.0 + 200.0, top + 340.0 + 52.0);
    if let Some(t) = title {
        let mid = frame.left + frame.width / 2.0;
        svg.text(mid, 20.0, 14.0, Anchor::Middle, t);
    }
    log_axes(&frame, &mut svg);
    let mut entries = Vec::new();
    for (k, &n) in rules.iter().enumerate() {
        let color = SERIES[k % SERIES.len()];
        let mut mine: Vec<&EpochRow> = rows.iter().filter(|r| r.rules == n).collect();
        mine.sort_by_key(|r| r.rows);
        let solid = Stroke::solid(color, 1.6);
        let dashed = Stroke {
            dash: Some("6 4"),
            ..solid
        };
        let at = |r: &EpochRow, s: f64| frame.point(log(r.rows as f64), log(s));
        let label = format!("{n} rules");
        svg.group("series", &[("data-label", &label)], |svg| {
            let epoch: Vec<_> = mine.iter().map(|r| at(r, r.seconds_per_epoch)).collect();
            let bound: Vec<_> = mine.iter().map(|r| at(r, r.bound_seconds)).collect();
            svg.polyline(&epoch, solid);
            svg.polyline(&bound, dashed);
            for (r, (&(ex, ey), &(bx, by))) in mine.iter().zip(epoch.iter().zip(&bound)) {
                svg.circle(ex, ey, 3.5, color, None);
                svg.circle(bx, by, 3.5, "white", Some(Stroke::solid(color, 1.2)));
                let ratio = format!("{:.1}x", r.seconds_per_epoch / r.bound_seconds);
                // Left of the dot near the right edge, so the label stays inside the frame.
                let (dx, anchor) = if ex > frame.left + frame.width - 40.0 {
                    (-6.0, Anchor::End)
                } else {
                    (6.0, Anchor::Start)
                };
                svg.text(ex + dx, ey - 6.0, 10.0, anchor, &ratio);
            }
        });
        entries.push((Swatch::Dot(color), format!("{label}: epoch")));
        entries.push((Swatch::Line(dashed), format!("{label}: bound")));
    }
    let x = frame.left + frame.width + 12.0;
    let note_y = top + 16.0 * entries.len() as f64 + 24.0;
    legend(&mut svg, x, top, &entries);
    svg.text(x, note_y, 11.0, Anchor::Start, "1.8x: epoch / bound");
    svg
}

/// Decade ticks and grid lines on both axes of a frame whose data are log10 values, and the
/// axis labels.
fn log_axes(frame: &Frame, svg: &mut Svg) {
    let axis = Stroke::solid("black", 1.0);
    let grid = Stroke::solid("#dddddd", 0.5);
    let bottom = frame.top + frame.height;
    let right = frame.left + frame.width;
    let decades = |a: f64, b: f64| (a.round() as i32)..=(b.round() as i32);
    for k in decades(frame.x0, frame.x1) {
        let x = frame.px(f64::from(k));
        svg.line(x, frame.top, x, bottom, grid);
        svg.line(x, bottom, x, bottom + 4.0, axis);
        let text = tick_label(10f64.powi(k));
        svg.text(x, bottom + 16.0, 11.0, Anchor::Middle, &text);
    }
    for k in decades(frame.y0, frame.y1) {
        let y = frame.py(f64::from(k));
        svg.line(frame.left, y, right, y, grid);
        svg.line(frame.left - 4.0, y, frame.left, y, axis);
        let text = tick_label(10f64.powi(k));
        svg.text(frame.left - 6.0, y + 4.0, 11.0, Anchor::End, &text);
    }
    svg.rect_outline(frame.left, frame.top, frame.width, frame.height);
    let mid = frame.left + frame.width / 2.0;
    svg.text(mid, bottom + 34.0, 12.0, Anchor::Middle, "rows of data");
    let label = "seconds per hybrid epoch (log)";
    svg.text_vertical(
        frame.left - 48.0,
        frame.top + frame.height / 2.0,
        12.0,
        label,
    );
}

fn invalid(file: &str, message: String) -> PlotError {
    PlotError::Invalid {
        file: file.to_string(),
        message,
    }
}
