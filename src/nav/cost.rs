//! The navigators' own work, in seconds and bytes, for the cost model (`base::cost`): the
//! Bayesian map's updates (`BayesParams::work`), the infotaxis belief's
//! (`InfotaxisParams::work`), the ANFIS model's evaluations, and a fixed cost per decision.
//! The counts are the navigators' own; the unit costs are measured by the commands named
//! beside them in docs/benchmarks.md ("Unit costs"), rounded up.

use super::bayes::BayesParams;
use super::infotaxis::InfotaxisParams;
use crate::base::Estimate;
use crate::sim::Area;

/// One decision of a navigator without a map (zigzag, moth), its bookkeeping included (s).
pub const DECIDE_S: f64 = 0.5e-6;
/// One visit of a Bayesian map cell (s): `time anfis-osl run --navigator bayes --seed 1` on
/// the default preset with `bayes.cell_m: 0.1` (3.8 s of CPU for 214 s of search, about
/// 2.3 ns per visit of `BayesParams::work`'s count), rounded up.
pub const MAP_CELL_S: f64 = 3e-9;
/// One visit of an infotaxis belief cell as `InfotaxisParams::work` counts them (s): `time
/// anfis-osl run --preset presets/paper-test4.ron --navigator infotaxis --seed 2` (0.51 s of
/// CPU for 246 s of search; `cargo bench --bench nav -- "infotaxis decision"` gives 28 ns
/// per cell per candidate, but the count's per-step passes are mostly skipped).
pub const BELIEF_CELL_S: f64 = 12e-9;
/// One term of an ANFIS model's evaluation, a rule times an input plus one (s): `cargo
/// bench --bench nav -- fu-anfis`, less the moth's episode (not remeasured: the engine's
/// forward pass, 10 ns per row of 64 rules x 7 terms, bounds it).
pub const MODEL_TERM_S: f64 = 3e-9;
/// Memory per map or belief cell, its scratch arrays included (bytes).
pub const CELL_BYTES: f64 = 24.0;

/// The Bayesian map's work over a search of `seconds` (s) in steps of `dt` (s).
pub fn bayes(p: &BayesParams, area: &Area, seconds: f64, dt: f64) -> Estimate {
    let decisions = (seconds / dt).ceil();
    Estimate::new(
        p.work(area, seconds, dt) * MAP_CELL_S + decisions * DECIDE_S,
        p.map_cells(area) * CELL_BYTES + (p.max_history_s / dt).ceil() * 16.0,
    )
}

/// The infotaxis belief's work over a search of `seconds` (s) in steps of `dt` (s).
pub fn infotaxis(p: &InfotaxisParams, area: &Area, seconds: f64, dt: f64) -> Estimate {
    let decisions = (seconds / dt).ceil();
    Estimate::new(
        p.work(area, seconds, dt) * BELIEF_CELL_S + decisions * DECIDE_S,
        // The belief, a copy per candidate heading's expected entropy.
        p.cells(area) * CELL_BYTES * 3.0,
    )
}

/// A navigator without a map over `seconds` (s) in steps of `dt` (s).
pub fn plain(seconds: f64, dt: f64) -> Estimate {
    Estimate::new((seconds / dt).ceil() * DECIDE_S, 0.0)
}

/// An ANFIS model of `rules` rules on `inputs` inputs deciding every step of `dt` (s) for
/// `seconds` (s), its plume finder not included.
pub fn model(rules: f64, inputs: f64, seconds: f64, dt: f64) -> Estimate {
    let steps = (seconds / dt).ceil();
    Estimate::new(
        steps * (rules * (inputs + 1.0) * MODEL_TERM_S + DECIDE_S),
        rules * (inputs + 1.0) * 8.0,
    )
}
