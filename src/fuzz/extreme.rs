//! Well-formed but extreme presets: every number drawn from its default, its range, its edges
//! and far beyond (0, tiny, huge, NaN, infinities, negatives). A preset is either refused with
//! named fields, or accepted with a cost under the limits; an accepted one then runs its first
//! steps, and what they do (wind sub-steps, live puffs, the Bayesian map's cells) stays within
//! what its cost estimate promised: the estimate that bounds every run's time and memory holds.

use proptest::prelude::*;
use proptest::test_runner::RngSeed;

use crate::base::Validate;
use crate::experiment::core::preset::MAX_MAP_CELLS;
use crate::experiment::{NavigatorKind, Preset, build_navigator};
use crate::sim::{
    Area, NoiseConfig, PlumeConfig, Point2, SourceConfig, Vector2, WindConfig, World, WorldCost,
};

/// A value in [lo, hi] (log-uniform when the range spans decades), its default, or now and
/// then one at the edges of f64: most presets are in range (and their cost is what is
/// tested), some are not (and their errors are).
fn num(default: f64, lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    let spread = if lo > 0.0 && hi / lo > 100.0 {
        (lo.ln()..=hi.ln()).prop_map(f64::exp).boxed()
    } else {
        (lo..=hi).boxed()
    };
    prop_oneof![
        30 => Just(default),
        60 => spread,
        1 => Just(hi * 10.0),
        1 => Just(1e300),
        1 => Just(-1.0),
        1 => Just(1e-300),
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
    ]
}

fn count(default: usize, lo: usize, hi: usize) -> impl Strategy<Value = usize> {
    prop_oneof![
        30 => Just(default),
        60 => lo..=hi,
        1 => Just(hi * 10),
        1 => Just(0usize),
        1 => Just(usize::MAX),
    ]
}

prop_compose! {
    fn world_part()(
        (x_max, y_half) in (num(100.0, 1.0, 1e4), num(50.0, 1.0, 5e3)),
        (rate, u, v) in (num(10.0, 0.0, 1e3), num(1.0, -30.0, 30.0), num(0.0, -30.0, 30.0)),
        (nodes, k_x, k_y) in (count(21, 2, 300), num(10.0, 0.0, 1e3), num(10.0, 0.0, 1e3)),
        (zeta, gain, damping, bw) in (num(3.0, 0.0, 100.0), num(0.5, 0.0, 50.0),
            num(0.1, 1e-3, 100.0), num(0.2, 1e-3, 100.0)),
        (r0, growth, sigma, max_puffs) in (num(0.001, 1e-6, 100.0), num(0.001, 0.0, 100.0),
            num(0.5, 0.0, 100.0), count(20_000, 1, 1_000_000)),
    ) -> Preset {
        let mut p = Preset {
            area: Area { x_max, y_min: -y_half, y_max: y_half, ..Area::default() },
            source: SourceConfig {
                position: Point2::new((x_max * 0.2).min(20.0), 0.0),
                release_rate: rate,
            },
            wind: WindConfig { u0: Vector2::new(u, v), nodes: (nodes, nodes), k_x, k_y },
            noise: NoiseConfig { zeta, gain, damping, bandwidth: bw },
            plume: PlumeConfig { r0_sq: r0, growth, sigma, max_puffs, ..PlumeConfig::default() },
            ..Preset::default()
        };
        p.robot.start = Point2::new(x_max * 0.6, 0.0);
        p
    }
}

prop_compose! {
    fn preset()(
        base in world_part(),
        (speed, dt, limit, warmup) in (num(1.0, 0.01, 50.0), num(0.1, 1e-3, 10.0),
            num(300.0, 1.0, 1e6), num(60.0, 0.0, 1e5)),
        (radius, cell) in (num(2.0, 0.01, 1e4), num(1.0, 0.1, 1e4)),
    ) -> Preset {
        let mut p = base;
        p.robot.speed = speed;
        p.episode.dt = dt;
        p.episode.time_limit_s = limit;
        p.episode.warmup_s = warmup;
        p.episode.success_radius_m = radius;
        p.bayes.cell_m = cell;
        p
    }
}

