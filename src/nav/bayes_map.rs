//! The Bayesian navigator's source probability map and its update (see `bayes`): each
//! back-traced release point is a separable Gaussian that touches only the cells within
//! 3 sigma of its centre, so an update costs O(releases x window), not O(cells x releases).

use std::f64::consts::PI;

/// The source probability map.
#[derive(Debug, Clone)]
pub struct SourceMap {
    pub x_min: f64,
    pub y_min: f64,
    pub cell_m: f64,
    pub nx: usize,
    pub ny: usize,
    /// Probabilities, row-major by y, summing to 1.
    pub p: Vec<f64>,
    /// Scratch: sum over releases of ln(1 - q_ij), and the cells it touched.
    log_miss: Vec<f64>,
    touched: Vec<usize>,
    wx: Vec<f64>,
    wy: Vec<f64>,
}

impl SourceMap {
    pub fn uniform(x_min: f64, x_max: f64, y_min: f64, y_max: f64, cell_m: f64) -> Self {
        let nx = ((x_max - x_min) / cell_m).ceil().max(1.0) as usize;
        let ny = ((y_max - y_min) / cell_m).ceil().max(1.0) as usize;
        let n = nx * ny;
        Self {
            x_min,
            y_min,
            cell_m,
            nx,
            ny,
            p: vec![1.0 / n as f64; n],
            log_miss: vec![0.0; n],
            touched: Vec::new(),
            wx: Vec::new(),
            wy: Vec::new(),
        }
    }

    /// Centre of cell `k` (m).
    pub fn centre(&self, k: usize) -> (f64, f64) {
        let (i, j) = (k % self.nx, k / self.nx);
        (
            self.x_min + (i as f64 + 0.5) * self.cell_m,
            self.y_min + (j as f64 + 0.5) * self.cell_m,
        )
    }

    /// The most probable cell (its index).
    pub fn argmax(&self) -> usize {
        let mut best = 0;
        for (k, &v) in self.p.iter().enumerate() {
            if v > self.p[best] {
                best = k;
            }
        }
        best
    }

    /// Probability within `radius` (m) of a point.
    pub fn mass_near(&self, x: f64, y: f64, radius: f64) -> f64 {
        (0..self.p.len())
            .filter(|&k| {
                let c = self.centre(k);
                (c.0 - x).hypot(c.1 - y) <= radius
            })
            .map(|k| self.p[k])
            .sum()
    }

    fn clear_near(&mut self, (x, y): (f64, f64), radius: f64, factor: f64) {
        let c = self.cell_m;
        let i0 = (((x - radius - self.x_min) / c).floor().max(0.0) as usize).min(self.nx - 1);
        let i1 = (((x + radius - self.x_min) / c).floor().max(0.0) as usize).min(self.nx - 1);
        let j0 = (((y - radius - self.y_min) / c).floor().max(0.0) as usize).min(self.ny - 1);
        let j1 = (((y + radius - self.y_min) / c).floor().max(0.0) as usize).min(self.ny - 1);
        for j in j0..=j1 {
            for i in i0..=i1 {
                let k = j * self.nx + i;
                let (cx, cy) = self.centre(k);
                if (cx - x).hypot(cy - y) <= radius {
                    self.p[k] *= factor;
                }
            }
        }
    }

    /// Adds ln(1 - q) for one back-traced release N((cx, cy), s2 I) to the touched cells.
    fn add_release(&mut self, cx: f64, cy: f64, s2: f64) {
        let s = s2.sqrt();
        let c = self.cell_m;
        let Some(i0) = gauss_1d(cx, s, self.x_min, c, self.nx, &mut self.wx) else {
            return;
        };
        let Some(j0) = gauss_1d(cy, s, self.y_min, c, self.ny, &mut self.wy) else {
            return;
        };
        let area = c * c;
        for (dj, &gy) in self.wy.iter().enumerate() {
            let row = (j0 + dj) * self.nx + i0;
            for (di, &gx) in self.wx.iter().enumerate() {
                let k = row + di;
                let q = (area * gx * gy).min(0.999_999);
                if self.log_miss[k] == 0.0 {
                    self.touched.push(k);
                }
                self.log_miss[k] += (-q).ln_1p();
            }
        }
    }

    /// The Bayes update for one observation at `robot`; `releases` are (x, y, variance) of
    /// back-traced release points; without a detection, cells within `clear_radius` of the
    /// robot are also multiplied by 1 - mu.
    pub fn update(
        &mut self,
        detected: bool,
        robot: (f64, f64),
        releases: &[(f64, f64, f64)],
        mu: f64,
        eps: f64,
        clear_radius: f64,
    ) {
        for &(x, y, s2) in releases {
            self.add_release(x, y, s2);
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
        for &k in &self.touched {
            let alpha = 1.0 - self.log_miss[k].exp();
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

    fn mass(map: &SourceMap, pred: impl Fn(f64, f64) -> bool) -> f64 {
        (0..map.p.len())
            .filter(|&k| pred(map.centre(k).0, map.centre(k).1))
            .map(|k| map.p[k])
            .sum()
    }

    #[test]
    fn non_detection_clears_the_robots_neighbourhood() {
        let mut map = SourceMap::uniform(0.0, 100.0, -50.0, 50.0, 1.0);
        let near = |m: &SourceMap| mass(m, |x, y| (x - 30.0).hypot(y) < 2.0);
        let before = near(&map);
        map.update(false, (30.0, 0.0), &[], 0.95, 0.05, 3.0);
        assert!(near(&map) < 0.1 * before);
        assert!((map.p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    }

    #[test]
    fn a_detection_favours_the_back_traced_cells() {
        let mut map = SourceMap::uniform(0.0, 100.0, -50.0, 50.0, 1.0);
        let before = map.mass_near(40.0, 0.0, 2.0);
        map.update(true, (50.0, 0.0), &[(40.0, 0.0, 4.0)], 0.95, 0.05, 3.0);
        let k = map.argmax();
        let (x, y) = map.centre(k);
        assert!(
            (x - 40.0).abs() <= 0.5 && y.abs() <= 0.5,
            "peak at the release point, got ({x}, {y})"
        );
        assert!((map.p.iter().sum::<f64>() - 1.0).abs() < 1e-12);
        // The peak cell's alpha is 1 / (2 pi 4) = 0.04: its factor (0.95 alpha + 0.05) is 1.76
        // times that of an untouched cell (0.05).
        let after = map.mass_near(40.0, 0.0, 2.0);
        assert!(
            after > 1.4 * before && after < 1.8 * before,
            "{before} -> {after}"
        );
    }
}
