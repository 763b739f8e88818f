//! The infotaxis navigator's belief over source cells (see `infotaxis`): the detection
//! likelihood built on the mean plume, the Bayes update, and the expected entropy after a move.
//!
//! **Likelihood.** In the frame of the measured mean wind (unit vector `a` downwind, `n` to
//! its left), a source at cell c seen from a point q lies X = (q - c).a downwind and
//! Y = (q - c).n across. A detection is a puff within reach of the sensor, so, as in
//! Vergassola et al.'s hit model, the chance of one in a window is 1 - exp(-Lambda), Lambda the
//! expected number of puffs within reach during the window. The puffs of method.md section 3
//! pass at U with n / U of them per metre along the wind, their centres Gaussian across it
//! with variance s^2 = near_m^2 + spread_m X (spread_m = sigma^2 / U, the closed form's
//! dispersion; the puffs' own size is folded into near_m and the reach d). Within reach at
//! some time of a window of T seconds is the area pi d^2 plus the strip 2 d U T the air
//! carries past, so at the instantaneous plume's centre Lambda = n (pi d^2 / U + 2 d T) /
//! (sqrt(2 pi) s). The wind's meander sweeps that plume from side to side, which over a
//! search widens it to w^2 = s^2 + (meander X)^2 (meander: the measured wind direction's
//! spread) and spreads its puffs over that width:
//!
//! Lambda(X, Y) = h / w exp(-Y^2 / (2 w^2)),   h = n (pi d^2 / U + 2 d T) / sqrt(2 pi),
//!
//! for X > 0; upwind of the source (X <= 0) only its near field, with w = near_m and
//! X^2 + Y^2 in the exponent. In slow, dense plumes Lambda is large and the chance is a
//! plateau across the plume; in fast, sparse ones it is small and the chance Gaussian
//! (docs/navigators.md compares both with `plume-stats --window`). A detection is then
//! eps + (1 - eps) (1 - exp(-Lambda)) likely: eps stands for detections the model cannot
//! explain (gusts, a plume bent by the wind's history). Cells farther than 5 w across (5
//! near_m upwind) count as out of the plume, so a window costs the cells of the plume's cone,
//! not the whole map, beyond a cheap test per cell.
//!
//! **Expected entropy** after moving to q, Vergassola et al. (2007): with probability P_f
//! (the belief within the capture radius of q) the search ends, entropy 0; otherwise the
//! robot detects or not, and the belief's entropy becomes that of the posterior. Written with
//! the unnormalised posteriors P_j f_j (f = the likelihood of the outcome), the expectation is
//! sum over outcomes of Z ln Z - sum_j P_j f_j (ln P_j + ln f_j), Z = sum_j P_j f_j, over the
//! cells outside the capture disk; the cells outside the cone share f = eps (or 1 - eps) and
//! enter through the belief's total sums, so a candidate costs one pass of cheap tests.

use std::f64::consts::PI;

use nalgebra::{Point2, Vector2};

use super::cells::{Cells, argmax};
use crate::sim::Area;
use crate::sim::geom::distance;

/// The mean-plume detection likelihood of one decision window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PlumeLikelihood {
    /// Downwind unit vector of the measured mean wind.
    pub along: Vector2<f64>,
    /// h: the expected puffs within reach in one window at the centre of a plume 1 m wide
    /// (m; the module's documentation).
    pub hits_m: f64,
    /// Probability of a detection the model cannot explain.
    pub eps: f64,
    /// The plume's width at the source, and the near field's radius (m).
    pub near_m: f64,
    /// The puffs' crosswind variance per metre downwind (m^2 / m).
    pub spread_m: f64,
    /// The meander's angular spread (rad): the width grows by (meander X)^2.
    pub meander: f64,
    /// Exponent on a window's likelihood in the update (1: windows independent; below 1: the
    /// evidence of consecutive windows, which see the same meander, counted partly).
    pub evidence: f64,
}

impl PlumeLikelihood {
    /// h for a plume of `rate_hz` puffs per second in a wind of `speed` (m/s), a sensor
    /// reach of `reach_m` (m) and windows of `window_s` (s).
    pub fn hits(rate_hz: f64, speed: f64, reach_m: f64, window_s: f64) -> f64 {
        rate_hz * (PI * reach_m * reach_m / speed + 2.0 * reach_m * window_s) / (2.0 * PI).sqrt()
    }

