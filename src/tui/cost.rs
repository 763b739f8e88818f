//! What a preset costs the dashboard, checked before it is applied: a valid preset can still
//! ask for work no frame can hold (U0 east 1e7 m/s needs 10^12 wind sub-steps per control step;
//! a warm-up of hours; a plume of millions of puffs). The estimate multiplies counts known
//! from the parameters alone (steps, wind sub-steps, grid nodes and live puffs from
//! `sim::WorldConfig::cost`, picture cells from the puffs' largest size) by the simulator's
//! unit costs (`sim::cost`, measured as docs/benchmarks.md's "Unit costs" says): the
//! dashboard's bounds are per frame and per step, the worst case of the same model every
//! command consults.

use crate::experiment::core::preset::MAX_MAP_CELLS;
use crate::experiment::{NavigatorKind, Preset};
use crate::sim::cost::{PUFF_STEP_S as PUFF_S, SPLAT_CELL_S, WIND_NODE_S as WIND_CELL_S};
/// The picture a 200 x 60 terminal draws in braille (pixels across and down).
const PICTURE_PX: (f64, f64) = (270.0, 230.0);

/// Most wall time one control step may take (s): keys and frames get in between steps.
pub const MAX_STEP_S: f64 = 0.020;
/// Most wall time drawing the plume may take per frame (s).
pub const MAX_FRAME_S: f64 = 0.030;
/// Most wall time a warm-up may take (s); it runs on a worker thread.
pub const MAX_WARMUP_S: f64 = 30.0;
/// Warm-ups estimated above this (s) are built on a worker thread while the screen says so
/// (the estimate is about 5 times the time measured: the default preset's 150 s warm-up is
/// estimated at 0.2 s and takes about 40 ms).
pub const BACKGROUND_WARMUP_S: f64 = 0.25;
/// Most control steps of one episode (its trace is kept and drawn every frame).
pub const MAX_STEPS: f64 = 500_000.0;

/// The estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cost {
    /// Wind sub-steps per control step.
    pub wind_substeps: f64,
    /// Wind nodes, borders included.
    pub wind_nodes: f64,
    /// Live puffs at most (the cap, or everything released in warm-up and episode).
    pub puffs: f64,
    /// Wall time of one control step (s).
    pub step_s: f64,
    /// Wall time of the warm-up (s).
    pub warmup_s: f64,
    /// Wall time of the plume picture per frame (s).
    pub frame_s: f64,
    /// Control steps of an episode at most.
    pub steps: f64,
    /// Cells of the Bayesian map.
    pub map_cells: f64,
}

/// Numbers as people read them: whole below ten thousand, else in e-notation.
fn big(v: f64) -> String {
    if v.abs() < 1e4 {
        format!("{v:.0}")
    } else {
        format!("{v:.1e}")
    }
}

fn ms(s: f64) -> String {
    format!("{} ms", big(s * 1e3))
}

/// `v <= max`, false for NaN.
fn within(v: f64, max: f64) -> bool {
    v <= max
}

/// The cost of running `p` in the dashboard: the counts are `sim::WorldConfig::cost`'s.
pub fn estimate(p: &Preset) -> Cost {
    let ep = &p.episode;
    let world = p.world_config();
    let lifetime = ep.warmup_s + ep.time_limit_s;
    let life = world.cost(lifetime);
    let (wind_substeps, wind_nodes, puffs) =
        (life.substeps_per_step, life.wind_nodes, life.live_puffs);
    let step_s = wind_substeps * wind_nodes * WIND_CELL_S + puffs * PUFF_S;
    // The largest puff covers 6 radii of picture cells each way, at most the whole picture.
    let r = (p.plume.r0_sq + p.plume.growth * lifetime).sqrt();
    let (w, h) = (p.area.width(), p.area.height());
    let across = (6.0 * r / (w / PICTURE_PX.0) + 2.0).min(PICTURE_PX.0);
    let down = (6.0 * r / (h / PICTURE_PX.1) + 2.0).min(PICTURE_PX.1);
    Cost {
        wind_substeps,
        wind_nodes,
        puffs,
        step_s,
        warmup_s: world.cost(ep.warmup_s).steps * step_s,
        frame_s: puffs * across * down * SPLAT_CELL_S,
        steps: world.cost(ep.time_limit_s).steps,
        map_cells: p.bayes.map_cells(&p.area),
    }
}

