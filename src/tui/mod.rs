//! The interactive terminal dashboard: a live view of the search, the plume, the membership
//! functions and background training. Only this module imports ratatui, crossterm and tokio;
//! the engine below knows nothing of it.
//!
//! Its public surface is [`run`] with its [`Options`], [`watch`] (a training log followed
//! full screen) with its [`WatchOptions`], and [`Headless`], the same dashboard drawn without a
//! terminal (benchmarks, screenshots). Inside:
//! - `app`: the state (owners: `preset_slot`, `model_slot`, `view`); `episodes`: resets,
//!   stepping, ended episodes; `actions`: what keys ask
//!   for; `trainer`: training runs; `input`: keys to transitions;
//! - `action`, `keys`, `keymap`: actions, key names, default keys, the RON override file;
//! - `theme`: colours, markers; `backend`: 16-colour codes; `terminal`: set-up, restore,
//!   suspend; `event_loop`: the one event loop (signals, keys, frames); `run`: the dashboard
//!   on it;
//! - `clock`: speed levels and the step accumulator; `cost`: what a preset costs;
//! - `lineedit`, `complete`, `prompt`, `form` (+ `form_ron`), `train_setup`: editing state;
//! - `files`: fresh save paths, what the file prompts (reads go through `base::read`)
//!   do; `save`: saves confined to `models/` and `presets/`, numbered backups and autosaves;
//!   `builtin`: the shipped preset and model built in;
//! - `messages`: the message log; `stats`: statistics per preset and navigator;
//! - `prefetch`: the next episode warmed up on a worker thread;
//! - `episode_slot`: the episode in use, its seed and navigator, and the playback;
//! - `train`: background jobs; `model`: the seam to the ANFIS engine; `model_slot`: the model
//!   in use, its name, file and unsaved state; `preset_slot`: the preset in use, its name,
//!   file and edits; `train_run`: the training run, its job, progress and last set-up;
//!   `watch`: the log view;
//!   `watch_screen`: the log view as a screen of its own (`anfis-osl watch`);
//!   `watch_lines`: the same as plain lines, without a terminal;
//! - `field_text`: the field panel as plain text, for drawing a world outside the dashboard;
//! - `race`: searches racing beside the episode in copies of its world, `racing`: setting one
//!   on the app; `frame_export`: the view written as text and an SVG figure (`f`);
//! - `render`: one file per panel.

pub(crate) mod action;
pub(crate) mod actions;
pub(crate) mod app;
pub(crate) mod backend;
mod bench;
pub(crate) mod builtin;
pub(crate) mod clock;
pub(crate) mod complete;
pub(crate) mod cost;
pub(crate) mod episode_slot;
pub(crate) mod episodes;
mod error;
mod event_loop;
mod field_text;
pub(crate) mod files;
pub(crate) mod form;
pub(crate) mod form_ron;
mod frame_export;
pub(crate) mod input;
pub(crate) mod keymap;
pub(crate) mod keys;
pub(crate) mod lineedit;
pub(crate) mod messages;
pub(crate) mod model;
pub(crate) mod model_slot;
pub(crate) mod prefetch;
pub(crate) mod preset_slot;
pub(crate) mod prompt;
pub(crate) mod race;
mod racing;
pub(crate) mod render;
mod replay;
mod replay_screen;
pub(crate) mod run;
pub(crate) mod save;
pub(crate) mod stats;
pub(crate) mod terminal;
#[cfg(test)]
mod tests;
pub(crate) mod theme;
pub(crate) mod train;
pub(crate) mod train_cost;
pub(crate) mod train_run;
pub(crate) mod train_setup;
pub(crate) mod train_spec;
pub(crate) mod trainer;
pub(crate) mod view;
pub(crate) mod watch;
mod watch_lines;
mod watch_screen;

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::experiment::NavigatorKind;

