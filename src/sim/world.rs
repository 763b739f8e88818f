//! The world: one [`Environment`] (wind and plume) and one robot advanced together by a fixed
//! control step, fully determined by a seed. The wind and the plume draw from their own random
//! streams, so the same seed gives the same plume whatever the robot does.

use nalgebra::Point2;

use super::config::WorldConfig;
use super::environment::Environment;
use super::geom::distance;
use super::picture::{Picture, Weighting};
use super::plume::Plume;
use super::robot::{Readings, Robot};
use super::wind::WindField;
use crate::base::Checked;

/// The simulated world of one seed.
///
/// ```
/// use anfis_osl::base::Validate;
/// use anfis_osl::sim::{World, WorldConfig};
///
/// // The default configuration is presets/default.ron's world (U0 = (0.4, 0) m/s).
/// let mut world = World::new(WorldConfig::default().check()?, 7);
/// world.warm_up(60.0);
/// assert!(world.plume().len() > 100, "ten puffs a second for a minute");
/// world.step(0.0); // drive straight on for one control step
/// let r = world.sense();
/// assert!((r.t - 0.1).abs() < 1e-12);
/// assert!(r.wind_speed() > 0.0);
/// # Ok::<(), anfis_osl::base::FieldErrors>(())
/// ```
#[derive(Debug, Clone)]
pub struct World {
    env: Environment,
    robot: Robot,
    /// Control steps since the robot started; warm-up does not count. Time is derived from it
    /// so it does not drift by repeated addition.
    steps: u64,
}

impl World {
    /// A world at rest (wind at U0 everywhere, no puffs, robot at its start).
    pub fn new(cfg: Checked<WorldConfig>, seed: u64) -> Self {
        Self {
            robot: Robot::new(&cfg.robot),
            env: Environment::new(cfg, seed),
            steps: 0,
        }
    }

    /// The configuration it was built from.
    pub fn config(&self) -> &WorldConfig {
        self.env.config()
    }
    /// Time since the robot started (s).
    pub fn time_s(&self) -> f64 {
        self.steps as f64 * self.env.config().dt
    }
    /// The wind and the plume.
    pub fn environment(&self) -> &Environment {
        &self.env
    }
    /// The wind field.
    pub fn wind(&self) -> &WindField {
        self.env.wind()
    }
    /// The live puffs.
    pub fn plume(&self) -> &Plume {
        self.env.plume()
    }
    /// The robot.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// Advances wind and plume only, `seconds` (s) in control steps, leaving the robot and the
    /// clock where they are: lets the plume develop before a search starts.
    pub fn warm_up(&mut self, seconds: f64) {
        self.env.warm_up(seconds);
    }

    /// Advances wind and plume by one control step (the clock and the robot stay).
    pub fn advance_environment(&mut self) {
        self.env.advance();
    }

    /// One control step: the wind and the plume advance by dt, then the robot turns by `psi_c`
    /// (rad, positive clockwise) and moves. Returns the distance the robot moved (m).
    pub fn step(&mut self, psi_c: f64) -> f64 {
        self.env.advance();
        let cfg = self.env.config();
        let d = self.robot.step(psi_c, cfg.dt, &cfg.area);
        self.steps += 1;
        d
    }

    /// What the robot's sensors read now.
    pub fn sense(&self) -> Readings {
        self.env.sense(&self.robot, self.time_s())
    }

    /// Concentration at any point (concentration units).
    pub fn concentration_at(&self, p: &Point2<f64>) -> f64 {
        self.env.concentration_at(p)
    }

    /// Fills `picture` with the current puffs.
    pub fn picture(&self, picture: &mut Picture, weighting: Weighting) {
        self.env.picture(picture, weighting);
    }

    /// Distance from the robot to the source (m).
    pub fn distance_to_source(&self) -> f64 {
        distance(&self.robot.position, &self.env.config().source.position)
    }
}
