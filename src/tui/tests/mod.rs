//! The dashboard's tests without a terminal: state transitions ([`app`], [`training`],
//! [`presets`]), saves, backups and autosaves ([`save`]), the freezes users hit ([`freeze`]), drawing with ratatui's TestBackend and
//! insta snapshots ([`render`], [`screens`]), and the keymap table of docs/dashboard.md
//! ([`docs`]). The end-to-end tests in tmux are `tests/tui_e2e.rs`.

mod app;
mod common;
mod docs;
mod freeze;
mod presets;
mod render;
mod save;
mod screens;
mod training;
