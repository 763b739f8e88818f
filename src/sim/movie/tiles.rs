//! A frame cut into tiles, the container's chunks in y and x: a search reads only the tiles
//! around the robot, not whole frames (a 10 GB movie's frames are megabytes each).

/// How a frame of `ny` x `nx` pixels is cut into tiles of `th` x `tw` pixels (the last row
/// and column of tiles may be smaller).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Tiling {
    /// Rows (y) and columns (x) of the frame.
    pub ny: usize,
    pub nx: usize,
    /// Rows and columns of a tile, at least 1 each and at most the frame's.
    pub th: usize,
    pub tw: usize,
}

/// One tile's pixels: rows `y0..y1`, columns `x0..x1` of the frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Rect {
    pub y0: usize,
    pub y1: usize,
    pub x0: usize,
    pub x1: usize,
}

impl Rect {
    /// Its pixels.
    pub fn len(&self) -> usize {
        (self.y1 - self.y0) * (self.x1 - self.x0)
    }
}

impl Tiling {
    /// A frame of `ny` x `nx` pixels in tiles of `th` x `tw` (clamped to 1..=the frame's).
    pub fn new(ny: usize, nx: usize, th: usize, tw: usize) -> Self {
        Self {
            ny,
            nx,
            th: th.clamp(1, ny.max(1)),
            tw: tw.clamp(1, nx.max(1)),
        }
    }
    /// The whole frame as one tile.
    pub fn whole(ny: usize, nx: usize) -> Self {
        Self::new(ny, nx, ny, nx)
    }
    /// Tiles along x.
    fn across(&self) -> usize {
        self.nx.div_ceil(self.tw)
    }
    /// Tiles in a frame.
    pub fn count(&self) -> usize {
        self.ny.div_ceil(self.th) * self.across()
    }
    /// The pixels of tile `n` (row-major over tiles).
    pub fn rect(&self, n: usize) -> Rect {
        let (ty, tx) = (n / self.across(), n % self.across());
        Rect {
            y0: ty * self.th,
            y1: ((ty + 1) * self.th).min(self.ny),
            x0: tx * self.tw,
            x1: ((tx + 1) * self.tw).min(self.nx),
        }
    }
    /// Pixels in the largest tile.
    pub fn tile_len(&self) -> usize {
        self.th * self.tw
    }
    /// The tile holding pixel (row `i`, column `j`) and the pixel's index within it.
    pub fn locate(&self, i: usize, j: usize) -> (usize, usize) {
        let (ty, tx) = (i / self.th, j / self.tw);
        let w = (self.tw).min(self.nx - tx * self.tw);
        (
            ty * self.across() + tx,
            (i - ty * self.th) * w + (j - tx * self.tw),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_pixel_is_in_one_tile_at_its_place_whatever_the_cut() {
        for (ny, nx, th, tw) in [(5, 7, 2, 3), (4, 4, 4, 4), (3, 9, 1, 9), (6, 5, 64, 2)] {
            let t = Tiling::new(ny, nx, th, tw);
            let mut seen = vec![0; ny * nx];
            for n in 0..t.count() {
                let r = t.rect(n);
                let mut k = 0;
                for i in r.y0..r.y1 {
                    for j in r.x0..r.x1 {
                        assert_eq!(t.locate(i, j), (n, k), "{ny}x{nx}/{th}x{tw} ({i}, {j})");
                        seen[i * nx + j] += 1;
                        k += 1;
                    }
                }
                assert_eq!(k, r.len());
                assert!(r.len() <= t.tile_len());
            }
            assert!(seen.iter().all(|&s| s == 1), "{ny}x{nx}/{th}x{tw}");
        }
    }
}