pub(crate) use app::App;
pub use bench::Headless;
pub use error::{Refusal, TuiError};
pub use field_text::field_text;
pub(crate) use keymap::Keymap;
pub use keymap::KeymapError;
use messages::Level;
pub(crate) use render::Ui;
pub use render::field::{Racer, Scene};
pub use replay::{MAX_TRACES as MAX_REPLAY_TRACES, ReplayView, replay_text};
pub use replay_screen::run as replay;
pub(crate) use theme::Theme;
pub use theme::{Colors, Marker, UnknownColors, UnknownMarker};
pub use watch_screen::{WatchOptions, run as watch};

/// How the dashboard is opened.
#[derive(Debug, Clone, Default)]
pub struct Options {
    /// The preset file to open; `None`: `presets/default.ron` in the working directory, or
    /// the built-in copy of it.
    pub preset: Option<PathBuf>,
    /// A model to load; `None`: `models/fu-anfis.ron` in the working directory, or the
    /// built-in copy of it.
    pub model: Option<PathBuf>,
    /// The navigator to start with (default: anfis with a model that drives, else zigzag).
    pub navigator: Option<NavigatorKind>,
    /// The seed of the first episode (default: the preset's); below 2^63.
    pub seed: Option<u64>,
    /// The colours the terminal gets.
    pub colors: Colors,
    /// How the plume is drawn.
    pub marker: Marker,
    /// A keymap override file (RON).
    pub keymap: Option<PathBuf>,
    /// Start paused.
    pub paused: bool,
    /// Mouse reports: wheel = speed, click = run/pause (off by default).
    pub mouse: bool,
    /// A plume movie the opened preset plays instead of the simulator's plume (its
    /// `plume_movie` section's path, the section's other settings kept), as `run
    /// --plume-movie`; presets opened later play their own sections.
    pub plume_movie: Option<PathBuf>,
    /// Navigators or model files racing beside the episode's (up to 3; `--race`).
    pub race: Vec<String>,
    /// What draws an exported frame's figure (`f`); without one only its text is written.
    pub figure: Option<FigureWriter>,
}

pub use builtin::{SHIPPED_MODEL, SHIPPED_PRESET};
pub use frame_export::{FigureWriter, FrameFigure};
/// The folder a training run is autosaved to, as `autosave-N.ron` (the next free N), on
/// SIGHUP, SIGTERM, SIGINT and the quit dialog's `s`.
pub const AUTOSAVE_DIR: &str = save::AUTOSAVE_DIR;

/// The name a file is shown by: its file name.
fn file_name(p: &Path) -> String {
    p.file_name().map_or_else(
        || p.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    )
}

