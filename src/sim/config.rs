//! The world's parameters (area, source, wind, noise, plume, robot, sensor) with their
//! documented defaults; their range checks ([`Validate`]) are in `config_check.rs`.
//!
//! Every struct deserialises with every field optional (missing fields take the defaults
//! below, which are those of `presets/default.ron`, the paper's Fig. 8 setting) and unknown
//! fields refused, so a preset file can name only what it changes.

use nalgebra::{Point2, Vector2};
use serde::{Deserialize, Serialize};

use super::geom::{point_tuple, vector_tuple};

/// The rectangular search area (m).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Area {
    /// West edge (m).
    pub x_min: f64,
    /// East edge (m).
    pub x_max: f64,
    /// South edge (m).
    pub y_min: f64,
    /// North edge (m).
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
    /// Whether `p` lies inside the area or on its border.
    pub fn contains(&self, p: &Point2<f64>) -> bool {
        p.x >= self.x_min && p.x <= self.x_max && p.y >= self.y_min && p.y <= self.y_max
    }
    /// East-west extent (m).
    pub fn width(&self) -> f64 {
        self.x_max - self.x_min
    }
    /// North-south extent (m).
    pub fn height(&self) -> f64 {
        self.y_max - self.y_min
    }
    /// The centre (m).
    pub fn centre(&self) -> Point2<f64> {
        Point2::new(
            (self.x_min + self.x_max) / 2.0,
            (self.y_min + self.y_max) / 2.0,
        )
    }
    /// The nearest point of the area to `p` (m).
    pub fn clamp(&self, p: &Point2<f64>) -> Point2<f64> {
        Point2::new(
            p.x.clamp(self.x_min, self.x_max),
            p.y.clamp(self.y_min, self.y_max),
        )
    }
}

/// The odor source. In files: `source: (x: 20.0, y: 0.0, release_rate: 10.0)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(from = "SourceFile", into = "SourceFile")]
pub struct SourceConfig {
    /// Position (m).
    pub position: Point2<f64>,
    /// Mean puff release rate (puffs/s), a Poisson process.
    pub release_rate: f64,
}

/// The source as preset files write it.
#[derive(Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
struct SourceFile {
    x: f64,
    y: f64,
    release_rate: f64,
}

impl Default for SourceFile {
    fn default() -> Self {
        Self {
            x: 20.0,
            y: 0.0,
            release_rate: 10.0,
        }
    }
}

impl From<SourceFile> for SourceConfig {
    fn from(f: SourceFile) -> Self {
        Self {
            position: Point2::new(f.x, f.y),
            release_rate: f.release_rate,
        }
    }
}

impl From<SourceConfig> for SourceFile {
    fn from(s: SourceConfig) -> Self {
        Self {
            x: s.position.x,
            y: s.position.y,
            release_rate: s.release_rate,
        }
    }
}

impl Default for SourceConfig {
    fn default() -> Self {
        SourceFile::default().into()
    }
}

/// The gridded wind field (Farrell 2002 section 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct WindConfig {
    /// Mean wind U0 = (u, v) (m/s), also the value every node starts at.
    #[serde(with = "vector_tuple")]
    pub u0: Vector2<f64>,
    /// Interior grid nodes along x and y; they span the area edge to edge.
    pub nodes: (usize, usize),
    /// Diffusivity Kx (m^2/s) of the advection-diffusion update (Farrell: 1-30).
    pub k_x: f64,
    /// Diffusivity Ky (m^2/s).
    pub k_y: f64,
}

impl Default for WindConfig {
    fn default() -> Self {
        Self {
            u0: Vector2::new(0.4, 0.0),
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
            zeta: 5.0,
            gain: 0.24,
            damping: 0.1,
            bandwidth: 0.2,
        }
    }
}

impl NoiseConfig {
    /// Whether the corners' noise can move at all (`zeta` and `gain` both above 0).
    pub fn is_on(&self) -> bool {
        self.zeta > 0.0 && self.gain > 0.0
    }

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
            sigma: 0.3162,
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
    #[serde(with = "point_tuple")]
    pub start: Point2<f64>,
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
            start: Point2::new(60.0, -40.0),
            heading: std::f64::consts::FRAC_PI_2,
            speed: 1.0,
            max_turn_rate: Some(1.0),
            turn_time_constant_s: Some(1.0),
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

/// Everything the world needs, plus the fixed control step. The default is the world of
/// `presets/default.ron`.
#[derive(Debug, Clone, PartialEq)]
pub struct WorldConfig {
    /// The search area.
    pub area: Area,
    /// The odor source.
    pub source: SourceConfig,
    /// The wind field.
    pub wind: WindConfig,
    /// The boundary noise.
    pub noise: NoiseConfig,
    /// The puffs.
    pub plume: PlumeConfig,
    /// The robot.
    pub robot: RobotConfig,
    /// The chemical sensor.
    pub sensor: SensorConfig,
    /// Control step (s).
    pub dt: f64,
    /// A recorded plume the chemical sensor reads instead of the puffs (and the anemometer,
    /// where the movie records wind); `None`: the filament plume.
    pub movie: Option<super::movie::MovieConfig>,
}

impl Default for WorldConfig {
    fn default() -> Self {
        Self {
            area: Area::default(),
            source: SourceConfig::default(),
            wind: WindConfig::default(),
            noise: NoiseConfig::default(),
            plume: PlumeConfig::default(),
            robot: RobotConfig::default(),
            sensor: SensorConfig::default(),
            dt: 0.1,
            movie: None,
        }
    }
}
