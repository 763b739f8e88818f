//! The Bayesian navigator's source probability map and its update (see `bayes`): each
//! back-traced release point is a separable Gaussian that touches only the cells within
//! 3 sigma of its centre, so an update costs O(releases x window), not O(cells x releases).

use std::f64::consts::PI;

use nalgebra::Point2;

use super::cells::{Cells, argmax};
use super::infotaxis_belief::vmath::exp_into;
use super::ln_1p::ln_1p_into;
use crate::sim::Area;
use crate::sim::geom::distance;

/// The source probability map.
#[derive(Debug, Clone)]
pub struct SourceMap {
    /// The cells over the area.
    pub cells: Cells,
    /// Probabilities, row-major by y, summing to 1.
    pub p: Vec<f64>,
    /// Scratch: sum over releases of ln(1 - q_ij), and the cells it touched.
    log_miss: Vec<f64>,
    touched: Vec<usize>,
    wx: Vec<f64>,
    wy: Vec<f64>,
    /// Scratch: -q of a release's window, then ln(1 - q), row by row (in the update's last
    /// pass: the touched cells' sums, then their exponentials).
    neg_q: Vec<f64>,
    ln_miss: Vec<f64>,
}

impl SourceMap {
    /// A uniform prior over `area` in cells of `cell_m` (m).
    pub fn uniform(area: &Area, cell_m: f64) -> Self {
        let cells = Cells::over(area, cell_m);
        Self {
            cells,
            p: cells.uniform(),
            log_miss: vec![0.0; cells.len()],
            touched: Vec::new(),
            wx: Vec::new(),
            wy: Vec::new(),
            neg_q: Vec::new(),
            ln_miss: Vec::new(),
        }
    }

    /// Centre of cell `k` (m).
    pub fn centre(&self, k: usize) -> Point2<f64> {
        self.cells.centre(k)
    }

    /// The most probable cell (its index).
    pub fn argmax(&self) -> usize {
        argmax(&self.p)
    }

    /// Probability of the cells whose centres satisfy `pred`.
    pub fn mass_where(&self, pred: impl Fn(&Point2<f64>) -> bool) -> f64 {
        self.cells.mass_where(&self.p, pred)
    }

    /// Probability within `radius` (m) of a point.
    pub fn mass_near(&self, at: &Point2<f64>, radius: f64) -> f64 {
        self.mass_where(|c| distance(c, at) <= radius)
    }

    fn clear_near(&mut self, at: &Point2<f64>, radius: f64, factor: f64) {
        let cells = self.cells;
        for k in cells.disk(at, radius) {
            self.p[k] *= factor;
        }
    }

    /// Adds ln(1 - q) for one back-traced release N(c, s2 I) to the touched cells.
    fn add_release(&mut self, c: &Point2<f64>, s2: f64) {
        let (cx, cy) = (c.x, c.y);
        let s = s2.sqrt();
        let g = self.cells;
        let c = g.cell_m;
        let Some(i0) = gauss_1d(cx, s, g.x_min, c, g.nx, &mut self.wx) else {
            return;
        };
        let Some(j0) = gauss_1d(cy, s, g.y_min, c, g.ny, &mut self.wy) else {
            return;
        };
        let area = c * c;
        // The window's ln(1 - q) at once (four at a time: `ln_1p`), then added cell by cell
        // in the same order as one at a time.
        let w = self.wx.len().max(1);
        self.neg_q.resize(w * self.wy.len(), 0.0);
        for (row, &gy) in self.neg_q.chunks_exact_mut(w).zip(&self.wy) {
            for (v, &gx) in row.iter_mut().zip(&self.wx) {
                *v = -(area * gx * gy).min(0.999_999);
            }
        }
        self.ln_miss.resize(self.neg_q.len(), 0.0);
        ln_1p_into(&self.neg_q, &mut self.ln_miss);
        for (dj, ln_row) in self.ln_miss.chunks_exact(w).enumerate() {
            let row = (j0 + dj) * g.nx + i0;
            for (di, &l) in ln_row.iter().enumerate() {
                let k = row + di;
                if self.log_miss[k] == 0.0 {
                    self.touched.push(k);
                }
                self.log_miss[k] += l;
            }
        }
    }

