//! What a movie container hands out: frames of its variables, a slab of frames at a time,
//! whole or a tile of them (its chunks in y and x). The readers (`npy.rs`, `h5.rs`,
//! `zarr.rs`) implement it; the opened movie (`opened.rs`) asks it.

use std::fmt::Debug;

use super::error::MovieError;
use super::grid::MovieGrid;
use super::tiles::Rect;

/// A variable of a movie.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Var {
    /// The concentration (the movie's units, scaled by the preset).
    Concentration,
    /// The wind's x component (m/s).
    WindU,
    /// The wind's y component (m/s).
    WindV,
}

impl Var {
    /// Its array's name in a dataset.
    pub fn name(self) -> &'static str {
        match self {
            Var::Concentration => "concentration",
            Var::WindU => "wind_u",
            Var::WindV => "wind_v",
        }
    }
}

/// How a movie's wind is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WindLayout {
    /// No wind arrays: the preset's wind field blows.
    None,
    /// `wind_u`, `wind_v` with dims `["t"]`: one wind vector per frame, uniform in space.
    Uniform,
    /// `wind_u`, `wind_v` with dims `["t", "y", "x"]`, on the concentration's grid.
    Field,
}

/// A container of movie frames.
pub trait FrameSource: Send + Sync + Debug {
    /// The movie's grid (frames, size, frame rate, calibration).
    fn grid(&self) -> &MovieGrid;
    /// How its wind is given.
    fn wind(&self) -> WindLayout;
    /// Frames one read should cover (the container's chunk along t), at least 1.
    fn slab(&self, var: Var) -> usize;
    /// What reading, decoding and checking one value costs when the movie is opened (s).
    fn value_s(&self) -> f64 {
        crate::sim::cost::MOVIE_VALUE_S
    }
    /// Frames `t0..t1` of `var` in row-major (t, y, x) order (`(t)` for a uniform wind), as
    /// f32; a chunk that cannot be read or decoded is refused, naming it.
    fn read(&self, var: Var, t0: usize, t1: usize) -> Result<Vec<f32>, MovieError>;
    /// The container's chunk in y and x (rows, columns) for a variable on the frame's grid:
    /// a tile read costs its chunks alone. The whole frame where the container has no
    /// cheaper part (`.npy`, HDF5).
    fn tile(&self, _var: Var) -> (usize, usize) {
        (self.grid().ny, self.grid().nx)
    }
    /// Frames `t0..t1` of the pixels `r` of `var`, row-major (t, y, x).
    fn read_tile(&self, var: Var, t0: usize, t1: usize, r: Rect) -> Result<Vec<f32>, MovieError> {
        let whole = self.read(var, t0, t1)?;
        let (ny, nx) = (self.grid().ny, self.grid().nx);
        if r == (Rect {
            y0: 0,
            y1: ny,
            x0: 0,
            x1: nx,
        }) {
            return Ok(whole);
        }
        let mut v = Vec::with_capacity((t1 - t0) * r.len());
        for frame in whole.chunks(ny * nx) {
            for i in r.y0..r.y1 {
                v.extend_from_slice(frame.get(i * nx + r.x0..i * nx + r.x1).unwrap_or(&[]));
            }
        }
        Ok(v)
    }
}
