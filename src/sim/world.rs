//! The world: wind, plume and robot advanced together by a fixed control step, fully
//! determined by a seed. The wind and the plume draw from their own random streams, so the
//! same seed gives the same plume whatever the robot does.

use rand::SeedableRng;
use rand_xoshiro::Xoshiro256PlusPlus;

use super::config::{FieldError, WorldConfig};
use super::picture::{Picture, Weighting};
use super::plume::Plume;
use super::robot::{Readings, Robot};
use super::wind::WindField;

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
    pub fn new(cfg: WorldConfig, seed: u64) -> Result<Self, Vec<FieldError>> {
        let errors = cfg.validate();
        if !errors.is_empty() {
            return Err(errors);
        }
        let wind_rng = Xoshiro256PlusPlus::seed_from_u64(seed);
        let mut plume_rng = wind_rng.clone();
        plume_rng.jump();
        Ok(Self {
            wind: WindField::new(&cfg.area, &cfg.wind, &cfg.noise),
            plume: Plume::new(&cfg.plume, &cfg.source),
            robot: Robot::new(&cfg.robot),
            steps: 0,
            cfg,
            wind_rng,
            plume_rng,
        })
    }

    pub fn config(&self) -> &WorldConfig {
        &self.cfg
    }
    /// Time since the robot started (s).
    pub fn time_s(&self) -> f64 {
        self.steps as f64 * self.cfg.dt
    }
    pub fn wind(&self) -> &WindField {
        &self.wind
    }
    pub fn plume(&self) -> &Plume {
        &self.plume
    }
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
            .concentration_at(r.x, r.y)
            .min(self.cfg.sensor.max_reading);
        let (u_x, u_y) = self.wind.at(r.x, r.y);
        Readings {
            t: self.time_s(),
            rho,
            u: u_x.hypot(u_y),
            phi: u_y.atan2(u_x),
            u_x,
            u_y,
            x: r.x,
            y: r.y,
            psi: r.psi,
            detected: rho > self.cfg.sensor.threshold,
        }
    }

    /// Concentration at any point (concentration units).
    pub fn concentration_at(&self, x: f64, y: f64) -> f64 {
        self.plume.concentration_at(x, y)
    }

    /// Fills `picture` with the current puffs.
    pub fn picture(&self, picture: &mut Picture, weighting: Weighting) {
        picture.splat(&self.plume, weighting);
    }

    /// Distance from the robot to the source (m).
    pub fn distance_to_source(&self) -> f64 {
        (self.robot.x - self.cfg.source.x).hypot(self.robot.y - self.cfg.source.y)
    }
}
