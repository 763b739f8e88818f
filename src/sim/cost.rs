//! What simulating a world costs, counted before it runs ([`WorldCost`]), the limits one
//! run may take (preset validation, `wind-stats`, `plume-stats` and the dashboard ask here),
//! and the simulator's unit costs that turn the counts into seconds and bytes for the cost
//! model (`base::cost`). Each unit cost is measured by the command named beside it in
//! docs/benchmarks.md ("Unit costs"), on the project's 2-core machine, rounded up.

use crate::base::Estimate;

use super::config::WorldConfig;
use super::substeps::{substeps, substeps_per_s};

/// What simulating a world for some time costs, counted before it runs: the quantities its
/// work is proportional to. Upper bounds (live puffs are bounded by both the cap and what the
/// source can have released).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorldCost {
    /// Control steps.
    pub steps: f64,
    /// Wind sub-steps per control step (the explicit scheme's stability).
    pub substeps_per_step: f64,
    /// Wind grid nodes, borders included.
    pub wind_nodes: f64,
    /// Live puffs at most: the cap, or every puff the source can have released.
    pub live_puffs: f64,
    /// Wind grid node updates (steps x sub-steps x nodes).
    pub wind_node_updates: f64,
    /// Puff updates (steps x live puffs, at most).
    pub puff_updates: f64,
    /// Live puffs expected on average: the cap, or what the source releases while a puff
    /// crosses the area to its farthest corner at the mean wind (all it releases in a calm).
    /// The cost model's count; `live_puffs` is the bound the limits use.
    pub mean_puffs: f64,
}

/// One wind-grid node in one sub-step (s): `bench sim` on a preset of 300 x 300 nodes, less
/// the puffs' share (3.2 ns measured).
pub const WIND_NODE_S: f64 = 3.5e-9;
/// One live puff in one control step: moved, grown, sensed by one robot (s): `bench sim` on
/// paper-test2 and paper-test1 (`--warmup 300 --seconds 300`), the step over the mean live
/// puffs: 15.0 ns and 11.4 ns per puff with the vector step, 26.4 and 24.2 ns with the scalar
/// loop before it, the two builds alternating at load 6 (docs/benchmarks.md, "Simulator").
pub const PUFF_STEP_S: f64 = 20e-9;
/// One control step's fixed work besides the wind grid and the puffs (s): the robot, the
/// release draw, the bookkeeping.
pub const STEP_S: f64 = 1e-6;
/// One puff's concentration at one point (s): `cargo bench --bench sim -- concentration`,
/// the direct sum (0.9 ns per puff per point measured at 3000 puffs; the index is faster).
pub const PUFF_EVAL_S: f64 = 1e-9;
/// One picture cell one puff touches (s): `cargo bench --bench sim -- picture` (0.1-0.3 ns
/// measured).
pub const SPLAT_CELL_S: f64 = 0.5e-9;
/// Memory of one live puff, with its share of the puff index (bytes).
pub const PUFF_BYTES: f64 = 96.0;
/// Memory of one wind-grid node, its scratch copies included (bytes).
pub const NODE_BYTES: f64 = 64.0;

/// One movie value read from disk, decoded and checked when a Zarr or `.npy` movie is opened
/// (s): a bound over the 1.6 ns (Zarr, Blosc) and 2.9 ns (`.npy`) measured on 600 frames of
/// 256 x 320 by `python python/bench/movie_open.py 600` (docs/benchmarks.md).
pub const MOVIE_VALUE_S: f64 = 10e-9;
/// The same for an HDF5 movie (s): a bound over the 9.0 ns (contiguous) to 17.4 ns (gzip 4
/// with shuffle, one frame a chunk) measured by the same bench.
pub const MOVIE_HDF5_VALUE_S: f64 = 25e-9;
/// What each chunk of an HDF5 movie costs besides its values (s): 15-19 us measured by
/// `python python/bench/movie_open.py 100 BIN --tiles` (gzip chunks of 4 x 4 to 64 x 64
/// pixels a frame), so a movie in small tiles is costed as it runs.
pub const MOVIE_HDF5_CHUNK_S: f64 = 25e-6;
/// What each chunk of a Zarr movie costs besides its values (s): 6.7 us measured quiet,
/// 11.2 us with a build beside it, by `python python/bench/movie_open.py 100 BIN
/// --zarr-tiles` (Blosc chunks of 8 frames of 4 x 4 pixels), so a movie in small chunks is
/// costed as it runs.
pub const MOVIE_ZARR_CHUNK_S: f64 = 15e-6;
/// Decoded movie frames held at most (bytes): a movie is read a chunk of frames at a time
/// and never held whole.
pub const MOVIE_CACHE_BYTES: usize = 64 << 20;

