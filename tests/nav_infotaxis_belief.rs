//! Properties of the infotaxis belief on random inputs: the update keeps a distribution, the
//! entropy stays within [0, ln cells], the mean-plume likelihood is a probability that falls
//! off across and down the plume, a detection favours the cells whose plume reaches the robot
//! (a non-detection the others), and the expected entropy after a move is a proper expectation
//! that never exceeds the entropy now (information is gained on average).

use anfis_osl::nav::{Belief, PlumeLikelihood};
use anfis_osl::sim::{Area, Point2};
use nalgebra::Vector2;
use proptest::prelude::*;

/// A likelihood from random parameters; `angle` the downwind direction (rad).
fn likelihood(
    angle: f64,
    hits_m: f64,
    eps: f64,
    spread_m: f64,
    meander: f64,
    evidence: f64,
) -> PlumeLikelihood {
    PlumeLikelihood {
        along: Vector2::new(angle.cos(), angle.sin()),
        hits_m,
        eps,
        near_m: 1.0,
        spread_m,
        meander,
        evidence,
    }
}

fn lik_strategy() -> impl Strategy<Value = PlumeLikelihood> {
    (
        -3.2..3.2f64,
        0.01..20.0f64,
        0.001..0.5f64,
        0.0..1.0f64,
        0.0..0.6f64,
        0.1..=1.0f64,
    )
        .prop_map(|(a, h, e, s, m, b)| likelihood(a, h, e, s, m, b))
}

/// Windows observed at random points of the default area (100 m x 100 m), detected or not.
fn windows() -> impl Strategy<Value = Vec<(f64, f64, bool)>> {
    prop::collection::vec((1.0..99.0f64, -49.0..49.0f64, any::<bool>()), 1..12)
}

fn sum(b: &Belief) -> f64 {
    b.p.iter().sum()
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 64,
        // The same cases every run (determinism): a failure is the code's, not the draw's.
        rng_seed: proptest::test_runner::RngSeed::Fixed(1),
        ..ProptestConfig::default()
    })]

    #[test]
    fn updates_and_rule_outs_keep_a_distribution(lik in lik_strategy(), seen in windows(),
                                                 mix in 0.0..0.01f64) {
        let mut b = Belief::uniform(&Area::default(), 2.0);
        let n = b.p.len() as f64;
        prop_assert!((b.entropy() - n.ln()).abs() < 1e-9, "uniform: ln cells");
        for &(x, y, detected) in &seen {
            let robot = Point2::new(x, y);
            b.rule_out_near(&robot, 2.0);
            prop_assert!((sum(&b) - 1.0).abs() < 1e-9);
            b.update(&robot, &lik, detected, mix);
            prop_assert!((sum(&b) - 1.0).abs() < 1e-9, "sum {}", sum(&b));
            prop_assert!(b.p.iter().all(|v| v.is_finite() && *v >= 0.0));
            let h = b.entropy();
            prop_assert!(h >= -1e-12 && h <= n.ln() + 1e-9, "entropy {h}");
        }
    }

    #[test]
    fn the_likelihood_is_a_probability_falling_off_across_and_downwind(
        lik in lik_strategy(), x in -10.0..120.0f64, y in 0.0..60.0f64, dy in 0.0..20.0f64,
        dx in 0.0..50.0f64,
    ) {
        let m = lik.plume(x, y);
        prop_assert!((0.0..1.0).contains(&m), "{m}");
        prop_assert!(lik.lambda(x, y) >= 0.0 && lik.lambda(x, y).is_finite());
        prop_assert_eq!(lik.plume(x, y), lik.plume(x, -y), "symmetric across the wind");
        prop_assert!(lik.plume(x, y + dy) <= m, "falls off across the plume");
        if x > 0.0 {
            prop_assert!(lik.plume(x + dx, 0.0) <= lik.plume(x, 0.0), "thins downwind");
        }
        // Upwind of the source, only its near field (5 near_m).
        prop_assert_eq!(lik.plume(-5.01 * lik.near_m, 0.0), 0.0);
        // More puffs, more detections.
        let richer = PlumeLikelihood { hits_m: lik.hits_m * 2.0, ..lik };
        prop_assert!(richer.plume(x, y) >= m);
    }

    #[test]
    fn a_detection_favours_the_cells_whose_plume_reaches_the_robot(
        lik in lik_strategy(), prior in windows(), x in 1.0..99.0f64, y in -49.0..49.0f64,
        detected in any::<bool>(),
    ) {
        let mut b = Belief::uniform(&Area::default(), 2.0);
        for &(px, py, d) in &prior {
            b.update(&Point2::new(px, py), &lik, d, 0.0);
        }
        let before = b.p.clone();
        let robot = Point2::new(x, y);
        b.update(&robot, &lik, detected, 0.0);
        // The posterior over the prior, per cell, against the likelihood there: the cells the
        // plume does not reach share one ratio; a detection raises the others above it, a
        // non-detection lowers them below.
        let ratios: Vec<(f64, f64)> = (0..b.p.len())
            .filter(|&k| before[k] > 1e-200)
            .map(|k| {
                let c = b.centre(k);
                let d = robot - c;
                let along = d.dot(&lik.along);
                let across = d.y * lik.along.x - d.x * lik.along.y;
                (lik.plume(along, across), b.p[k] / before[k])
            })
            .collect();
        let outside: Vec<f64> = ratios.iter().filter(|r| r.0 == 0.0).map(|r| r.1).collect();
        prop_assume!(!outside.is_empty());
        let base = outside[0];
        for r in &outside {
            prop_assert!((r - base).abs() <= 1e-9 * base);
        }
        for &(m, r) in ratios.iter().filter(|r| r.0 > 0.0) {
            if detected {
                prop_assert!(r >= base * (1.0 - 1e-9), "plume {m}: {r} < {base}");
            } else {
                prop_assert!(r <= base * (1.0 + 1e-9), "plume {m}: {r} > {base}");
            }
        }
    }

    #[test]
    fn the_expected_entropy_is_an_expectation_below_the_entropy(
        lik in lik_strategy(), prior in windows(), qx in 1.0..99.0f64, qy in -49.0..49.0f64,
    ) {
        // Evidence 1: the update is Bayes's rule, so the expected posterior entropy cannot
        // exceed the prior's (a search that ends counts entropy 0).
        let lik = PlumeLikelihood { evidence: 1.0, ..lik };
        let mut b = Belief::uniform(&Area::default(), 2.0);
        for &(px, py, d) in &prior {
            b.update(&Point2::new(px, py), &lik, d, 1e-4);
        }
        b.prepare();
        let q = Point2::new(qx, qy);
        let o = b.outcomes(&q, &lik, 2.0);
        let total = o.found + o.chance[0] + o.chance[1];
        prop_assert!((total - 1.0).abs() < 1e-9, "outcomes sum to {total}");
        prop_assert!(o.chance.iter().all(|c| *c >= 0.0) && o.found >= 0.0);
        let n = b.p.len() as f64;
        for h in o.entropy {
            prop_assert!(h >= -1e-9 && h <= n.ln() + 1e-9, "{h}");
        }
        let expected = b.expected_entropy(&q, &lik, 2.0);
        prop_assert!(expected <= b.entropy() + 1e-9, "{expected} > {}", b.entropy());
    }
}