    /// Expected puffs within reach in one window at offset (x downwind, y across) from a
    /// source (m): Lambda; 0 beyond 5 widths.
    #[inline]
    pub fn lambda(&self, x: f64, y: f64) -> f64 {
        let n2 = self.near_m * self.near_m;
        if x <= 0.0 {
            let d2 = x * x + y * y;
            if d2 > 25.0 * n2 {
                return 0.0;
            }
            return self.hits_m / self.near_m * (-0.5 * d2 / n2).exp();
        }
        let mx = self.meander * x;
        let w2 = n2 + self.spread_m * x + mx * mx;
        if y * y > 25.0 * w2 {
            return 0.0;
        }
        self.hits_m / w2.sqrt() * (-0.5 * y * y / w2).exp()
    }

    /// Probability of a detection in one window at offset (x downwind, y across) from a
    /// source (m), without the unexplained part eps: 1 - exp(-Lambda).
    #[inline]
    pub fn plume(&self, x: f64, y: f64) -> f64 {
        -(-self.lambda(x, y)).exp_m1()
    }

    /// The offset (downwind, across) of point `q` from cell centre `c` (m).
    #[inline]
    fn offset(&self, q: &Point2<f64>, cx: f64, cy: f64) -> (f64, f64) {
        let (dx, dy) = (q.x - cx, q.y - cy);
        let a = &self.along;
        (dx * a.x + dy * a.y, dy * a.x - dx * a.y)
    }
}

/// The belief: a probability per cell that the source lies there.
#[derive(Debug, Clone)]
pub struct Belief {
    /// The cells over the area.
    pub cells: Cells,
    /// Probabilities, row-major by y, summing to 1.
    pub p: Vec<f64>,
    /// ln p per cell (0 where p = 0) and sum p: refreshed by `prepare`.
    ln_p: Vec<f64>,
    total: f64,
}

/// x ln x, 0 at 0.
#[inline]
fn xlnx(x: f64) -> f64 {
    if x > 0.0 { x * x.ln() } else { 0.0 }
}

impl Belief {
    /// A uniform prior over `area` in cells of `cell_m` (m).
    pub fn uniform(area: &Area, cell_m: f64) -> Self {
        let cells = Cells::over(area, cell_m);
        Self {
            cells,
            p: cells.uniform(),
            ln_p: vec![0.0; cells.len()],
            total: 1.0,
        }
    }

    /// Centre of cell `k` (m).
    #[inline]
    pub fn centre(&self, k: usize) -> Point2<f64> {
        self.cells.centre(k)
    }

    /// The most probable cell.
    pub fn argmax(&self) -> usize {
        argmax(&self.p)
    }

    /// Probability within `radius` (m) of a point.
    pub fn mass_near(&self, at: &Point2<f64>, radius: f64) -> f64 {
        self.cells
            .mass_where(&self.p, |c| distance(c, at) <= radius)
    }

    /// Entropy of the belief (nats).
    pub fn entropy(&self) -> f64 {
        -self.p.iter().map(|&v| xlnx(v)).sum::<f64>()
    }

    /// The Bayes update for one window observed at `robot`: every cell times the likelihood
    /// of what was seen (a detection or none), then mixed with `mix` of the uniform belief
    /// (a source the model has all but ruled out is never ruled out for good) and normalised.
    pub fn update(&mut self, robot: &Point2<f64>, lik: &PlumeLikelihood, detected: bool, mix: f64) {
        let eps = lik.eps;
        // Cells outside the cone keep their share: their factor (eps, or 1 - eps) is the one
        // the others are divided by.
        let outside = if detected { eps } else { 1.0 - eps };
        let b = lik.evidence;
        for k in 0..self.p.len() {
            let c = self.centre(k);
            let (x, y) = lik.offset(robot, c.x, c.y);
            let m = lik.plume(x, y);
            if m > 0.0 {
                let mu = eps + (1.0 - eps) * m;
                let f = if detected { mu } else { 1.0 - mu } / outside;
                self.p[k] *= if b == 1.0 { f } else { f.powf(b) };
            }
        }
        let sum: f64 = self.p.iter().sum();
        let n = self.p.len() as f64;
        if sum > 0.0 && sum.is_finite() {
            let (keep, add) = ((1.0 - mix) / sum, mix / n);
            self.p.iter_mut().for_each(|v| *v = *v * keep + add);
        } else {
            self.p.iter_mut().for_each(|v| *v = 1.0 / n);
        }
    }

