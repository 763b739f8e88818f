//! Puffs (filaments) after Farrell 2002 / pompy's `PlumeModel`: Poisson release at the source,
//! advection by the local wind plus a dt-independent centre-relative random walk, growth of the
//! squared radius, removal at the border, and the concentration they make at a point.

use nalgebra::Point2;
use rand::Rng;
use rand_distr::{Distribution, Poisson, StandardNormal};

use super::config::{Area, PlumeConfig, SourceConfig};
use super::kernel::{TWO_PI_POW_1_5, contribution};
use super::normals::NormalPairs;
use super::puff_index::{Drift, IndexCache, PuffIndex};
use super::puff_step;
use super::puff_walk::Walk;
use super::wind::WindField;

/// A spatial index over a plume's puffs as they are now, built once: what benchmarks measure
/// (a plume keeps its own, carried from state to state).
#[derive(Debug, Clone)]
pub struct PlumeIndex(PuffIndex);

impl PlumeIndex {
    /// Indexes `plume`'s puffs.
    pub fn new(plume: &Plume) -> Self {
        Self(PuffIndex::build(&plume.xs, &plume.ys, &plume.r2s))
    }

    /// The concentration at `p` of `plume`, the plume indexed (concentration units): equal to
    /// [`Plume::concentration_direct`] to the bit.
    pub fn concentration_at(&self, plume: &Plume, p: &Point2<f64>) -> f64 {
        self.0
            .sum(p.x, p.y, Drift::NONE, &plume.xs, &plume.ys, &plume.r2s)
            * plume.cfg.q
            / TWO_PI_POW_1_5
    }
}

/// The live puffs, stored as columns for speed (m, m, m^2).
#[derive(Debug, Clone)]
pub struct Plume {
    pub(crate) xs: Vec<f64>,
    pub(crate) ys: Vec<f64>,
    pub(crate) r2s: Vec<f64>,
    cfg: PlumeConfig,
    source: Point2<f64>,
    /// The release distribution, cached with the mean (puffs per step) it was built for.
    release: Option<(f64, Poisson<f64>)>,
    release_rate: f64,
    /// The spatial index over the puffs, built on demand.
    index: IndexCache,
    /// The random walk's normals of the step under way (scratch).
    normals: NormalPairs,
}

/// One puff: its centre (m) and squared radius (m^2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Puff {
    /// Centre (m).
    pub position: Point2<f64>,
    /// Squared radius r^2 (m^2).
    pub r2: f64,
}

impl Plume {
    /// No puffs yet; releases at `source`.
    pub fn new(cfg: &PlumeConfig, source: &SourceConfig) -> Self {
        Self {
            xs: Vec::new(),
            ys: Vec::new(),
            r2s: Vec::new(),
            cfg: cfg.clone(),
            source: source.position,
            release: None,
            release_rate: source.release_rate,
            index: IndexCache::default(),
            normals: NormalPairs::default(),
        }
    }

    /// Live puffs.
    pub fn len(&self) -> usize {
        self.xs.len()
    }

    /// Whether no puff is alive.
    pub fn is_empty(&self) -> bool {
        self.xs.is_empty()
    }

    /// The puffs' parameters.
    pub fn config(&self) -> &PlumeConfig {
        &self.cfg
    }

    /// Adds a puff (for pictures and tests of a chosen configuration; the cap does not apply).
    pub fn add(&mut self, puff: Puff) {
        self.index.next_state(false);
        self.xs.push(puff.position.x);
        self.ys.push(puff.position.y);
        self.r2s.push(puff.r2);
    }

