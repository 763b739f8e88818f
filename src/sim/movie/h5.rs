//! HDF5 movies (the PLIF and DNS recordings): one dataset (t, y, x) of float32, float64,
//! uint8 or uint16, either byte order, contiguous or chunked (gzip, shuffle, fletcher32),
//! named by plume_nav_sim's YAML sidecar (`h5_dataset`), which also gives the frame rate
//! and calibration. Optional wind: datasets `wind_u` and `wind_v` (m/s) beside it in the
//! same group, (t) for a uniform wind or (t, y, x) on its grid, as in a Zarr dataset.
//! Read by hdf5-reader, in Rust: no system HDF5 library. Frames are read a chunk along t at
//! a time, never the whole dataset; the reader keeps no chunk cache of its own (the movie's
//! frame cache is the one bound).

use std::fmt;
use std::path::{Path, PathBuf};

use hdf5_reader::messages::datatype::Datatype;
use hdf5_reader::{Dataset, Hdf5File, OpenOptions, SliceInfo, SliceInfoElem};

use super::error::MovieError;
use super::grid::{MovieGrid, checked_values};
use super::sidecar::{Sidecar, sidecar_path};
use super::source::{FrameSource, Var, WindLayout};

/// The element types read, as stored.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    F32,
    F64,
    U8,
    U16,
}

/// One dataset of the movie: its path in the file, type and frames per chunk.
#[derive(Clone)]
struct Var3 {
    name: String,
    data: Dataset,
    kind: Kind,
    slab: usize,
    /// Values a chunk holds (the whole dataset's when contiguous).
    chunk_values: f64,
}

/// An opened HDF5 movie.
pub struct Hdf5Source {
    path: PathBuf,
    grid: MovieGrid,
    conc: Var3,
    wind: Option<(Var3, Var3)>,
    layout: WindLayout,
}

impl fmt::Debug for Hdf5Source {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Hdf5Source")
            .field("path", &self.path)
            .field("dataset", &self.conc.name)
            .field("grid", &self.grid)
            .field("wind", &self.layout)
            .finish()
    }
}

/// `/a/b` for `a/b`, `/a/b/`, `//a//b`.
fn normal(name: &str) -> String {
    let parts: Vec<&str> = name.split('/').filter(|s| !s.is_empty()).collect();
    format!("/{}", parts.join("/"))
}

fn kind(path: &Path, name: &str, dtype: &Datatype) -> Result<Kind, MovieError> {
    match dtype {
        Datatype::FloatingPoint { size: 4, .. } => Ok(Kind::F32),
        Datatype::FloatingPoint { size: 8, .. } => Ok(Kind::F64),
        Datatype::FixedPoint {
            size: 1,
            signed: false,
            ..
        } => Ok(Kind::U8),
        Datatype::FixedPoint {
            size: 2,
            signed: false,
            ..
        } => Ok(Kind::U16),
        other => Err(MovieError::invalid(
            path,
            name,
            format!(
                "dtype {} is not read: write float32, float64, uint8 or uint16",
                describe(other)
            ),
        )),
    }
}

fn describe(dtype: &Datatype) -> String {
    match dtype {
        Datatype::FloatingPoint { size, .. } => format!("float{}", 8 * u32::from(*size)),
        Datatype::FixedPoint { size, signed, .. } => {
            format!(
                "{}int{}",
                if *signed { "" } else { "u" },
                8 * u32::from(*size)
            )
        }
        Datatype::String { .. } => "string".into(),
        Datatype::Compound { .. } => "compound".into(),
        _ => "of another class".into(),
    }
}

/// The datasets in the group `group` of `file`.
fn datasets_in(file: &Hdf5File, group: &str) -> Result<Vec<String>, hdf5_reader::error::Error> {
    Ok(file.group(group)?.member_names()?.1)
}

/// The group holding dataset `name` (`/` at the root).
fn parent(name: &str) -> String {
    match name.rfind('/') {
        Some(0) | None => "/".into(),
        Some(i) => name[..i].to_string(),
    }
}

fn child(group: &str, leaf: &str) -> String {
    if group == "/" {
        format!("/{leaf}")
    } else {
        format!("{group}/{leaf}")
    }
}

