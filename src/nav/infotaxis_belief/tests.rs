//! The belief's likelihood closed form, a detection's posterior, the expected entropy against the posteriors computed directly.

use super::*;

fn lik() -> PlumeLikelihood {
    PlumeLikelihood {
        along: Vector2::new(1.0, 0.0),
        hits_m: 2.0,
        eps: 0.05,
        near_m: 1.0,
        spread_m: 0.25,
        meander: 0.1,
        evidence: 1.0,
    }
}

#[test]
fn the_plume_likelihood_is_downwind_and_widens() {
    let l = lik();
    // On the axis 20 m downwind: w^2 = 1 + 5 + 4, Lambda = h / w.
    let w = 10.0f64.sqrt();
    assert!((l.lambda(20.0, 0.0) - 2.0 / w).abs() < 1e-12);
    assert!((l.plume(20.0, 0.0) - (1.0 - (-2.0 / w).exp())).abs() < 1e-12);
    // One width across: Lambda times e^-1/2.
    assert!((l.lambda(20.0, w) - 2.0 / w * (-0.5f64).exp()).abs() < 1e-12);
    assert_eq!(l.plume(20.0, 5.1 * w), 0.0, "beyond 5 widths");
    // Upwind of the source only its near field.
    assert!((l.lambda(-1.0, 0.0) - 2.0 * (-0.5f64).exp()).abs() < 1e-12);
    assert_eq!(l.plume(-6.0, 0.0), 0.0);
    assert!(l.plume(40.0, 0.0) < l.plume(10.0, 0.0));
    // h: puffs within 0.5 m for 1 s of a plume of 10 puffs/s at 1 m/s, 1 m wide.
    let h = PlumeLikelihood::hits(10.0, 1.0, 0.5, 1.0);
    assert!((h - 10.0 * (PI * 0.25 + 1.0) / (2.0 * PI).sqrt()).abs() < 1e-12);
}

#[test]
fn a_detection_puts_the_mass_upwind_on_the_wind_line() {
    let mut b = Belief::uniform(&Area::default(), 1.0);
    let robot = Point2::new(60.0, 0.0);
    for _ in 0..5 {
        b.update(&robot, &lik(), true, 0.0);
    }
    let s: f64 = b.p.iter().sum();
    assert!((s - 1.0).abs() < 1e-9);
    let c = b.centre(b.argmax());
    assert!(
        c.x < 60.0 && c.y.abs() < 1.0,
        "peak upwind on the axis: {c:?}"
    );
    let downwind: f64 = (0..b.p.len())
        .filter(|&k| b.centre(k).x > 62.0)
        .map(|k| b.p[k])
        .sum();
    assert!(downwind < 1e-3, "{downwind}");
}

#[test]
fn expected_entropy_matches_the_posteriors_computed_directly() {
    for evidence in [1.0, 0.4] {
        expected_entropy_directly(evidence);
    }
}

fn expected_entropy_directly(evidence: f64) {
    let mut b = Belief::uniform(&Area::default(), 2.0);
    let l = PlumeLikelihood { evidence, ..lik() };
    b.update(&Point2::new(60.0, 0.0), &l, true, 1e-4);
    b.update(&Point2::new(55.0, 3.0), &l, false, 1e-4);
    b.prepare();
    let q = Point2::new(50.0, 1.0);
    let fast = b.expected_entropy(&q, &l, 2.0);
    // Directly: the capture disk ends the search; otherwise each outcome's posterior.
    let mut post = [Vec::new(), Vec::new()];
    let mut pf = 0.0;
    for k in 0..b.p.len() {
        let c = b.centre(k);
        if distance(&c, &q) <= 2.0 {
            pf += b.p[k];
            continue;
        }
        let (x, y) = l.offset(&q, c.x, c.y);
        let f = l.eps + (1.0 - l.eps) * l.plume(x, y);
        for (o, f) in [f, 1.0 - f].into_iter().enumerate() {
            post[o].push((b.p[k] * f, b.p[k] * f.powf(evidence)));
        }
    }
    let mut slow = 0.0;
    for v in &post {
        let chance: f64 = v.iter().map(|x| x.0).sum();
        let z: f64 = v.iter().map(|x| x.1).sum();
        let h: f64 = -v.iter().map(|&(_, x)| xlnx(x / z)).sum::<f64>();
        slow += chance * h;
    }
    assert!(pf > 0.0);
    assert!((fast - slow).abs() < 1e-9 * slow.abs(), "{fast} vs {slow}");
    assert!(fast < b.entropy(), "information is gained on average");
}

/// A small deterministic generator for the equality sweep (splitmix64), values in [0, 1).
struct Mix(u64);

