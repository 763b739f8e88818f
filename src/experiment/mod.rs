//! Experiments on top of the simulator and the navigators. What a user needs is re-exported
//! here (a [`Preset`], an [`Episode`], navigators by [`NavigatorKind`] or a
//! [`NavigatorFactory`], a [`Sweep`] with its [`EpisodeRecord`]s and [`Summary`], training
//! data by [`GenerateSpec`]); the code sits in three groups:
//! - core (crate-private, everything a user needs is re-exported here): presets, episodes,
//!   one world shared by many searches, sweeps, batches and their statistics, training-data
//!   generation, traces and layouts;
//! - [`cluster`]: a sweep cut into shards, the shard files, their merge, parameter grids;
//! - [`measure`]: plume transects, wind statistics and speed measurements.

pub mod cluster;
pub(crate) mod core;
mod error;
pub mod measure;

pub use core::batch::{
    EpisodeRecord, RECORD_COLUMNS, Summaries, Summary, summarize, wilson, write_records_csv,
};
pub use core::builtin;
pub use core::cost;
pub use core::episode::{Episode, run_episode};
pub use core::field_path::PresetField;
pub use core::generate::{GenerateSpec, Generated};
pub use core::layout::{Layout, LayoutConfig};
pub use core::navigators::{
    BuiltIn, NavigatorFactory, NavigatorKind, UnknownNavigator, build_navigator, model_fingerprint,
    navigator_fn,
};
pub use core::outcome::{EpisodeResult, Outcome};
pub use core::placement::{with_random_layouts, with_sources};
pub use core::preset::{EpisodeConfig, LocatedError, Preset, PresetError};
pub use core::replay::Replay;
pub use core::shape::{MAX_RUN_EPISODES, Shape, checked_product};
pub use core::shard::Shard;
pub use core::sweep::{Job, Prepared, RunOptions, Sweep};
pub use core::trace::{TRACE_COLUMNS, TraceRow, TraceWriter, write_trace};
pub use core::trace_read::{parse_trace, read_trace};
pub use error::ExperimentError;
