//! Plume statistics: a cross-wind transect at x = X, time-averaged, giving at each y the mean
//! concentration, the fraction of time above the detection threshold and, over windows of a
//! given length, the fraction of windows with a detection (what a navigator that decides once
//! a window sees: the infotaxis likelihood's calibration, docs/navigators.md).

use nalgebra::Point2;

use crate::base::cost::{Allow, Estimate, check};
use crate::base::{Checked, FieldErrors};
use crate::experiment::core::preset::Preset;
use crate::sim::World;
use crate::sim::cost::PUFF_EVAL_S;

/// The most sample points a transect may have.
pub const MAX_POINTS: f64 = 1e5;

/// Where and when to sample.
#[derive(Debug, Clone, PartialEq)]
pub struct TransectSpec {
    /// Downwind position of the transect (m).
    pub x: f64,
    /// Sampling starts this long after the world starts (s).
    pub from_s: f64,
    /// Sampling ends then (s).
    pub to_s: f64,
    /// Spacing of the sample points along y (m).
    pub dy: f64,
    /// Sampled span of y (m); the whole area when `None`.
    pub y_range: Option<(f64, f64)>,
    /// Length of the detection windows (s); `None`: one control step.
    pub window_s: Option<f64>,
}

/// One sample point's statistics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TransectPoint {
    /// Cross-wind position (m).
    pub y: f64,
    /// Time-mean concentration (concentration units).
    pub mean: f64,
    /// Fraction of the sampled steps with concentration above the preset's threshold.
    pub frac_above: f64,
    /// Fraction of the whole windows (of `window_s`) with a step above the threshold.
    pub frac_windows: f64,
}

/// Runs the preset's world (no robot influence) and samples the transect every control step,
/// once its estimate (the world's, and every sample's sum over the expected puffs) is under
/// the ceilings or `allow` lifts them.
pub fn transect(
    preset: &Checked<Preset>,
    spec: &TransectSpec,
    seed: u64,
    allow: Allow,
) -> Result<Vec<TransectPoint>, FieldErrors> {
    let mut e = FieldErrors::new();
    let a = &preset.area;
    e.require(spec.x >= a.x_min && spec.x <= a.x_max, "x", || {
        format!(
            "{} lies outside the area [{}, {}]",
            spec.x, a.x_min, a.x_max
        )
    });
    e.require(
        spec.from_s >= 0.0 && spec.to_s > spec.from_s && spec.to_s.is_finite(),
        "to",
        || format!("need 0 <= from < to, got {} .. {}", spec.from_s, spec.to_s),
    );
    e.need(spec.dy > 0.0 && spec.dy.is_finite(), "dy", "> 0 m", spec.dy);
    let window = spec.window_s.unwrap_or(preset.episode.dt);
    e.need(
        window.is_finite() && window > 0.0 && window <= spec.to_s - spec.from_s,
        "window",
        "> 0 s and no longer than the sampled span",
        window,
    );
    let (y0, y1) = spec.y_range.unwrap_or((a.y_min, a.y_max));
    e.require(
        y0.is_finite() && y1.is_finite() && y1 >= y0,
        "y_range",
        || format!("need y_min <= y_max, got {y0} .. {y1}"),
    );
    if e.is_empty() {
        let cost = preset.world_config().cost(spec.to_s);
        if let Some(why) = cost.excess() {
            e.push("to", format!("simulating to {} s costs {why}", spec.to_s));
        }
        let points = ((y1 - y0) / spec.dy + 1e-9).floor() + 1.0;
        e.require(points <= MAX_POINTS, "dy", || {
            format!(
                "{} m across in steps of {} m is {points:.3e} sample points, more than {MAX_POINTS:.0e}: use a larger dy or a narrower y range",
                y1 - y0,
                spec.dy
            )
        });
        // Each sample sums over the live puffs: the cost model's expected count, not the cap.
        let sampled = ((spec.to_s - spec.from_s) / preset.episode.dt).ceil();
        let live = cost.mean_puffs;
        let sampling = Estimate::new(points * sampled * live * PUFF_EVAL_S, points * 32.0);
        let refused = check(
            "the transect",
            cost.estimate().plus(sampling),
            || {
                format!(
                    "{points:.0} points (dy, y range) x {sampled:.0} steps (from, to over episode.dt) x about {live:.0} puffs (source.release_rate, the wind's crossing time, plume.max_puffs)"
                )
            },
            allow,
        );
        if let Err(why) = refused {
            e.push("to", why.to_string());
        }
    }
    e.into_result(())?;
    let mut world = World::new(preset.world(), seed);
    let dt = preset.episode.dt;
    let threshold = preset.sensor.threshold;
    let n = ((y1 - y0) / spec.dy + 1e-9).floor() as usize + 1;
    let ys: Vec<f64> = (0..n).map(|k| y0 + k as f64 * spec.dy).collect();
    let mut sum = vec![0.0; n];
    let mut above = vec![0usize; n];
    // Steps per window; a window counts once whole.
    let per_window = ((window / dt).round() as usize).max(1);
    let mut in_window = vec![false; n];
    let mut windows_hit = vec![0usize; n];
    let mut windows = 0usize;
    let start = (spec.from_s / dt).round() as usize;
    let end = (spec.to_s / dt).round() as usize;
    for _ in 0..start {
        world.advance_environment();
    }
    let mut samples = 0usize;
    for _ in start..end {
        world.advance_environment();
        for (k, &y) in ys.iter().enumerate() {
            let c = world.concentration_at(&Point2::new(spec.x, y));
            sum[k] += c;
            above[k] += usize::from(c > threshold);
            in_window[k] |= c > threshold;
        }
        samples += 1;
        if samples.is_multiple_of(per_window) {
            windows += 1;
            for (hit, w) in windows_hit.iter_mut().zip(in_window.iter_mut()) {
                *hit += usize::from(*w);
                *w = false;
            }
        }
    }
    let w = windows.max(1) as f64;
    let s = samples.max(1) as f64;
    Ok(ys
        .iter()
        .enumerate()
        .map(|(k, &y)| TransectPoint {
            y,
            mean: sum[k] / s,
            frac_above: above[k] as f64 / s,
            frac_windows: windows_hit[k] as f64 / w,
        })
        .collect())
}

