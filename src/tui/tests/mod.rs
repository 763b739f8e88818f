//! The dashboard's tests without a terminal: state transitions ([`app`], [`training`],
//! [`presets`]), what a quit key closes ([`close`]), saves, backups and autosaves
//! ([`save`]), the freezes users hit ([`freeze`]), drawing with ratatui's TestBackend and
//! insta snapshots ([`render`], [`screens`], the statistics [`stats`]), the maps over the plume ([`map`]), a recorded plume ([`movie`]), races ([`race`]), exported frames (`frame`), nothing
//! cut at 80 x 24 ([`fit80`]), and the keymap table of docs/dashboard.md ([`docs`]). The
//! end-to-end tests in tmux are `tests/tui_e2e.rs`.

mod app;
mod close;
mod common;
mod dialog;
mod docs;
mod fit80;
#[cfg(feature = "plot")]
mod frame;
mod freeze;
mod map;
mod mfs;
mod movie;
mod presets;
mod race;
mod render;
mod save;
mod screens;
mod stats;
mod training;
