//! Writing a movie in plume_nav_sim's Zarr v2 contract: the group's attrs, a float32
//! `concentration` (t, y, x) chunked along t (and in y and x if asked), optional `wind_u`/`wind_v` (m/s), and
//! `manifest.json`. The fill value is NaN, never 0: xarray turns values equal to an array's
//! fill value into NaN, so a zero must not be one. Frames are written a chunk at a time.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde_json::{Value, json};
use zarrs::array::{Array, ArrayMetadata, ArrayMetadataV2, ArraySubset};
use zarrs::filesystem::FilesystemStore;
use zarrs::group::{Group, GroupMetadata};
use zarrs::metadata::v2::{DataTypeMetadataV2, GroupMetadataV2, MetadataV2};

use super::error::MovieError;
use super::grid::MovieGrid;
use super::source::WindLayout;
use super::zarr::SCHEMA_VERSION;

type ZArray = Array<FilesystemStore>;

/// A Zarr movie being written, frame by frame.
#[derive(Debug)]
pub struct ZarrWriter {
    path: PathBuf,
    part: PathBuf,
    grid: MovieGrid,
    chunk_t: usize,
    arrays: Vec<ZArray>,
    layout: WindLayout,
    buffers: Vec<Vec<f32>>,
    frames: usize,
}

fn zerr(path: &Path, field: &str, e: impl std::fmt::Display) -> MovieError {
    MovieError::invalid(
        path,
        field,
        format!(
            "cannot be written: {}",
            crate::base::text::message(&e.to_string())
        ),
    )
}

impl ZarrWriter {
    /// Starts the dataset `path` (written as `path.part`, renamed when whole) for `grid`'s
    /// frames, in chunks of `chunk` (t, y, x; frames, rows, columns; each clamped to the
    /// movie's), with `wind` arrays or none; `source_dtype` and `cli_args` go into the attrs
    /// and the manifest.
    pub fn create(
        path: &Path,
        grid: MovieGrid,
        chunk: [usize; 3],
        wind: WindLayout,
        source_dtype: &str,
        cli_args: &[String],
    ) -> Result<Self, MovieError> {
        if path.exists() {
            return Err(MovieError::invalid(
                path,
                "output",
                "exists: remove it or choose another --out",
            ));
        }
        let mut part = path.as_os_str().to_owned();
        part.push(".part");
        let part = PathBuf::from(part);
        if part.exists() {
            std::fs::remove_dir_all(&part)
                .map_err(|e| MovieError::io(&part, "an unfinished earlier output", e))?;
        }
        std::fs::create_dir_all(&part)
            .map_err(|e| MovieError::io(&part, "the output folder", e))?;
        let store = Arc::new(FilesystemStore::new(&part).map_err(|e| zerr(path, "store", e))?);
        let (ey, ex) = grid.extent();
        let attrs = json!({
            "schema_version": SCHEMA_VERSION,
            "fps": grid.fps,
            "source_dtype": source_dtype,
            "pixel_to_grid": [grid.pixel_to_grid.0, grid.pixel_to_grid.1],
            "origin": [grid.origin.0, grid.origin.1],
            "extent": [ey, ex],
            "dims": ["t", "y", "x"],
        });
        let attrs = json_map(attrs);
        let group = Group::new_with_metadata(
            store.clone(),
            "/",
            GroupMetadata::V2(GroupMetadataV2::new().with_attributes(attrs)),
        )
        .map_err(|e| zerr(path, ".zgroup", e))?;
        group
            .store_metadata()
            .map_err(|e| zerr(path, ".zgroup", e))?;
        let chunk_t = chunk[0].clamp(1, grid.frames.max(1));
        let (t, y, x) = (grid.frames as u64, grid.ny as u64, grid.nx as u64);
        let (cy, cx) = (
            chunk[1].clamp(1, grid.ny.max(1)) as u64,
            chunk[2].clamp(1, grid.nx.max(1)) as u64,
        );
        let mut arrays = vec![array(
            &store,
            path,
            "concentration",
            vec![t, y, x],
            vec![chunk_t as u64, cy, cx],
            &["t", "y", "x"],
        )?];
        match wind {
            WindLayout::None => {}
            WindLayout::Field => {
                for n in ["wind_u", "wind_v"] {
                    arrays.push(array(
                        &store,
                        path,
                        n,
                        vec![t, y, x],
                        vec![chunk_t as u64, cy, cx],
                        &["t", "y", "x"],
                    )?);
                }
            }
            WindLayout::Uniform => {
                for n in ["wind_u", "wind_v"] {
                    arrays.push(array(
                        &store,
                        path,
                        n,
                        vec![t],
                        vec![chunk_t as u64],
                        &["t"],
                    )?);
                }
            }
        }
        let manifest = json!({
            "created_at": "1970-01-01T00:00:00Z",
            "package_version": null,
            "cli_args": cli_args,
            "source_dtype": source_dtype,
            "env": {},
        });
        let text =
            serde_json::to_string_pretty(&manifest).map_err(|e| zerr(path, "manifest.json", e))?;
        std::fs::write(part.join("manifest.json"), text)
            .map_err(|e| MovieError::io(&part, "manifest.json", e))?;
        let n = arrays.len();
        Ok(Self {
            path: path.to_path_buf(),
            part,
            grid,
            chunk_t,
            arrays,
            layout: wind,
            buffers: vec![Vec::new(); n],
            frames: 0,
        })
    }

