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
