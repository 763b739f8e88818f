//! Recorded plumes: plume movies (plume_nav_sim's Zarr datasets, numpy `.npy` arrays and
//! HDF5 datasets with their YAML sidecars) read a chunk of frames at a time through a bounded cache, checked
//! before a search starts, and played as the world's plume ([`MovieField`]).
//!
//! Sampling: bilinear between pixel centres, linear between frames, zero outside the movie
//! ([`MovieGrid::sample`]).

mod cache;
mod config;
mod error;
mod field;
mod grid;
mod h5;
mod npy;
mod opened;
mod shared;
mod sidecar;
mod source;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod tests_h5;
#[cfg(test)]
mod tests_tiles;
mod tiles;
mod write;
mod zarr;

pub use config::{EndPolicy, MovieConfig};
pub use error::MovieError;
pub use field::MovieField;
pub use grid::MovieGrid;
pub use opened::Movie;
pub use shared::open_shared;
pub use sidecar::{Sidecar, sidecar_path};
pub use source::{Var, WindLayout};
pub use write::ZarrWriter;
pub use zarr::SCHEMA_VERSION;
