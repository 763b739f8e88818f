//! numpy `.npy` movies: one array (t, y, x) of float32, float64, uint8 or uint16 in C order,
//! with plume_nav_sim's YAML sidecar giving the frame rate and calibration. Frames are read by
//! seeking into the file (npyz), never the whole array.

use std::fs::File;
use std::io::{BufReader, Seek};
use std::path::{Path, PathBuf};

use npyz::{NpyFile, NpyHeader, Order};

use super::error::MovieError;
use super::grid::{MovieGrid, checked_values};
use super::sidecar::{Sidecar, sidecar_path};
use super::source::{FrameSource, Var, WindLayout};

/// The element types read, as numpy writes their `descr`.
const TYPES: [&str; 7] = ["<f4", ">f4", "<f8", ">f8", "|u1", "<u2", ">u2"];

/// An opened `.npy` movie.
#[derive(Debug)]
pub struct NpySource {
    path: PathBuf,
    grid: MovieGrid,
}

fn header(path: &Path) -> Result<(NpyHeader, BufReader<File>), MovieError> {
    let file =
        crate::base::read::open_regular(path).map_err(|e| MovieError::io(path, "the movie", e))?;
    let mut r = BufReader::new(file);
    let h = NpyHeader::from_reader(&mut r)
        .map_err(|e| MovieError::invalid(path, "header", format!("not a .npy header: {e}")))?;
    Ok((h, r))
}

impl NpySource {
    /// Opens `path` and its sidecar, checking the array's shape, type, order and length.
    pub fn open(path: &Path) -> Result<Self, MovieError> {
        let side_path = sidecar_path(path);
        let sidecar = Sidecar::load(&side_path, false)?;
        let (h, mut r) = header(path)?;
        let descr = h.dtype().descr();
        let descr = descr.trim_matches('\'');
        if !TYPES.contains(&descr) {
            return Err(MovieError::invalid(
                path,
                "header.descr",
                format!("dtype {descr} is not read: write float32, float64, uint8 or uint16"),
            ));
        }
        if h.order() == Order::Fortran {
            return Err(MovieError::invalid(
                path,
                "header.fortran_order",
                "Fortran order is not read: save a C-ordered array (np.ascontiguousarray)",
            ));
        }
        let shape = h.shape().to_vec();
        let &[t, y, x] = shape.as_slice() else {
            return Err(MovieError::invalid(
                path,
                "header.shape",
                format!("{shape:?} is not (t, y, x)"),
            ));
        };
        if t == 0 || y < 2 || x < 2 {
            return Err(MovieError::invalid(
                path,
                "header.shape",
                format!("{shape:?}: a movie needs a frame of at least 2 x 2 pixels"),
            ));
        }
        // A corrupt or hostile header: the movie's size must not overflow what is counted.
        if checked_values(t, y, x).is_none() {
            return Err(MovieError::invalid(
                path,
                "header.shape",
                format!("{shape:?}: more values than this machine can count"),
            ));
        }
        let start = r
            .stream_position()
            .map_err(|e| MovieError::io(path, "the movie", e))?;
        let item = h.dtype().num_bytes().unwrap_or(0) as u64;
        let want = start + t * y * x * item;
        let size = std::fs::metadata(path)
            .map_err(|e| MovieError::io(path, "the movie", e))?
            .len();
        if size < want {
            return Err(MovieError::invalid(
                path,
                "data",
                format!("truncated: {size} bytes, the header's shape {shape:?} needs {want}"),
            ));
        }
        let grid = sidecar.grid(t, y, x);
        Ok(Self {
            path: path.to_path_buf(),
            grid,
        })
    }
}

/// `n` values of type `T` from value `start` on, as f32.
fn take<T: npyz::Deserialize>(
    file: NpyFile<BufReader<File>>,
    start: u64,
    n: usize,
    cast: fn(T) -> f32,
) -> std::io::Result<Vec<f32>> {
    let mut data = file
        .data::<T>()
        .map_err(|e| std::io::Error::new(std::io::ErrorKind::InvalidData, e.to_string()))?;
    data.seek_to(start)?;
    let mut v = Vec::with_capacity(n);
    for x in data.take(n) {
        v.push(cast(x?));
    }
    Ok(v)
}

impl FrameSource for NpySource {
    fn grid(&self) -> &MovieGrid {
        &self.grid
    }
    fn wind(&self) -> WindLayout {
        WindLayout::None
    }
    fn slab(&self, _: Var) -> usize {
        1
    }
    fn read(&self, var: Var, t0: usize, t1: usize) -> Result<Vec<f32>, MovieError> {
        let at = format!("{}[t={t0}..{t1}]", var.name());
        if var != Var::Concentration || t1 > self.grid.frames || t0 >= t1 {
            return Err(MovieError::invalid(&self.path, at, "no such frames"));
        }
        let (h, r) = header(&self.path)?;
        let file = NpyFile::with_header(h, r);
        let start = (t0 * self.grid.frame_len()) as u64;
        let n = (t1 - t0) * self.grid.frame_len();
        let descr = file.dtype().descr();
        let read = match descr.trim_matches('\'').get(1..) {
            Some("f4") => take::<f32>(file, start, n, |x| x),
            Some("f8") => take::<f64>(file, start, n, |x| x as f32),
            Some("u1") => take::<u8>(file, start, n, f32::from),
            _ => take::<u16>(file, start, n, f32::from),
        };
        let v = read.map_err(|e| MovieError::io(&self.path, at.clone(), e))?;
        if v.len() < n {
            return Err(MovieError::invalid(&self.path, at, "truncated"));
        }
        Ok(v)
    }
}
