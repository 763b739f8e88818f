//! Charts of `anfis-osl eval --json` summaries: grouped bars per preset (and start), one bar per
//! navigator, of the success rate with its 95% interval and of the mean search time (over the
//! successful episodes) with +/- one standard deviation.

use std::path::Path;

use serde::Deserialize;

use super::axes::{Frame, nice_ceil};
use super::input::read_text;
use super::item::{Anchor, Stroke};
use super::legend::{SERIES, Swatch, legend};
use super::svg::Svg;
use super::{PlotError, Result};

/// The fields of one `eval --json` summary that the chart uses.
#[derive(Debug, Clone, PartialEq, Deserialize)]
pub struct EvalRow {
    /// The preset's name (a group of bars).
    pub preset: String,
    /// The navigator's name (a bar colour).
    pub navigator: String,
    /// The robot's start x (m); rows with different starts are grouped apart.
    #[serde(default)]
    pub start_x: Option<f64>,
    /// The robot's start y (m).
    #[serde(default)]
    pub start_y: Option<f64>,
    /// Episodes run.
    pub episodes: usize,
    /// Fraction of successful episodes, in [0, 1].
    pub success_rate: f64,
    /// Lower end of the success rate's 95% (Wilson) interval.
    pub success_ci_low: f64,
    /// Upper end of the success rate's 95% interval.
    pub success_ci_high: f64,
    /// Mean search time over the successful episodes (s); `None` without successes.
    pub mean_time_s: Option<f64>,
    /// Median search time over the successful episodes (s).
    #[serde(default)]
    pub median_time_s: Option<f64>,
    /// Standard deviation of the search time over the successful episodes (s).
    #[serde(default)]
    pub std_time_s: Option<f64>,
}

/// Parses the JSON array printed by `anfis-osl eval --json`; `file` names it in errors.
pub fn parse_eval(text: &str, file: &str) -> Result<Vec<EvalRow>> {
    let rows: Vec<EvalRow> = serde_json::from_str(text).map_err(|source| PlotError::Json {
        file: file.to_string(),
        line: source.line(),
        column: source.column(),
        source,
    })?;
    let invalid = |message: String| PlotError::Invalid {
        file: file.to_string(),
        message,
    };
    if rows.is_empty() {
        return Err(invalid("the eval summary is an empty array".to_string()));
    }
    for (k, r) in rows.iter().enumerate() {
        let ok = [r.success_rate, r.success_ci_low, r.success_ci_high]
            .iter()
            .all(|v| v.is_finite() && (0.0..=1.0).contains(v));
        if !ok {
            return Err(invalid(format!(
                "entry {} ({} / {}): success rates must lie in [0, 1]",
                k + 1,
                r.preset,
                r.navigator
            )));
        }
    }
    Ok(rows)
}

/// Reads an eval summary file.
pub fn read_eval(path: &Path) -> Result<Vec<EvalRow>> {
    parse_eval(&read_text(path)?, &path.display().to_string())
}

/// First-seen order of the distinct values of `key`.
fn distinct<T: PartialEq + Clone>(rows: &[EvalRow], key: impl Fn(&EvalRow) -> T) -> Vec<T> {
    let mut out: Vec<T> = Vec::new();
    for r in rows {
        let k = key(r);
        if !out.contains(&k) {
            out.push(k);
        }
    }
    out
}

type GroupKey = (String, Option<(i64, i64)>);

