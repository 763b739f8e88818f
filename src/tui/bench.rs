//! The dashboard without a terminal: the same state and drawing as [`super::run`], drawn into
//! ratatui's TestBackend and driven by key names. For benchmarks (`cargo bench --bench tui`),
//! screenshots and tests of code built on the dashboard.

use ratatui::Terminal;
use ratatui::backend::TestBackend;

use super::app::{App, TrainStatus, Training};
use super::error::{Refusal, TuiError};
use super::input::handle_key;
use super::keymap::{Key, Keymap};
use super::render::Ui;
use super::theme::{Colors, Marker, Theme};
use crate::anfis::{EpochReport, Model};
use crate::base::Checked;
use crate::experiment::Preset;

/// A dashboard of `width` x `height` cells with no terminal behind it.
pub struct Headless {
    app: App,
    ui: Ui,
    terminal: Terminal<TestBackend>,
}

impl Headless {
    /// The dashboard on `preset`, paused, with the default keys, no model, and `marker` and
    /// colour as `--marker` and `--no-color` would set them.
    pub fn new(
        preset: Checked<Preset>,
        width: u16,
        height: u16,
        marker: Marker,
        color: bool,
    ) -> Result<Self, TuiError> {
        let mut app = App::new(preset, Keymap::default())?;
        app.episode_mut().set_paused(true);
        let terminal = Terminal::new(TestBackend::new(width, height))
            .map_err(|e| Refusal::TestTerminal(e.to_string()))?;
        Ok(Self {
            app,
            ui: Ui::new(
                Theme::new(if color { Colors::Ansi16 } else { Colors::None }),
                marker,
            ),
            terminal,
        })
    }

    /// Advances the simulation by up to `steps` control steps; returns how many were taken.
    pub fn advance(&mut self, steps: usize) -> usize {
        self.app.advance(steps)
    }

    /// Presses a key named as in keymap files (`q`, `?`, `ctrl-c`, `space`, `enter`).
    pub fn press(&mut self, key: &str) -> Result<(), TuiError> {
        let key = Key::parse(key).map_err(Refusal::UnknownKey)?;
        handle_key(&mut self.app, key);
        Ok(())
    }

    /// Loads a model: the MF panel shows it, and the ANFIS navigator runs it on the next reset.
    pub fn set_model(&mut self, model: Model) {
        self.app.set_model(model);
    }

    /// Shows a training run's curves as if it had run (running, or done when `finished`).
    pub fn show_training(&mut self, history: Vec<EpochReport>, finished: bool) {
        let elapsed_s = history.iter().map(|r| r.seconds).sum();
        self.app.training_mut().show(Training {
            history,
            status: if finished {
                TrainStatus::Done
            } else {
                TrainStatus::Running
            },
            elapsed_s,
            ..Training::default()
        });
    }

    /// Draws one whole frame.
    pub fn draw(&mut self) -> Result<(), TuiError> {
        let (ui, app) = (&mut self.ui, &self.app);
        self.terminal
            .draw(|f| ui.draw(f, app))
            .map_err(|e| Refusal::TestTerminal(e.to_string()))?;
        Ok(())
    }

    /// The last frame drawn, one quoted line per row (TestBackend's text form).
    pub fn screen(&self) -> String {
        self.terminal.backend().to_string()
    }

    /// Live puffs in the current episode's world.
    pub fn puffs(&self) -> usize {
        self.app.episode().get().world().plume().len()
    }

    /// Whether the user has asked to quit.
    pub fn quit(&self) -> bool {
        self.app.quit()
    }
}