/// Opens dataset `name`, its type checked.
fn open_var(path: &Path, file: &Hdf5File, name: &str) -> Result<Var3, MovieError> {
    let data = file.dataset(name).map_err(|e| {
        let group = parent(name);
        let held = match datasets_in(file, &group) {
            Ok(d) if d.is_empty() => format!("; {group} holds no dataset"),
            Ok(d) => format!("; {group} holds {}", d.join(", ")),
            Err(_) => format!("; there is no group {group}"),
        };
        MovieError::invalid(
            path,
            name,
            format!("cannot be opened as a dataset: {e}{held}"),
        )
    })?;
    let kind = kind(path, name, data.dtype())?;
    let chunks = data.chunks();
    let slab = chunks
        .as_ref()
        .and_then(|c| c.first().copied())
        .map_or(1, |c| (c as usize).max(1));
    let chunk_values = match &chunks {
        Some(c) => c.iter().map(|&d| f64::from(d.max(1))).product(),
        None => data.shape().iter().map(|&d| d.max(1) as f64).product(),
    };
    Ok(Var3 {
        name: name.to_string(),
        data,
        kind,
        slab,
        chunk_values,
    })
}

impl Hdf5Source {
    /// Opens `path` and its sidecar, checking the dataset's shape and type and its wind.
    pub fn open(path: &Path) -> Result<Self, MovieError> {
        let sidecar = Sidecar::load(&sidecar_path(path), true)?;
        // Checked by the sidecar: an HDF5 movie's sidecar names its dataset.
        let name = normal(sidecar.h5_dataset.as_deref().unwrap_or_default());
        // The movie must be a regular file of the size it says (not a FIFO or a device).
        crate::base::read::open_regular(path).map_err(|e| MovieError::io(path, "the movie", e))?;
        let options = OpenOptions {
            chunk_cache_bytes: 0,
            ..OpenOptions::default()
        };
        let file = Hdf5File::open_with_options(path, options)
            .map_err(|e| MovieError::invalid(path, "container", format!("not HDF5: {e}")))?;
        let conc = open_var(path, &file, &name)?;
        let shape = conc.data.shape().to_vec();
        let &[t, y, x] = shape.as_slice() else {
            return Err(MovieError::invalid(
                path,
                &name,
                format!("shape {shape:?} is not (t, y, x)"),
            ));
        };
        if t == 0 || y < 2 || x < 2 {
            return Err(MovieError::invalid(
                path,
                &name,
                format!("shape {shape:?}: a movie needs a frame of at least 2 x 2 pixels"),
            ));
        }
        // A corrupt or hostile header: the frame's size must not overflow what is counted.
        if checked_values(t, y, x).is_none() {
            return Err(MovieError::invalid(
                path,
                &name,
                format!("shape {shape:?}: more values than this machine can count"),
            ));
        }
        let (wind, layout) = wind(path, &file, &name, &shape)?;
        let grid = sidecar.grid(t, y, x);
        Ok(Self {
            path: path.to_path_buf(),
            grid,
            conc,
            wind,
            layout,
        })
    }

    fn var(&self, var: Var) -> Option<&Var3> {
        match (var, &self.wind) {
            (Var::Concentration, _) => Some(&self.conc),
            (Var::WindU, Some((u, _))) => Some(u),
            (Var::WindV, Some((_, v))) => Some(v),
            _ => None,
        }
    }
}