/// Draws the two panels (success rate above, mean search time below).
pub fn draw(rows: &[EvalRow], title: Option<&str>) -> Svg {
    let starts_differ = distinct(rows, start_key).len() > 1;
    let group_of = |r: &EvalRow| -> GroupKey {
        (
            r.preset.clone(),
            if starts_differ { start_key(r) } else { None },
        )
    };
    let groups = distinct(rows, group_of);
    let navs = distinct(rows, |r| r.navigator.clone());
    let find = |g: &GroupKey, n: &str| rows.iter().find(|r| group_of(r) == *g && r.navigator == n);

    let group_w = (26.0 * navs.len() as f64 + 30.0).max(90.0);
    let bar_w = (group_w - 30.0) / navs.len().max(1) as f64;
    let plot_w = group_w * groups.len() as f64;
    let top = if title.is_some() { 58.0 } else { 30.0 };
    let (left, ph, gap) = (70.0, 220.0, 80.0);
    let mut svg = Svg::new(left + plot_w + 220.0, top + 2.0 * ph + gap + 36.0);
    if let Some(t) = title {
        svg.text(left + plot_w / 2.0, 24.0, 14.0, Anchor::Middle, t);
    }

    let t_max = rows
        .iter()
        .filter_map(|r| r.mean_time_s.map(|m| m + r.std_time_s.unwrap_or(0.0)))
        .fold(0.0, f64::max);
    let panels = [
        (
            Frame {
                left,
                top,
                width: plot_w,
                height: ph,
                x0: 0.0,
                x1: 1.0,
                y0: 0.0,
                y1: 100.0,
            },
            "success rate (%)",
        ),
        (
            Frame {
                left,
                top: top + ph + gap,
                width: plot_w,
                height: ph,
                x0: 0.0,
                x1: 1.0,
                y0: 0.0,
                y1: nice_ceil(t_max.max(1.0) * 1.08),
            },
            "mean search time (s)",
        ),
    ];
    let whisker = Stroke::solid("black", 1.0);
    for (p, (frame, label)) in panels.iter().enumerate() {
        frame.y_grid(&mut svg);
        svg.group("bars", &[("data-panel", &p.to_string())], |svg| {
            for (gi, g) in groups.iter().enumerate() {
                let gx = left + gi as f64 * group_w + 15.0;
                for (ni, n) in navs.iter().enumerate() {
                    let Some(r) = find(g, n) else { continue };
                    let x = gx + ni as f64 * bar_w;
                    let cx = x + bar_w / 2.0;
                    let color = SERIES[ni % SERIES.len()];
                    let (value, lo, hi, text) = if p == 0 {
                        (
                            100.0 * r.success_rate,
                            100.0 * r.success_ci_low,
                            100.0 * r.success_ci_high,
                            format!("{:.0}", 100.0 * r.success_rate),
                        )
                    } else {
                        match r.mean_time_s {
                            Some(m) => {
                                let sd = r.std_time_s.unwrap_or(0.0);
                                (m, (m - sd).max(0.0), m + sd, format!("{m:.0}"))
                            }
                            None => {
                                svg.text(cx, frame.py(0.0) - 4.0, 9.0, Anchor::Middle, "n/a");
                                continue;
                            }
                        }
                    };
                    let y = frame.py(value.min(frame.y1));
                    svg.rect(x + 1.0, y, bar_w - 2.0, frame.py(0.0) - y, color);
                    let (ylo, yhi) = (frame.py(lo), frame.py(hi.min(frame.y1)));
                    svg.line(cx, ylo, cx, yhi, whisker);
                    svg.line(cx - 3.0, ylo, cx + 3.0, ylo, whisker);
                    svg.line(cx - 3.0, yhi, cx + 3.0, yhi, whisker);
                    svg.text(cx, yhi.min(y) - 3.0, 9.0, Anchor::Middle, &text);
                }
                let name = match &g.1 {
                    Some((sx, sy)) => format!("{} ({sx},{sy})", g.0),
                    None => g.0.clone(),
                };
                let bottom = frame.top + frame.height;
                svg.text(
                    gx + (group_w - 30.0) / 2.0,
                    bottom + 16.0,
                    11.0,
                    Anchor::Middle,
                    &name,
                );
            }
        });
        frame.y_axis(&mut svg, label);
    }
    let mut entries: Vec<(Swatch, String)> = navs
        .iter()
        .enumerate()
        .map(|(k, n)| (Swatch::Box(SERIES[k % SERIES.len()]), n.clone()))
        .collect();
    entries.push((Swatch::Line(whisker), "95% interval / +-1 std".to_string()));
    legend(&mut svg, left + plot_w + 12.0, top, &entries);
    svg
}

/// The start rounded to metres, for grouping (the JSON's start_x, start_y).
fn start_key(r: &EvalRow) -> Option<(i64, i64)> {
    match (r.start_x, r.start_y) {
        (Some(x), Some(y)) => Some((x.round() as i64, y.round() as i64)),
        _ => None,
    }
}
