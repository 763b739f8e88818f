//! plume_nav_sim's Zarr v2 video plume dataset (its
//! `src/backend/docs/contracts/video_plume_dataset.md`): a group whose attrs hold
//! `schema_version` "1.0.0", `fps`, `source_dtype`, `pixel_to_grid`, `origin` and `extent`
//! (y, x), a float32 array `concentration` with `_ARRAY_DIMENSIONS` ["t", "y", "x"], a
//! `manifest.json` at the root; optionally `wind_u` and `wind_v` (m/s) with dims
//! ["t", "y", "x"] on the same grid or ["t"]. Read through `zarrs`, a slab of frames at a
//! time, whole or one chunk in y and x.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde_json::{Map, Value};
use zarrs::array::{Array, ArrayMetadata, ArraySubset};
use zarrs::filesystem::FilesystemStore;
use zarrs::group::Group;
use zarrs::metadata::v2::{ArrayMetadataV2Order, DataTypeMetadataV2};

use super::error::MovieError;
use super::grid::{MovieGrid, checked_values};
use super::source::{FrameSource, Var, WindLayout};
use super::tiles::Rect;

/// The contract's schema version.
pub const SCHEMA_VERSION: &str = "1.0.0";

/// The source dtypes the contract allows (plume_nav_sim's `ALLOWED_SOURCE_DTYPES`).
pub const SOURCE_DTYPES: [&str; 4] = ["uint8", "uint16", "float32", "float64"];

type ZArray = Array<FilesystemStore>;

/// An opened Zarr movie.
#[derive(Debug)]
pub struct ZarrSource {
    path: PathBuf,
    grid: MovieGrid,
    conc: ZArray,
    wind: Option<(ZArray, ZArray)>,
    layout: WindLayout,
}

fn number(path: &Path, attrs: &Map<String, Value>, key: &str) -> Result<f64, MovieError> {
    let field = format!("attrs.{key}");
    match attrs.get(key) {
        None => Err(MovieError::invalid(path, field, "missing")),
        Some(v) => v
            .as_f64()
            .filter(|x| x.is_finite())
            .ok_or_else(|| MovieError::invalid(path, field, format!("must be a number, got {v}"))),
    }
}

fn pair(
    path: &Path,
    attrs: &Map<String, Value>,
    key: &str,
    positive: bool,
) -> Result<(f64, f64), MovieError> {
    let field = format!("attrs.{key}");
    let v = attrs
        .get(key)
        .ok_or_else(|| MovieError::invalid(path, &field, "missing"))?;
    let nums: Option<Vec<f64>> = v
        .as_array()
        .map(|a| a.iter().filter_map(Value::as_f64).collect());
    match nums.as_deref() {
        Some(&[y, x])
            if v.as_array().is_some_and(|a| a.len() == 2) && y.is_finite() && x.is_finite() =>
        {
            if positive && !(y > 0.0 && x > 0.0) {
                Err(MovieError::invalid(
                    path,
                    field,
                    format!("must be two positive numbers (y, x), got {v}"),
                ))
            } else {
                Ok((y, x))
            }
        }
        _ => Err(MovieError::invalid(
            path,
            field,
            format!("must be two numbers (y, x), got {v}"),
        )),
    }
}

fn text<'a>(path: &Path, attrs: &'a Map<String, Value>, key: &str) -> Result<&'a str, MovieError> {
    let field = format!("attrs.{key}");
    match attrs.get(key) {
        None => Err(MovieError::invalid(path, field, "missing")),
        Some(Value::String(s)) => Ok(s),
        Some(v) => Err(MovieError::invalid(
            path,
            field,
            format!("must be a string, got {v}"),
        )),
    }
}