/// `wind_u` and `wind_v` beside the concentration, both or neither, on its grid or along t.
fn wind(
    path: &Path,
    file: &Hdf5File,
    name: &str,
    shape: &[u64],
) -> Result<(Option<(Var3, Var3)>, WindLayout), MovieError> {
    let group = parent(name);
    // A group that cannot be listed is refused: taking it for one without a wind would
    // search in the preset's wind instead of the movie's.
    let held = datasets_in(file, &group).map_err(|e| {
        MovieError::invalid(path, &group, format!("cannot be listed for its wind: {e}"))
    })?;
    let has = |leaf: &str| held.iter().any(|d| d == leaf);
    let (u_name, v_name) = (child(&group, "wind_u"), child(&group, "wind_v"));
    match (has("wind_u"), has("wind_v")) {
        (false, false) => return Ok((None, WindLayout::None)),
        (true, false) => return Err(MovieError::invalid(path, v_name, "missing beside wind_u")),
        (false, true) => return Err(MovieError::invalid(path, u_name, "missing beside wind_v")),
        (true, true) => {}
    }
    let u = open_var(path, file, &u_name)?;
    let v = open_var(path, file, &v_name)?;
    let mut layout = WindLayout::None;
    for a in [&u, &v] {
        let s = a.data.shape();
        let l = if s == shape {
            WindLayout::Field
        } else if s == &shape[..1] {
            WindLayout::Uniform
        } else {
            return Err(MovieError::invalid(
                path,
                &a.name,
                format!(
                    "shape {s:?}: a wind must be (t) = {:?} or (t, y, x) = {shape:?}, as {name}",
                    &shape[..1]
                ),
            ));
        };
        if layout != WindLayout::None && l != layout {
            return Err(MovieError::invalid(
                path,
                &a.name,
                "its shape differs from the other wind component's",
            ));
        }
        layout = l;
    }
    Ok((Some((u, v)), layout))
}

/// Frames `t0..t1` of `v` as f32.
fn read_frames(v: &Var3, t0: usize, t1: usize) -> Result<Vec<f32>, hdf5_reader::error::Error> {
    let all = SliceInfoElem::Slice {
        start: 0,
        end: u64::MAX,
        step: 1,
    };
    let mut selections = vec![SliceInfoElem::Slice {
        start: t0 as u64,
        end: t1 as u64,
        step: 1,
    }];
    selections.resize(v.data.ndim(), all);
    let sel = SliceInfo { selections };
    // A fresh read is in row-major order: its values are taken as a slice, 5x faster than
    // through ndarray's n-dimensional iterator (kept for any other layout).
    macro_rules! flat {
        ($t:ty, $f:expr) => {{
            let a = v.data.read_slice::<$t>(&sel)?;
            match a.as_slice() {
                Some(s) => s.iter().map(|&x| $f(x)).collect(),
                None => a.iter().map(|&x| $f(x)).collect(),
            }
        }};
    }
    Ok(match v.kind {
        Kind::F32 => flat!(f32, |x: f32| x),
        Kind::F64 => flat!(f64, |x: f64| x as f32),
        Kind::U8 => flat!(u8, f32::from),
        Kind::U16 => flat!(u16, f32::from),
    })
}

impl FrameSource for Hdf5Source {
    fn grid(&self) -> &MovieGrid {
        &self.grid
    }
    fn wind(&self) -> WindLayout {
        self.layout
    }
    fn slab(&self, var: Var) -> usize {
        self.var(var).map_or(1, |v| v.slab)
    }
    // A value's decoding, and its share of its chunk's fixed cost (small chunks dominate).
    fn value_s(&self) -> f64 {
        use crate::sim::cost::{MOVIE_HDF5_CHUNK_S, MOVIE_HDF5_VALUE_S};
        let vars = [Var::Concentration, Var::WindU, Var::WindV];
        (vars.iter().filter_map(|&v| self.var(v)))
            .map(|v| MOVIE_HDF5_VALUE_S + MOVIE_HDF5_CHUNK_S / v.chunk_values)
            .fold(0.0, f64::max)
    }
    fn read(&self, var: Var, t0: usize, t1: usize) -> Result<Vec<f32>, MovieError> {
        let Some(v) = self.var(var) else {
            return Err(MovieError::invalid(
                &self.path,
                var.name(),
                "the movie has no wind",
            ));
        };
        let at = format!("{}[t={t0}..{t1}]", v.name);
        if t1 > self.grid.frames || t0 >= t1 {
            return Err(MovieError::invalid(&self.path, at, "no such frames"));
        }
        let want = (t1 - t0)
            * match (var, self.layout) {
                (Var::Concentration, _) | (_, WindLayout::Field) => self.grid.frame_len(),
                _ => 1,
            };
        let got = read_frames(v, t0, t1)
            .map_err(|e| MovieError::invalid(&self.path, &at, format!("cannot be read: {e}")))?;
        if got.len() != want {
            return Err(MovieError::invalid(
                &self.path,
                at,
                format!("{} values read, {want} expected", got.len()),
            ));
        }
        Ok(got)
    }
}
