//! The dashboard's tests without a terminal: state transitions ([`app`]), drawing with
//! ratatui's TestBackend and insta snapshots ([`render`]), and the keymap table of
//! docs/dashboard.md ([`docs`]). The end-to-end tests in tmux are `tests/tui_e2e.rs`.

mod app;
mod docs;
mod freeze;
mod render;