    /// Every live puff, oldest first.
    pub fn puffs(&self) -> impl Iterator<Item = Puff> + '_ {
        (0..self.xs.len()).map(|k| Puff {
            position: Point2::new(self.xs[k], self.ys[k]),
            r2: self.r2s[k],
        })
    }

    /// One step of `dt` (s): release, move, grow, remove those outside `area`. The normals
    /// of the random walk are drawn first, two a puff in the puffs' order, then the puffs
    /// move several at a time and the columns close up over those that left, in one pass
    /// (`super::puff_step`).
    pub(crate) fn update<R: Rng + ?Sized>(
        &mut self,
        dt: f64,
        wind: &WindField,
        area: &Area,
        rng: &mut R,
    ) {
        self.release_puffs(dt, rng);
        let n = self.xs.len();
        self.normals.draw(n, rng);
        let walk = Walk {
            dt,
            spread: self.cfg.sigma * dt.sqrt(),
            grow: self.cfg.growth * dt,
        };
        let (xs, ys, r2s) = (&mut self.xs, &mut self.ys, &mut self.r2s);
        let keep = puff_step::advance(xs, ys, r2s, &self.normals, &wind.lookup(), area, &walk);
        self.index.next_state(keep < n);
        self.xs.truncate(keep);
        self.ys.truncate(keep);
        self.r2s.truncate(keep);
    }

    /// [`Plume::update`] as it was written before the columns were stepped several puffs at
    /// a time: one puff after another, its two normals drawn as it moves. The reference the
    /// tests pin the step to, and what `cargo bench --bench sim` times beside it.
    pub(crate) fn update_reference<R: Rng + ?Sized>(
        &mut self,
        dt: f64,
        wind: &WindField,
        area: &Area,
        rng: &mut R,
    ) {
        self.release_puffs(dt, rng);
        let spread = self.cfg.sigma * dt.sqrt();
        let grow = self.cfg.growth * dt;
        let mut keep = 0;
        for k in 0..self.xs.len() {
            let (x, y) = (self.xs[k], self.ys[k]);
            let (u, v) = wind.at_xy(x, y);
            let nx: f64 = StandardNormal.sample(rng);
            let ny: f64 = StandardNormal.sample(rng);
            let (x, y) = (x + u * dt + spread * nx, y + v * dt + spread * ny);
            if x >= area.x_min && x <= area.x_max && y >= area.y_min && y <= area.y_max {
                self.xs[keep] = x;
                self.ys[keep] = y;
                self.r2s[keep] = self.r2s[k] + grow;
                keep += 1;
            }
        }
        self.index.next_state(keep < self.xs.len());
        self.xs.truncate(keep);
        self.ys.truncate(keep);
        self.r2s.truncate(keep);
    }

    fn release_puffs<R: Rng + ?Sized>(&mut self, dt: f64, rng: &mut R) {
        let mean = self.release_rate * dt;
        if mean <= 0.0 {
            return;
        }
        let dist = match self.release {
            Some((m, d)) if m == mean => d,
            _ => match Poisson::new(mean) {
                Ok(d) => self.release.insert((mean, d)).1,
                Err(_) => return,
            },
        };
        let n = dist.sample(rng) as usize;
        let room = self.cfg.max_puffs.saturating_sub(self.xs.len());
        for _ in 0..n.min(room) {
            self.xs.push(self.source.x);
            self.ys.push(self.source.y);
            self.r2s.push(self.cfg.r0_sq);
        }
    }

    /// Concentration at `p`: sum of Q / ((2 pi)^(3/2) r^3) exp(-d^2 / (2 r^2)) over puffs
    /// (the plane through the puff centres of 3-D Gaussian puffs; concentration units).
    /// Many puffs queried more than once are summed through a spatial index, to the same value.
    pub fn concentration_at(&self, p: &Point2<f64>) -> f64 {
        let c = self
            .index
            .sum(p.x, p.y, &self.xs, &self.ys, &self.r2s)
            .unwrap_or_else(|| self.direct_sum(p));
        c * self.cfg.q / TWO_PI_POW_1_5
    }

    /// The concentration at `p` summed over every puff, without the index (concentration
    /// units): the reference the index is tested against.
    pub fn concentration_direct(&self, p: &Point2<f64>) -> f64 {
        self.direct_sum(p) * self.cfg.q / TWO_PI_POW_1_5
    }

    fn direct_sum(&self, p: &Point2<f64>) -> f64 {
        let (x, y) = (p.x, p.y);
        let mut c = 0.0;
        for k in 0..self.xs.len() {
            if let Some(v) = contribution(x, y, self.xs[k], self.ys[k], self.r2s[k]) {
                c += v;
            }
        }
        c
    }
}