/// The array `name`, checked: Zarr v2, C order, one of `types`, its `_ARRAY_DIMENSIONS`.
fn array(
    path: &Path,
    store: &Arc<FilesystemStore>,
    name: &str,
    types: &[&str],
) -> Result<(ZArray, Vec<String>), MovieError> {
    let a = Array::open(store.clone(), &format!("/{name}"))
        .map_err(|e| MovieError::invalid(path, name, format!("not a readable Zarr array: {e}")))?;
    let ArrayMetadata::V2(m) = a.metadata() else {
        return Err(MovieError::invalid(
            path,
            name,
            "is Zarr v3; the contract is Zarr v2",
        ));
    };
    let dtype = match &m.dtype {
        DataTypeMetadataV2::Simple(s) => s.clone(),
        other => format!("{other:?}"),
    };
    if !types.contains(&dtype.as_str()) {
        let want = types.join(" or ");
        return Err(MovieError::invalid(
            path,
            format!("{name}.dtype"),
            format!("{dtype}: must be {want}"),
        ));
    }
    if m.order != ArrayMetadataV2Order::C {
        return Err(MovieError::invalid(
            path,
            format!("{name}.order"),
            "F order is not read: write order 'C'",
        ));
    }
    let dims_field = format!("{name}._ARRAY_DIMENSIONS");
    let dims: Vec<String> = match m.attributes.get("_ARRAY_DIMENSIONS") {
        None => return Err(MovieError::invalid(path, dims_field, "missing")),
        Some(v) => match v.as_array().map(|a| {
            a.iter()
                .map(|d| d.as_str().map(str::to_owned))
                .collect::<Option<Vec<_>>>()
        }) {
            Some(Some(d)) => d,
            _ => {
                return Err(MovieError::invalid(
                    path,
                    dims_field,
                    format!("must be a list of names, got {v}"),
                ));
            }
        },
    };
    if dims.len() != a.shape().len() {
        return Err(MovieError::invalid(
            path,
            dims_field,
            format!(
                "{dims:?} names {} dims, the array has {}",
                dims.len(),
                a.shape().len()
            ),
        ));
    }
    Ok((a, dims))
}

fn to_usize(v: u64) -> usize {
    usize::try_from(v).unwrap_or(usize::MAX)
}

impl ZarrSource {
    /// Opens the dataset at `path` (a folder) and checks it against the contract.
    pub fn open(path: &Path) -> Result<Self, MovieError> {
        let store =
            Arc::new(FilesystemStore::new(path).map_err(|e| {
                MovieError::invalid(path, "store", format!("not a Zarr folder: {e}"))
            })?);
        let group = Group::open(store.clone(), "/")
            .map_err(|e| MovieError::invalid(path, ".zgroup", format!("not a Zarr group: {e}")))?;
        let attrs = group.attributes();
        let version = text(path, attrs, "schema_version")?;
        if version != SCHEMA_VERSION {
            return Err(MovieError::invalid(
                path,
                "attrs.schema_version",
                format!(
                    "must be \"{SCHEMA_VERSION}\", got \"{}\"",
                    crate::base::text::escape(version)
                ),
            ));
        }
        let fps = number(path, attrs, "fps")?;
        if fps <= 0.0 {
            return Err(MovieError::invalid(
                path,
                "attrs.fps",
                format!("must be positive, got {fps}"),
            ));
        }
        let source_dtype = text(path, attrs, "source_dtype")?.to_owned();
        if !SOURCE_DTYPES.contains(&source_dtype.as_str()) {
            return Err(MovieError::invalid(
                path,
                "attrs.source_dtype",
                format!(
                    "\"{}\": must be one of {}",
                    crate::base::text::escape(&source_dtype),
                    SOURCE_DTYPES.join(", ")
                ),
            ));
        }
        let pixel_to_grid = pair(path, attrs, "pixel_to_grid", true)?;
        let origin = pair(path, attrs, "origin", false)?;
        let extent = pair(path, attrs, "extent", true)?;
        if let Some(d) = attrs.get("dims")
            && *d != serde_json::json!(["t", "y", "x"])
        {
            return Err(MovieError::invalid(
                path,
                "attrs.dims",
                format!("{d} contradicts the array's [\"t\", \"y\", \"x\"]"),
            ));
        }
        manifest(path, &source_dtype)?;
        let (conc, dims) = array(path, &store, "concentration", &["<f4", ">f4"])?;
        if dims != ["t", "y", "x"] {
            return Err(MovieError::invalid(
                path,
                "concentration._ARRAY_DIMENSIONS",
                format!("{dims:?}: must be [\"t\", \"y\", \"x\"]"),
            ));
        }
        let shape = conc.shape().to_vec();
        if checked_values(shape[0], shape[1], shape[2]).is_none() {
            return Err(MovieError::invalid(
                path,
                "concentration.shape",
                format!("{shape:?}: more values than this machine can count"),
            ));
        }
        let (t, y, x) = (to_usize(shape[0]), to_usize(shape[1]), to_usize(shape[2]));
        if t == 0 || y < 2 || x < 2 {
            return Err(MovieError::invalid(
                path,
                "concentration.shape",
                format!("{shape:?}: a movie needs a frame of at least 2 x 2 pixels"),
            ));
        }
        let grid = MovieGrid {
            frames: t,
            ny: y,
            nx: x,
            fps,
            pixel_to_grid,
            origin,
        };
        let (ey, ex) = grid.extent();
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-6 * a.abs().max(b.abs());
        if !close(ey, extent.0) || !close(ex, extent.1) {
            return Err(MovieError::invalid(
                path,
                "attrs.extent",
                format!(
                    "[{}, {}] contradicts the shape {shape:?} times pixel_to_grid, [{ey}, {ex}]",
                    extent.0, extent.1
                ),
            ));
        }
        let (wind, layout) = wind(path, &store, &shape)?;
        Ok(Self {
            path: path.to_path_buf(),
            grid,
            conc,
            wind,
            layout,
        })
    }
}

