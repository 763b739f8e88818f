//! Where a movie's pixels are and when its frames were taken, and sampling one frame between
//! its pixel centres.
//!
//! Pixel (row i, column j) covers grid y in `origin.y + [i, i + 1) * pixel_to_grid.y` and grid
//! x in `origin.x + [j, j + 1) * pixel_to_grid.x` (plume_nav_sim's grid: rows along +y, columns
//! along +x); its value stands at the pixel's centre. Frame k was taken at `k / fps` (s).

/// A movie's size, frame rate and grid.
#[derive(Debug, Clone, PartialEq)]
pub struct MovieGrid {
    /// Frames (t).
    pub frames: usize,
    /// Rows (y).
    pub ny: usize,
    /// Columns (x).
    pub nx: usize,
    /// Frames per second (Hz).
    pub fps: f64,
    /// Grid units per pixel (y, x).
    pub pixel_to_grid: (f64, f64),
    /// The grid position of the first pixel's outer corner (y, x), in grid units.
    pub origin: (f64, f64),
}

/// The values of a movie of `t` frames of `y` x `x` pixels, when that many f64 would still be
/// addressable (a corrupt or hostile header must not overflow what is counted from it).
pub fn checked_values(t: u64, y: u64, x: u64) -> Option<usize> {
    let n = t.checked_mul(y)?.checked_mul(x)?;
    usize::try_from(n.checked_mul(8)?).ok()?;
    usize::try_from(n).ok()
}

impl MovieGrid {
    /// Values in one frame.
    pub fn frame_len(&self) -> usize {
        self.ny * self.nx
    }
    /// The movie's length (s): `frames / fps`.
    pub fn duration_s(&self) -> f64 {
        self.frames as f64 / self.fps
    }
    /// The extent covered (y, x), in grid units: pixels times `pixel_to_grid`.
    pub fn extent(&self) -> (f64, f64) {
        (
            self.ny as f64 * self.pixel_to_grid.0,
            self.nx as f64 * self.pixel_to_grid.1,
        )
    }
    /// The grid rectangle covered: (x_min, x_max, y_min, y_max), in grid units.
    pub fn bounds(&self) -> (f64, f64, f64, f64) {
        let (ey, ex) = self.extent();
        (
            self.origin.1,
            self.origin.1 + ex,
            self.origin.0,
            self.origin.0 + ey,
        )
    }

    /// The value of `frame` (row-major, `ny` x `nx`) at grid point (`gx`, `gy`): bilinear
    /// between the four nearest pixel centres; within the movie but beyond the outermost
    /// centres, the nearest centres' values (the edge held); outside the movie, zero.
    pub fn sample(&self, frame: &[f32], gx: f64, gy: f64) -> f64 {
        if frame.len() < self.frame_len() {
            return 0.0;
        }
        self.sample_with(gx, gy, |i, j| f64::from(frame[i * self.nx + j]))
    }

    /// [`MovieGrid::sample`] with pixel (row, column)'s value from `at`, asked only for the
    /// four pixels the point lies between (a tiled frame reads only their tiles).
    pub fn sample_with(&self, gx: f64, gy: f64, mut at: impl FnMut(usize, usize) -> f64) -> f64 {
        let (x0, x1, y0, y1) = self.bounds();
        // Outside (or NaN): nothing was recorded there.
        if !(gx >= x0 && gx <= x1 && gy >= y0 && gy <= y1) || self.ny == 0 || self.nx == 0 {
            return 0.0;
        }
        // Continuous pixel coordinates, 0 at the first centre.
        let cx = ((gx - x0) / self.pixel_to_grid.1 - 0.5).clamp(0.0, (self.nx - 1) as f64);
        let cy = ((gy - y0) / self.pixel_to_grid.0 - 0.5).clamp(0.0, (self.ny - 1) as f64);
        let (j, i) = (cx.floor() as usize, cy.floor() as usize);
        let (j1, i1) = ((j + 1).min(self.nx - 1), (i + 1).min(self.ny - 1));
        let (fx, fy) = (cx - j as f64, cy - i as f64);
        let south = at(i, j) * (1.0 - fx) + at(i, j1) * fx;
        let north = at(i1, j) * (1.0 - fx) + at(i1, j1) * fx;
        south * (1.0 - fy) + north * fy
    }

    /// The grid point (x, y) of pixel (row `i`, column `j`)'s centre, in grid units.
    pub fn centre(&self, i: usize, j: usize) -> (f64, f64) {
        (
            self.origin.1 + (j as f64 + 0.5) * self.pixel_to_grid.1,
            self.origin.0 + (i as f64 + 0.5) * self.pixel_to_grid.0,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid() -> MovieGrid {
        MovieGrid {
            frames: 1,
            ny: 2,
            nx: 3,
            fps: 1.0,
            pixel_to_grid: (0.5, 2.0),
            origin: (-1.0, 10.0),
        }
    }

    #[test]
    fn pixel_centres_give_their_values_and_between_them_is_bilinear() {
        let g = grid();
        let f = [0.0, 1.0, 2.0, 10.0, 11.0, 12.0];
        for i in 0..2 {
            for j in 0..3 {
                let (x, y) = g.centre(i, j);
                assert_eq!(g.sample(&f, x, y), f64::from(f[i * 3 + j]));
            }
        }
        // Halfway between the four centres of the first two columns.
        let ((xa, ya), (xb, yb)) = (g.centre(0, 0), g.centre(1, 1));
        let mid = g.sample(&f, (xa + xb) / 2.0, (ya + yb) / 2.0);
        assert!((mid - 5.5).abs() < 1e-12, "{mid}");
    }

    #[test]
    fn the_edge_is_held_inside_and_outside_is_zero() {
        let g = grid();
        let f = [1.0; 6];
        assert_eq!(g.sample(&f, 10.0, -1.0), 1.0, "the outer corner is inside");
        assert_eq!(g.sample(&f, 16.0, 0.0), 1.0);
        assert_eq!(g.sample(&f, 16.01, 0.0), 0.0);
        assert_eq!(g.sample(&f, 9.99, -0.5), 0.0);
        assert_eq!(g.sample(&f, f64::NAN, 0.0), 0.0);
        assert_eq!(g.extent(), (1.0, 6.0));
    }
}