use std::sync::atomic::{AtomicUsize, Ordering};

/// Cases tried and accepted so far (the test checks that the generator reaches valid presets
/// at all, and reports both).
static TRIED: AtomicUsize = AtomicUsize::new(0);
static ACCEPTED: AtomicUsize = AtomicUsize::new(0);

#[test]
fn the_generator_reaches_accepted_presets() {
    // (The counts are this test's alone when tests run one at a time, `--test-threads 1`.)
    let (t0, a0) = (
        TRIED.load(Ordering::Relaxed),
        ACCEPTED.load(Ordering::Relaxed),
    );
    extreme_presets_are_refused_or_run_within_their_cost();
    let tried = TRIED.load(Ordering::Relaxed) - t0;
    let n = ACCEPTED.load(Ordering::Relaxed) - a0;
    println!(
        "extreme presets: {tried} tried, {n} accepted and run, {} refused, 0 failures",
        tried - n
    );
    // About 4% are accepted (1117 of 30,003 in the long run); none would mean the generator
    // no longer reaches a valid preset, and the property above would test refusals only.
    assert!(n >= 1, "none of the {tried} generated presets was accepted");
}

/// The seed of the extreme-preset generator: `PROPTEST_RNG_SEED`, else 1.
fn rng_seed() -> u64 {
    std::env::var("PROPTEST_RNG_SEED")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(1)
}

/// Cases of the extreme-preset property: `PROPTEST_CASES`, else 300.
fn cases() -> u32 {
    std::env::var("PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(300)
}

proptest! {
    // 300 cases unless `PROPTEST_CASES` says otherwise (the long run of docs/reliability.md),
    // from a fixed seed unless `PROPTEST_RNG_SEED` gives another: the same cases every run.
    #![proptest_config(ProptestConfig {
        cases: cases(),
        rng_seed: RngSeed::Fixed(rng_seed()),
        ..ProptestConfig::default()
    })]

    #[test]
    fn extreme_presets_are_refused_or_run_within_their_cost(p in preset()) {
        TRIED.fetch_add(1, Ordering::Relaxed);
        let errors = p.errors();
        let Ok(p) = p.check() else {
            // Refused: every error names a field.
            prop_assert!(!errors.is_empty());
            prop_assert!(errors.iter().all(|e| !e.path.is_empty() && !e.message.is_empty()));
            return Ok(());
        };
        ACCEPTED.fetch_add(1, Ordering::Relaxed);
        let seconds = p.episode.warmup_s + p.episode.time_limit_s;
        let cost = p.world_config().cost(seconds);
        prop_assert!(cost.excess().is_none(), "{cost:?}");
        prop_assert!(cost.wind_node_updates <= WorldCost::MAX_WIND_NODE_UPDATES);
        prop_assert!(p.bayes.map_cells(&p.area) <= MAX_MAP_CELLS);
        // The first steps, while they stay cheap, do no more than the estimate says.
        let mut world = World::new(p.world(), 5);
        let mut nav = build_navigator(NavigatorKind::Bayes, &p, None)
            .map_err(|e| TestCaseError::fail(e.to_string()))?;
        let per_step = cost.substeps_per_step * cost.wind_nodes + p.plume.max_puffs as f64;
        let steps = ((2e7 / per_step) as usize).clamp(1, 40);
        for _ in 0..steps {
            world.step(nav.decide(&world.sense()).psi_c);
            prop_assert!(world.plume().len() <= p.plume.max_puffs);
        }
        prop_assert!(world.wind().substeps_per_step(p.episode.dt) <= cost.substeps_per_step);
        let released = p.source.release_rate * steps as f64 * p.episode.dt;
        // Live puffs: within the cap, and about what the source released (Poisson slack).
        prop_assert!(
            (world.plume().len() as f64) <= released + 10.0 * released.sqrt() + 20.0,
            "{} puffs after releasing about {released}",
            world.plume().len()
        );
        let r = world.sense();
        prop_assert!(r.rho.is_finite() && r.wind.x.is_finite() && r.position.x.is_finite());
    }
}
