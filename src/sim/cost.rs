//! What simulating a world costs, counted before it runs ([`WorldCost`]), and the limits one
//! run may take: preset validation, `wind-stats`, `plume-stats` and the dashboard ask here.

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
}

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

impl WorldConfig {
    /// What `seconds` (s) of this world cost (meaningful for a valid configuration).
    pub fn cost(&self, seconds: f64) -> WorldCost {
        let steps = (seconds.max(0.0) / self.dt).ceil();
        let per_step = substeps(self.dt, substeps_per_s(&self.area, &self.wind, &self.noise));
        let nodes = ((self.wind.nodes.0 + 2) * (self.wind.nodes.1 + 2)) as f64;
        let live = (self.plume.max_puffs as f64).min(self.source.release_rate * seconds + 1.0);
        WorldCost {
            steps,
            substeps_per_step: per_step,
            wind_nodes: nodes,
            live_puffs: live,
            wind_node_updates: steps * per_step * nodes,
            puff_updates: steps * live,
        }
    }
}
