//! A movie as the world's plume: its clock advanced with the world's, the two frames around
//! the current time held, and concentration (and wind, where the movie has it) sampled at any
//! point: bilinear between pixel centres, linear between frames, zero outside the movie.

use std::sync::Arc;

use nalgebra::{Point2, Vector2};

use super::config::{EndPolicy, MovieConfig};
use super::opened::Movie;
use super::source::{Var, WindLayout};

/// Two frames of one variable.
type Frames = (Arc<[f32]>, Arc<[f32]>);

/// The frames around one instant and the weight of the later one.
#[derive(Debug, Clone)]
struct Pair {
    k: (usize, usize),
    w: f64,
    conc: (Arc<[f32]>, Arc<[f32]>),
    wind: Option<[Frames; 2]>,
}

/// A movie played as a plume.
#[derive(Debug, Clone)]
pub struct MovieField {
    movie: Option<Arc<Movie>>,
    cfg: MovieConfig,
    /// The world's time since it was made (s), warm-up included: `base_s + steps * dt`, so
    /// it does not drift by repeated addition of a constant step.
    t_s: f64,
    base_s: f64,
    dt: f64,
    steps: u64,
    pair: Option<Pair>,
    ended: bool,
    failure: Option<String>,
}

impl MovieField {
    /// The movie at the world's time 0 (its frame at `cfg.time_offset_s`).
    pub fn new(movie: Arc<Movie>, cfg: MovieConfig) -> Self {
        let mut f = Self::at_start(Some(movie), cfg, None);
        f.load();
        f
    }

    /// A movie that could not be opened (a checked configuration's movie removed since its
    /// check): it reads zero and reports `failure`.
    pub fn failed(cfg: MovieConfig, why: String) -> Self {
        Self::at_start(None, cfg, Some(why))
    }

    /// At time 0, nothing loaded.
    fn at_start(movie: Option<Arc<Movie>>, cfg: MovieConfig, failure: Option<String>) -> Self {
        Self {
            movie,
            cfg,
            t_s: 0.0,
            base_s: 0.0,
            dt: 0.0,
            steps: 0,
            pair: None,
            ended: false,
            failure,
        }
    }

    /// The movie (`None` when it could not be opened).
    pub fn movie(&self) -> Option<&Arc<Movie>> {
        self.movie.as_ref()
    }
    /// Its settings.
    pub fn config(&self) -> &MovieConfig {
        &self.cfg
    }
    /// The movie's clock (s): the world's time plus the offset, before the end policy.
    pub fn movie_time_s(&self) -> f64 {
        self.t_s + self.cfg.time_offset_s
    }
    /// Whether the movie has run out under the `end` policy (the episode should end).
    pub fn ended(&self) -> bool {
        self.ended
    }
    /// A frame that could not be read after the movie was opened (the file changed under
    /// it): the search reads zero from then on, and should be stopped.
    pub fn failure(&self) -> Option<&str> {
        self.failure.as_deref()
    }
    /// The frames and the later one's weight at the current time.
    pub fn frames(&self) -> Option<((usize, usize), f64)> {
        self.pair.as_ref().map(|p| (p.k, p.w))
    }

    /// Advances the clock by `dt` (s) and loads the frames around the new time.
    pub fn advance(&mut self, dt: f64) {
        if dt != self.dt {
            (self.base_s, self.dt, self.steps) = (self.t_s, dt, 0);
        }
        self.steps += 1;
        self.t_s = self.base_s + self.steps as f64 * dt;
        self.load();
    }

    /// The frame position at the current time under the end policy: frames k0, k1 and the
    /// weight of k1.
    fn position(&mut self, movie: &Movie) -> (usize, usize, f64) {
        let g = movie.grid();
        let n = g.frames;
        let s = (self.movie_time_s() * g.fps).max(0.0);
        // A clock on a frame, but for rounding (0.1 s steps are not exact in binary), shows
        // that frame alone.
        let s = if (s - s.round()).abs() < 1e-9 {
            s.round()
        } else {
            s
        };
        let last = (n - 1) as f64;
        match self.cfg.end {
            EndPolicy::Loop => {
                let s = s.rem_euclid(n as f64);
                let k0 = (s.floor() as usize).min(n - 1);
                (k0, (k0 + 1) % n, s - k0 as f64)
            }
            EndPolicy::Hold | EndPolicy::End => {
                if self.cfg.end == EndPolicy::End && s > last {
                    self.ended = true;
                }
                let s = s.min(last);
                let k0 = s.floor() as usize;
                ((k0), (k0 + 1).min(n - 1), s - k0 as f64)
            }
        }
    }

    fn load(&mut self) {
        let Some(movie) = self.movie.clone() else {
            return;
        };
        let (k0, k1, w) = self.position(&movie);
        if let Some(p) = &mut self.pair
            && p.k == (k0, k1)
        {
            p.w = w;
            return;
        }
        let m = &movie;
        let both = |var: Var| Ok::<_, super::MovieError>((m.frame(var, k0)?, m.frame(var, k1)?));
        let read = (|| {
            let conc = both(Var::Concentration)?;
            let wind = match m.wind() {
                WindLayout::None => None,
                _ => Some([both(Var::WindU)?, both(Var::WindV)?]),
            };
            Ok::<_, super::MovieError>(Pair {
                k: (k0, k1),
                w,
                conc,
                wind,
            })
        })();
        match read {
            Ok(p) => self.pair = Some(p),
            Err(e) => {
                self.failure.get_or_insert_with(|| e.to_string());
                self.pair = None;
            }
        }
    }

    /// The movie's concentration at `p` (m), times `scale` (concentration units).
    pub fn concentration_at(&self, p: &Point2<f64>) -> f64 {
        let (Some(pair), Some(movie)) = (&self.pair, &self.movie) else {
            return 0.0;
        };
        let (gx, gy) = (p.x / self.cfg.m_per_unit, p.y / self.cfg.m_per_unit);
        let g = movie.grid();
        let a = g.sample(&pair.conc.0, gx, gy);
        let b = if pair.w > 0.0 {
            g.sample(&pair.conc.1, gx, gy)
        } else {
            a
        };
        self.cfg.scale * (a * (1.0 - pair.w) + b * pair.w)
    }

    /// The movie's wind at `p` (m/s), if it records one.
    pub fn wind_at(&self, p: &Point2<f64>) -> Option<Vector2<f64>> {
        let (pair, movie) = (self.pair.as_ref()?, self.movie.as_ref()?);
        let [u, v] = pair.wind.as_ref()?;
        let g = movie.grid();
        let (gx, gy) = (p.x / self.cfg.m_per_unit, p.y / self.cfg.m_per_unit);
        let at = |f: &Frames| {
            let one = |frame: &[f32]| match movie.wind() {
                WindLayout::Uniform => frame.first().map_or(0.0, |&x| f64::from(x)),
                _ => g.sample(frame, gx, gy),
            };
            one(&f.0) * (1.0 - pair.w) + one(&f.1) * pair.w
        };
        Some(Vector2::new(at(u), at(v)))
    }
}
