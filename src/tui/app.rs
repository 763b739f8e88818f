//! The dashboard's state and its small transitions: no terminal and no clock, so every
//! transition is tested directly (`tests/app.rs`). The episode lifecycle is `episodes.rs`,
//! what keys ask for `actions.rs`, training `trainer.rs`, file prompts `files.rs`.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use crate::base::Checked;
use crate::experiment::{NavigatorKind, Preset};

use super::cost;
pub use super::episode_slot::{EpisodeSlot, LastResult};
use super::error::{Refusal, TuiError};
use super::form::Form;
use super::frame_export::FigureWriter;
use super::keymap::Keymap;
use super::messages::{Level, Messages};
use super::model::{self, Model};
use super::model_slot::ModelSlot;
use super::prefetch;
use super::preset_slot::PresetSlot;
use super::prompt::Prompt;
use super::stats::Stats;
pub use super::train::{TrainStatus, Training};
use super::train_run::TrainRun;
use super::train_setup::TrainSetup;
pub use super::view::{Panel, View};
use super::watch::WatchView;

/// What has the keyboard.
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    Normal,
    /// The help overlay, scrolled by `scroll` lines.
    Help {
        scroll: usize,
    },
    /// The message log, `scroll` lines up from its end.
    Log {
        scroll: usize,
    },
    Form(Form),
    Prompt(Prompt),
    TrainSetup(TrainSetup),
    /// Asking whether a cancelled training run keeps its best model so far.
    CancelTrain,
    /// Quitting with a training run whose model is not saved: autosave it, quit, or stay.
    QuitSave,
    /// A training log followed full screen (`v`).
    Watch(Box<WatchView>),
}

/// The dashboard's state: a few owners, each changed through its own methods, reached by
/// accessors; the quit and suspend requests; and the mode (what has the keyboard).
pub struct App {
    /// The preset, its name and file, and the form edits applied.
    preset: PresetSlot,
    keymap: Keymap,
    /// The episode, its seed and navigator, the ones being built, and the playback.
    episode: EpisodeSlot,
    pub mode: Mode,
    /// The panels: focus, zoom, the map, the scroll limit.
    view: View,
    messages: Messages,
    stats: Stats,
    /// The ANFIS model (shown in the MF panel, driving the anfis navigator), its name and
    /// file, and whether it is a training run's unsaved model.
    model: ModelSlot,
    /// The training run: its job, progress, latest model and last set-up.
    training: TrainRun,
    quit: bool,
    /// Autosave the training run on the way out (the quit dialog's `s`).
    save_on_quit: bool,
    /// The folder whose `models/` and `presets/` saves are confined to (`.`).
    root: PathBuf,
    /// Suspend to the shell (ctrl-z) at the loop's next turn.
    suspend: bool,
    /// What draws an exported frame's figure (the binary's figure layer), if any.
    figure: Option<FigureWriter>,
}

/// The owners, read and changed through their own methods.
impl App {
    pub fn preset(&self) -> &PresetSlot {
        &self.preset
    }
    pub fn preset_mut(&mut self) -> &mut PresetSlot {
        &mut self.preset
    }
    pub fn keymap(&self) -> &Keymap {
        &self.keymap
    }
    pub fn episode(&self) -> &EpisodeSlot {
        &self.episode
    }
    pub fn episode_mut(&mut self) -> &mut EpisodeSlot {
        &mut self.episode
    }
    pub fn view(&self) -> &View {
        &self.view
    }
    pub fn view_mut(&mut self) -> &mut View {
        &mut self.view
    }
    /// The message log ([`App::say`] adds to it).
    pub fn messages(&self) -> &Messages {
        &self.messages
    }
    pub fn stats(&self) -> &Stats {
        &self.stats
    }
    pub fn stats_mut(&mut self) -> &mut Stats {
        &mut self.stats
    }
    pub fn model(&self) -> &ModelSlot {
        &self.model
    }
    pub fn model_mut(&mut self) -> &mut ModelSlot {
        &mut self.model
    }
    pub fn training(&self) -> &TrainRun {
        &self.training
    }
    pub fn training_mut(&mut self) -> &mut TrainRun {
        &mut self.training
    }

