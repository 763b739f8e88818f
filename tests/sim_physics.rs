//! The simulator against closed forms and conservation laws (method.md section 3).

use anfis_osl::base::{Checked, Validate};
use anfis_osl::experiment::Preset;
use anfis_osl::experiment::measure::transect::{TransectSpec, transect};
use anfis_osl::sim::{Picture, PictureGrid, Point2, Vector2, Weighting, World};

/// The world these checks were written for: U0 = (1, 0), zeta 3, gain 0.5, sigma 0.5.
fn base() -> Preset {
    let mut p = Preset::default();
    p.wind.u0 = Vector2::new(1.0, 0.0);
    p.noise.zeta = 3.0;
    p.noise.gain = 0.5;
    p.plume.sigma = 0.5;
    p
}

fn checked(p: Preset) -> Checked<Preset> {
    p.check().expect("valid preset")
}

/// A steady wind along +x with no boundary noise.
fn steady(u: f64) -> Checked<Preset> {
    let mut p = base();
    p.wind.u0 = Vector2::new(u, 0.0);
    p.noise.zeta = 0.0;
    checked(p)
}

/// C(X, 0) = n Q / (2 pi U r sqrt(r^2 + s^2)) and variance r^2 + s^2, with
/// r^2 = r0^2 + gamma X / U and s^2 = sigma^2 X / U.
fn closed_form(p: &Preset, downwind: f64) -> (f64, f64) {
    let u = p.wind.u0.x;
    let age = downwind / u;
    let r2 = p.plume.r0_sq + p.plume.growth * age;
    let s2 = p.plume.sigma * p.plume.sigma * age;
    let c = p.source.release_rate * p.plume.q
        / (2.0 * std::f64::consts::PI * u * r2.sqrt() * (r2 + s2).sqrt());
    (c, r2 + s2)
}

#[test]
fn steady_plume_matches_closed_form() {
    let p = steady(1.0);
    for downwind in [20.0, 40.0] {
        let (c_expected, var_expected) = closed_form(&p, downwind);
        let half = 5.0 * var_expected.sqrt();
        let spec = TransectSpec {
            x: p.source.position.x + downwind,
            from_s: 100.0,
            to_s: 1300.0,
            dy: 0.25,
            y_range: Some((-half, half)),
            window_s: None,
        };
        let pts =
            transect(&p, &spec, 11, anfis_osl::base::Allow::flag(false)).expect("valid transect");
        let total: f64 = pts.iter().map(|q| q.mean).sum();
        let mean_y: f64 = pts.iter().map(|q| q.mean * q.y).sum::<f64>() / total;
        let var: f64 = pts
            .iter()
            .map(|q| q.mean * (q.y - mean_y).powi(2))
            .sum::<f64>()
            / total;
        // Centreline: average the three samples nearest y = 0 to damp sampling noise.
        let centre: Vec<f64> = pts
            .iter()
            .filter(|q| q.y.abs() <= 0.26)
            .map(|q| q.mean)
            .collect();
        let c_centre = centre.iter().sum::<f64>() / centre.len() as f64;
        let c_err = (c_centre - c_expected).abs() / c_expected;
        let v_err = (var - var_expected).abs() / var_expected;
        eprintln!(
            "X = {downwind} m: C {c_centre:.4} vs {c_expected:.4} ({c_err:.3}); var {var:.3} vs {var_expected:.3} ({v_err:.3})"
        );
        assert!(
            c_err < 0.10,
            "centreline concentration at {downwind} m: {c_centre} vs closed form {c_expected}"
        );
        assert!(
            v_err < 0.10,
            "cross-wind variance at {downwind} m: {var} vs closed form {var_expected}"
        );
        assert!(
            mean_y.abs() < 0.3,
            "profile centred on the source line, got {mean_y}"
        );
    }
}

fn world_after(p: &Checked<Preset>, seconds: f64, seed: u64) -> World {
    let mut w = World::new(p.world(), seed);
    w.warm_up(seconds);
    w
}

