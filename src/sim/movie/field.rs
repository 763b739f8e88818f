//! A movie as the world's plume: its clock advanced with the world's, the two frames around
//! the current time held, and concentration (and wind, where the movie has it) sampled at any
//! point: bilinear between pixel centres, linear between frames, zero outside the movie.

use std::sync::{Arc, OnceLock};

use nalgebra::{Point2, Vector2};

use super::config::{EndPolicy, MovieConfig};
use super::opened::Movie;
use super::source::{Var, WindLayout};
use super::tiles::Tiling;

/// One frame of one variable, each tile read when a point in it is first sampled.
#[derive(Debug, Clone)]
struct Lazy {
    var: Var,
    k: usize,
    tiling: Tiling,
    tiles: Box<[OnceLock<Arc<[f32]>>]>,
}

impl Lazy {
    fn new(movie: &Movie, var: Var, k: usize) -> Self {
        let tiling = movie.tiling(var);
        Self {
            var,
            k,
            tiling,
            tiles: (0..tiling.count()).map(|_| OnceLock::new()).collect(),
        }
    }

    /// Pixel (row `i`, column `j`); a tile that cannot be read reads zero, and the first
    /// such failure is kept in `failure`.
    fn value(&self, movie: &Movie, i: usize, j: usize, failure: &OnceLock<String>) -> f64 {
        let (n, at) = self.tiling.locate(i, j);
        let Some(slot) = self.tiles.get(n) else {
            return 0.0;
        };
        let tile = slot.get_or_init(|| {
            movie.tile(self.var, self.k, n).unwrap_or_else(|e| {
                let _ = failure.set(e.to_string());
                Arc::from([])
            })
        });
        tile.get(at).map_or(0.0, |&x| f64::from(x))
    }
}

/// Two frames of one variable.
type Frames = [Lazy; 2];

/// The frames around one instant and the weight of the later one.
#[derive(Debug, Clone)]
struct Pair {
    k: (usize, usize),
    w: f64,
    conc: Frames,
    wind: Option<[Frames; 2]>,
}

impl Pair {
    /// Frame `k` of `var` as this pair holds it, with the tiles it has read.
    fn reuse(&self, var: Var, k: usize) -> Option<Lazy> {
        let frames = match var {
            Var::Concentration => &self.conc,
            Var::WindU => &self.wind.as_ref()?[0],
            Var::WindV => &self.wind.as_ref()?[1],
        };
        frames.iter().find(|f| f.k == k).cloned()
    }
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
    /// A tile that could not be read while sampling.
    late_failure: OnceLock<String>,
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
            late_failure: OnceLock::new(),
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
        (self.failure.as_deref()).or(self.late_failure.get().map(String::as_str))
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
        let old = self.pair.take();
        let frame = |var: Var, k: usize| {
            (old.as_ref().and_then(|p| p.reuse(var, k)))
                .unwrap_or_else(|| Lazy::new(&movie, var, k))
        };
        let both = |var: Var| [frame(var, k0), frame(var, k1)];
        let wind = match movie.wind() {
            WindLayout::None => None,
            _ => Some([both(Var::WindU), both(Var::WindV)]),
        };
        self.pair = Some(Pair {
            k: (k0, k1),
            w,
            conc: both(Var::Concentration),
            wind,
        });
    }

    /// The movie's concentration at `p` (m), times `scale` (concentration units).
    pub fn concentration_at(&self, p: &Point2<f64>) -> f64 {
        let (Some(pair), Some(movie)) = (&self.pair, &self.movie) else {
            return 0.0;
        };
        let (gx, gy) = (p.x / self.cfg.m_per_unit, p.y / self.cfg.m_per_unit);
        let g = movie.grid();
        let at = |f: &Lazy| g.sample_with(gx, gy, |i, j| f.value(movie, i, j, &self.late_failure));
        let a = at(&pair.conc[0]);
        let b = if pair.w > 0.0 { at(&pair.conc[1]) } else { a };
        self.cfg.scale * (a * (1.0 - pair.w) + b * pair.w)
    }

    /// The movie's wind at `p` (m/s), if it records one.
    pub fn wind_at(&self, p: &Point2<f64>) -> Option<Vector2<f64>> {
        let (pair, movie) = (self.pair.as_ref()?, self.movie.as_ref()?);
        let [u, v] = pair.wind.as_ref()?;
        let g = movie.grid();
        let (gx, gy) = (p.x / self.cfg.m_per_unit, p.y / self.cfg.m_per_unit);
        let fail = &self.late_failure;
        let at = |f: &Frames| {
            let one = |frame: &Lazy| match movie.wind() {
                WindLayout::Uniform => frame.value(movie, 0, 0, fail),
                _ => g.sample_with(gx, gy, |i, j| frame.value(movie, i, j, fail)),
            };
            one(&f[0]) * (1.0 - pair.w) + one(&f[1]) * pair.w
        };
        Some(Vector2::new(at(u), at(v)))
    }
}
