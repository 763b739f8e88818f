//! Experiments on top of the simulator and the navigators, in three groups:
//! - [`core`]: presets, single episodes with their traces, shared worlds, sweeps of presets x
//!   navigators x starts x seeds run as batches or as training-data generation;
//! - [`cluster`]: a sweep cut into shards, the shard files, their merge and parameter grids;
//! - [`measure`]: plume transects, wind statistics and speed measurements.

pub mod cluster;
pub mod core;
mod error;
pub mod measure;

pub use cluster::shard::Shard;
pub use core::episode::{Episode, run_episode};
pub use core::layout::{Layout, LayoutConfig};
pub use core::navigators::{
    BuiltIn, NavigatorFactory, NavigatorKind, UnknownNavigator, build_navigator, navigator_fn,
};
pub use core::outcome::{EpisodeResult, Outcome};
pub use core::preset::{EpisodeConfig, LocatedError, Preset, PresetError};
pub use core::shape::Shape;
pub use core::sweep::{Job, Prepared, RunOptions, Sweep};
pub use core::trace::{TRACE_COLUMNS, TraceRow, write_trace};
pub use error::ExperimentError;
