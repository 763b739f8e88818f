//! anfis-osl: odor source localization research in one crate.
//!
//! Layers, lowest first; a layer never imports a higher one:
//! - [`base`], the foundation every layer may use (field errors, checked parameters, atomic
//!   file writes, fingerprints);
//! - [`sim`] and [`anfis`] side by side at the bottom, blind to each other;
//! - [`nav`], the navigators (instructors and the ANFIS navigator);
//! - [`experiment`], episodes, batches and data generation;
//! - [`plot`], figures of traces, training logs, models and eval summaries (SVG, PNG).
//!
//! - [`tui`], the terminal dashboard, on top of everything (the only module that imports
//!   ratatui, crossterm and tokio).
//!
//! # The front door
//!
//! The types a user needs are re-exported here, from the layer that owns each: a scenario
//! ([`Preset`]), its simulated [`World`], navigators by name ([`NavigatorKind`]) or your own
//! ([`NavigatorFactory`], [`navigator_fn`]), one [`Episode`], a batch ([`Sweep`]) with its
//! [`EpisodeRecord`]s and [`Summary`], training data ([`GenerateSpec`], [`Dataset`]),
//! training parameters ([`TrainParams`]) and a [`Model`].
//!
//! ```
//! use anfis_osl::{Episode, NavigatorKind, Preset, Sweep, TrainParams, Validate, World};
//!
//! // A scenario: name only what differs from presets/default.ron.
//! let preset = Preset::parse("(wind: (u0: (1.0, 0.0)), episode: (warmup_s: 60.0))", "t.ron")?;
//! let world = World::new(preset.world(), 7); // the simulator alone: plume, wind, robot
//! assert_eq!(world.time_s(), 0.0);
//! // One episode, stepped as the dashboard steps it, with the moth-inspired instructor.
//! let moth = NavigatorKind::Moth.factory(None);
//! let mut episode = Episode::new(&preset, moth.build(&preset)?, 7, false);
//! while episode.step().is_none() {}
//! // A batch (presets x navigators x starts x seeds) and its Table III summary.
//! let bayes = "bayes".parse::<NavigatorKind>()?.factory(None);
//! let presets = vec![("t".to_string(), preset)];
//! let sweep = Sweep { presets, navigators: vec![moth, bayes], starts: vec![], seeds: vec![1, 2] };
//! let table = anfis_osl::summarize(&sweep.run(&|| {})?);
//! assert!(table.iter().all(|row| row.episodes == 2));
//! // A shipped model drives the ANFIS navigator; training parameters are checked whole.
//! let model = anfis_osl::anfis::load_model("models/fu-anfis.ron".as_ref())?;
//! let anfis = NavigatorKind::Anfis.factory(Some(std::sync::Arc::new(model)));
//! assert_eq!(anfis.name(), "anfis");
//! assert!(TrainParams { epochs: 0, ..TrainParams::default() }.check().is_err());
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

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

pub use anfis::{Dataset, Model, TrainParams};
pub use base::{Checked, Validate};
pub use experiment::{
    Episode, EpisodeRecord, EpisodeResult, ExperimentError, GenerateSpec, Generated,
    NavigatorFactory, NavigatorKind, Outcome, Preset, RunOptions, Summaries, Summary, Sweep,
    navigator_fn, summarize,
};
pub use nav::Navigator;
pub use sim::World;
