//! `anfis-osl tui` (and `anfis-osl` with no subcommand): the interactive dashboard.

use std::path::PathBuf;

use anfis_osl::tui::{self, Marker, color_wanted};

#[derive(clap::Args, Default)]
pub struct Args {
    /// Scenario preset (RON).
    #[arg(long, default_value = super::common::DEFAULT_PRESET)]
    pub preset: PathBuf,
    /// ANFIS model to load [default: the shipped models/fu-anfis.ron, when present].
    #[arg(long, value_name = "FILE")]
    pub model: Option<PathBuf>,
    /// No colours (also when the NO_COLOR environment variable is set).
    #[arg(long)]
    pub no_color: bool,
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
}

pub fn run(args: Args) -> anyhow::Result<()> {
    Ok(tui::run(tui::Options {
        preset: args.preset,
        model: args.model,
        color: color_wanted(args.no_color),
        marker: args.marker,
        keymap: args.keys,
        paused: args.paused,
        mouse: args.mouse,
    })?)
}

/// What `anfis-osl` with no subcommand does: the dashboard on the default preset.
pub fn default_dashboard() -> anyhow::Result<()> {
    run(Args {
        preset: super::common::default_preset_path(),
        ..Args::default()
    })
}
