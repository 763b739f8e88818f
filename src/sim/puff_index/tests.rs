//! The index against the direct sum, bit for bit.

use super::*;
use crate::base::Validate;
use crate::sim::{PlumeIndex, Point2, Puff, World, WorldConfig};
use rand::{RngExt, SeedableRng};
use rand_xoshiro::Xoshiro256PlusPlus;

/// The direct sum, term by term in puff order.
fn direct(x: f64, y: f64, xs: &[f64], ys: &[f64], r2s: &[f64]) -> f64 {
    (0..xs.len())
        .filter_map(|k| contribution(x, y, xs[k], ys[k], r2s[k]))
        .fold(0.0, |c, v| c + v)
}

fn check(xs: &[f64], ys: &[f64], r2s: &[f64], points: &[(f64, f64)]) -> usize {
    let index = PuffIndex::build(xs, ys, r2s);
    let drift = Drift::NONE;
    let mut nonzero = 0;
    for &(x, y) in points {
        let (a, b) = (
            index.sum(x, y, drift, xs, ys, r2s),
            direct(x, y, xs, ys, r2s),
        );
        assert_eq!(
            a.to_bits(),
            b.to_bits(),
            "at ({x}, {y}): index {a}, direct {b}"
        );
        nonzero += usize::from(b > 0.0);
    }
    nonzero
}

/// Query points: a grid over the puffs' box and beyond, every puff centre, and points just
/// inside and outside a puff's reach.
fn points(xs: &[f64], ys: &[f64], r2s: &[f64]) -> Vec<(f64, f64)> {
    let mut p = Vec::new();
    for i in 0..=60 {
        for j in 0..=40 {
            p.push((-10.0 + 2.0 * i as f64, -45.0 + 2.25 * j as f64));
        }
    }
    for k in (0..xs.len()).step_by(7) {
        let reach = (CUTOFF_R2 * r2s[k]).sqrt();
        p.push((xs[k], ys[k]));
        p.push((xs[k] + reach * (1.0 - 1e-12), ys[k]));
        p.push((xs[k], ys[k] - reach * (1.0 + 1e-12)));
    }
    p
}

#[test]
fn equals_the_direct_sum_on_random_puffs() {
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
    for (n, spread, r2_max) in [
        (1, 10.0, 0.5),
        (40, 2.0, 0.01),
        (700, 40.0, 0.6),
        (5000, 30.0, 2.0),
    ] {
        let xs: Vec<f64> = (0..n)
            .map(|_| 50.0 + spread * (rng.random::<f64>() - 0.5))
            .collect();
        let ys: Vec<f64> = (0..n)
            .map(|_| spread * 0.3 * (rng.random::<f64>() - 0.5))
            .collect();
        let r2s: Vec<f64> = (0..n)
            .map(|_| 0.001 + r2_max * rng.random::<f64>())
            .collect();
        let hit = check(&xs, &ys, &r2s, &points(&xs, &ys, &r2s));
        assert!(hit > 0, "{n} puffs: some points see the plume");
    }
    // Degenerate boxes: every puff at one point, puffs on a line.
    let xs = vec![20.0; 600];
    check(
        &xs,
        &[0.0; 600],
        &[0.3; 600],
        &points(&xs, &[0.0; 600], &[0.3; 600]),
    );
    let xs: Vec<f64> = (0..600).map(|k| 20.0 + 0.1 * k as f64).collect();
    let r2s: Vec<f64> = (0..600).map(|k| 0.001 * (k + 1) as f64).collect();
    check(&xs, &[1.5; 600], &r2s, &points(&xs, &[1.5; 600], &r2s));
}

#[test]
fn a_simulated_plume_reads_the_same_through_the_index() {
    // Slow wind: the puffs pile up (about 3000 after 300 s), young and small at the
    // source, old and wide downwind.
    let mut cfg = WorldConfig::default();
    cfg.wind.u0.x = 0.1;
    cfg.noise.gain = 0.06;
    let mut world = World::new(cfg.check().unwrap(), 9);
    world.warm_up(300.0);
    let plume = world.plume();
    assert!(plume.len() > 2000, "{} puffs", plume.len());
    let hit = check(
        &plume.xs,
        &plume.ys,
        &plume.r2s,
        &points(&plume.xs, &plume.ys, &plume.r2s),
    );
    assert!(hit > 100, "{hit} points in the plume");
    // Through the plume's own cache: the first query sums directly, later ones use the
    // index; every one equals the direct sum.
    for k in 0..50 {
        let p = Point2::new(20.0 + 1.3 * k as f64, 0.37 * k as f64 - 9.0);
        assert_eq!(
            plume.concentration_at(&p).to_bits(),
            plume.concentration_direct(&p).to_bits()
        );
        assert_eq!(
            PlumeIndex::new(plume).concentration_at(plume, &p).to_bits(),
            plume.concentration_direct(&p).to_bits()
        );
    }
    assert!(
        !format!("{plume:?}").contains("not indexed"),
        "queried states are indexed"
    );
    let mut moved = plume.clone();
    moved.add(Puff {
        position: Point2::new(30.0, 0.0),
        r2: 1.0,
    });
    assert!(
        format!("{moved:?}").contains("not indexed"),
        "a changed plume drops its index"
    );
}

#[test]
fn a_grid_serves_later_states_and_stays_exact() {
    // paper-test1's slow wind and paper-test2's fast one.
    for (u, sigma, warm) in [(0.1, 0.1581, 200.0), (1.0, 0.5, 60.0)] {
        let mut cfg = WorldConfig::default();
        cfg.wind.u0.x = u;
        cfg.noise.gain = 0.6 * u;
        cfg.plume.sigma = sigma;
        let mut world = World::new(cfg.check().unwrap(), 4);
        world.warm_up(warm);
        let p = world.plume();
        let grid = PuffIndex::build(&p.xs, &p.ys, &p.r2s);
        let (mut carried, mut steps) = (0, 0);
        for step in 0..300 {
            world.step(0.0);
            let p = world.plume();
            if let Some(drift) = grid.drift(&p.xs, &p.ys, &p.r2s) {
                carried += 1;
                assert!(drift.moved_m > 0.0 && drift.grown_m2 > 0.0);
                for k in 0..20 {
                    let (x, y) = (21.0 + 2.1 * k as f64, 0.4 * (k % 5) as f64 - 1.0);
                    let a = grid.sum(x, y, drift, &p.xs, &p.ys, &p.r2s);
                    assert_eq!(a.to_bits(), direct(x, y, &p.xs, &p.ys, &p.r2s).to_bits());
                }
            }
            // Through the plume's own cache, three robots a step.
            for k in 0..3 {
                let q = Point2::new(25.0 + 10.0 * k as f64, 0.5 * step as f64 % 7.0 - 3.0);
                assert_eq!(
                    p.concentration_at(&q).to_bits(),
                    p.concentration_direct(&q).to_bits()
                );
            }
            steps += 1;
        }
        if u < 0.5 {
            // Slow wind: no puff leaves, and the grid serves the next states until drift.
            assert!(carried > 5, "carried {carried} of {steps} states");
        }
    }
}
