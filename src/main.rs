//! The `anfis-osl` command line: parses arguments and dispatches to `cmd/`.

// User input must never reach a panic: no unwrap or expect in the library or the binary
// (tests may: a failed unwrap is a failed test).
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]

#[macro_use]
mod cmd;

use clap::{Parser, Subcommand};

/// Odor source localization research: a filament plume simulator, navigators
/// ("instructors") and a MATLAB-compatible ANFIS engine that learns to imitate them.
#[derive(Parser)]
#[command(
    name = "anfis-osl",
    version,
    about,
    long_about = None,
    args_conflicts_with_subcommands = true
)]
struct Cli {
    /// With no subcommand: the dashboard, with its flags.
    #[cfg(feature = "tui")]
    #[command(flatten)]
    dashboard: cmd::tui::Args,
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// The interactive terminal dashboard (also what no subcommand opens).
    #[cfg(feature = "tui")]
    Tui(cmd::tui::Args),
    /// Follow a training log (train --log) full screen as it grows: curves, best, rate, ETA.
    #[cfg(feature = "tui")]
    Watch(cmd::watch::Args),
    /// Run one search episode headless and print its outcome.
    Run(cmd::run::Args),
    /// Run many episodes in parallel and summarise them as in the paper's Table III.
    Eval(cmd::eval::Args),
    /// Generate ANFIS training data (u_x, u_y, rho, x, y, psi, psi_c) from instructor searches.
    Generate(cmd::generate::Args),
    /// Join the shard files of a sharded eval or generate into what one run writes.
    Merge(cmd::merge::Args),
    /// Concatenate data sets with the same columns (the paper's fused set).
    Fuse(cmd::fuse::Args),
    /// Cross-wind concentration transect of a preset's plume, time-averaged (CSV).
    PlumeStats(cmd::plume_stats::Args),
    /// Wind statistics at a point over a time window (mean, std, direction spread).
    WindStats(cmd::wind_stats::Args),
    /// Train an ANFIS model on a CSV data set with hybrid (or backprop) learning.
    Train(cmd::train::Args),
    /// Evaluate a trained ANFIS model on the rows of a CSV file.
    Predict(cmd::predict::Args),
    /// Write a model as a MATLAB .fis file (readfis, Octave's fuzzy-logic-toolkit).
    Export(cmd::fis::ExportArgs),
    /// Read a MATLAB .fis file (first-order Sugeno) into a model.
    Import(cmd::fis::ImportArgs),
    /// Draw figures as SVG or PNG: trajectories, RMSE curves, membership functions, eval charts.
    #[cfg(feature = "plot")]
    #[command(subcommand)]
    Plot(cmd::plot::Args),
    /// Measure the speed of the simulator or the ANFIS engine.
    #[command(subcommand)]
    Bench(cmd::BenchTarget),
}

fn main() -> std::process::ExitCode {
    // A closed pipe is a failed write like any other (`outln!` reports it and the exit is 1),
    // not a silent death by SIGPIPE.
    // SAFETY: setting a signal's disposition to "ignore" has no preconditions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_IGN);
    }
    // A closed standard output would swallow every line (Rust's stdout ignores a closed
    // descriptor) and let the next file opened take its number.
    if let Err(e) = cmd::check_standard_streams() {
        errln!("error: {e:#}");
        return std::process::ExitCode::FAILURE;
    }
    let cli = Cli::parse();
    let result = match cli.command {
        #[cfg(feature = "tui")]
        None => cmd::tui::run(cli.dashboard),
        #[cfg(not(feature = "tui"))]
        None => {
            use clap::CommandFactory;
            let _ = Cli::command().print_help();
            return std::process::ExitCode::from(2);
        }
        #[cfg(feature = "tui")]
        Some(Command::Tui(args)) => cmd::tui::run(args),
        #[cfg(feature = "tui")]
        Some(Command::Watch(args)) => cmd::watch::run(args),
        Some(Command::Run(args)) => cmd::run::run(args),
        Some(Command::Eval(args)) => cmd::eval::run(args),
        Some(Command::Generate(args)) => cmd::generate::run(args),
        Some(Command::Merge(args)) => cmd::merge::run(args),
        Some(Command::Fuse(args)) => cmd::fuse::run(args),
        Some(Command::PlumeStats(args)) => cmd::plume_stats::run(args),
        Some(Command::WindStats(args)) => cmd::wind_stats::run(args),
        Some(Command::Train(args)) => cmd::train::run(args),
        Some(Command::Predict(args)) => cmd::predict::run(args),
        Some(Command::Export(args)) => cmd::fis::export(args),
        Some(Command::Import(args)) => cmd::fis::import(args),
        #[cfg(feature = "plot")]
        Some(Command::Plot(args)) => cmd::plot::run(args),
        Some(Command::Bench(target)) => cmd::bench(target),
    };
    // A failure to write the last of the output is a failure too.
    let result = result.and_then(|()| {
        use std::io::Write as _;
        std::io::stdout().flush().map_err(cmd::stdout_error)
    });
    match result {
        Ok(()) => std::process::ExitCode::SUCCESS,
        Err(err) => {
            // Control characters of a file name or a quoted value are escaped, not sent to
            // the terminal (`errln!`, base::text).
            errln!("error: {err:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