/// The estimate if every bound holds for `nav` on `p`; else every bound it breaks, in words
/// naming the fields that drive it.
pub fn check(p: &Preset, nav: NavigatorKind) -> Result<Cost, String> {
    let c = estimate(p);
    let mut why = Vec::new();
    if !within(c.step_s, MAX_STEP_S) {
        let wind = c.wind_substeps * c.wind_nodes * WIND_CELL_S;
        let cause = if wind >= c.puffs * PUFF_S {
            format!(
                "the wind field needs {} sub-steps per {} s step on {} nodes for stability \
                 (wind.u0, wind.k_x, wind.k_y, wind.nodes, noise.gain, episode.dt)",
                big(c.wind_substeps),
                p.episode.dt,
                big(c.wind_nodes)
            )
        } else {
            format!(
                "up to {} puffs (source.release_rate, plume.max_puffs)",
                big(c.puffs)
            )
        };
        why.push(format!(
            "one control step would take about {} (at most {}): {cause}",
            ms(c.step_s),
            ms(MAX_STEP_S)
        ));
    }
    if !within(c.warmup_s, MAX_WARMUP_S) && c.step_s <= MAX_STEP_S {
        why.push(format!(
            "the warm-up would take about {} s (at most {MAX_WARMUP_S} s): episode.warmup_s = {} s \
             in steps of episode.dt = {} s",
            big(c.warmup_s),
            p.episode.warmup_s,
            p.episode.dt
        ));
    }
    if !within(c.frame_s, MAX_FRAME_S) {
        why.push(format!(
            "drawing the plume would take about {} a frame (at most {}): up to {} puffs \
             growing to {:.0} m (plume.growth, plume.r0_sq, source.release_rate, plume.max_puffs)",
            ms(c.frame_s),
            ms(MAX_FRAME_S),
            big(c.puffs),
            6.0 * (p.plume.r0_sq + p.plume.growth * (p.episode.warmup_s + p.episode.time_limit_s))
                .sqrt()
        ));
    }
    if !within(c.steps, MAX_STEPS) {
        why.push(format!(
            "an episode would have up to {} control steps (episode.time_limit_s / episode.dt; \
             at most {}, each kept and drawn)",
            big(c.steps),
            big(MAX_STEPS)
        ));
    }
    if nav == NavigatorKind::Bayes && !within(c.map_cells, MAX_MAP_CELLS) {
        why.push(format!(
            "the Bayesian map would have {} cells (the area over bayes.cell_m = {} m; at most {})",
            big(c.map_cells),
            p.bayes.cell_m,
            big(MAX_MAP_CELLS)
        ));
    }
    if why.is_empty() {
        Ok(c)
    } else {
        Err(format!(
            "too costly for the dashboard (`anfis-osl run` has no such bound): {}",
            why.join("; ")
        ))
    }
}

/// The estimate if a race of `navs` (the episode's navigator first) can run on `p`: every
/// navigator's bounds, and one control step of every robot's copy of the world within
/// [`MAX_STEP_S`] (each copy simulates the world again).
pub fn check_race(p: &Preset, navs: &[NavigatorKind]) -> Result<Cost, String> {
    let mut c = estimate(p);
    for &nav in navs {
        c = check(p, nav).map_err(|e| format!("{nav}: {e}"))?;
    }
    let n = navs.len() as f64;
    if !within(n * c.step_s, MAX_STEP_S) {
        return Err(format!(
            "too costly for the dashboard: a race of {} robots would take about {} a control \
             step (at most {}; each robot's world is simulated again)",
            navs.len(),
            ms(n * c.step_s),
            ms(MAX_STEP_S)
        ));
    }
    Ok(c)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_preset_is_cheap_and_an_exploding_wind_is_not() {
        let p = Preset::default();
        let c = check(&p, NavigatorKind::Bayes).expect("the default preset runs");
        assert_eq!(c.wind_substeps, 1.0);
        assert!(
            c.step_s < 1e-3 && c.warmup_s < BACKGROUND_WARMUP_S * 4.0,
            "{c:?}"
        );
        let mut fast = p.clone();
        fast.wind.u0.x = 1e7;
        let e = check(&fast, NavigatorKind::Moth).unwrap_err();
        assert!(e.contains("wind.u0") && e.contains("sub-steps"), "{e}");
        let mut long = p.clone();
        long.episode.warmup_s = 1e6;
        let e = check(&long, NavigatorKind::Moth).unwrap_err();
        assert!(e.contains("episode.warmup_s"), "{e}");
        let mut many = p.clone();
        many.source.release_rate = 1e6;
        many.plume.max_puffs = 10_000_000;
        let e = check(&many, NavigatorKind::Moth).unwrap_err();
        assert!(e.contains("puffs"), "{e}");
        let mut fine = p.clone();
        fine.bayes.cell_m = 0.1;
        fine.area.x_max = 1000.0;
        assert!(check(&fine, NavigatorKind::Moth).is_ok());
        let e = check(&fine, NavigatorKind::Bayes).unwrap_err();
        assert!(e.contains("bayes.cell_m"), "{e}");
    }
}
