//! anfis-osl: odor source localization research in one crate.
//!
//! Layers, lowest first; a layer never imports a higher one:
//! - [`base`], the foundation every layer may use (field errors, checked parameters, atomic
//!   file writes);
//! - [`sim`] and [`anfis`] side by side at the bottom, blind to each other;
//! - [`nav`], the navigators (instructors and the ANFIS navigator);
//! - [`experiment`], episodes, batches and data generation;
//! - [`plot`], figures of traces, training logs, models and eval summaries (SVG, PNG).
//!
//! - [`tui`], the terminal dashboard, on top of everything (the only module that imports
//!   ratatui, crossterm and tokio).

// User input must never reach a panic: no unwrap or expect in the library or the binary
// (tests may: a failed unwrap is a failed test).
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

pub mod anfis;
pub mod base;
pub mod experiment;
#[cfg(test)]
mod fuzz;
pub mod nav;
#[cfg(feature = "plot")]
pub mod plot;
pub mod sim;
#[cfg(feature = "tui")]
pub mod tui;
