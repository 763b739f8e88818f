//! Wind statistics at a point over a time window: what a robot's anemometer would see there.

use serde::Serialize;

use nalgebra::Point2;

use super::preset::Preset;
use crate::base::{Checked, FieldErrors};
use crate::sim::World;
use crate::sim::angle::wrap;
use crate::sim::geom::{angle_of, length};

/// What an anemometer at a point sees over a time window.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WindStats {
    /// Time-mean u (m/s).
    pub mean_u: f64,
    /// Time-mean v (m/s).
    pub mean_v: f64,
    /// Standard deviation of u (m/s).
    pub std_u: f64,
    /// Standard deviation of v (m/s).
    pub std_v: f64,
    /// Mean speed (m/s).
    pub mean_speed: f64,
    /// Direction of the mean wind (deg, counter-clockwise from +x).
    pub mean_dir_deg: f64,
    /// Standard deviation of the direction about the mean direction (deg).
    pub std_dir_deg: f64,
    /// Samples taken (one per control step).
    pub samples: usize,
}

/// Samples the wind at `at` (m) every control step from `from_s` to `to_s` (s) after the world
/// starts.
pub fn wind_stats(
    preset: &Checked<Preset>,
    at: &Point2<f64>,
    from_s: f64,
    to_s: f64,
    seed: u64,
) -> Result<WindStats, FieldErrors> {
    let mut e = FieldErrors::new();
    e.require(
        from_s >= 0.0 && to_s > from_s && to_s.is_finite(),
        "to",
        || format!("need 0 <= from < to, got {from_s} .. {to_s}"),
    );
    e.into_result(())?;
    let mut world = World::new(preset.world(), seed);
    let dt = preset.episode.dt;
    let (start, end) = ((from_s / dt).round() as usize, (to_s / dt).round() as usize);
    let mut samples = Vec::with_capacity(end.saturating_sub(start));
    for step in 0..end {
        world.advance_environment();
        if step >= start {
            samples.push(world.wind().at(at));
        }
    }
    let n = samples.len().max(1) as f64;
    let mean_u = samples.iter().map(|s| s.x).sum::<f64>() / n;
    let mean_v = samples.iter().map(|s| s.y).sum::<f64>() / n;
    let std_u = (samples.iter().map(|s| (s.x - mean_u).powi(2)).sum::<f64>() / n).sqrt();
    let std_v = (samples.iter().map(|s| (s.y - mean_v).powi(2)).sum::<f64>() / n).sqrt();
    let mean_dir = mean_v.atan2(mean_u);
    let std_dir = (samples
        .iter()
        .map(|s| wrap(angle_of(s) - mean_dir).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    Ok(WindStats {
        mean_u,
        mean_v,
        std_u,
        std_v,
        mean_speed: samples.iter().map(length).sum::<f64>() / n,
        mean_dir_deg: mean_dir.to_degrees(),
        std_dir_deg: std_dir.to_degrees(),
        samples: samples.len(),
    })
}