    /// Appends one frame: `conc` row-major (`ny * nx`), and the wind (u, v) when the dataset
    /// has one (`ny * nx` each, or 1 each for a uniform wind), in m/s.
    pub fn push(&mut self, conc: &[f32], wind: Option<(&[f32], &[f32])>) -> Result<(), MovieError> {
        let per_wind = match self.layout {
            WindLayout::Field => self.grid.frame_len(),
            _ => 1,
        };
        let ok = conc.len() == self.grid.frame_len()
            && match (self.layout, wind) {
                (WindLayout::None, None) => true,
                (WindLayout::None, Some(_)) | (_, None) => false,
                (_, Some((u, v))) => u.len() == per_wind && v.len() == per_wind,
            };
        if !ok || self.frames >= self.grid.frames {
            return Err(MovieError::invalid(
                &self.path,
                format!("frame {}", self.frames),
                "does not fit the dataset",
            ));
        }
        self.buffers[0].extend_from_slice(conc);
        if let Some((u, v)) = wind {
            self.buffers[1].extend_from_slice(u);
            self.buffers[2].extend_from_slice(v);
        }
        self.frames += 1;
        if self.frames.is_multiple_of(self.chunk_t) || self.frames == self.grid.frames {
            self.flush()?;
        }
        Ok(())
    }

    fn flush(&mut self) -> Result<(), MovieError> {
        let t0 = ((self.frames - 1) / self.chunk_t * self.chunk_t) as u64;
        for (a, buf) in self.arrays.iter().zip(&mut self.buffers) {
            let name = a.path().as_str().trim_start_matches('/').to_owned();
            let ranges: Vec<_> = std::iter::once(t0..self.frames as u64)
                .chain(a.shape()[1..].iter().map(|&n| 0..n))
                .collect();
            a.store_array_subset(&ArraySubset::new_with_ranges(&ranges), buf.as_slice())
                .map_err(|e| zerr(&self.path, &name, e))?;
            buf.clear();
        }
        Ok(())
    }

    /// Checks every frame was given and moves the dataset into place.
    pub fn finish(self) -> Result<PathBuf, MovieError> {
        if self.frames != self.grid.frames {
            return Err(MovieError::invalid(
                &self.path,
                "frames",
                format!("{} of {} written", self.frames, self.grid.frames),
            ));
        }
        std::fs::rename(&self.part, &self.path)
            .map_err(|e| MovieError::io(&self.path, "the finished dataset into place", e))?;
        Ok(self.path)
    }
}

fn array(
    store: &Arc<FilesystemStore>,
    path: &Path,
    name: &str,
    shape: Vec<u64>,
    chunks: Vec<u64>,
    dims: &[&str],
) -> Result<ZArray, MovieError> {
    let chunks = chunks
        .into_iter()
        .map(|c| std::num::NonZeroU64::new(c.max(1)).ok_or_else(|| zerr(path, name, "empty chunk")))
        .collect::<Result<Vec<_>, _>>()?;
    let compressor: MetadataV2 = serde_json::from_value(json!({"id": "zstd", "level": 3}))
        .map_err(|e| zerr(path, name, e))?;
    let fill = serde_json::from_value(json!("NaN")).map_err(|e| zerr(path, name, e))?;
    let meta = ArrayMetadataV2::new(
        shape,
        chunks,
        DataTypeMetadataV2::Simple("<f4".into()),
        fill,
        Some(compressor),
        None,
    )
    .with_attributes(json_map(json!({"_ARRAY_DIMENSIONS": dims})));
    let a = Array::new_with_metadata(store.clone(), &format!("/{name}"), ArrayMetadata::V2(meta))
        .map_err(|e| zerr(path, name, e))?;
    a.store_metadata().map_err(|e| zerr(path, name, e))?;
    Ok(a)
}

fn json_map(v: Value) -> serde_json::Map<String, Value> {
    match v {
        Value::Object(m) => m,
        _ => serde_json::Map::new(),
    }
}
