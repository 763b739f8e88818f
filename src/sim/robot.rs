//! The robot: a point at constant speed that turns by a heading command, and the readings of
//! its sensors.
//!
//! Heading command convention (the paper's Fig. 3): psi_c is the turn from the current heading
//! psi to the target direction, in [-pi, pi]; positive = clockwise, negative = anticlockwise.
//! With psi counter-clockwise from +x, the target is psi - psi_c.

use super::angle::wrap;
use super::config::{Area, RobotConfig};

#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// Position (m).
    pub x: f64,
    pub y: f64,
    /// Heading (rad, counter-clockwise from +x, in [-pi, pi]).
    pub psi: f64,
    /// Speed (m/s).
    pub speed: f64,
    /// Largest turn rate (rad/s), or none.
    pub max_turn_rate: Option<f64>,
}

impl Robot {
    pub fn new(cfg: &RobotConfig) -> Self {
        Self {
            x: cfg.start.0,
            y: cfg.start.1,
            psi: wrap(cfg.heading),
            speed: cfg.speed,
            max_turn_rate: cfg.max_turn_rate,
        }
    }

    /// Turns by the command `psi_c` (rad, positive clockwise; limited by the turn rate), then
    /// moves `speed dt` along the new heading, staying inside `area`. Returns the distance
    /// moved (m).
    pub fn step(&mut self, psi_c: f64, dt: f64, area: &Area) -> f64 {
        let mut turn = if psi_c.is_finite() { wrap(psi_c) } else { 0.0 };
        if let Some(rate) = self.max_turn_rate {
            turn = turn.clamp(-rate * dt, rate * dt);
        }
        self.psi = wrap(self.psi - turn);
        let (x0, y0) = (self.x, self.y);
        let d = self.speed * dt;
        self.x = (x0 + d * self.psi.cos()).clamp(area.x_min, area.x_max);
        self.y = (y0 + d * self.psi.sin()).clamp(area.y_min, area.y_max);
        (self.x - x0).hypot(self.y - y0)
    }
}

/// What the robot's sensors read at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Readings {
    /// Simulated time (s).
    pub t: f64,
    /// Concentration at the robot, saturating at the sensor's `max_reading` (concentration
    /// units).
    pub rho: f64,
    /// Wind speed (m/s) and direction the air moves toward (rad, counter-clockwise from +x);
    /// upwind is phi + pi.
    pub u: f64,
    pub phi: f64,
    /// u cos(phi), u sin(phi) (m/s).
    pub u_x: f64,
    pub u_y: f64,
    /// Position (m) and heading (rad).
    pub x: f64,
    pub y: f64,
    pub psi: f64,
    /// rho above the detection threshold.
    pub detected: bool,
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn robot(psi: f64) -> Robot {
        Robot::new(&RobotConfig {
            start: (50.0, 0.0),
            heading: psi,
            ..RobotConfig::default()
        })
    }

    #[test]
    fn positive_command_turns_clockwise() {
        let mut r = robot(FRAC_PI_2); // facing +y (north)
        r.step(FRAC_PI_2, 1.0, &Area::default());
        assert!(
            r.psi.abs() < 1e-12,
            "clockwise from north is east, got {}",
            r.psi
        );
        assert!((r.x - 51.0).abs() < 1e-12 && r.y.abs() < 1e-12);
        r.step(-FRAC_PI_2, 1.0, &Area::default());
        assert!(
            (r.psi - FRAC_PI_2).abs() < 1e-12,
            "anticlockwise from east is north"
        );
    }

    #[test]
    fn turn_rate_limits_the_turn() {
        let mut r = robot(0.0);
        r.max_turn_rate = Some(0.5);
        r.step(2.0, 0.1, &Area::default());
        assert!((r.psi + 0.05).abs() < 1e-12);
    }

    #[test]
    fn stays_in_area() {
        let mut r = robot(0.0);
        for _ in 0..100 {
            r.step(0.0, 1.0, &Area::default());
        }
        assert_eq!(r.x, 100.0);
    }
}
