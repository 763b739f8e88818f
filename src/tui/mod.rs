//! The interactive terminal dashboard: a live view of the search, the plume, the membership
//! functions and background training. Only this module imports ratatui, crossterm and tokio;
//! the engine below knows nothing of it.
//!
//! - [`app`]: the state and its plain transitions; [`input`]: keys to transitions;
//! - [`keymap`]: actions, default keys, the RON override file; [`theme`]: colours, markers;
//! - [`clock`]: speed levels and the step accumulator; [`form`], [`prompt`]: editing state;
//! - [`files`]: what the file prompts do (models, presets, training data);
//! - [`prefetch`]: the next episode warmed up on a worker thread;
//! - [`train`]: background jobs; [`model`]: the seam to the ANFIS engine;
//! - [`render`]: one file per panel; [`run`]: the event loop; [`terminal`]: set-up, restore.

pub mod app;
pub mod clock;
pub mod files;
pub mod form;
pub mod input;
pub mod keymap;
pub mod model;
pub mod prefetch;
pub mod prompt;
pub mod render;
pub mod run;
pub mod terminal;
pub mod theme;
pub mod train;

use std::path::{Path, PathBuf};

use crate::experiment::Preset;

pub use app::App;
pub use keymap::Keymap;
pub use render::Ui;
pub use theme::{Marker, Theme};

/// How the dashboard is opened.
#[derive(Debug, Clone)]
pub struct Options {
    pub preset: PathBuf,
    /// A model to load; `None` loads the shipped one if there is one.
    pub model: Option<PathBuf>,
    pub color: bool,
    pub marker: Marker,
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
pub fn build_app(opts: &Options) -> anyhow::Result<App> {
    let preset = Preset::load(&opts.preset)?;
    let keymap = match &opts.keymap {
        Some(p) => Keymap::load(p).map_err(anyhow::Error::msg)?,
        None => Keymap::default(),
    };
    let mut app = App::new(preset, &opts.preset, keymap).map_err(anyhow::Error::msg)?;
    app.paused = opts.paused;
    match &opts.model {
        Some(p) => {
            app.set_model(model::load(p).map_err(anyhow::Error::msg)?);
            app.model_path = Some(p.clone());
        }
        None if Path::new(SHIPPED_MODEL).exists() => match model::load(Path::new(SHIPPED_MODEL)) {
            Ok(m) => {
                app.set_model(m);
                app.model_path = Some(PathBuf::from(SHIPPED_MODEL));
            }
            Err(e) => app.message = Some(e),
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
pub fn run(opts: Options) -> anyhow::Result<()> {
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
