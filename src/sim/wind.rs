//! The wind field (Farrell 2002; pompy's `WindModel`): (u, v) on a grid of interior nodes that
//! span the area edge to edge plus one ring of boundary nodes. Boundary corners get the mean
//! wind plus coloured noise, edges are linear between their corners, and the interior follows
//! du/dt = -u du/dx - v du/dy + (Kx/2) d2u/dx2 + (Ky/2) d2u/dy2 (and likewise v) by explicit
//! Euler with centred differences. Off-grid values are bilinear.

use nalgebra::{Point2, Vector2};
use rand::Rng;

use super::config::{Area, NoiseConfig, WindConfig};
use super::noise::ColouredNoise;
use super::substeps::{speed_bound, substeps, substeps_per_s};

/// The wind on its grid, with the boundary noise that drives it.
#[derive(Debug, Clone)]
pub struct WindField {
    /// Nodes per axis including the boundary ring: interior + 2.
    nx: usize,
    ny: usize,
    /// Node spacing (m).
    dx: f64,
    dy: f64,
    /// Position of node (0, 0), the lower-left boundary corner (m).
    x0: f64,
    y0: f64,
    u0: Vector2<f64>,
    k_x: f64,
    k_y: f64,
    /// Row-major by y: index = j * nx + i.
    u: Vec<f64>,
    v: Vec<f64>,
    du: Vec<f64>,
    dv: Vec<f64>,
    noise: ColouredNoise,
    /// Sub-steps per call of `update`, so the explicit scheme stays stable for any dt.
    substeps_per_s: f64,
    /// The square of the speed (m^2/s^2) past which a node is held (`HELD_SPEED_FACTOR` times
    /// the speed the sub-steps are sized for); infinite without noise, where the field stays
    /// uniform.
    held_speed_sq: f64,
    /// Set once a node has been held at the speed cap.
    held: bool,
}

/// A wind field's grid borrowed for bilinear lookups: what [`WindField::at`] reads, laid open
/// so that the puffs' step can look up several puffs at once with the same operations.
#[derive(Debug, Clone, Copy)]
pub(crate) struct WindLookup<'a> {
    /// Nodes per axis including the boundary ring.
    pub nx: usize,
    pub ny: usize,
    /// Node spacing (m).
    pub dx: f64,
    pub dy: f64,
    /// Position of node (0, 0) (m).
    pub x0: f64,
    pub y0: f64,
    /// Row-major by y (m/s).
    pub u: &'a [f64],
    pub v: &'a [f64],
}

impl WindLookup<'_> {
    /// Wind (u, v) at (x, y) (m, m/s), bilinear between nodes; points beyond the boundary
    /// ring take the nearest ring value. The one scalar definition: the puffs' vector step
    /// is tested against it to the bit.
    #[inline(always)]
    pub fn at(&self, x: f64, y: f64) -> (f64, f64) {
        let fx = ((x - self.x0) / self.dx).clamp(0.0, (self.nx - 1) as f64);
        let fy = ((y - self.y0) / self.dy).clamp(0.0, (self.ny - 1) as f64);
        let i = (fx as usize).min(self.nx - 2);
        let j = (fy as usize).min(self.ny - 2);
        let (tx, ty) = (fx - i as f64, fy - j as f64);
        let c = j * self.nx + i;
        let n = self.nx;
        let lerp2 = |f: &[f64]| {
            let bottom = f[c] + tx * (f[c + 1] - f[c]);
            let top = f[c + n] + tx * (f[c + n + 1] - f[c + n]);
            bottom + ty * (top - bottom)
        };
        (lerp2(self.u), lerp2(self.v))
    }
}

/// A node faster than this multiple of the speed the sub-steps were sized for is held at it.
/// Centred differences overshoot at high cell Peclet numbers (|u| dx / (K/2) well above 2, as
/// with paper-test5's noise), and an overshoot can feed itself until the field is infinite,
/// then NaN (paper-test5 seeds 43 and 53 within 600 s). The other seeds probed stay well
/// below this multiple (docs/simulator.md, "Limits").
const HELD_SPEED_FACTOR: f64 = 2.0;

impl WindField {
    /// The field at rest: U0 at every node, the noise filters at zero.
    pub fn new(area: &Area, cfg: &WindConfig, noise: &NoiseConfig) -> Self {
        let (ix, iy) = cfg.nodes;
        let dx = area.width() / (ix - 1) as f64;
        let dy = area.height() / (iy - 1) as f64;
        let (nx, ny) = (ix + 2, iy + 2);
        let cells = nx * ny;
        let substeps_per_s = substeps_per_s(area, cfg, noise);
        let held_speed_sq = if noise.is_on() {
            (HELD_SPEED_FACTOR * speed_bound(cfg, noise)).powi(2)
        } else {
            f64::INFINITY
        };
        Self {
            nx,
            ny,
            dx,
            dy,
            x0: area.x_min - dx,
            y0: area.y_min - dy,
            u0: cfg.u0,
            k_x: cfg.k_x,
            k_y: cfg.k_y,
            u: vec![cfg.u0.x; cells],
            v: vec![cfg.u0.y; cells],
            du: vec![0.0; cells],
            dv: vec![0.0; cells],
            noise: ColouredNoise::new(noise, 8),
            substeps_per_s,
            held_speed_sq,
            held: false,
        }
    }