    /// The Bayes update for one observation at `robot`; `releases` are back-traced release
    /// points (m) with their variances (m^2); without a detection, cells within `clear_radius`
    /// (m) of the robot are also multiplied by 1 - mu.
    pub fn update(
        &mut self,
        detected: bool,
        robot: &Point2<f64>,
        releases: &[(Point2<f64>, f64)],
        mu: f64,
        eps: f64,
        clear_radius: f64,
    ) {
        for (at, s2) in releases {
            self.add_release(at, *s2);
        }
        if !detected && clear_radius > 0.0 {
            self.clear_near(robot, clear_radius, 1.0 - mu);
        }
        if detected {
            // Untouched cells have alpha = 0: factor eps. Scale everything by eps once, then fix
            // the touched cells up to (mu alpha + eps).
            for v in &mut self.p {
                *v *= eps;
            }
        }
        // exp of every touched cell's sum at once (four at a time: `vmath`), then the update.
        self.neg_q.clear();
        self.neg_q
            .extend(self.touched.iter().map(|&k| self.log_miss[k]));
        self.ln_miss.resize(self.neg_q.len(), 0.0);
        exp_into(&self.neg_q, &mut self.ln_miss);
        for (&k, &miss) in self.touched.iter().zip(&self.ln_miss) {
            // A cell listed twice (a sum back at 0) is reset by its first visit: exp(0) = 1.
            let miss = if self.log_miss[k] == 0.0 { 1.0 } else { miss };
            let alpha = 1.0 - miss;
            self.p[k] *= if detected {
                (mu * alpha + eps) / eps
            } else {
                1.0 - mu * alpha
            };
            self.log_miss[k] = 0.0;
        }
        self.touched.clear();
        let sum: f64 = self.p.iter().sum();
        if sum > 0.0 && sum.is_finite() {
            let inv = 1.0 / sum;
            self.p.iter_mut().for_each(|v| *v *= inv);
        } else {
            let u = 1.0 / self.p.len() as f64;
            self.p.iter_mut().for_each(|v| *v = u);
        }
    }
}

/// The normal density along one axis, sampled at the centres of the cells within 3 s of `c`:
/// fills `out` with the 1-D densities (1/m) and returns the first cell index.
fn gauss_1d(c: f64, s: f64, origin: f64, cell: f64, n: usize, out: &mut Vec<f64>) -> Option<usize> {
    out.clear();
    let lo = ((c - 3.0 * s - origin) / cell).floor();
    let hi = ((c + 3.0 * s - origin) / cell).floor();
    if hi < 0.0 || lo >= n as f64 {
        return None;
    }
    let (lo, hi) = (lo.max(0.0) as usize, (hi as usize).min(n - 1));
    let norm = 1.0 / ((2.0 * PI).sqrt() * s);
    for i in lo..=hi {
        let d = origin + (i as f64 + 0.5) * cell - c;
        out.push(norm * (-0.5 * d * d / (s * s)).exp());
    }
    Some(lo)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map() -> SourceMap {
        SourceMap::uniform(&Area::default(), 1.0)
    }

    fn mass(map: &SourceMap, pred: impl Fn(f64, f64) -> bool) -> f64 {
        map.mass_where(|c| pred(c.x, c.y))
    }

    #[test]
    fn non_detection_clears_the_robots_neighbourhood() {
        let mut map = map();
        let near = |m: &SourceMap| mass(m, |x, y| (x - 30.0).hypot(y) < 2.0);
        let before = near(&map);
        map.update(false, &Point2::new(30.0, 0.0), &[], 0.95, 0.05, 3.0);
        assert!(near(&map) < 0.1 * before);
        assert!((map.p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_detection_favours_the_back_traced_cells() {
        let mut map = map();
        let before = map.mass_near(&Point2::new(40.0, 0.0), 2.0);
        map.update(
            true,
            &Point2::new(50.0, 0.0),
            &[(Point2::new(40.0, 0.0), 4.0)],
            0.95,
            0.05,
            3.0,
        );
        let k = map.argmax();
        let c = map.centre(k);
        let (x, y) = (c.x, c.y);
        assert!(
            (x - 40.0).abs() <= 0.5 && y.abs() <= 0.5,
            "peak at the release point, got ({x}, {y})"
        );
        assert!((map.p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        // The peak cell's alpha is 1 / (2 pi 4) = 0.04: its factor (0.95 alpha + 0.05) is 1.76
        // times that of an untouched cell (0.05).
        let after = map.mass_near(&Point2::new(40.0, 0.0), 2.0);
        assert!(
            after > 1.4 * before && after < 1.8 * before,
            "{before} -> {after}"
        );
    }
}