fn manifest(path: &Path, source_dtype: &str) -> Result<(), MovieError> {
    let file = path.join("manifest.json");
    let text = crate::base::read::read_text(&file, crate::base::read::MAX_SMALL_FILE)
        .map_err(|e| MovieError::io(&file, "the dataset's manifest", e))?;
    let v: Value = serde_json::from_str(&text).map_err(|e| {
        MovieError::invalid(
            &file,
            format!("line {} column {}", e.line(), e.column()),
            "not JSON",
        )
    })?;
    match v.get("source_dtype") {
        Some(Value::String(s)) if s == source_dtype => Ok(()),
        Some(other) => Err(MovieError::invalid(
            &file,
            "source_dtype",
            format!(
                "{other} contradicts the dataset's attrs.source_dtype \"{}\"",
                crate::base::text::escape(source_dtype)
            ),
        )),
        None => Err(MovieError::invalid(&file, "source_dtype", "missing")),
    }
}

/// `wind_u` and `wind_v`, both or neither, on the concentration's grid or along t alone.
fn wind(
    path: &Path,
    store: &Arc<FilesystemStore>,
    shape: &[u64],
) -> Result<(Option<(ZArray, ZArray)>, WindLayout), MovieError> {
    let has = |n: &str| path.join(n).join(".zarray").exists();
    match (has("wind_u"), has("wind_v")) {
        (false, false) => return Ok((None, WindLayout::None)),
        (true, false) => return Err(MovieError::invalid(path, "wind_v", "missing beside wind_u")),
        (false, true) => return Err(MovieError::invalid(path, "wind_u", "missing beside wind_v")),
        (true, true) => {}
    }
    let types = ["<f4", ">f4", "<f8", ">f8"];
    let (u, du) = array(path, store, "wind_u", &types)?;
    let (v, dv) = array(path, store, "wind_v", &types)?;
    let mut layout = WindLayout::None;
    for (name, a, d) in [("wind_u", &u, &du), ("wind_v", &v, &dv)] {
        let l = if d == &["t", "y", "x"] && a.shape() == shape {
            WindLayout::Field
        } else if d == &["t"] && a.shape() == &shape[..1] {
            WindLayout::Uniform
        } else {
            return Err(MovieError::invalid(
                path,
                name,
                format!(
                    "dims {d:?} shape {:?}: must be [\"t\", \"y\", \"x\"] of shape {shape:?} or [\"t\"] of shape [{}]",
                    a.shape(),
                    shape[0]
                ),
            ));
        };
        if layout != WindLayout::None && l != layout {
            return Err(MovieError::invalid(
                path,
                name,
                "its dims differ from the other wind component's",
            ));
        }
        layout = l;
    }
    Ok((Some((u, v)), layout))
}