    /// Sub-steps one control step of `dt` (s) takes (what the cost estimate counts).
    pub fn substeps_per_step(&self, dt: f64) -> f64 {
        substeps(dt, self.substeps_per_s)
    }

    /// Advances the field by `dt` (s), in as many equal sub-steps as stability needs.
    pub(crate) fn update<R: Rng + ?Sized>(&mut self, dt: f64, rng: &mut R) {
        let n = substeps(dt, self.substeps_per_s) as usize;
        let h = dt / n as f64;
        for _ in 0..n {
            self.apply_boundary();
            self.noise.update(h, rng);
            self.euler_interior(h);
        }
    }

    /// Whether a node has been held at the speed cap (`HELD_SPEED_FACTOR`): the field left
    /// the range where the explicit scheme follows the flow, and what it shows since is not
    /// the preset's physics (docs/simulator.md, "Limits").
    pub fn was_held(&self) -> bool {
        self.held
    }

    /// Corners: U0 + noise (channels: u at 4 corners, then v); edges: linear between corners.
    fn apply_boundary(&mut self) {
        let o = self.noise.output();
        let (nx, ny) = (self.nx, self.ny);
        let corners = |base: f64, c: &[f64]| [base + c[0], base + c[1], base + c[2], base + c[3]];
        let cu = corners(self.u0.x, &o[0..4]);
        let cv = corners(self.u0.y, &o[4..8]);
        // Corner order: (x_min, y_min), (x_max, y_min), (x_min, y_max), (x_max, y_max).
        for (field, c) in [(&mut self.u, cu), (&mut self.v, cv)] {
            for i in 0..nx {
                let s = i as f64 / (nx - 1) as f64;
                field[i] = c[0] + s * (c[1] - c[0]);
                field[(ny - 1) * nx + i] = c[2] + s * (c[3] - c[2]);
            }
            for j in 0..ny {
                let s = j as f64 / (ny - 1) as f64;
                field[j * nx] = c[0] + s * (c[2] - c[0]);
                field[j * nx + nx - 1] = c[1] + s * (c[3] - c[1]);
            }
        }
    }

    fn euler_interior(&mut self, h: f64) {
        let (nx, ny) = (self.nx, self.ny);
        let (ax, ay) = (0.5 / self.dx, 0.5 / self.dy);
        let (kx, ky) = (
            0.5 * self.k_x / (self.dx * self.dx),
            0.5 * self.k_y / (self.dy * self.dy),
        );
        let (u, v) = (&self.u, &self.v);
        for j in 1..ny - 1 {
            for i in 1..nx - 1 {
                let c = j * nx + i;
                let (e, w, n, s) = (c + 1, c - 1, c + nx, c - nx);
                let (uc, vc) = (u[c], v[c]);
                self.du[c] = -uc * (u[e] - u[w]) * ax - vc * (u[n] - u[s]) * ay
                    + kx * (u[e] + u[w] - 2.0 * uc)
                    + ky * (u[n] + u[s] - 2.0 * uc);
                self.dv[c] = -uc * (v[e] - v[w]) * ax - vc * (v[n] - v[s]) * ay
                    + kx * (v[e] + v[w] - 2.0 * vc)
                    + ky * (v[n] + v[s] - 2.0 * vc);
            }
        }
        let mut over = false;
        let max_sq = self.held_speed_sq;
        for j in 1..ny - 1 {
            for c in j * nx + 1..j * nx + nx - 1 {
                let (u, v) = (self.u[c] + h * self.du[c], self.v[c] + h * self.dv[c]);
                // (`|`, not `||`: a branch-free test keeps the loop vectorized.)
                over |= u * u + v * v > max_sq;
                self.u[c] = u;
                self.v[c] = v;
            }
        }
        if over {
            self.hold(max_sq);
        }
    }

    /// Holds every interior node faster than sqrt(`max_sq`) (m/s) at that speed, its
    /// direction kept, so that the field stays finite whatever the preset
    /// (`HELD_SPEED_FACTOR`).
    #[cold]
    fn hold(&mut self, max_sq: f64) {
        self.held = true;
        for j in 1..self.ny - 1 {
            for c in j * self.nx + 1..j * self.nx + self.nx - 1 {
                let sq = self.u[c] * self.u[c] + self.v[c] * self.v[c];
                if sq > max_sq {
                    let f = (max_sq / sq).sqrt();
                    self.u[c] *= f;
                    self.v[c] *= f;
                }
            }
        }
    }

