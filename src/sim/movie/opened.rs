//! An opened plume movie: its container (Zarr dataset, or `.npy` or HDF5 with a sidecar) checked,
//! every frame scanned once for what would spoil a search (an undecodable chunk, NaN or
//! infinite values), and frames handed out a tile at a time through a bounded cache.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use super::cache::FrameCache;
use super::error::MovieError;
use super::grid::MovieGrid;
use super::h5::Hdf5Source;
use super::npy::NpySource;
use super::source::{FrameSource, Var, WindLayout};
use super::tiles::Tiling;
use super::zarr::ZarrSource;
use crate::base::{Allow, Estimate};
use crate::sim::Area;
use crate::sim::cost::MOVIE_CACHE_BYTES;

/// A plume movie, shared by every search that reads it.
#[derive(Debug)]
pub struct Movie {
    path: PathBuf,
    source: Box<dyn FrameSource>,
    cache: Mutex<FrameCache>,
}

/// How `source` cuts `var`'s frames into tiles: its chunks in y and x, or one value a frame
/// for a uniform wind.
fn tiling(source: &dyn FrameSource, var: Var) -> Tiling {
    let g = source.grid();
    match (var, source.wind()) {
        (Var::WindU | Var::WindV, WindLayout::Uniform) => Tiling::whole(1, 1),
        _ => {
            let (th, tw) = source.tile(var);
            Tiling::new(g.ny, g.nx, th, tw)
        }
    }
}

/// The container `path` is, opened (not yet scanned).
fn source(path: &Path) -> Result<Box<dyn FrameSource>, MovieError> {
    let meta = std::fs::metadata(path).map_err(|e| MovieError::io(path, "the movie", e))?;
    let ext = path
        .extension()
        .and_then(|e| e.to_str())
        .map(str::to_ascii_lowercase);
    if meta.is_dir() {
        return Ok(Box::new(ZarrSource::open(path)?));
    }
    match ext.as_deref() {
        Some("npy") => Ok(Box::new(NpySource::open(path)?)),
        Some("h5" | "hdf5") => Ok(Box::new(Hdf5Source::open(path)?)),
        _ => Err(MovieError::invalid(
            path,
            "container",
            "not a plume movie: give a Zarr dataset (a folder), or a .npy, .h5 or .hdf5 file with its .plume-movie.yaml sidecar",
        )),
    }
}

impl Movie {
    /// Values to decode when scanning the movie: every frame of every variable.
    fn values(source: &dyn FrameSource) -> f64 {
        let g = source.grid();
        let frame = g.frame_len() as f64;
        let wind = match source.wind() {
            WindLayout::None => 0.0,
            WindLayout::Uniform => 2.0,
            WindLayout::Field => 2.0 * frame,
        };
        g.frames as f64 * (frame + wind)
    }

    /// What opening a movie of `values` values at `value_s` (s) each costs: scanning every
    /// value once, and the cache it then holds.
    pub fn scan_estimate(values: f64, value_s: f64) -> Estimate {
        Estimate::new(values * value_s, MOVIE_CACHE_BYTES as f64)
    }

    /// Opens the movie at `path`, checks its container, and scans every frame (refusing an
    /// undecodable chunk or a NaN or infinite value, naming the frame), after checking what
    /// the scan costs against the ceilings (`allow` lifts them).
    pub fn open(path: &Path, allow: Allow) -> Result<Arc<Movie>, MovieError> {
        let source = source(path)?;
        let values = Self::values(source.as_ref());
        let job = format!("reading the plume movie {}", crate::base::text::path(path));
        crate::base::cost::check(
            job,
            Self::scan_estimate(values, source.value_s()),
            || {
                let g = source.grid();
                format!("{} frames of {} x {} pixels", g.frames, g.ny, g.nx)
            },
            allow,
        )?;
        for var in [Var::Concentration, Var::WindU, Var::WindV] {
            let t = tiling(source.as_ref(), var);
            let slab_bytes = (source.slab(var))
                .saturating_mul(t.tile_len())
                .saturating_mul(size_of::<f32>());
            if slab_bytes.saturating_mul(2) > MOVIE_CACHE_BYTES {
                return Err(MovieError::invalid(
                    path,
                    format!("{}.chunks", var.name()),
                    format!(
                        "a chunk of {} frames of {} x {} pixels decodes to {} bytes, more than half the {} bytes of frames held: rechunk along t, or in y and x",
                        source.slab(var),
                        t.th,
                        t.tw,
                        slab_bytes,
                        MOVIE_CACHE_BYTES
                    ),
                ));
            }
        }
        let movie = Movie {
            path: path.to_path_buf(),
            source,
            cache: Mutex::new(FrameCache::new(MOVIE_CACHE_BYTES)),
        };
        movie.scan()?;
        Ok(Arc::new(movie))
    }

