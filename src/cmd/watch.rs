//! `anfis-osl watch LOG.csv`: a training log (`train --log`) followed full screen as it grows.

use std::path::PathBuf;

use anfis_osl::tui::{self, Colors};

/// Arguments of `watch`.
#[derive(clap::Args)]
pub struct Args {
    /// The training log (CSV: epoch,rmse_train,rmse_check,step,epochs); it may not exist yet.
    pub log: PathBuf,
    /// The run's epochs (train --epochs), for the ETA; by default the log's `epochs` column
    /// (a log written before that column needs this).
    #[arg(long)]
    pub epochs: Option<usize>,
    /// No colours (also when the NO_COLOR environment variable is set).
    #[arg(long)]
    pub no_color: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    super::tui::no_terminal_exits(tui::watch(tui::WatchOptions {
        log: args.log,
        epochs: args.epochs,
        colors: Colors::detect(args.no_color, None),
    }))
}