/// Builds the app from the options: every file is read and checked before the terminal is
/// touched, so bad input is reported on the normal screen.
pub(crate) fn build_app(opts: &Options) -> Result<App, TuiError> {
    let here = |p: &str| Path::new(p).is_file();
    let (preset, name, path) = match &opts.preset {
        Some(p) => (files::load_preset(p)?, file_name(p), Some(p.clone())),
        None if here(SHIPPED_PRESET) => {
            let p = PathBuf::from(SHIPPED_PRESET);
            (files::load_preset(&p)?, file_name(&p), Some(p))
        }
        None => (builtin::preset()?, builtin::PRESET_NAME.to_string(), None),
    };
    let preset = match &opts.plume_movie {
        None => preset,
        Some(m) => preset
            .with_plume_movie(m)
            .map_err(|e| TuiError::Flag(e.with_context("--plume-movie")))?,
    };
    let keymap = match &opts.keymap {
        Some(p) => Keymap::load(p)?,
        None => Keymap::default(),
    };
    let mut app = App::new(preset, keymap)?;
    app.preset_mut().rename(name);
    app.preset_mut().set_path(path);
    app.episode_mut().set_paused(opts.paused);
    app.set_figure_writer(opts.figure.clone());
    let mut built_in = Vec::new();
    if app.preset().path().is_none() {
        built_in.push(SHIPPED_PRESET);
    }
    match &opts.model {
        Some(p) => {
            let name = p.display().to_string();
            if let Some(why) = app.take_model(model::load(p)?, name.clone(), Some(p.clone())) {
                app.say(Level::Warn, format!("{name}: {why}"));
            }
        }
        None if here(SHIPPED_MODEL) => match model::load(Path::new(SHIPPED_MODEL)) {
            Ok(m) => {
                app.take_model(m, SHIPPED_MODEL.into(), Some(SHIPPED_MODEL.into()));
            }
            Err(e) => app.say(Level::Error, e.to_string()),
        },
        None => {
            app.take_model(builtin::model()?, builtin::MODEL_NAME.into(), None);
            built_in.push(SHIPPED_MODEL);
        }
    }
    if !built_in.is_empty() {
        app.say(
            Level::Info,
            format!(
                "{} not in this folder: the built-in copy is in use",
                built_in.join(" and ")
            ),
        );
    }
    if let Some(seed) = opts.seed {
        if seed >= form::SEED_LIMIT {
            return Err(Refusal::SeedTooLarge(seed).into());
        }
        app.episode_mut().set_seed(seed);
    }
    if let Some(k) = opts.navigator {
        if let Some(why) = app.cannot_run(k) {
            return Err(Refusal::Navigator { kind: k, why }.into());
        }
        app.episode_mut().choose(k);
    }
    if !opts.race.is_empty() {
        // (Restarts the episode with the race.)
        let said = app
            .set_race(&opts.race.join(" "))
            .map_err(|e| TuiError::Flag(format!("--race: {e}")))?;
        app.say(Level::Info, said);
    } else if app.episode().next_nav() != app.episode().nav() || opts.seed.is_some() {
        // With a model that can drive, the dashboard opens on the anfis navigator.
        app.reset();
    }
    Ok(app)
}

/// Opens the dashboard and runs it until the user quits; the terminal is restored on every
/// way out. Without a terminal on standard input and output it touches nothing and returns
/// [`TuiError::NoTerminal`]; on a terminal that says it cannot draw (`TERM=dumb`),
/// [`TuiError::DumbTerminal`].
pub fn run(opts: Options) -> Result<(), TuiError> {
    let mut app = build_app(&opts)?;
    if !terminal::is_terminal() {
        return Err(TuiError::NoTerminal);
    }
    if std::env::var_os("TERM").is_some_and(|t| t == "dumb") {
        return Err(TuiError::DumbTerminal);
    }
    let mut ui = Ui::new(Theme::new(opts.colors), opts.marker);
    // (The dashboard's folder is the working one: `app.root()` is `.`.)
    let autosave_dir = Path::new(AUTOSAVE_DIR);
    let ending = event_loop::on_terminal(opts.mouse, async |guard| {
        // For the end-to-end test of the panic hook: a worker thread that panics after 1 s.
        if std::env::var_os("ANFIS_OSL_TUI_TEST_PANIC").is_some_and(|v| v == "worker") {
            std::thread::spawn(|| {
                std::thread::sleep(std::time::Duration::from_secs(1));
                panic!("test panic in a worker thread (ANFIS_OSL_TUI_TEST_PANIC)");
            });
        }
        run::run(guard, &mut app, &mut ui, autosave_dir).await
    })?;
    // The terminal is restored: say on the normal screen what was saved (a hung-up
    // terminal may take no more output: errors writing it are ignored).
    let mut err = std::io::stderr();
    let stopped = event_loop::Stop::outcome(ending.signal);
    match ending.autosave {
        Some(Ok(p)) => {
            let _ = writeln!(
                err,
                "anfis-osl: the training run is saved to {}",
                p.display()
            );
        }
        // Nothing saved is a failure the exit status says: 1, or the signal's own status.
        Some(Err(e)) if stopped.is_ok() => return Err(TuiError::Autosave(Box::new(e))),
        Some(Err(e)) => {
            let _ = writeln!(err, "anfis-osl: autosave failed: {e}");
        }
        None => {}
    }
    stopped
}
