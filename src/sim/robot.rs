//! The robot: a point at constant speed that turns by a heading command, and the readings of
//! its sensors.
//!
//! Heading command convention (the paper's Fig. 3): psi_c is the turn from the current heading
//! psi to the target direction, in [-pi, pi]; positive = clockwise, negative = anticlockwise.
//! With psi counter-clockwise from +x, the target is psi - psi_c.

use nalgebra::{Point2, Vector2};

use super::angle::wrap;
use super::config::{Area, RobotConfig};
use super::geom::{angle_of, direction, length};

/// The robot's state and its motion limits.
#[derive(Debug, Clone, PartialEq)]
pub struct Robot {
    /// Position (m).
    pub position: Point2<f64>,
    /// Heading (rad, counter-clockwise from +x, in [-pi, pi]).
    pub psi: f64,
    /// Speed (m/s).
    pub speed: f64,
    /// Largest turn rate (rad/s), or none.
    pub max_turn_rate: Option<f64>,
    /// Heading controller time constant (s), or none (the whole command at once).
    pub turn_time_constant_s: Option<f64>,
}

impl Robot {
    /// The robot at its configured start.
    pub fn new(cfg: &RobotConfig) -> Self {
        Self {
            position: cfg.start,
            psi: wrap(cfg.heading),
            speed: cfg.speed,
            max_turn_rate: cfg.max_turn_rate,
            turn_time_constant_s: cfg.turn_time_constant_s,
        }
    }

    /// The largest command (rad) that still changes what the robot does in a step of `dt`
    /// (s): beyond `max_turn_rate max(tau, dt)` the turn-rate limit caps the turn anyway, so a
    /// larger command and this one turn the robot alike. pi without a turn-rate limit.
    pub fn command_saturation(&self, dt: f64) -> f64 {
        match self.max_turn_rate {
            Some(rate) => {
                let reach = self.turn_time_constant_s.unwrap_or(dt).max(dt);
                (rate * reach).min(std::f64::consts::PI)
            }
            None => std::f64::consts::PI,
        }
    }

    /// Turns by the command `psi_c` (rad, positive clockwise; a fraction `dt / tau` of it
    /// with a heading time constant, then limited by the turn rate), then moves `speed dt`
    /// along the new heading, staying inside `area`. Returns the distance moved (m).
    pub fn step(&mut self, psi_c: f64, dt: f64, area: &Area) -> f64 {
        let mut turn = if psi_c.is_finite() { wrap(psi_c) } else { 0.0 };
        // A first-order heading loop: the heading approaches the target exponentially, so a
        // small error in the command gives a gentle drift, not a full-rate turn.
        if let Some(tau) = self.turn_time_constant_s {
            turn *= (dt / tau).min(1.0);
        }
        if let Some(rate) = self.max_turn_rate {
            turn = turn.clamp(-rate * dt, rate * dt);
        }
        self.psi = wrap(self.psi - turn);
        let from = self.position;
        self.position = area.clamp(&(from + direction(self.psi) * (self.speed * dt)));
        length(&(self.position - from))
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
    /// Wind at the robot (m/s, inertial frame): (u_x, u_y), the way the air moves.
    pub wind: Vector2<f64>,
    /// Position (m).
    pub position: Point2<f64>,
    /// Heading (rad, counter-clockwise from +x, in [-pi, pi]).
    pub psi: f64,
    /// rho above the detection threshold.
    pub detected: bool,
}

impl Readings {
    /// Wind speed u (m/s).
    #[inline]
    pub fn wind_speed(&self) -> f64 {
        length(&self.wind)
    }

    /// Wind direction phi: where the air moves toward (rad, counter-clockwise from +x);
    /// upwind is phi + pi.
    #[inline]
    pub fn wind_direction(&self) -> f64 {
        angle_of(&self.wind)
    }

    /// Readings with wind `(u_x, u_y)` at `(x, y)`, heading `psi`, at time `t`; no odor.
    /// A shorthand for tests and examples.
    pub fn at(t: f64, x: f64, y: f64, psi: f64, u_x: f64, u_y: f64) -> Self {
        Self {
            t,
            position: Point2::new(x, y),
            psi,
            wind: Vector2::new(u_x, u_y),
            ..Self::default()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn robot(psi: f64) -> Robot {
        // No turn-rate limit or time constant unless a test sets them.
        Robot::new(&RobotConfig {
            start: Point2::new(50.0, 0.0),
            heading: psi,
            max_turn_rate: None,
            turn_time_constant_s: None,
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
        assert!((r.position.x - 51.0).abs() < 1e-12 && r.position.y.abs() < 1e-12);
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
    fn time_constant_turns_a_fraction_of_the_command() {
        let mut r = robot(0.0);
        r.turn_time_constant_s = Some(1.0);
        r.max_turn_rate = Some(1.0);
        // A small error: a tenth of it per 0.1 s step, under the rate limit.
        r.step(0.05, 0.1, &Area::default());
        assert!((r.psi + 0.005).abs() < 1e-12, "{}", r.psi);
        // A large one: the rate limit still caps the turn.
        r.step(2.0, 0.1, &Area::default());
        assert!((r.psi + 0.105).abs() < 1e-12, "{}", r.psi);
        // The heading error decays as exp(-t / tau): after 1 s about 35% of it is left
        // ((1 - 0.1)^10 with a 0.1 s step).
        let mut r = robot(0.0);
        r.turn_time_constant_s = Some(1.0);
        let target = -0.5;
        for _ in 0..10 {
            let c = r.psi - target;
            r.step(c, 0.1, &Area::default());
        }
        let left = (r.psi - target) / (0.0 - target);
        assert!((left - 0.9f64.powi(10)).abs() < 1e-12, "{left}");
    }

    #[test]
    fn saturated_commands_turn_alike() {
        let area = Area::default();
        for (rate, tau) in [
            (Some(1.0), Some(1.0)),
            (Some(1.0), None),
            (Some(0.5), Some(0.05)),
        ] {
            let mut r = robot(0.3);
            r.max_turn_rate = rate;
            r.turn_time_constant_s = tau;
            let lim = r.command_saturation(0.1);
            let (mut a, mut b) = (r.clone(), r.clone());
            a.step(lim, 0.1, &area);
            b.step(3.0, 0.1, &area);
            assert!((a.psi - b.psi).abs() < 1e-12, "{rate:?} {tau:?}");
            let mut c = r.clone();
            c.step(0.9 * lim, 0.1, &area);
            assert!(
                (c.psi - a.psi).abs() > 1e-6,
                "below the limit the command still counts"
            );
        }
        assert_eq!(robot(0.0).command_saturation(0.1), std::f64::consts::PI);
    }

    #[test]
    fn stays_in_area() {
        let mut r = robot(0.0);
        for _ in 0..100 {
            r.step(0.0, 1.0, &Area::default());
        }
        assert_eq!(r.position.x, 100.0);
    }
}
