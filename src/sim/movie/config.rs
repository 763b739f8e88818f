//! A preset's `plume_movie` section: which movie the chemical sensor reads instead of the
//! filament plume, and how its units and clock map onto the world's.

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

use crate::base::{FieldErrors, Validate};

/// What happens when the search outlasts the movie. Written as its name, a string
/// (`"loop"`), so that a preset passes through parameter sweeps, which handle presets as RON
/// values (where a bare variant name is lost); read from either the string or the bare name
/// (`end: loop`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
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
    /// Every policy.
    pub const ALL: [EndPolicy; 3] = [EndPolicy::Loop, EndPolicy::Hold, EndPolicy::End];
    const NAMES: [&'static str; 3] = ["loop", "hold", "end"];

    /// Its name in presets.
    pub fn name(self) -> &'static str {
        match self {
            EndPolicy::Loop => "loop",
            EndPolicy::Hold => "hold",
            EndPolicy::End => "end",
        }
    }
}

impl Serialize for EndPolicy {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> Deserialize<'de> for EndPolicy {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        // Untagged, serde buffers what it reads, and ron hands a buffer a bare name as its
        // text: `loop` and `"loop"` (in a file or a RON value) read alike.
        #[derive(Deserialize)]
        #[serde(untagged, expecting = "loop, hold or end")]
        enum Raw {
            Name(String),
        }
        let Raw::Name(name) = Raw::deserialize(d)?;
        (EndPolicy::ALL.into_iter().find(|p| p.name() == name))
            .ok_or_else(|| serde::de::Error::unknown_variant(&name, &EndPolicy::NAMES))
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
