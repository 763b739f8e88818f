//! `anfis-osl` with no subcommand (or `anfis-osl tui`): the interactive dashboard. Without a
//! terminal (`ssh host anfis-osl` without `-t`) it says so in one line and exits with 2.

use std::path::PathBuf;

use anfis_osl::experiment::NavigatorKind;
use anfis_osl::tui::{self, Colors, Marker, TuiError};

/// The dashboard's flags, taken at the top level and by `anfis-osl tui`.
#[derive(clap::Args, Default, Clone)]
pub struct Args {
    /// Scenario preset (RON) [default: presets/default.ron in this folder, else its built-in copy].
    #[arg(long, value_name = "FILE")]
    pub preset: Option<PathBuf>,
    /// ANFIS model to load [default: models/fu-anfis.ron in this folder, else its built-in copy].
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// Navigator to start with: zigzag, moth, bayes, infotaxis or anfis [default: anfis when the model drives].
    #[arg(long, value_name = "NAME")]
    pub navigator: Option<NavigatorKind>,
    /// Seed of the first episode (below 2^63) [default: the preset's].
    #[arg(long)]
    pub seed: Option<u64>,
    /// No colours (also when the NO_COLOR environment variable is set).
    #[arg(long)]
    pub no_color: bool,
    /// Colours: 16, 256 or none [default: 256 when TERM or COLORTERM says the terminal has them, else 16].
    #[arg(long, value_name = "16|256|none")]
    pub colors: Option<Colors>,
    /// How the plume is drawn: braille (finest), halfblock, or block (any font).
    #[arg(
        long,
        default_value = "braille",
        value_name = "braille|halfblock|block"
    )]
    pub marker: Marker,
    /// Key bindings overriding the defaults (RON: { "action": ["key", ...] }, see docs/dashboard.md).
    #[arg(long, value_name = "FILE.ron")]
    pub keys: Option<PathBuf>,
    /// Open paused.
    #[arg(long)]
    pub paused: bool,
    /// Use the mouse: wheel for speed, click to run or pause (off by default).
    #[arg(long)]
    pub mouse: bool,
    /// Play this plume movie (Zarr folder, .npy or HDF5 file) as the opened preset's plume.
    #[arg(long, value_name = "MOVIE")]
    pub plume_movie: Option<PathBuf>,
    /// Race this navigator (zigzag, moth, bayes, infotaxis, anfis) or model file beside the
    /// first one, in the same world; up to 3 times (R in the dashboard sets a race too).
    #[arg(long, value_name = "NAV|MODEL")]
    pub race: Vec<String>,
}

/// Exits with 2 and one line when there is no terminal, with 128 + the signal's number when
/// SIGINT or SIGQUIT ended the dashboard; other errors go to `main`.
pub(super) fn no_terminal_exits(result: Result<(), TuiError>) -> anyhow::Result<()> {
    match result {
        Err(e @ (TuiError::NoTerminal | TuiError::DumbTerminal)) => {
            errln!("anfis-osl: {e}");
            std::process::exit(2);
        }
        Err(e @ TuiError::Signal { code, .. }) => {
            use std::io::Write;
            let _ = writeln!(std::io::stderr(), "anfis-osl: {e}");
            std::process::exit(code);
        }
        other => Ok(other?),
    }
}

pub fn run(args: Args) -> anyhow::Result<()> {
    no_terminal_exits(tui::run(tui::Options {
        preset: args.preset,
        model: args.model,
        navigator: args.navigator,
        seed: args.seed,
        colors: Colors::detect(args.no_color, args.colors),
        marker: args.marker,
        keymap: args.keys,
        paused: args.paused,
        mouse: args.mouse,
        plume_movie: args.plume_movie,
        race: args.race,
        figure: figure_writer(),
    }))
}

/// The figure layer's trajectory figure of an exported frame: the plume now (a 200 x 200
/// picture of the area), every robot's path by phase, the source; without the `plot`
/// feature, none (the dashboard then writes only the frame's text).
#[cfg(feature = "plot")]
fn figure_writer() -> Option<tui::FigureWriter> {
    use anfis_osl::plot::{trajectory, write_figure};
    Some(tui::FigureWriter(std::sync::Arc::new(
        |f: &tui::FrameFigure<'_>, path: &std::path::Path| {
            let svg = trajectory::draw_now(f.preset, f.world, &f.paths, &f.title, 200);
            write_figure(path, &svg)
                .map(drop)
                .map_err(|e| e.to_string())
        },
    )))
}

#[cfg(not(feature = "plot"))]
fn figure_writer() -> Option<tui::FigureWriter> {
    None
}
