//! Properties on random inputs: picture mass, angle wrapping, heading commands.

use anfis_osl::nav::command_toward;
use anfis_osl::sim::angle::wrap;
use anfis_osl::sim::{
    Area, Picture, PictureGrid, Plume, PlumeConfig, Point2, Puff, Robot, RobotConfig, SourceConfig,
    Weighting,
};
use proptest::prelude::*;

proptest! {
    #[test]
    fn splat_keeps_every_puffs_mass(puffs in prop::collection::vec((1.0..99.0f64, -49.0..49.0f64, 1e-4..0.3f64), 1..200),
                                    nx in 1usize..300, ny in 1usize..200) {
        let mut plume = Plume::new(&PlumeConfig { q: 2.5, ..PlumeConfig::default() }, &SourceConfig::default());
        for &(x, y, r2) in &puffs {
            plume.add(Puff { position: Point2::new(x, y), r2 });
        }
        // Margin of 3 r_max = 1.7 m around the puffs: no window is cut.
        let grid = PictureGrid { x_min: -1.0, x_max: 101.0, y_min: -51.0, y_max: 51.0, nx, ny };
        let mut pic = Picture::new(grid);
        pic.splat(&plume, Weighting::Mass);
        let expected = 2.5 * puffs.len() as f64;
        prop_assert!((pic.integral() - expected).abs() < 1e-9 * expected);
        prop_assert!(pic.values.iter().all(|v| *v >= 0.0));
    }

    #[test]
    fn splat_drops_only_what_falls_outside(x in -2.0..2.0f64, r2 in 0.01..0.3f64) {
        // A puff straddling the left edge keeps the part of its mass inside the picture.
        let mut plume = Plume::new(&PlumeConfig::default(), &SourceConfig::default());
        plume.add(Puff { position: Point2::new(x, 0.0), r2 });
        let grid = PictureGrid { x_min: 0.0, x_max: 10.0, y_min: -5.0, y_max: 5.0, nx: 37, ny: 23 };
        let mut pic = Picture::new(grid);
        pic.splat(&plume, Weighting::Mass);
        let r = r2.sqrt();
        let erf3 = libm::erf(3.0 / std::f64::consts::SQRT_2);
        let z = (x / r).clamp(-3.0, 3.0);
        let inside = 0.5 + 0.5 * libm::erf(z / std::f64::consts::SQRT_2) / erf3;
        prop_assert!((pic.integral() - inside).abs() < 1e-5, "{} vs {}", pic.integral(), inside);
    }

    #[test]
    fn wrap_is_in_range_and_equivalent(a in -1e4..1e4f64) {
        let w = wrap(a);
        prop_assert!((-std::f64::consts::PI..=std::f64::consts::PI).contains(&w));
        prop_assert!(((a - w) / std::f64::consts::TAU - ((a - w) / std::f64::consts::TAU).round()).abs() < 1e-9);
    }

    #[test]
    fn command_toward_reaches_the_target(psi in -3.0..3.0f64, target in -10.0..10.0f64) {
        // No turn-rate limit or time constant: the whole command turns the robot at once.
        let mut robot = Robot::new(&RobotConfig {
            start: Point2::new(50.0, 0.0),
            heading: psi,
            max_turn_rate: None,
            turn_time_constant_s: None,
            ..RobotConfig::default()
        });
        let c = command_toward(robot.psi, target);
        prop_assert!(c.abs() <= std::f64::consts::PI);
        robot.step(c, 0.1, &Area::default());
        prop_assert!(wrap(robot.psi - target).abs() < 1e-9);
    }
}
