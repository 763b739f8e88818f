//! Simulator speed, measured the same way by `anfis-osl bench sim` and the criterion bench.

use std::time::Instant;

use serde::Serialize;

use crate::base::Checked;
use crate::experiment::core::preset::Preset;
use crate::sim::{Picture, PictureGrid, Weighting, World};

/// What `bench sim` measures.
#[derive(Debug, Clone, Serialize)]
pub struct SimSpeed {
    /// Simulated seconds measured (after the warm-up).
    pub sim_seconds: f64,
    /// Control step (s).
    pub dt: f64,
    /// Wall seconds per simulated second.
    pub wall_per_sim_s: f64,
    /// Simulated seconds per wall second.
    pub realtime_factor: f64,
    /// Wall time of one control step (us).
    pub step_us: f64,
    /// Live puffs, mean over the measured steps.
    pub mean_live_puffs: f64,
    /// Live puffs, most at any measured step.
    pub max_live_puffs: usize,
    /// Cost of one 200 x 120 concentration picture of the final plume (ms), mean of 50.
    pub picture_ms: f64,
    /// Live puffs when the picture was timed.
    pub picture_puffs: usize,
}

/// Warms the world up for `warmup_s`, then times `sim_seconds` of control steps (robot
/// driving straight) and the picture.
pub fn measure(preset: &Checked<Preset>, seed: u64, warmup_s: f64, sim_seconds: f64) -> SimSpeed {
    let mut world = World::new(preset.world(), seed);
    world.warm_up(warmup_s);
    let dt = preset.episode.dt;
    let steps = (sim_seconds / dt).round().max(1.0) as usize;
    let (mut puff_sum, mut puff_max) = (0usize, 0usize);
    let start = Instant::now();
    for _ in 0..steps {
        world.step(0.0);
        let n = world.plume().len();
        puff_sum += n;
        puff_max = puff_max.max(n);
    }
    let wall = start.elapsed().as_secs_f64();
    let mut pic = Picture::new(PictureGrid::covering(&preset.area, 200, 120));
    let reps = 50;
    let start = Instant::now();
    for _ in 0..reps {
        world.picture(&mut pic, Weighting::Concentration);
    }
    let picture_ms = start.elapsed().as_secs_f64() * 1e3 / reps as f64;
    let simulated = steps as f64 * dt;
    SimSpeed {
        sim_seconds: simulated,
        dt,
        wall_per_sim_s: wall / simulated,
        realtime_factor: simulated / wall,
        step_us: wall * 1e6 / steps as f64,
        mean_live_puffs: puff_sum as f64 / steps as f64,
        max_live_puffs: puff_max,
        picture_ms,
        picture_puffs: world.plume().len(),
    }
}
