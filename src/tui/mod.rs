//! The interactive terminal dashboard: a live view of the search, the plume, the membership
//! functions and background training. Only this module imports ratatui, crossterm and tokio;
//! the engine below knows nothing of it.
//!
//! Its public surface is [`run`] with its [`Options`], and [`Headless`], the same dashboard
//! drawn without a terminal (benchmarks, screenshots). Inside:
//! - `app`: the state and its plain transitions; `input`: keys to transitions;
//! - `keymap`: actions, default keys, the RON override file; `theme`: colours, markers;
//! - `clock`: speed levels and the step accumulator; `form`, `prompt`: editing state;
//! - `files`: what the file prompts do (models, presets, training data);
//! - `prefetch`: the next episode warmed up on a worker thread;
//! - `train`: background jobs; `model`: the seam to the ANFIS engine;
//! - `render`: one file per panel; `run`: the event loop; `terminal`: set-up, restore.

pub(crate) mod app;
mod bench;
pub(crate) mod clock;
mod error;
pub(crate) mod files;
pub(crate) mod form;
pub(crate) mod input;
pub(crate) mod keymap;
pub(crate) mod model;
pub(crate) mod prefetch;
pub(crate) mod prompt;
pub(crate) mod render;
pub(crate) mod run;
pub(crate) mod terminal;
#[cfg(test)]
mod tests;
pub(crate) mod theme;
pub(crate) mod train;

use std::path::{Path, PathBuf};

use crate::experiment::Preset;

pub(crate) use app::App;
pub use bench::Headless;
pub use error::TuiError;
pub(crate) use keymap::Keymap;
pub use keymap::KeymapError;
pub(crate) use render::Ui;
pub(crate) use theme::Theme;
pub use theme::{Marker, UnknownMarker, color_wanted};

/// How the dashboard is opened.
#[derive(Debug, Clone)]
pub struct Options {
    /// The preset file to open.
    pub preset: PathBuf,
    /// A model to load; `None` loads the shipped one if there is one.
    pub model: Option<PathBuf>,
    /// Colours (false: the monochrome theme).
    pub color: bool,
    /// How the plume is drawn.
    pub marker: Marker,
    /// A keymap override file (RON).
    pub keymap: Option<PathBuf>,
    /// Start paused.
    pub paused: bool,
    /// Mouse reports: wheel = speed, click = run/pause (off by default).
    pub mouse: bool,
}

/// The shipped FU-ANFIS model, loaded when no `--model` is given and the file exists.
pub const SHIPPED_MODEL: &str = "models/fu-anfis.ron";
/// Where a training run in progress is saved on SIGHUP.
pub const AUTOSAVE: &str = "models/autosave.ron";

/// Builds the app from the options: every file is read and checked before the terminal is
/// touched, so bad input is reported on the normal screen.
pub(crate) fn build_app(opts: &Options) -> Result<App, TuiError> {
    let preset = Preset::load(&opts.preset)?;
    let keymap = match &opts.keymap {
        Some(p) => Keymap::load(p)?,
        None => Keymap::default(),
    };
    let mut app = App::new(preset, keymap)?;
    app.paused = opts.paused;
    match &opts.model {
        Some(p) => {
            app.set_model(model::load(p)?);
            app.model_path = Some(p.clone());
        }
        None if Path::new(SHIPPED_MODEL).exists() => match model::load(Path::new(SHIPPED_MODEL)) {
            Ok(m) => {
                app.set_model(m);
                app.model_path = Some(PathBuf::from(SHIPPED_MODEL));
            }
            Err(e) => app.message = Some(e.to_string()),
        },
        None => {}
    }
    // With a model that can drive, the dashboard opens on the anfis navigator.
    if app.next_nav != app.nav {
        app.reset();
    }
    Ok(app)
}

/// Opens the dashboard and runs it until the user quits; the terminal is restored on every
/// way out.
pub fn run(opts: Options) -> Result<(), TuiError> {
    let mut app = build_app(&opts)?;
    let mut ui = Ui::new(Theme::new(opts.color), opts.marker);
    let rt = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()?;
    let mut guard = terminal::setup(opts.mouse)?;
    // For the end-to-end test of the panic hook: a worker thread that panics after 1 s.
    if std::env::var_os("ANFIS_OSL_TUI_TEST_PANIC").is_some_and(|v| v == "worker") {
        std::thread::spawn(|| {
            std::thread::sleep(std::time::Duration::from_secs(1));
            panic!("test panic in a worker thread (ANFIS_OSL_TUI_TEST_PANIC)");
        });
    }
    let result = rt.block_on(run::run(
        &mut guard.terminal,
        &mut app,
        &mut ui,
        Path::new(AUTOSAVE),
    ));
    drop(guard);
    result
}
