//! The infotaxis navigator: plume finding, the turn upwind, the declare rule, named bounds.

use super::*;
use crate::sim::angle::wrap;

fn nav(p: InfotaxisParams) -> Infotaxis {
    Infotaxis::new(
        p.check().unwrap(),
        ZigzagParams::default().check().unwrap(),
        NavContext::default(),
    )
}

fn reading(t: f64, x: f64, y: f64, psi: f64, detected: bool) -> Readings {
    Readings {
        detected,
        rho: if detected { 1.0 } else { 0.0 },
        ..Readings::at(t, x, y, psi, 1.0, 0.0)
    }
}

#[test]
fn zigzag_until_the_first_detection_then_up_the_plume() {
    let mut n = nav(InfotaxisParams::default());
    let d = n.decide(&reading(0.0, 60.0, 0.0, 0.0, false));
    assert_eq!(d.phase, Phase::Zigzag);
    assert!(n.estimate().is_none());
    // Detections in a steady wind toward +x, the robot heading downwind (+x): infotaxis
    // turns it around, upwind (toward -x), where the detections say the source is.
    let mut d = n.decide(&reading(0.1, 60.0, 0.0, 0.0, true));
    for k in 2..40 {
        d = n.decide(&reading(0.1 * k as f64, 60.0, 0.0, 0.0, true));
    }
    assert_eq!(d.phase, Phase::Infotaxis);
    let h = wrap(0.0 - d.psi_c);
    assert!(h.abs() > 2.0, "heading {h} turns upwind");
    let est = n.estimate().expect("an estimate");
    assert!(est.x < 60.0 && est.y.abs() < 2.0, "{est:?}");
    let total: f64 = n.belief().p.iter().sum();
    assert!((total - 1.0).abs() < 1e-9);
    assert_eq!(n.map().expect("a map").values.len(), 100 * 100);
}

#[test]
fn infotaxis_takes_over_after_zigzag_max_s_without_a_detection() {
    let mut n = nav(InfotaxisParams {
        zigzag_max_s: 5.0,
        ..InfotaxisParams::default()
    });
    let phase = |n: &mut Infotaxis, k: usize| {
        n.decide(&reading(0.1 * k as f64, 60.0, -40.0, 1.5, false))
            .phase
    };
    assert!((0..49).all(|k| phase(&mut n, k) == Phase::Zigzag));
    assert_eq!(phase(&mut n, 49), Phase::Infotaxis, "at 5 s");
    assert!(n.estimate().is_some());
    let mut n = nav(InfotaxisParams {
        zigzag_max_s: 0.0,
        ..InfotaxisParams::default()
    });
    let phases: Vec<Phase> = (0..11).map(|k| phase(&mut n, k)).collect();
    assert_eq!(
        phases[10],
        Phase::Infotaxis,
        "from the first window: {phases:?}"
    );
}

#[test]
fn declares_on_a_concentrated_belief_at_the_robot() {
    let mut n = nav(InfotaxisParams {
        declare_mass: 0.5,
        ..InfotaxisParams::default()
    });
    n.searching = true;
    let k = 50 * n.belief.cells.nx + 30; // centre (30.5, 0.5)
    n.belief.p.iter_mut().for_each(|v| *v = 0.0);
    n.belief.p[k] = 1.0;
    n.declare_check(&reading(10.0, 30.0, 0.0, 0.0, false));
    assert_eq!(n.declared, Some(Point2::new(30.5, 0.5)));
    assert_eq!(
        n.decide(&reading(10.1, 30.0, 0.0, 0.0, false)).phase,
        Phase::Declared
    );
}

#[test]
fn parameters_out_of_range_are_named() {
    let e = InfotaxisParams {
        headings: 0,
        rate_hz: -1.0,
        cell_m: f64::NAN,
        ..InfotaxisParams::default()
    }
    .check()
    .unwrap_err()
    .to_string();
    assert!(
        e.contains("headings") && e.contains("rate_hz") && e.contains("cell_m"),
        "{e}"
    );
}
