//! The world: wind, plume and robot advanced together by a fixed control step, fully
//! determined by a seed. The wind and the plume draw from their own random streams, so the
//! same seed gives the same plume whatever the robot does.

use nalgebra::Point2;
use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use super::config::WorldConfig;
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
    cfg: WorldConfig,
    /// Control steps since the robot started; warm-up does not count. Time is derived from it
    /// so it does not drift by repeated addition.
    steps: u64,
    wind: WindField,
    plume: Plume,
    robot: Robot,
    wind_rng: Xoshiro256PlusPlus,
    plume_rng: Xoshiro256PlusPlus,
}

impl World {
    /// A world at rest (wind at U0 everywhere, no puffs, robot at its start).
    pub fn new(cfg: Checked<WorldConfig>, seed: u64) -> Self {
        let cfg = cfg.into_inner();
        let wind_rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut plume_rng = wind_rng.clone();
        plume_rng.jump();
        Self {
            wind: WindField::new(&cfg.area, &cfg.wind, &cfg.noise),
            plume: Plume::new(&cfg.plume, &cfg.source),
            robot: Robot::new(&cfg.robot),
            steps: 0,
            cfg,
            wind_rng,
            plume_rng,
        }
    }

    /// The configuration it was built from.
    pub fn config(&self) -> &WorldConfig {
        &self.cfg
    }
    /// Time since the robot started (s).
    pub fn time_s(&self) -> f64 {
        self.steps as f64 * self.cfg.dt
    }
    /// The wind field.
    pub fn wind(&self) -> &WindField {
        &self.wind
    }
    /// The live puffs.
    pub fn plume(&self) -> &Plume {
        &self.plume
    }
    /// The robot.
    pub fn robot(&self) -> &Robot {
        &self.robot
    }

    /// Advances wind and plume only, `seconds` (s) in control steps, leaving the robot and the
    /// clock where they are: lets the plume develop before a search starts.
    pub fn warm_up(&mut self, seconds: f64) {
        let steps = (seconds / self.cfg.dt).round().max(0.0) as usize;
        for _ in 0..steps {
            self.advance_environment();
        }
    }

    /// Advances wind and plume by one control step (the clock and the robot stay).
    pub fn advance_environment(&mut self) {
        let dt = self.cfg.dt;
        self.wind.update(dt, &mut self.wind_rng);
        self.plume
            .update(dt, &self.wind, &self.cfg.area, &mut self.plume_rng);
    }

    /// One control step: the wind and the plume advance by dt, then the robot turns by `psi_c`
    /// (rad, positive clockwise) and moves. Returns the distance the robot moved (m).
    pub fn step(&mut self, psi_c: f64) -> f64 {
        self.advance_environment();
        let d = self.robot.step(psi_c, self.cfg.dt, &self.cfg.area);
        self.steps += 1;
        d
    }

    /// What the robot's sensors read now.
    pub fn sense(&self) -> Readings {
        let r = &self.robot;
        let rho = self
            .plume
            .concentration_at(&r.position)
            .min(self.cfg.sensor.max_reading);
        Readings {
            t: self.time_s(),
            rho,
            wind: self.wind.at(&r.position),
            position: r.position,
            psi: r.psi,
            detected: rho > self.cfg.sensor.threshold,
        }
    }

    /// Concentration at any point (concentration units).
    pub fn concentration_at(&self, p: &Point2<f64>) -> f64 {
        self.plume.concentration_at(p)
    }

    /// Fills `picture` with the current puffs.
    pub fn picture(&self, picture: &mut Picture, weighting: Weighting) {
        picture.splat(&self.plume, weighting);
    }

    /// Distance from the robot to the source (m).
    pub fn distance_to_source(&self) -> f64 {
        distance(&self.robot.position, &self.cfg.source.position)
    }
}
