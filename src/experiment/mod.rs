//! Experiments on top of the simulator and the navigators: presets, single episodes with their
//! traces, plume statistics and speed measurements.

pub mod batch;
pub mod episode;
pub mod generate;
pub mod locate;
pub mod navigators;
pub mod preset;
pub mod speed;
pub mod trace;
pub mod transect;
pub mod wind_stats;

pub use episode::{Episode, EpisodeResult, Outcome, run_episode};
pub use navigators::{NavigatorKind, build_navigator};
pub use preset::{EpisodeConfig, Preset, PresetError};
pub use trace::{TRACE_HEADER, TraceRow, write_trace};
