//! Wind statistics at a point over a time window: what a robot's anemometer would see there.

use serde::Serialize;

use super::preset::Preset;
use crate::sim::angle::wrap;
use crate::sim::{FieldError, World};

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct WindStats {
    /// Time-mean components and their standard deviations (m/s).
    pub mean_u: f64,
    pub mean_v: f64,
    pub std_u: f64,
    pub std_v: f64,
    /// Mean speed (m/s).
    pub mean_speed: f64,
    /// Direction of the mean wind and the std of the direction about it (deg).
    pub mean_dir_deg: f64,
    pub std_dir_deg: f64,
    pub samples: usize,
}

/// Samples the wind at (x, y) every control step from `from_s` to `to_s` after the world starts.
pub fn wind_stats(
    preset: &Preset,
    x: f64,
    y: f64,
    from_s: f64,
    to_s: f64,
    seed: u64,
) -> Result<WindStats, Vec<FieldError>> {
    if !(from_s >= 0.0 && to_s > from_s && to_s.is_finite()) {
        return Err(vec![FieldError::new(
            "to",
            format!("need 0 <= from < to, got {from_s} .. {to_s}"),
        )]);
    }
    let mut world = World::new(preset.world_config(), seed)?;
    let dt = preset.episode.dt;
    let (start, end) = ((from_s / dt).round() as usize, (to_s / dt).round() as usize);
    let mut samples = Vec::with_capacity(end.saturating_sub(start));
    for step in 0..end {
        world.advance_environment();
        if step >= start {
            samples.push(world.wind().at(x, y));
        }
    }
    let n = samples.len().max(1) as f64;
    let mean_u = samples.iter().map(|s| s.0).sum::<f64>() / n;
    let mean_v = samples.iter().map(|s| s.1).sum::<f64>() / n;
    let std_u = (samples.iter().map(|s| (s.0 - mean_u).powi(2)).sum::<f64>() / n).sqrt();
    let std_v = (samples.iter().map(|s| (s.1 - mean_v).powi(2)).sum::<f64>() / n).sqrt();
    let mean_dir = mean_v.atan2(mean_u);
    let std_dir = (samples
        .iter()
        .map(|s| wrap(s.1.atan2(s.0) - mean_dir).powi(2))
        .sum::<f64>()
        / n)
        .sqrt();
    Ok(WindStats {
        mean_u,
        mean_v,
        std_u,
        std_v,
        mean_speed: samples.iter().map(|s| s.0.hypot(s.1)).sum::<f64>() / n,
        mean_dir_deg: mean_dir.to_degrees(),
        std_dir_deg: std_dir.to_degrees(),
        samples: samples.len(),
    })
}