impl Mix {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Equal to the bit (NaN where the reference gives NaN: a non-detection certain to fail).
fn same_bits(a: &Outcomes, b: &Outcomes) -> bool {
    let bits = |o: &Outcomes| {
        [
            o.found,
            o.chance[0],
            o.chance[1],
            o.entropy[0],
            o.entropy[1],
            o.distance_m[0],
            o.distance_m[1],
        ]
        .map(f64::to_bits)
    };
    bits(a) == bits(b)
}

#[test]
fn the_batched_outcomes_equal_the_straightforward_loop_to_the_bit() {
    let mut r = Mix(24);
    let area = Area::default();
    let mut nan = 0;
    for case in 0..40 {
        let cell_m = [1.0, 2.0, 0.7][case % 3];
        let angle = r.next() * std::f64::consts::TAU;
        let l = PlumeLikelihood {
            along: Vector2::new(angle.cos(), angle.sin()),
            // Slow winds give many puffs within reach: f rounds to 1 near the source.
            hits_m: PlumeLikelihood::hits(10.0, 0.05 + 2.0 * r.next(), 0.5, 1.0),
            eps: 0.01 + 0.2 * r.next(),
            near_m: 0.5 + r.next(),
            spread_m: 0.5 * r.next(),
            meander: 0.02 + 0.5 * r.next(),
            evidence: if case % 4 == 0 { 1.0 } else { r.next() },
        };
        let mut b = Belief::uniform(&area, cell_m);
        let robot = Point2::new(20.0 + 60.0 * r.next(), -30.0 + 60.0 * r.next());
        if case % 5 == 1 {
            // Exact zeros: the upwind prior with nothing mixed back.
            b.keep_upwind_of(&robot, &l.along);
        }
        let mix = if case % 5 == 1 { 0.0 } else { 1e-4 };
        for w in 0..(case % 7) {
            let at = robot + Vector2::new(r.next() - 0.5, r.next() - 0.5) * 4.0;
            b.update(&at, &l, w % 2 == 0, mix);
        }
        b.rule_out_near(&robot, 2.0);
        b.prepare();
        for h in 0..8 {
            let a = h as f64 * std::f64::consts::TAU / 8.0;
            let q = robot + Vector2::new(a.cos(), a.sin()) * 2.0;
            let capture = [2.0, 0.3, 5.0][h % 3];
            let (fast, slow) = (
                b.outcomes(&q, &l, capture),
                b.outcomes_reference(&q, &l, capture),
            );
            assert!(
                same_bits(&fast, &slow),
                "case {case} heading {h}: {fast:?} vs {slow:?}"
            );
            let (e, want) = (b.expected_entropy(&q, &l, capture), slow.expected_entropy());
            assert_eq!(
                e.to_bits(),
                want.to_bits(),
                "case {case} heading {h}: {e} vs {want}"
            );
            nan += usize::from(slow.entropy[1].is_nan());
        }
        // The batched passes (more points than a group's lanes, some off the area) against
        // the reference, point by point.
        let qs: Vec<Point2<f64>> = (0..11)
            .map(|h| {
                let a = h as f64 * std::f64::consts::TAU / 8.0 + 0.3 * r.next();
                robot + Vector2::new(a.cos(), a.sin()) * (2.0 + 60.0 * r.next() * r.next())
            })
            .collect();
        for capture in [2.0, 0.3, 5.0] {
            let (all, es) = (
                b.outcomes_of(&qs, &l, capture),
                b.expected_entropies(&qs, &l, capture),
            );
            assert_eq!((all.len(), es.len()), (qs.len(), qs.len()));
            for (h, q) in qs.iter().enumerate() {
                let slow = b.outcomes_reference(q, &l, capture);
                assert!(
                    same_bits(&all[h], &slow),
                    "case {case} point {h}: {:?} vs {slow:?}",
                    all[h]
                );
                let want = slow.expected_entropy();
                assert_eq!(es[h].to_bits(), want.to_bits(), "case {case} point {h}");
            }
        }
    }
    assert!(nan < 40 * 8, "most cases are finite ({nan} NaN)");
}

#[test]
fn prepare_takes_the_logarithm_of_every_cell_to_the_bit() {
    let mut b = Belief::uniform(&Area::default(), 1.0);
    let l = lik();
    b.keep_upwind_of(&Point2::new(60.0, 0.0), &l.along);
    b.update(&Point2::new(55.0, 1.0), &l, true, 0.0);
    b.p[7] = f64::NAN;
    b.prepare();
    let zeros = b.p.iter().filter(|&&v| v == 0.0).count();
    assert!(zeros > 1000, "{zeros} cells ruled out");
    for (k, (&v, &l)) in b.p.iter().zip(&b.ln_p).enumerate() {
        let want = if v > 0.0 { v.ln() } else { 0.0 };
        assert_eq!(l.to_bits(), want.to_bits(), "cell {k}: p {v:e}");
    }
}
