//! The world's parameters (area, source, wind, noise, plume, robot, sensor) with their
//! documented defaults, and their range checks.
//!
//! Every struct deserialises with every field optional (missing fields take the defaults
//! below) and unknown fields refused, so a preset file can name only what it changes.

use serde::{Deserialize, Serialize};

/// A value outside its allowed range: `path` is the dotted field name (`wind.k_x`).
#[derive(Debug, Clone, PartialEq)]
pub struct FieldError {
    pub path: String,
    pub message: String,
}

impl FieldError {
    pub fn new(path: impl Into<String>, message: impl Into<String>) -> Self {
        Self {
            path: path.into(),
            message: message.into(),
        }
    }
}

/// The rectangular search area (m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Area {
    pub x_min: f64,
    pub x_max: f64,
    pub y_min: f64,
    pub y_max: f64,
}

impl Default for Area {
    fn default() -> Self {
        Self {
            x_min: 0.0,
            x_max: 100.0,
            y_min: -50.0,
            y_max: 50.0,
        }
    }
}

impl Area {
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.x_min && x <= self.x_max && y >= self.y_min && y <= self.y_max
    }
    pub fn width(&self) -> f64 {
        self.x_max - self.x_min
    }
    pub fn height(&self) -> f64 {
        self.y_max - self.y_min
    }
}

/// The odor source.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SourceConfig {
    /// Position (m).
    pub x: f64,
    pub y: f64,
    /// Mean puff release rate (puffs/s), a Poisson process.
    pub release_rate: f64,
}

impl Default for SourceConfig {
    fn default() -> Self {
        Self {
            x: 20.0,
            y: 0.0,
            release_rate: 10.0,
        }
    }
}

/// The gridded wind field (Farrell 2002 section 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WindConfig {
    /// Mean wind U0 = (u, v) (m/s), also the value every node starts at.
    pub u0: (f64, f64),
    /// Interior grid nodes along x and y; they span the area edge to edge.
    pub nodes: (usize, usize),
    /// Diffusivities Kx, Ky (m^2/s) of the advection-diffusion update (Farrell: 1-30).
    pub k_x: f64,
    pub k_y: f64,
}

impl Default for WindConfig {
    fn default() -> Self {
        Self {
            u0: (1.0, 0.0),
            nodes: (21, 21),
            k_x: 10.0,
            k_y: 10.0,
        }
    }
}

/// Coloured noise on the four boundary corners (8 channels: 4 corners x {u, v}).
///
/// Each channel is x'' + 2 z w x' + w^2 x = G w^2 n(t) with n white noise of variance `zeta`
/// (the paper's "Gaussian white noise of variance zeta"). The stationary corner std is
/// `gain * sqrt(zeta) * sqrt(bandwidth / (4 damping))` (m/s). `zeta = 0` turns noise off.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NoiseConfig {
    /// Variance of the white noise driving each channel (the paper's zeta; 3 or 5).
    pub zeta: f64,
    /// Gain G of the shaping filter (m/s per unit noise).
    pub gain: f64,
    /// Damping ratio z of the shaping filter.
    pub damping: f64,
    /// Natural frequency w of the shaping filter (rad/s).
    pub bandwidth: f64,
}

impl Default for NoiseConfig {
    fn default() -> Self {
        Self {
            zeta: 3.0,
            gain: 0.5,
            damping: 0.1,
            bandwidth: 0.2,
        }
    }
}

impl NoiseConfig {
    /// Stationary standard deviation of one corner channel (m/s).
    pub fn corner_std(&self) -> f64 {
        if self.zeta == 0.0 || self.gain == 0.0 {
            return 0.0;
        }
        self.gain * self.zeta.sqrt() * (self.bandwidth / (4.0 * self.damping)).sqrt()
    }
}

/// Puffs (filaments): release size, growth, dispersion, strength and the cap.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PlumeConfig {
    /// Initial squared radius r0^2 (m^2).
    pub r0_sq: f64,
    /// Growth rate gamma of r^2 (m^2/s).
    pub growth: f64,
    /// Centre-relative dispersion sigma (m/s^0.5): each axis gets a displacement
    /// sigma sqrt(dt) N(0,1) per step, so the spread's variance grows by sigma^2 per second
    /// whatever dt is.
    pub sigma: f64,
    /// Puff strength Q (concentration units x m^3); concentration scales linearly with it.
    pub q: f64,
    /// At most this many live puffs; releases pause while the cap is reached.
    pub max_puffs: usize,
}

impl Default for PlumeConfig {
    fn default() -> Self {
        Self {
            r0_sq: 0.001,
            growth: 0.001,
            sigma: 0.5,
            q: 1.0,
            max_puffs: 20_000,
        }
    }
}

/// The robot: a point moving at constant speed.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RobotConfig {
    /// Start position (m).
    pub start: (f64, f64),
    /// Start heading (rad, counter-clockwise from +x).
    pub heading: f64,
    /// Speed (m/s).
    pub speed: f64,
    /// Largest turn per second (rad/s); `None` turns instantly to any commanded heading.
    pub max_turn_rate: Option<f64>,
    /// Time constant of the heading controller (s): each step the robot turns `dt / tau` of
    /// the commanded turn (all of it when `dt >= tau`), then the turn-rate limit applies.
    /// `None` turns by the whole command at once.
    pub turn_time_constant_s: Option<f64>,
}