    /// Whether the user asked to quit.
    pub fn quit(&self) -> bool {
        self.quit
    }
    /// Whether quitting autosaves the training run.
    pub fn save_on_quit(&self) -> bool {
        self.save_on_quit
    }
    /// Asks to quit at the loop's next turn, autosaving the training run or not.
    pub fn request_quit(&mut self, save: bool) {
        self.quit = true;
        self.save_on_quit |= save;
    }
    /// Asks to suspend to the shell at the loop's next turn.
    pub fn request_suspend(&mut self) {
        self.suspend = true;
    }
    /// Whether a suspend was asked for, clearing the request.
    pub fn take_suspend(&mut self) -> bool {
        std::mem::take(&mut self.suspend)
    }
    /// What draws an exported frame's figure, if anything does.
    pub fn figure_writer(&self) -> Option<&FigureWriter> {
        self.figure.as_ref()
    }
    /// Exported frames get their figure drawn by `w`.
    pub fn set_figure_writer(&mut self, w: Option<FigureWriter>) {
        self.figure = w;
    }
    /// The folder saves are confined to.
    pub fn root(&self) -> &Path {
        &self.root
    }
    /// Confines saves to `root` (tests).
    #[cfg(test)]
    pub fn set_root(&mut self, root: PathBuf) {
        self.root = root;
    }
}

impl App {
    /// The dashboard on `preset`, running, with the preset's seed; refused when the preset
    /// is too costly for it (`cost.rs`).
    pub fn new(preset: Checked<Preset>, keymap: Keymap) -> Result<App, TuiError> {
        let seed = preset.episode.seed % super::form::SEED_LIMIT;
        let nav = NavigatorKind::ALL[0];
        cost::check(&preset, nav).map_err(Refusal::CannotRun)?;
        let episode = prefetch::build(&preset, nav, None, seed)?;
        Ok(App {
            preset: PresetSlot::new(preset),
            keymap,
            episode: EpisodeSlot::new(episode, nav, seed),
            mode: Mode::Normal,
            view: View::default(),
            messages: Messages::default(),
            stats: Stats::default(),
            model: ModelSlot::default(),
            training: TrainRun::default(),
            quit: false,
            save_on_quit: false,
            root: PathBuf::from("."),
            suspend: false,
            figure: None,
        })
    }

    /// Whether a training run is running, or ran and its model is not saved: what quitting
    /// or a signal autosaves.
    pub fn run_to_save(&self) -> bool {
        self.training.running() || self.model.unsaved_run()
    }

    /// Whether the simulation should be advancing by the clock.
    pub fn running(&self) -> bool {
        !self.episode.paused() && !self.quit && self.episode.building().is_none()
    }

    /// Adds a message to the log (the message line shows it).
    pub fn say(&mut self, level: Level, text: impl Into<String>) {
        self.messages.push(level, text);
    }

    /// The message line's text (tests).
    #[cfg(test)]
    pub fn message(&self) -> Option<&str> {
        self.messages.shown().map(|m| m.text.as_str())
    }

    /// Takes a new model: the MF panel shows it; when the anfis navigator can drive it
    /// (`nav::check_model`) the anfis navigator is chosen for the next reset, else an anfis
    /// choice falls back to the moth instructor and the words saying why it cannot drive are
    /// returned, for the caller's message.
    pub fn take_model(&mut self, m: Model, name: String, path: Option<PathBuf>) -> Option<String> {
        let m = Arc::new(m);
        let cannot = match model::can_drive(&m) {
            Ok(()) => {
                self.episode.choose(NavigatorKind::Anfis);
                None
            }
            Err(why) => {
                let fallback = self.episode.next_nav() == NavigatorKind::Anfis;
                if fallback {
                    self.episode.choose(NavigatorKind::Moth);
                }
                let then = if fallback {
                    "; the next episode runs moth"
                } else {
                    ""
                };
                Some(format!(
                    "it is shown in the MF panel, but it cannot drive the anfis navigator{then}: \
                     {why}"
                ))
            }
        };
        self.model.set(m, name, path);
        self.episode.drop_prefetch();
        cannot
    }

    /// Takes a model with no file behind it (tests, [`super::Headless`]); says when it
    /// cannot drive.
    pub fn set_model(&mut self, m: Model) {
        if let Some(why) = self.take_model(m, "the model".into(), None) {
            self.say(Level::Warn, format!("the model: {why}"));
        }
    }

    /// The navigator after `k` that can run now: the anfis navigator only with a model it can
    /// drive.
    pub fn next_usable(&self, k: NavigatorKind) -> NavigatorKind {
        let drives = self
            .model
            .get()
            .is_some_and(|m| model::can_drive(m).is_ok());
        let mut n = next_kind(k);
        while n == NavigatorKind::Anfis && !drives && n != k {
            n = next_kind(n);
        }
        n
    }
}

/// The navigator after `k` in [`NavigatorKind::ALL`], wrapping.
pub fn next_kind(k: NavigatorKind) -> NavigatorKind {
    let all = NavigatorKind::ALL;
    let i = all.iter().position(|&n| n == k).unwrap_or(0);
    all[(i + 1) % all.len()]
}