    /// Wind (u, v) at a point (m/s), bilinear between nodes; points beyond the boundary ring
    /// take the nearest ring value.
    #[inline]
    pub fn at(&self, p: &Point2<f64>) -> Vector2<f64> {
        let (u, v) = self.at_xy(p.x, p.y);
        Vector2::new(u, v)
    }

    /// [`WindField::at`] on scalars: a pair of floats travels in registers where a nalgebra
    /// vector would not.
    #[inline(always)]
    pub(crate) fn at_xy(&self, x: f64, y: f64) -> (f64, f64) {
        self.lookup().at(x, y)
    }

    /// The grid as the puffs' step reads it (`super::puff_step`): its geometry and both
    /// components, borrowed.
    #[inline(always)]
    pub(crate) fn lookup(&self) -> WindLookup<'_> {
        WindLookup {
            nx: self.nx,
            ny: self.ny,
            dx: self.dx,
            dy: self.dy,
            x0: self.x0,
            y0: self.y0,
            u: &self.u,
            v: &self.v,
        }
    }

    /// Interior node positions (m) and their wind (m/s), for drawing and statistics.
    pub fn interior_nodes(&self) -> impl Iterator<Item = (Point2<f64>, Vector2<f64>)> + '_ {
        (1..self.ny - 1).flat_map(move |j| {
            (1..self.nx - 1).map(move |i| {
                let c = j * self.nx + i;
                (
                    Point2::new(self.x0 + i as f64 * self.dx, self.y0 + j as f64 * self.dy),
                    Vector2::new(self.u[c], self.v[c]),
                )
            })
        })
    }

    /// Mean wind over the interior nodes (m/s).
    pub fn interior_mean(&self) -> Vector2<f64> {
        let (mut sum, mut n) = (Vector2::zeros(), 0.0);
        for (_, w) in self.interior_nodes() {
            sum += w;
            n += 1.0;
        }
        sum / n
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_xoshiro::Xoshiro256PlusPlus;

    fn field(noise: NoiseConfig) -> WindField {
        WindField::new(
            &Area::default(),
            &WindConfig {
                u0: Vector2::new(1.0, 0.2),
                ..WindConfig::default()
            },
            &noise,
        )
    }

    #[test]
    fn steady_without_noise() {
        let mut w = field(NoiseConfig {
            zeta: 0.0,
            ..NoiseConfig::default()
        });
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(3);
        for _ in 0..500 {
            w.update(0.1, &mut rng);
        }
        for (x, y) in [(0.0, -50.0), (37.3, 12.9), (100.0, 50.0), (-3.0, 70.0)] {
            let at = w.at(&Point2::new(x, y));
            let (u, v) = (at.x, at.y);
            assert!(
                (u - 1.0).abs() < 1e-12 && (v - 0.2).abs() < 1e-12,
                "({x},{y}) -> ({u},{v})"
            );
        }
    }

    #[test]
    fn bilinear_reproduces_a_linear_field() {
        let mut w = field(NoiseConfig {
            zeta: 0.0,
            ..NoiseConfig::default()
        });
        let (nx, ny) = (w.nx, w.ny);
        for j in 0..ny {
            for i in 0..nx {
                let (x, y) = (w.x0 + i as f64 * w.dx, w.y0 + j as f64 * w.dy);
                w.u[j * nx + i] = 0.5 + 0.01 * x - 0.02 * y;
                w.v[j * nx + i] = 0.03 * y;
            }
        }
        for (x, y) in [(12.5, -7.25), (99.9, 49.0), (0.1, 0.0)] {
            let at = w.at(&Point2::new(x, y));
            let (u, v) = (at.x, at.y);
            assert!((u - (0.5 + 0.01 * x - 0.02 * y)).abs() < 1e-12);
            assert!((v - 0.03 * y).abs() < 1e-12);
        }
    }

    #[test]
    fn stiff_noise_filters_stay_stable() {
        // An overdamped corner filter (z = 50) is stiff: 1 s steps must be sub-stepped for it.
        for (damping, bandwidth) in [(50.0, 0.2), (0.01, 5.0), (1.0, 20.0)] {
            let mut w = field(NoiseConfig {
                zeta: 3.0,
                gain: 0.5,
                damping,
                bandwidth,
            });
            let mut rng = Xoshiro256PlusPlus::seed_from_u64(4);
            for _ in 0..300 {
                w.update(1.0, &mut rng);
            }
            assert!(
                w.interior_nodes()
                    .all(|(_, v)| v.x.is_finite() && v.x.abs() < 1e3 && v.y.abs() < 1e3),
                "z {damping}, w {bandwidth}"
            );
        }
    }

    #[test]
    fn large_steps_stay_stable() {
        let noise = NoiseConfig {
            zeta: 5.0,
            gain: 0.5,
            ..NoiseConfig::default()
        };
        let mut w = field(noise);
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(9);
        for _ in 0..200 {
            w.update(2.0, &mut rng);
        }
        assert!(
            w.interior_nodes()
                .all(|(_, w)| w.x.abs() < 50.0 && w.y.abs() < 50.0)
        );
    }
}