    /// The source is not within `radius` (m) of `at`: the robot is there and has not found
    /// it. Those cells are set to 0 and the rest renormalised (back to uniform if nothing is
    /// left).
    pub fn rule_out_near(&mut self, at: &Point2<f64>, radius: f64) {
        let mut removed = 0.0;
        let cells = self.cells;
        for k in cells.disk(at, radius) {
            removed += self.p[k];
            self.p[k] = 0.0;
        }
        if removed > 0.0 {
            self.normalise();
        }
    }

    /// Zeroes the cells downwind of `at` (along the unit vector `downwind`) and renormalises
    /// (the upwind prior, `InfotaxisParams::upwind_prior`).
    pub fn keep_upwind_of(&mut self, at: &Point2<f64>, downwind: &nalgebra::Vector2<f64>) {
        for k in 0..self.p.len() {
            let c = self.centre(k);
            if (c - at).dot(downwind) > 0.0 {
                self.p[k] = 0.0;
            }
        }
        self.normalise();
    }

    /// Scales the belief to sum 1; uniform when nothing (or nothing finite) is left.
    fn normalise(&mut self) {
        let sum: f64 = self.p.iter().sum();
        if sum > 0.0 && sum.is_finite() {
            self.p.iter_mut().for_each(|v| *v /= sum);
        } else {
            let n = self.p.len() as f64;
            self.p.iter_mut().for_each(|v| *v = 1.0 / n);
        }
    }

    /// Refreshes ln p and sum p: call after an update, before [`Belief::outcomes`].
    // `!(v > 0)`: NaN gets 0, as in `if v > 0 { ln v } else { 0 }`.
    #[allow(clippy::neg_cmp_op_on_partial_ord)]
    pub fn prepare(&mut self) {
        vmath::ln_into(&self.p, &mut self.ln_p);
        let mut t = 0.0;
        for (l, &v) in self.ln_p.iter_mut().zip(&self.p) {
            if !(v > 0.0) {
                *l = 0.0;
            }
            t += v;
        }
        self.total = t;
    }
}

/// The outcomes of a move (see [`Belief::outcomes`]); index 0 is a detection, 1 none.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcomes {
    /// Probability that the move ends the search (the source within the capture radius).
    pub found: f64,
    /// Probability of each observation without the search ending (with `found`, they sum to 1).
    pub chance: [f64; 2],
    /// Entropy of the belief after each observation (nats).
    pub entropy: [f64; 2],
    /// Mean distance from the point to the source under that belief (m).
    pub distance_m: [f64; 2],
}

impl Outcomes {
    /// The expected entropy (nats): each observation's chance times the entropy after it (a
    /// search that ends counts 0).
    pub fn expected_entropy(&self) -> f64 {
        self.chance[0] * self.entropy[0] + self.chance[1] * self.entropy[1]
    }

    /// The expected space-aware objective of Loisy & Eloy (2022),
    /// J = log2(D / cell + 2^(H - 1) - 1/2), H in bits, J = 0 once the source is found: the
    /// entropy's "volume" of the cells still possible, plus the mean distance to them.
    pub fn space_aware(&self, cell_m: f64) -> f64 {
        (0..2)
            .map(|o| {
                let h_bits = self.entropy[o] / std::f64::consts::LN_2;
                let j = (self.distance_m[o] / cell_m + (h_bits - 1.0).exp2() - 0.5)
                    .max(1e-12)
                    .log2();
                self.chance[o] * j
            })
            .sum()
    }
}

/// The circular standard deviation (rad) of directions whose unit vectors average to a vector
/// of length `r` (in [0, 1]): sqrt(-2 ln r); pi for no common direction at all.
pub fn circular_std(r: f64) -> f64 {
    if r <= 0.0 {
        PI
    } else {
        (-2.0 * r.min(1.0).ln()).sqrt().min(PI)
    }
}

mod libm_tables;
mod outcomes;
mod reference;
mod select;
mod totals;
pub(crate) mod vmath;

#[cfg(test)]
mod tests;
