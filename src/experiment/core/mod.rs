//! The experiment's core: presets, episodes and the searches inside them, one world shared by
//! many searches, sweeps, the navigators by name, batches with their statistics, training-data
//! generation, traces, source layouts and a sweep's shape.

pub mod batch;
pub mod builtin;
pub mod cost;
pub mod episode;
pub mod field_path;
pub mod generate;
pub mod layout;
pub mod navigators;
pub mod outcome;
pub mod placement;
pub mod preset;
mod preset_check;
pub mod replay;
mod schedule;
mod search;
pub mod shape;
pub mod shard;
mod shared;
pub mod sweep;
pub mod trace;
pub mod trace_read;
