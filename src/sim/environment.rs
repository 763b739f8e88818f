//! The environment: wind and plume advanced by a fixed control step, fully determined by a
//! seed, and what a robot's sensors read in it. It knows no robot: the wind and the plume draw
//! from their own random streams, so one environment can serve any number of robots (the
//! searches of one seed run in lockstep against it), and a [`World`](super::World) is one
//! environment with one robot.

use nalgebra::{Point2, Vector2};

use super::config::WorldConfig;
use super::movie::{MovieField, open_shared};
use super::picture::{Picture, Weighting};
use super::plume::Plume;
use super::robot::{Readings, Robot};
use super::wind::WindField;
use crate::base::{Allow, Checked, Stream, StreamRng};

/// Wind and plume of one seed.
///
/// ```
/// use anfis_osl::base::Validate;
/// use anfis_osl::sim::{Environment, Robot, WorldConfig};
///
/// let cfg = WorldConfig::default().check()?;
/// let mut env = Environment::new(cfg.clone(), 7);
/// env.warm_up(30.0);
/// // Two robots read the same plume, each at its own position.
/// let a = Robot::new(&cfg.robot);
/// let mut b = a.clone();
/// b.position.x = 30.0;
/// let (ra, rb) = (env.sense(&a, 0.0), env.sense(&b, 0.0));
/// assert_eq!(ra.rho, env.concentration_at(&a.position).min(cfg.sensor.max_reading));
/// assert_ne!(ra.position, rb.position);
/// # Ok::<(), anfis_osl::base::FieldErrors>(())
/// ```
#[derive(Debug, Clone)]
pub struct Environment {
    cfg: WorldConfig,
    wind: WindField,
    plume: Plume,
    wind_rng: StreamRng,
    plume_rng: StreamRng,
    /// The recorded plume the sensor reads instead of the puffs, when the configuration
    /// names one (the puffs then stay empty).
    movie: Option<MovieField>,
}

impl Environment {
    /// An environment at rest (wind at U0 everywhere, no puffs).
    pub fn new(cfg: Checked<WorldConfig>, seed: u64) -> Self {
        let cfg = cfg.into_inner();
        let (wind_rng, plume_rng) = (Stream::Wind.of(seed), Stream::Plume.of(seed));
        // A checked configuration's movie was opened by its check; this is the same `Arc`.
        let movie = cfg
            .movie
            .as_ref()
            .map(|m| match open_shared(&m.path, Allow::flag(false)) {
                Ok(movie) => MovieField::new(movie, m.clone()),
                Err(e) => MovieField::failed(m.clone(), e.to_string()),
            });
        Self {
            movie,
            wind: WindField::new(&cfg.area, &cfg.wind, &cfg.noise),
            plume: Plume::new(&cfg.plume, &cfg.source),
            cfg,
            wind_rng,
            plume_rng,
        }
    }

    /// The configuration it was built from (its robot part is only a default for worlds).
    pub fn config(&self) -> &WorldConfig {
        &self.cfg
    }
    /// The wind field.
    pub fn wind(&self) -> &WindField {
        &self.wind
    }
    /// The live puffs.
    pub fn plume(&self) -> &Plume {
        &self.plume
    }

    /// Advances wind and plume `seconds` (s) in control steps: lets the plume develop before a
    /// search starts.
    pub fn warm_up(&mut self, seconds: f64) {
        let steps = (seconds / self.cfg.dt).round().max(0.0) as usize;
        for _ in 0..steps {
            self.advance();
        }
    }

    /// Advances wind and plume by one control step.
    pub fn advance(&mut self) {
        let dt = self.cfg.dt;
        self.wind.update(dt, &mut self.wind_rng);
        match &mut self.movie {
            None => self
                .plume
                .update(dt, &self.wind, &self.cfg.area, &mut self.plume_rng),
            Some(m) => m.advance(dt),
        }
    }

    /// [`Environment::advance`] with the puffs stepped by the scalar loop the vector step
    /// replaced, one puff after another: the same state to the bit, slower. For the
    /// benchmark that times the two side by side (`cargo bench --bench sim`) and the tests.
    #[doc(hidden)]
    pub fn advance_scalar_reference(&mut self) {
        let dt = self.cfg.dt;
        self.wind.update(dt, &mut self.wind_rng);
        match &mut self.movie {
            None => {
                self.plume
                    .update_reference(dt, &self.wind, &self.cfg.area, &mut self.plume_rng)
            }
            Some(m) => m.advance(dt),
        }
    }

    /// The recorded plume, when the world plays one.
    pub fn movie(&self) -> Option<&MovieField> {
        self.movie.as_ref()
    }

    /// What `robot`'s sensors read now; `t` is the search's clock (s).
    pub fn sense(&self, robot: &Robot, t: f64) -> Readings {
        let rho = self
            .concentration_at(&robot.position)
            .min(self.cfg.sensor.max_reading);
        Readings {
            t,
            rho,
            wind: self.sense_wind(&robot.position),
            position: robot.position,
            psi: robot.psi,
            detected: rho > self.cfg.sensor.threshold,
        }
    }

    /// What the anemometer reads at `p` (m/s): the movie's wind where it records one, else
    /// the wind field's.
    pub fn sense_wind(&self, p: &Point2<f64>) -> Vector2<f64> {
        self.movie
            .as_ref()
            .and_then(|m| m.wind_at(p))
            .unwrap_or_else(|| self.wind.at(p))
    }

    /// Concentration at any point (concentration units).
    pub fn concentration_at(&self, p: &Point2<f64>) -> f64 {
        match &self.movie {
            None => self.plume.concentration_at(p),
            Some(m) => m.concentration_at(p),
        }
    }

    /// Fills `picture` with the current puffs, or the movie's frame sampled at the cells'
    /// centres (either weighting: a movie records concentration, not puffs).
    pub fn picture(&self, picture: &mut Picture, weighting: Weighting) {
        match &self.movie {
            None => picture.splat(&self.plume, weighting),
            Some(m) => {
                let g = picture.grid;
                let (w, h) = (g.cell_w(), g.cell_h());
                for j in 0..g.ny {
                    for i in 0..g.nx {
                        let p = Point2::new(
                            g.x_min + (i as f64 + 0.5) * w,
                            g.y_min + (j as f64 + 0.5) * h,
                        );
                        picture.values[j * g.nx + i] = m.concentration_at(&p);
                    }
                }
            }
        }
    }
}