impl Default for RobotConfig {
    fn default() -> Self {
        Self {
            start: (60.0, -40.0),
            heading: std::f64::consts::FRAC_PI_2,
            speed: 1.0,
            max_turn_rate: None,
            turn_time_constant_s: None,
        }
    }
}

/// The chemical sensor.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SensorConfig {
    /// Concentration above which the robot counts a detection (concentration units).
    pub threshold: f64,
    /// The sensor saturates here: readings are min(C, max_reading). Puff cores near the
    /// source reach hundreds of units; a real sensor's range ends long before, and a bounded
    /// reading keeps rho a useful ANFIS input (concentration units).
    pub max_reading: f64,
}

impl Default for SensorConfig {
    fn default() -> Self {
        Self {
            threshold: 0.1,
            max_reading: 10.0,
        }
    }
}

/// Everything the world needs, plus the fixed control step.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct WorldConfig {
    pub area: Area,
    pub source: SourceConfig,
    pub wind: WindConfig,
    pub noise: NoiseConfig,
    pub plume: PlumeConfig,
    pub robot: RobotConfig,
    pub sensor: SensorConfig,
    /// Control step (s).
    pub dt: f64,
}

fn check(errs: &mut Vec<FieldError>, ok: bool, path: &str, msg: impl FnOnce() -> String) {
    if !ok {
        errs.push(FieldError::new(path, msg()));
    }
}

fn positive(errs: &mut Vec<FieldError>, path: &str, v: f64) {
    check(errs, v.is_finite() && v > 0.0, path, || {
        format!("must be a finite number > 0, got {v}")
    });
}

fn non_negative(errs: &mut Vec<FieldError>, path: &str, v: f64) {
    check(errs, v.is_finite() && v >= 0.0, path, || {
        format!("must be a finite number >= 0, got {v}")
    });
}

fn finite(errs: &mut Vec<FieldError>, path: &str, v: f64) {
    check(errs, v.is_finite(), path, || {
        format!("must be a finite number, got {v}")
    });
}

impl WorldConfig {
    /// All range errors, each naming its field; empty when the configuration is usable.
    pub fn validate(&self) -> Vec<FieldError> {
        let mut e = Vec::new();
        let a = &self.area;
        for (p, v) in [
            ("area.x_min", a.x_min),
            ("area.x_max", a.x_max),
            ("area.y_min", a.y_min),
            ("area.y_max", a.y_max),
        ] {
            finite(&mut e, p, v);
        }
        check(&mut e, a.x_max > a.x_min, "area.x_max", || {
            format!("must exceed area.x_min ({})", a.x_min)
        });
        check(&mut e, a.y_max > a.y_min, "area.y_max", || {
            format!("must exceed area.y_min ({})", a.y_min)
        });
        let s = &self.source;
        check(&mut e, a.contains(s.x, s.y), "source", || {
            format!("({}, {}) lies outside the area", s.x, s.y)
        });
        non_negative(&mut e, "source.release_rate", s.release_rate);
        let w = &self.wind;
        finite(&mut e, "wind.u0", w.u0.0);
        finite(&mut e, "wind.u0", w.u0.1);
        check(
            &mut e,
            w.nodes.0 >= 2 && w.nodes.1 >= 2 && w.nodes.0 <= 1000 && w.nodes.1 <= 1000,
            "wind.nodes",
            || format!("needs 2 to 1000 nodes per axis, got {:?}", w.nodes),
        );
        non_negative(&mut e, "wind.k_x", w.k_x);
        non_negative(&mut e, "wind.k_y", w.k_y);
        let n = &self.noise;
        non_negative(&mut e, "noise.zeta", n.zeta);
        non_negative(&mut e, "noise.gain", n.gain);
        positive(&mut e, "noise.damping", n.damping);
        positive(&mut e, "noise.bandwidth", n.bandwidth);
        let p = &self.plume;
        positive(&mut e, "plume.r0_sq", p.r0_sq);
        non_negative(&mut e, "plume.growth", p.growth);
        non_negative(&mut e, "plume.sigma", p.sigma);
        positive(&mut e, "plume.q", p.q);
        check(
            &mut e,
            p.max_puffs >= 1 && p.max_puffs <= 10_000_000,
            "plume.max_puffs",
            || format!("must be 1 to 10000000, got {}", p.max_puffs),
        );
        let r = &self.robot;
        check(
            &mut e,
            a.contains(r.start.0, r.start.1),
            "robot.start",
            || format!("({}, {}) lies outside the area", r.start.0, r.start.1),
        );
        finite(&mut e, "robot.heading", r.heading);
        positive(&mut e, "robot.speed", r.speed);
        if let Some(rate) = r.max_turn_rate {
            positive(&mut e, "robot.max_turn_rate", rate);
        }
        if let Some(tau) = r.turn_time_constant_s {
            positive(&mut e, "robot.turn_time_constant_s", tau);
        }
        non_negative(&mut e, "sensor.threshold", self.sensor.threshold);
        let s = &self.sensor;
        check(
            &mut e,
            s.max_reading.is_finite() && s.max_reading > s.threshold,
            "sensor.max_reading",
            || {
                format!(
                    "must be a finite number above sensor.threshold ({}), got {}",
                    s.threshold, s.max_reading
                )
            },
        );
        check(
            &mut e,
            self.dt.is_finite() && self.dt > 0.0 && self.dt <= 10.0,
            "dt",
            || format!("must be in (0, 10] s, got {}", self.dt),
        );
        e
    }
}
