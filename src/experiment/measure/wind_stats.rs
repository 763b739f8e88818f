//! Wind statistics at a point over a time window: what a robot's anemometer would see there.

use serde::Serialize;

use nalgebra::{Point2, Vector2};

use crate::base::{Checked, FieldErrors};
use crate::experiment::core::preset::Preset;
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
    let cost = preset.world_config().cost(to_s);
    if let Some(why) = cost.excess() {
        e.push("to", format!("sampling to {to_s} s costs {why}"));
    }
    e.into_result(())?;
    let dt = preset.episode.dt;
    let (start, end) = ((from_s / dt).round() as usize, (to_s / dt).round() as usize);
    // Two passes over the same seeded world rather than a stored series: the memory stays
    // the same whatever the window (the means come first, then the spreads about them).
    let samples = |visit: &mut dyn FnMut(Vector2<f64>)| {
        let mut world = World::new(preset.world(), seed);
        for step in 0..end {
            world.advance_environment();
            if step >= start {
                visit(world.wind().at(at));
            }
        }
    };
    let (mut count, mut sum_u, mut sum_v, mut sum_speed) = (0usize, -0.0, -0.0, -0.0);
    samples(&mut |w| {
        count += 1;
        sum_u += w.x;
        sum_v += w.y;
        sum_speed += length(&w);
    });
    let n = count.max(1) as f64;
    let (mean_u, mean_v) = (sum_u / n, sum_v / n);
    let mean_dir = mean_v.atan2(mean_u);
    let (mut dev_u, mut dev_v, mut dev_dir) = (-0.0, -0.0, -0.0);
    samples(&mut |w| {
        dev_u += (w.x - mean_u).powi(2);
        dev_v += (w.y - mean_v).powi(2);
        dev_dir += wrap(angle_of(&w) - mean_dir).powi(2);
    });
    let (std_u, std_v, std_dir) = ((dev_u / n).sqrt(), (dev_v / n).sqrt(), (dev_dir / n).sqrt());
    Ok(WindStats {
        mean_u,
        mean_v,
        std_u,
        std_v,
        mean_speed: sum_speed / n,
        mean_dir_deg: mean_dir.to_degrees(),
        std_dir_deg: std_dir.to_degrees(),
        samples: count,
    })
}
