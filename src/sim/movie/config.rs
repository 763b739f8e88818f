//! A preset's `plume_movie` section: which movie the chemical sensor reads instead of the
//! filament plume, and how its units and clock map onto the world's.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::base::{FieldErrors, Validate};

/// What happens when the search outlasts the movie.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum EndPolicy {
    /// Start again from the first frame (the last frame blends into the first).
    #[default]
    Loop,
    /// Keep the last frame.
    Hold,
    /// End the episode (a failure, like the time limit).
    End,
}

impl EndPolicy {
    /// Its name in presets.
    pub fn name(self) -> &'static str {
        match self {
            EndPolicy::Loop => "loop",
            EndPolicy::Hold => "hold",
            EndPolicy::End => "end",
        }
    }
}

/// A recorded plume in place of the filament plume.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MovieConfig {
    /// The movie: a Zarr dataset (folder) or a `.npy` file with its sidecar; relative to the
    /// working directory.
    pub path: PathBuf,
    /// Metres per grid unit of the movie (m): the grid is the dataset's (`pixel_to_grid`,
    /// `origin`) or the sidecar's spatial unit (1 mm = 0.001).
    pub m_per_unit: f64,
    /// The sensor reads the movie's value times this (concentration units per movie unit).
    pub scale: f64,
    /// At the end of the movie: loop, hold or end.
    pub end: EndPolicy,
    /// The movie's time when the world starts (s): frame `time_offset_s * fps` is shown first.
    pub time_offset_s: f64,
}

impl Default for MovieConfig {
    fn default() -> Self {
        Self {
            path: PathBuf::new(),
            m_per_unit: 1.0,
            scale: 1.0,
            end: EndPolicy::Loop,
            time_offset_s: 0.0,
        }
    }
}

impl Validate for MovieConfig {
    fn validate(&self, e: &mut FieldErrors) {
        e.require(!self.path.as_os_str().is_empty(), "path", || {
            "must name the movie (a Zarr folder or a .npy file)".into()
        });
        let positive = |v: f64| v.is_finite() && v > 0.0;
        e.need(
            positive(self.m_per_unit),
            "m_per_unit",
            "a finite number > 0",
            self.m_per_unit,
        );
        e.need(
            positive(self.scale),
            "scale",
            "a finite number > 0",
            self.scale,
        );
        e.need(
            self.time_offset_s.is_finite() && self.time_offset_s >= 0.0,
            "time_offset_s",
            "a finite number >= 0",
            self.time_offset_s,
        );
    }
}