/// A transect in four numbers.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TransectSummary {
    /// Concentration-weighted centre of the profile (m).
    pub centre_y: f64,
    /// Concentration-weighted rms distance from the centre: the plume's width (m).
    pub rms_width: f64,
    /// Largest time-mean concentration on the transect.
    pub peak_mean: f64,
    /// Fraction of time above the threshold at the sample nearest the centre.
    pub frac_above_at_centre: f64,
    /// Fraction of windows with a detection there.
    pub frac_windows_at_centre: f64,
}

/// Summarises a transect; `None` when it saw no odor at all.
pub fn summarize(points: &[TransectPoint]) -> Option<TransectSummary> {
    let total: f64 = points.iter().map(|p| p.mean).sum();
    if total <= 0.0 {
        return None;
    }
    let centre_y = points.iter().map(|p| p.mean * p.y).sum::<f64>() / total;
    let var = points
        .iter()
        .map(|p| p.mean * (p.y - centre_y).powi(2))
        .sum::<f64>()
        / total;
    let peak_mean = points.iter().map(|p| p.mean).fold(0.0, f64::max);
    let nearest = points
        .iter()
        .min_by(|a, b| (a.y - centre_y).abs().total_cmp(&(b.y - centre_y).abs()))?;
    Some(TransectSummary {
        centre_y,
        rms_width: var.sqrt(),
        peak_mean,
        frac_above_at_centre: nearest.frac_above,
        frac_windows_at_centre: nearest.frac_windows,
    })
}

/// The columns of `plume-stats`' CSV, without and with the window column.
pub const TRANSECT_COLUMNS: [&str; 4] = [
    "y",
    "mean_concentration",
    "frac_above_threshold",
    "frac_windows_detected",
];

/// Writes the transect as CSV, one row per sample point; `windows` adds the fraction of
/// windows with a detection as a last column (asked for with a window length).
pub fn write_transect_csv<W: std::io::Write>(
    w: W,
    points: &[TransectPoint],
    windows: bool,
) -> std::io::Result<()> {
    let n = if windows { 4 } else { 3 };
    let mut out = csv::Writer::from_writer(w);
    out.write_record(&TRANSECT_COLUMNS[..n])?;
    for p in points {
        let row = [p.y, p.mean, p.frac_above, p.frac_windows];
        out.write_record(row[..n].iter().map(f64::to_string))?;
    }
    out.flush()
}

/// The transect at `x` (m) in one line: its [`summarize`] numbers, the window fraction with
/// `windows`, or that no odor reached it.
pub fn summary_line(x: f64, summary: Option<&TransectSummary>, windows: bool) -> String {
    match summary {
        Some(s) => {
            let mut line = format!(
                "x = {x} m: centre y {:.2} m, rms width {:.2} m, peak mean {:.3}, fraction above threshold at centre {:.2}",
                s.centre_y, s.rms_width, s.peak_mean, s.frac_above_at_centre
            );
            if windows {
                line.push_str(&format!(
                    ", of windows with a detection {:.2}",
                    s.frac_windows_at_centre
                ));
            }
            line
        }
        None => format!("x = {x} m: no odor reached the transect"),
    }
}
