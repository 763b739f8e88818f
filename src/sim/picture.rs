//! Concentration pictures for drawing: each puff's Gaussian is integrated exactly over the
//! cells within 3 r of its centre (separable, by erf at the cell edges) and renormalised so the
//! puff's whole weight lands in the picture. Cost O(puffs x cells a puff touches), never
//! O(cells x puffs): puffs (0.03-0.3 m) are far smaller than a terminal cell.

use super::config::Area;
use super::plume::Plume;

/// A regular grid of cells over a rectangle (m). Cell (i, j) spans
/// [x_min + i w, x_min + (i+1) w] x [y_min + j h, y_min + (j+1) h]; values on it are stored
/// row-major by y, row 0 at y_min.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PictureGrid {
    /// West edge (m).
    pub x_min: f64,
    /// East edge (m).
    pub x_max: f64,
    /// South edge (m).
    pub y_min: f64,
    /// North edge (m).
    pub y_max: f64,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
}

impl PictureGrid {
    /// `nx` x `ny` cells over the whole area.
    pub fn covering(area: &Area, nx: usize, ny: usize) -> Self {
        Self {
            x_min: area.x_min,
            x_max: area.x_max,
            y_min: area.y_min,
            y_max: area.y_max,
            nx,
            ny,
        }
    }
    /// Cell width (m).
    pub fn cell_w(&self) -> f64 {
        (self.x_max - self.x_min) / self.nx as f64
    }
    /// Cell height (m).
    pub fn cell_h(&self) -> f64 {
        (self.y_max - self.y_min) / self.ny as f64
    }
}

/// What a cell holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// Mean concentration over the cell in the plane of the puff centres (the sensor's units):
    /// each puff carries Q / (sqrt(2 pi) r), its concentration integrated over the plane.
    Concentration,
    /// Column mass per unit area: each puff carries its mass Q, so the picture's integral is
    /// Q times the puffs inside it.
    Mass,
}

/// Cell values, row-major by y (row 0 at y_min).
#[derive(Debug, Clone, PartialEq)]
pub struct Picture {
    /// The cells.
    pub grid: PictureGrid,
    /// One value per cell, row-major by y.
    pub values: Vec<f64>,
}

/// Puffs are cut at 3 r: the window holds erf(3 / sqrt 2) = 99.73% of a Gaussian, and the
/// weights are renormalised to 1 over it.
const WINDOW_R: f64 = 3.0;

impl Picture {
    /// A picture of zeros.
    pub fn new(grid: PictureGrid) -> Self {
        Self {
            grid,
            values: vec![0.0; grid.nx * grid.ny],
        }
    }

    /// The value of cell (i, j).
    pub fn at(&self, i: usize, j: usize) -> f64 {
        self.values[j * self.grid.nx + i]
    }

    /// The largest value (0 for an empty picture).
    pub fn max(&self) -> f64 {
        self.values.iter().copied().fold(0.0, f64::max)
    }

    /// Sum of value x cell area: the picture's integral.
    pub fn integral(&self) -> f64 {
        self.values.iter().sum::<f64>() * self.grid.cell_w() * self.grid.cell_h()
    }

    /// Fills the picture from the plume's puffs; the old values are overwritten.
    pub fn splat(&mut self, plume: &Plume, weighting: Weighting) {
        self.values.iter_mut().for_each(|v| *v = 0.0);
        let g = self.grid;
        if g.nx == 0 || g.ny == 0 {
            return;
        }
        let (cw, ch) = (g.cell_w(), g.cell_h());
        let inv_area = 1.0 / (cw * ch);
        let q = plume.config().q;
        let mut wx = Vec::with_capacity(16);
        let mut wy = Vec::with_capacity(16);
        for k in 0..plume.len() {
            let (px, py, r2) = (plume.xs[k], plume.ys[k], plume.r2s[k]);
            let r = r2.sqrt();
            let Some(i0) = axis_weights(px, r, g.x_min, cw, g.nx, &mut wx) else {
                continue;
            };
            let Some(j0) = axis_weights(py, r, g.y_min, ch, g.ny, &mut wy) else {
                continue;
            };
            let mass = match weighting {
                Weighting::Mass => q,
                Weighting::Concentration => q / (std::f64::consts::TAU.sqrt() * r),
            } * inv_area;
            for (dj, &fy) in wy.iter().enumerate() {
                let row = (j0 + dj) * g.nx + i0;
                let m = mass * fy;
                for (cell, &fx) in self.values[row..row + wx.len()].iter_mut().zip(&wx) {
                    *cell += m * fx;
                }
            }
        }
    }
}

/// Weights of the cells along one axis that the window [c - 3r, c + 3r] touches, normalised to
/// sum to 1 over the whole window (parts falling outside the picture are dropped). Returns the
/// first cell's index, or `None` when the window misses the picture.
fn axis_weights(
    c: f64,
    r: f64,
    origin: f64,
    cell: f64,
    n: usize,
    out: &mut Vec<f64>,
) -> Option<usize> {
    out.clear();
    let lo = c - WINDOW_R * r;
    let hi = c + WINDOW_R * r;
    let first = ((lo - origin) / cell).floor();
    let last = ((hi - origin) / cell).floor();
    if last < 0.0 || first >= n as f64 {
        return None;
    }
    let first = first.max(0.0) as usize;
    let last = (last as usize).min(n - 1);
    if first == last
        && lo >= origin + first as f64 * cell
        && hi <= origin + (first + 1) as f64 * cell
    {
        out.push(1.0);
        return Some(first);
    }
    let table = cdf_table();
    let inv_r = 1.0 / r;
    let cdf = |e: f64| table.at((e.clamp(lo, hi) - c) * inv_r);
    let mut prev = cdf(origin + first as f64 * cell);
    for i in first..=last {
        let next = cdf(origin + (i + 1) as f64 * cell);
        out.push(next - prev);
        prev = next;
    }
    Some(first)
}

/// The standard normal CDF over the window [-3, 3], renormalised to run from 0 to 1 there, by
/// linear interpolation in a table (error below 3e-7; a table lookup is several times cheaper
/// than erf, and the picture's cost is mostly these lookups).
struct CdfTable {
    values: Vec<f64>,
    per_unit: f64,
}

const CDF_POINTS: usize = 2048;

impl CdfTable {
    fn build() -> Self {
        let total = libm::erf(WINDOW_R / std::f64::consts::SQRT_2);
        let values = (0..=CDF_POINTS)
            .map(|k| {
                let z = -WINDOW_R + 2.0 * WINDOW_R * k as f64 / CDF_POINTS as f64;
                0.5 * (1.0 + libm::erf(z / std::f64::consts::SQRT_2) / total)
            })
            .collect();
        Self {
            values,
            per_unit: CDF_POINTS as f64 / (2.0 * WINDOW_R),
        }
    }

    /// CDF at z (in radii from the centre), 0 below -3 and 1 above 3.
    #[inline]
    fn at(&self, z: f64) -> f64 {
        let f = ((z + WINDOW_R) * self.per_unit).clamp(0.0, CDF_POINTS as f64);
        let k = (f as usize).min(CDF_POINTS - 1);
        let t = f - k as f64;
        self.values[k] + t * (self.values[k + 1] - self.values[k])
    }
}

fn cdf_table() -> &'static CdfTable {
    static TABLE: std::sync::OnceLock<CdfTable> = std::sync::OnceLock::new();
    TABLE.get_or_init(CdfTable::build)
}
