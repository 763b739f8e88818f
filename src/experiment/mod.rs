//! Experiments on top of the simulator and the navigators: presets, single episodes with their
//! traces, sweeps of presets x navigators x starts x seeds run as batches or as training-data
//! generation, plume and wind statistics and speed measurements.

pub mod batch;
pub mod episode;
mod error;
pub mod generate;
pub mod grid;
pub mod layout;
mod locate;
pub mod merge;
pub mod navigators;
pub mod preset;
mod search;
pub mod shape;
pub mod shard;
pub mod shard_file;
mod shared;
pub mod speed;
pub mod sweep;
pub mod trace;
pub mod transect;
pub mod wind_stats;

pub use episode::{Episode, EpisodeResult, Outcome, run_episode};
pub use error::ExperimentError;
pub use layout::{Layout, LayoutConfig};
pub use navigators::{
    BuiltIn, NavigatorFactory, NavigatorKind, UnknownNavigator, build_navigator, navigator_fn,
};
pub use preset::{EpisodeConfig, LocatedError, Preset, PresetError};
pub use shape::Shape;
pub use shard::Shard;
pub use sweep::{Job, Prepared, RunOptions, Sweep};
pub use trace::{TRACE_COLUMNS, TraceRow, write_trace};
