//! plume_nav_sim's movie metadata sidecar (`MOVIE.EXT.plume-movie.yaml`, schema v1): the
//! frame rate and spatial calibration of a movie whose container does not carry them.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::error::MovieError;
use super::grid::MovieGrid;
use crate::base::read::{MAX_SMALL_FILE, read_text};

/// The sidecar as written (plume_nav_sim's `MovieMetadataSidecar`; unknown fields refused).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sidecar {
    /// Schema version: 1.
    #[serde(default = "one")]
    pub version: i64,
    /// The original movie's path (informational).
    #[serde(default)]
    pub path: Option<String>,
    /// Frames per second (Hz).
    pub fps: f64,
    /// The unit of the movie's coordinates (`pixel`, `mm`, ...).
    pub spatial_unit: String,
    /// Pixels per spatial unit (y, x); omitted exactly when `spatial_unit` is `pixel`.
    #[serde(default)]
    pub pixels_per_unit: Option<(f64, f64)>,
    /// The dataset inside an HDF5 movie; never set for other containers.
    #[serde(default)]
    pub h5_dataset: Option<String>,
}

fn one() -> i64 {
    1
}

/// Where the sidecar of `movie` stands: `movie.ext.plume-movie.yaml` (plume_nav_sim's
/// `get_default_sidecar_path`), else `movie.plume-movie.yaml` if only that exists.
pub fn sidecar_path(movie: &Path) -> PathBuf {
    let mut name = movie.as_os_str().to_owned();
    name.push(".plume-movie.yaml");
    let canonical = PathBuf::from(name);
    let short = movie.with_extension("plume-movie.yaml");
    if !canonical.exists() && short.exists() {
        short
    } else {
        canonical
    }
}

impl Sidecar {
    /// Reads and checks the sidecar at `path`, for a movie that `is_hdf5` or not.
    pub fn load(path: &Path, is_hdf5: bool) -> Result<Self, MovieError> {
        let text = read_text(path, MAX_SMALL_FILE)
            .map_err(|e| MovieError::io(path, "the movie's sidecar", e))?;
        Self::parse(&text, path, is_hdf5)
    }

    /// Parses and checks sidecar `text` (named `path` in messages).
    pub fn parse(text: &str, path: &Path, is_hdf5: bool) -> Result<Self, MovieError> {
        let s: Sidecar = serde_yaml_ng::from_str(text).map_err(|e| {
            let (line, col) = e.location().map_or((0, 0), |l| (l.line(), l.column()));
            MovieError::Sidecar {
                file: crate::base::text::path(path),
                line,
                col,
                what: crate::base::text::message(&e.to_string()),
            }
        })?;
        let bad = |field: &str, what: String| Err(MovieError::invalid(path, field, what));
        if s.version != 1 {
            return bad("version", format!("must be 1, got {}", s.version));
        }
        if !(s.fps.is_finite() && s.fps > 0.0) {
            return bad("fps", format!("must be a positive number, got {}", s.fps));
        }
        match (s.spatial_unit.as_str(), s.pixels_per_unit) {
            ("pixel", Some(_)) => {
                return bad(
                    "pixels_per_unit",
                    "must be omitted when spatial_unit is 'pixel'".into(),
                );
            }
            ("pixel", None) => {}
            (_, None) => {
                return bad(
                    "pixels_per_unit",
                    format!(
                        "must be given when spatial_unit is '{}' (not 'pixel')",
                        crate::base::text::escape(&s.spatial_unit)
                    ),
                );
            }
            (_, Some((py, px))) => {
                if !(py.is_finite() && py > 0.0 && px.is_finite() && px > 0.0) {
                    return bad(
                        "pixels_per_unit",
                        format!("entries must be positive numbers, got [{py}, {px}]"),
                    );
                }
            }
        }
        match (&s.h5_dataset, is_hdf5) {
            (None, true) => bad("h5_dataset", "must be given for an HDF5 movie".into()),
            (Some(_), false) => bad(
                "h5_dataset",
                "must not be set for a movie that is not HDF5".into(),
            ),
            _ => Ok(s),
        }
    }

    /// The grid of a movie of `t` frames of `y` x `x` pixels it describes: its frame rate
    /// and calibration, starting at (0, 0) (a sidecar gives no origin).
    pub fn grid(&self, t: u64, y: u64, x: u64) -> MovieGrid {
        let size_of = |v: u64| usize::try_from(v).unwrap_or(usize::MAX);
        MovieGrid {
            frames: size_of(t),
            ny: size_of(y),
            nx: size_of(x),
            fps: self.fps,
            pixel_to_grid: self.pixel_to_grid(),
            origin: (0.0, 0.0),
        }
    }

    /// Grid units per pixel (y, x): 1 in pixel space, else 1 / pixels_per_unit.
    pub fn pixel_to_grid(&self) -> (f64, f64) {
        match self.pixels_per_unit {
            Some((py, px)) => (1.0 / py, 1.0 / px),
            None => (1.0, 1.0),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str, h5: bool) -> Result<Sidecar, String> {
        Sidecar::parse(text, Path::new("m.npy.plume-movie.yaml"), h5).map_err(|e| e.to_string())
    }

    #[test]
    fn the_contract_examples_are_read() {
        let s = parse(
            "version: 1\npath: m.avi\nfps: 30.0\nspatial_unit: pixel\n",
            false,
        )
        .unwrap();
        assert_eq!((s.fps, s.pixel_to_grid()), (30.0, (1.0, 1.0)));
        let h = "version: 1\nfps: 120.0\nspatial_unit: mm\npixels_per_unit: [50.0, 25.0]\nh5_dataset: /exchange/data\n";
        assert_eq!(parse(h, true).unwrap().pixel_to_grid(), (0.02, 0.04));
    }

    #[test]
    fn malformed_sidecars_are_located() {
        let cases = [
            (
                "fps: 30\nspatial_unit: pixel\ncolour: red\n",
                "m.npy.plume-movie.yaml:3:1: unknown field `colour`",
            ),
            (
                "fps: -1\nspatial_unit: pixel\n",
                "fps: must be a positive number, got -1",
            ),
            (
                "fps: 1\nspatial_unit: mm\n",
                "pixels_per_unit: must be given",
            ),
            (
                "fps: 1\nspatial_unit: pixel\npixels_per_unit: [1, 1]\n",
                "must be omitted",
            ),
            (
                "fps: 1\nspatial_unit: mm\npixels_per_unit: [0, 1]\n",
                "entries must be positive",
            ),
            (
                "version: 2\nfps: 1\nspatial_unit: pixel\n",
                "version: must be 1, got 2",
            ),
            (
                "fps: 1\nspatial_unit: pixel\nh5_dataset: /d\n",
                "h5_dataset: must not be set",
            ),
            ("fps: [1\n", "m.npy.plume-movie.yaml:"),
        ];
        for (text, want) in cases {
            let e = parse(text, false).unwrap_err();
            assert!(e.contains(want), "{text:?}: {e}");
        }
        assert!(
            parse("fps: 1\nspatial_unit: pixel\n", true)
                .unwrap_err()
                .contains("h5_dataset: must be given")
        );
    }
}