#[test]
fn picture_conserves_puff_mass() {
    let mut p = base();
    p.wind.u0 = Vector2::new(0.4, 0.0);
    p.noise.zeta = 5.0;
    let p = checked(p);
    let w = world_after(&p, 120.0, 5);
    let plume = w.plume();
    assert!(
        plume.len() > 500,
        "a developed plume, got {} puffs",
        plume.len()
    );
    // The picture extends past the area so no puff's 3 r window is cut.
    let grid = PictureGrid {
        x_min: -5.0,
        x_max: 105.0,
        y_min: -55.0,
        y_max: 55.0,
        nx: 220,
        ny: 137,
    };
    let mut pic = Picture::new(grid);
    w.picture(&mut pic, Weighting::Mass);
    let expected = p.plume.q * plume.len() as f64;
    assert!(
        (pic.integral() - expected).abs() / expected < 1e-9,
        "mass {} vs {}",
        pic.integral(),
        expected
    );
    w.picture(&mut pic, Weighting::Concentration);
    let expected: f64 = plume
        .puffs()
        .map(|puff| p.plume.q / (std::f64::consts::TAU.sqrt() * puff.r2.sqrt()))
        .sum();
    assert!((pic.integral() - expected).abs() / expected < 1e-9);
}

#[test]
fn picture_matches_point_concentration_where_smooth() {
    // A cell's mean concentration equals the point value at its centre when puffs are much
    // larger than the cell: check on a coarse plume far downwind with a fine picture.
    let p = steady(1.0);
    let w = world_after(&p, 150.0, 2);
    let grid = PictureGrid {
        x_min: 69.0,
        x_max: 71.0,
        y_min: -2.0,
        y_max: 2.0,
        nx: 40,
        ny: 80,
    };
    let mut pic = Picture::new(grid);
    w.picture(&mut pic, Weighting::Concentration);
    let (mut num, mut den) = (0.0, 0.0);
    for j in 0..grid.ny {
        for i in 0..grid.nx {
            let x = grid.x_min + (i as f64 + 0.5) * grid.cell_w();
            let y = grid.y_min + (j as f64 + 0.5) * grid.cell_h();
            let point = w.concentration_at(&Point2::new(x, y));
            num += (pic.at(i, j) - point).abs();
            den += point;
        }
    }
    assert!(den > 0.0);
    assert!(num / den < 0.05, "relative L1 difference {}", num / den);
}

#[test]
fn interior_wind_tracks_u0() {
    let mut p = base();
    p.wind.u0 = Vector2::new(1.0, 0.1);
    p.noise.zeta = 5.0;
    let mut w = World::new(checked(p).world(), 8);
    let (mut su, mut sv, mut n) = (0.0, 0.0, 0.0);
    let mut spread: f64 = 0.0;
    for step in 0..30_000 {
        w.advance_environment();
        if step >= 1000 && step % 10 == 0 {
            let m = w.wind().interior_mean();
            su += m.x;
            sv += m.y;
            n += 1.0;
            let pu = w.wind().at(&Point2::new(60.0, -40.0)).x;
            spread = spread.max((pu - 1.0).abs());
        }
    }
    let (mu, mv) = (su / n, sv / n);
    assert!(
        (mu - 1.0).abs() < 0.1 && (mv - 0.1).abs() < 0.1,
        "time-mean interior wind ({mu}, {mv})"
    );
    assert!(
        spread > 0.05,
        "the boundary noise reaches the interior (max deviation {spread})"
    );
}

/// Stormy corner noise over the grid makes the centred scheme overshoot; unheld, the overshoot
/// fed itself until the field was NaN (paper-test5, seed 53, before 360 s). The field is held
/// finite and says so, while paper-test5's seed 1 and paper-test2 are never held.
#[test]
fn an_overshooting_wind_is_held_finite_and_says_so() {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let load = |name: &str| Preset::load(&root.join("presets").join(name)).expect("preset");
    let finite_after = |p: &Checked<Preset>, seed: u64| {
        let mut w = World::new(p.world(), seed);
        for _ in 0..(600.0 / p.episode.dt) as usize {
            w.step(0.0);
        }
        let finite = w
            .wind()
            .interior_nodes()
            .all(|(_, v)| v.x.is_finite() && v.y.is_finite());
        (finite, w.wind().was_held())
    };
    let test5 = load("paper-test5.ron");
    assert_eq!(finite_after(&test5, 53), (true, true));
    assert_eq!(finite_after(&test5, 1), (true, false));
    assert_eq!(finite_after(&load("paper-test2.ron"), 1), (true, false));
}