impl FrameSource for ZarrSource {
    fn grid(&self) -> &MovieGrid {
        &self.grid
    }
    fn wind(&self) -> WindLayout {
        self.layout
    }
    fn slab(&self, var: Var) -> usize {
        match self.array(var).unwrap_or(&self.conc).metadata() {
            ArrayMetadata::V2(m) => m.chunks.first().map_or(1, |c| to_usize(c.get())),
            ArrayMetadata::V3(_) => 1,
        }
    }
    // A value's decoding, and its share of its chunk's fixed cost (small chunks dominate).
    fn value_s(&self) -> f64 {
        use crate::sim::cost::{MOVIE_VALUE_S, MOVIE_ZARR_CHUNK_S};
        let vars = [Var::Concentration, Var::WindU, Var::WindV];
        (vars.iter().filter_map(|&v| self.array(v)))
            .map(|a| {
                let values: f64 = match a.metadata() {
                    ArrayMetadata::V2(m) => m.chunks.iter().map(|c| c.get() as f64).product(),
                    ArrayMetadata::V3(_) => 1.0,
                };
                MOVIE_VALUE_S + MOVIE_ZARR_CHUNK_S / values.max(1.0)
            })
            .fold(0.0, f64::max)
    }
    fn read(&self, var: Var, t0: usize, t1: usize) -> Result<Vec<f32>, MovieError> {
        let whole = Rect {
            y0: 0,
            y1: self.grid.ny,
            x0: 0,
            x1: self.grid.nx,
        };
        self.region(var, t0, t1, whole)
    }
    fn tile(&self, var: Var) -> (usize, usize) {
        match self.array(var).map(Array::metadata) {
            Some(ArrayMetadata::V2(m)) if m.chunks.len() == 3 => {
                (to_usize(m.chunks[1].get()), to_usize(m.chunks[2].get()))
            }
            _ => (self.grid.ny, self.grid.nx),
        }
    }
    fn read_tile(&self, var: Var, t0: usize, t1: usize, r: Rect) -> Result<Vec<f32>, MovieError> {
        self.region(var, t0, t1, r)
    }
}

impl ZarrSource {
    fn array(&self, var: Var) -> Option<&ZArray> {
        match (var, &self.wind) {
            (Var::Concentration, _) => Some(&self.conc),
            (Var::WindU, Some((u, _))) => Some(u),
            (Var::WindV, Some((_, v))) => Some(v),
            _ => None,
        }
    }

    /// Frames `t0..t1` of the pixels `r` of `var` (all of a 1-D wind), as f32.
    fn region(&self, var: Var, t0: usize, t1: usize, r: Rect) -> Result<Vec<f32>, MovieError> {
        let at = format!("{}[t={t0}..{t1}]", var.name());
        let Some(a) = self.array(var) else {
            return Err(MovieError::invalid(
                &self.path,
                at,
                "the dataset has no wind",
            ));
        };
        if t0 >= t1 || t1 > self.grid.frames || r.y1 > self.grid.ny || r.x1 > self.grid.nx {
            return Err(MovieError::invalid(&self.path, at, "no such frames"));
        }
        let mut ranges = Vec::with_capacity(3);
        ranges.push(t0 as u64..t1 as u64);
        if a.shape().len() == 3 {
            ranges.push(r.y0 as u64..r.y1 as u64);
            ranges.push(r.x0 as u64..r.x1 as u64);
        }
        let subset = ArraySubset::new_with_ranges(&ranges);
        let bad = |e: zarrs::array::ArrayError| {
            MovieError::invalid(
                &self.path,
                &at,
                format!(
                    "a chunk cannot be read: {}",
                    crate::base::text::message(&e.to_string())
                ),
            )
        };
        let f64_type = matches!(a.metadata(), ArrayMetadata::V2(m) if matches!(&m.dtype, DataTypeMetadataV2::Simple(s) if s.ends_with("f8")));
        if f64_type {
            let v: Vec<f64> = a.retrieve_array_subset(&subset).map_err(bad)?;
            Ok(v.into_iter().map(|x| x as f32).collect())
        } else {
            a.retrieve_array_subset(&subset).map_err(bad)
        }
    }
}