/// Beyond `max`, or not a number (a cost that overflowed or was undefined).
fn over(v: f64, max: f64) -> bool {
    v.is_nan() || v > max
}

impl WorldCost {
    /// The most control steps one run may take.
    pub const MAX_STEPS: f64 = 1e8;
    /// The most wind-node updates one run may take (a few minutes of work).
    pub const MAX_WIND_NODE_UPDATES: f64 = 5e10;
    /// The most puff updates one run may take (a few minutes of work).
    pub const MAX_PUFF_UPDATES: f64 = 2e10;

    /// What is over the limits, in words; `None` when the run is affordable.
    pub fn excess(&self) -> Option<String> {
        if over(self.steps, Self::MAX_STEPS) {
            return Some(format!(
                "{:.3e} control steps, more than the {:.0e} one run may take: shorten it or raise dt",
                self.steps,
                Self::MAX_STEPS
            ));
        }
        if over(self.wind_node_updates, Self::MAX_WIND_NODE_UPDATES) {
            return Some(format!(
                "{:.3e} wind-grid updates ({:.3e} sub-steps per control step), more than the {:.0e} one run may take: bring wind.k_x and wind.k_y nearer 10, lower |wind.u0|, the noise or wind.nodes, or shorten the run",
                self.wind_node_updates,
                self.substeps_per_step,
                Self::MAX_WIND_NODE_UPDATES
            ));
        }
        if over(self.puff_updates, Self::MAX_PUFF_UPDATES) {
            return Some(format!(
                "{:.3e} puff updates, more than the {:.0e} one run may take: lower plume.max_puffs, source.release_rate or the run's length",
                self.puff_updates,
                Self::MAX_PUFF_UPDATES
            ));
        }
        None
    }
}

impl WorldCost {
    /// The estimated CPU time (s) and memory (bytes) of simulating the world: steps x (wind
    /// sub-steps x nodes, expected puffs, fixed work) at the unit costs above.
    pub fn estimate(&self) -> Estimate {
        let per_step = self.substeps_per_step * self.wind_nodes * WIND_NODE_S
            + self.mean_puffs * PUFF_STEP_S
            + STEP_S;
        Estimate::new(
            self.steps * per_step,
            self.live_puffs * PUFF_BYTES + self.wind_nodes * NODE_BYTES,
        )
    }
}

impl WorldConfig {
    /// The CPU time (s) of one concentration picture of `nx` x `ny` cells over the area
    /// after `seconds` (s) of this world: every expected puff splats the cells within 6 of
    /// its radii each way (its radius grown for `seconds`), then every cell is visited once.
    pub fn picture_s(&self, seconds: f64, nx: f64, ny: f64) -> f64 {
        let c = self.cost(seconds);
        let r = (self.plume.r0_sq + self.plume.growth * seconds.max(0.0)).sqrt();
        let across = (6.0 * r / (self.area.width() / nx) + 2.0).min(nx);
        let down = (6.0 * r / (self.area.height() / ny) + 2.0).min(ny);
        c.mean_puffs * across * down * SPLAT_CELL_S + nx * ny * SPLAT_CELL_S
    }

    /// What `seconds` (s) of this world cost (meaningful for a valid configuration).
    pub fn cost(&self, seconds: f64) -> WorldCost {
        let steps = (seconds.max(0.0) / self.dt).ceil();
        let per_step = substeps(self.dt, substeps_per_s(&self.area, &self.wind, &self.noise));
        let nodes = ((self.wind.nodes.0 + 2) * (self.wind.nodes.1 + 2)) as f64;
        let cap = self.plume.max_puffs as f64;
        let live = cap.min(self.source.release_rate * seconds + 1.0);
        // The farthest corner of the area from the source, crossed at the mean wind.
        let (a, s) = (&self.area, &self.source.position);
        let far = (s.x - a.x_min)
            .abs()
            .max((a.x_max - s.x).abs())
            .hypot((s.y - a.y_min).abs().max((a.y_max - s.y).abs()));
        let crossing = far / self.wind.u0.norm();
        let mean = cap.min(self.source.release_rate * seconds.min(crossing) + 1.0);
        WorldCost {
            steps,
            substeps_per_step: per_step,
            wind_nodes: nodes,
            live_puffs: live,
            wind_node_updates: steps * per_step * nodes,
            puff_updates: steps * live,
            mean_puffs: mean,
        }
    }
}