    fn vars(&self) -> &'static [Var] {
        match self.source.wind() {
            WindLayout::None => &[Var::Concentration],
            _ => &[Var::Concentration, Var::WindU, Var::WindV],
        }
    }

    /// Every chunk of every variable decoded once and its values checked finite.
    fn scan(&self) -> Result<(), MovieError> {
        let frames = self.grid().frames;
        for &var in self.vars() {
            let slab = self.source.slab(var).max(1);
            let t = self.tiling(var);
            for t0 in (0..frames).step_by(slab) {
                let t1 = (t0 + slab).min(frames);
                for n in 0..t.count() {
                    let v = self.read(var, t0, t1, n)?;
                    let Some(i) = v.iter().position(|x| !x.is_finite()) else {
                        continue;
                    };
                    let r = t.rect(n);
                    let (k, rest) = (t0 + i / r.len(), i % r.len());
                    let w = r.x1 - r.x0;
                    let at = if self.values_per_frame(var) > 1 {
                        format!(
                            "{}[t={k}, y={}, x={}]",
                            var.name(),
                            r.y0 + rest / w,
                            r.x0 + rest % w
                        )
                    } else {
                        format!("{}[t={k}]", var.name())
                    };
                    return Err(MovieError::invalid(
                        &self.path,
                        at,
                        format!("{} in frame {k}: a movie's values must be finite", v[i]),
                    ));
                }
            }
        }
        Ok(())
    }

    /// How `var`'s frames are cut into the tiles read and cached.
    pub fn tiling(&self, var: Var) -> Tiling {
        tiling(self.source.as_ref(), var)
    }

    /// Frames `t0..t1` of tile `n` of `var`, checked to be as many values as asked for.
    fn read(&self, var: Var, t0: usize, t1: usize, n: usize) -> Result<Vec<f32>, MovieError> {
        let t = self.tiling(var);
        let r = t.rect(n);
        let v = if t.count() == 1 {
            self.source.read(var, t0, t1)?
        } else {
            self.source.read_tile(var, t0, t1, r)?
        };
        let want = (t1 - t0) * r.len();
        if v.len() != want {
            return Err(MovieError::invalid(
                &self.path,
                format!(
                    "{}[t={t0}..{t1}, y={}..{}, x={}..{}]",
                    var.name(),
                    r.y0,
                    r.y1,
                    r.x0,
                    r.x1
                ),
                format!("{} values read, {want} expected", v.len()),
            ));
        }
        Ok(v)
    }

    fn values_per_frame(&self, var: Var) -> usize {
        match (var, self.source.wind()) {
            (Var::Concentration, _) | (_, WindLayout::Field) => self.grid().frame_len(),
            _ => 1,
        }
    }

    /// The file or folder it was read from.
    pub fn path(&self) -> &Path {
        &self.path
    }
    /// Its frames, size, frame rate and grid.
    pub fn grid(&self) -> &MovieGrid {
        self.source.grid()
    }
    /// How its wind is given.
    pub fn wind(&self) -> WindLayout {
        self.source.wind()
    }
    /// Bytes of decoded frames held now (at most `sim::cost::MOVIE_CACHE_BYTES`).
    pub fn cached_bytes(&self) -> usize {
        self.cache
            .lock()
            .unwrap_or_else(|p| p.into_inner())
            .used_bytes()
    }

    /// Tile `n` of frame `k` of `var` (row-major, see [`Movie::tiling`]), read with the
    /// slab of frames around it on a cache miss.
    pub fn tile(&self, var: Var, k: usize, n: usize) -> Result<Arc<[f32]>, MovieError> {
        let mut cache = self.cache.lock().unwrap_or_else(|p| p.into_inner());
        if let Some(f) = cache.get(var, k, n) {
            return Ok(f);
        }
        let (frames, tiles) = (self.grid().frames, self.tiling(var).count());
        if k >= frames || n >= tiles {
            return Err(MovieError::invalid(
                &self.path,
                format!("{}[t={k}] tile {n}", var.name()),
                "no such frame",
            ));
        }
        let slab = self.source.slab(var).max(1);
        let t0 = k - k % slab;
        let t1 = (t0 + slab).min(frames);
        let values = self.read(var, t0, t1, n)?;
        let per = values.len() / (t1 - t0);
        let mut want = None;
        for (i, chunk) in values.chunks(per.max(1)).enumerate() {
            let f: Arc<[f32]> = chunk.into();
            if t0 + i == k {
                want = Some(f.clone());
            }
            cache.put(var, t0 + i, n, f);
        }
        want.ok_or_else(|| {
            MovieError::invalid(
                &self.path,
                format!("{}[t={k}]", var.name()),
                "no such frame",
            )
        })
    }

    /// Frame `k` of `var` whole (`ny * nx` values row-major, or 1 for a uniform wind), put
    /// together from its tiles.
    pub fn frame(&self, var: Var, k: usize) -> Result<Arc<[f32]>, MovieError> {
        let t = self.tiling(var);
        let mut f = vec![0.0; t.ny * t.nx];
        for n in 0..t.count() {
            let tile = self.tile(var, k, n)?;
            let r = t.rect(n);
            let w = r.x1 - r.x0;
            for (i, row) in (r.y0..r.y1).zip(tile.chunks(w)) {
                f[i * t.nx + r.x0..i * t.nx + r.x1].copy_from_slice(row);
            }
        }
        Ok(f.into())
    }

    /// Refuses a search `area` (m) the movie does not cover at `m_per_unit` (m per grid
    /// unit), naming both rectangles.
    pub fn check_covers(&self, area: &Area, m_per_unit: f64) -> Result<(), MovieError> {
        let (x0, x1, y0, y1) = self.grid().bounds();
        let (x0, x1, y0, y1) = (
            x0 * m_per_unit,
            x1 * m_per_unit,
            y0 * m_per_unit,
            y1 * m_per_unit,
        );
        let eps = 1e-9 * (x1 - x0).abs().max(y1 - y0).max(1.0);
        if area.x_min + eps < x0
            || area.x_max > x1 + eps
            || area.y_min + eps < y0
            || area.y_max > y1 + eps
        {
            return Err(MovieError::invalid(
                &self.path,
                "extent",
                format!(
                    "the movie covers x {x0}..{x1} m, y {y0}..{y1} m at {m_per_unit} m per grid unit, smaller than the search area x {}..{} m, y {}..{} m",
                    area.x_min, area.x_max, area.y_min, area.y_max
                ),
            ));
        }
        Ok(())
    }
}
