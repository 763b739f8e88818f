//! A grid of square cells over the search area with a probability per cell: what the Bayesian
//! map and the infotaxis belief share (cell centres, the cells of a disk, the most probable
//! cell, the mass where a test holds, the grid the dashboard draws).

use nalgebra::Point2;

use crate::sim::geom::distance;
use crate::sim::{Area, PictureGrid};

/// Square cells over an area, row-major by y.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cells {
    /// West edge of the first cell (m).
    pub x_min: f64,
    /// South edge of the first row (m).
    pub y_min: f64,
    /// Side of a cell (m).
    pub cell_m: f64,
    /// Cells along x.
    pub nx: usize,
    /// Cells along y.
    pub ny: usize,
}

impl Cells {
    /// Cells of `cell_m` (m) covering `area`.
    pub fn over(area: &Area, cell_m: f64) -> Self {
        Self {
            x_min: area.x_min,
            y_min: area.y_min,
            cell_m,
            nx: (area.width() / cell_m).ceil().max(1.0) as usize,
            ny: (area.height() / cell_m).ceil().max(1.0) as usize,
        }
    }

    /// How many cells.
    pub fn len(&self) -> usize {
        self.nx * self.ny
    }

    /// Never: a grid has at least one cell.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// A uniform probability over the cells.
    pub fn uniform(&self) -> Vec<f64> {
        vec![1.0 / self.len() as f64; self.len()]
    }

    /// Centre of cell `k` (m).
    #[inline]
    pub fn centre(&self, k: usize) -> Point2<f64> {
        let (i, j) = (k % self.nx, k / self.nx);
        Point2::new(
            self.x_min + (i as f64 + 0.5) * self.cell_m,
            self.y_min + (j as f64 + 0.5) * self.cell_m,
        )
    }

    /// The cells whose centres lie within `radius` (m) of `at`, found in its bounding box.
    pub fn disk(&self, at: &Point2<f64>, radius: f64) -> impl Iterator<Item = usize> + '_ {
        let c = self.cell_m;
        let cell = |v: f64, origin: f64, n: usize| {
            (((v - origin) / c).floor().max(0.0) as usize).min(n - 1)
        };
        let (i0, i1) = (
            cell(at.x - radius, self.x_min, self.nx),
            cell(at.x + radius, self.x_min, self.nx),
        );
        let (j0, j1) = (
            cell(at.y - radius, self.y_min, self.ny),
            cell(at.y + radius, self.y_min, self.ny),
        );
        let at = *at;
        (j0..=j1)
            .flat_map(move |j| (i0..=i1).map(move |i| j * self.nx + i))
            .filter(move |&k| distance(&self.centre(k), &at) <= radius)
    }

    /// Probability `p` (one value per cell) of the cells whose centres satisfy `pred`.
    pub fn mass_where(&self, p: &[f64], pred: impl Fn(&Point2<f64>) -> bool) -> f64 {
        (0..p.len())
            .filter(|&k| pred(&self.centre(k)))
            .map(|k| p[k])
            .sum()
    }

    /// The picture grid the cells cover (for [`super::MapView`]).
    pub fn picture_grid(&self) -> PictureGrid {
        PictureGrid {
            x_min: self.x_min,
            x_max: self.x_min + self.nx as f64 * self.cell_m,
            y_min: self.y_min,
            y_max: self.y_min + self.ny as f64 * self.cell_m,
            nx: self.nx,
            ny: self.ny,
        }
    }
}

/// The index of the largest value (the first of equals; 0 for an empty slice).
pub fn argmax(p: &[f64]) -> usize {
    let mut best = 0;
    for (k, &v) in p.iter().enumerate() {
        if v > p[best] {
            best = k;
        }
    }
    best
}
