//! The `anfis-osl` command line: parses arguments and dispatches to `cmd/`.

// User input must never reach a panic: no unwrap or expect in the library or the binary
// (tests may: a failed unwrap is a failed test).
#![cfg_attr(not(test), warn(clippy::unwrap_used, clippy::expect_used))]
// The entry point is `main` below, before Rust's runtime starts (see there).
#![no_main]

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
    /// Reopen a recorded search (run --trace) in its world, simulated again from its preset
    /// and seed, with a timeline; --at T prints one frame as text.
    #[cfg(feature = "tui")]
    Replay(cmd::replay::Args),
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
    /// Write a preset's plume (and wind) as a movie in plume_nav_sim's Zarr contract.
    Record(cmd::record::Args),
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

/// The process's entry point, called by the C runtime before Rust's own start: a standard
/// output the caller closed (`anfis-osl run --json >&-`) is seen closed only here. Rust's
/// start reopens a closed standard stream on `/dev/null`, read-write, where it can no longer
/// be told from a `/dev/null` given on purpose (Python's `subprocess.DEVNULL` opens it
/// read-write too). Everything else is Rust's as usual: on Linux the arguments reach
/// `std::env::args` without `argv`.
#[unsafe(no_mangle)]
pub extern "C" fn main(_argc: libc::c_int, _argv: *const *const libc::c_char) -> libc::c_int {
    // SAFETY: fcntl(F_GETFD) only asks whether a descriptor is open.
    let closed = |fd: libc::c_int| unsafe { libc::fcntl(fd, libc::F_GETFD) } == -1;
    let stdout_closed = closed(1);
    // As Rust's start does: a closed 0, 1 or 2 is opened on /dev/null (open takes the lowest
    // free number), so that no file the command opens later takes its number.
    for fd in 0..3 {
        if closed(fd) {
            // SAFETY: a constant NUL-terminated path; the descriptor is kept for the process.
            unsafe { libc::open(c"/dev/null".as_ptr(), libc::O_RDWR) };
        }
    }
    if stdout_closed {
        errln!(
            "error: the standard output is closed: nothing the command prints could be read \
             (give it a file or a pipe, or `>/dev/null` to drop it)"
        );
        return 1;
    }
    run()
}

/// Prints clap's error (or help) and gives its exit status. clap quotes a bad value as it came:
/// an argument holding a newline or an escape sequence is shown escaped (`base::text`), so it
/// can neither forge a line nor drive the terminal; clap's own line breaks are kept.
fn command_line_error(e: &clap::Error) -> libc::c_int {
    let raw: Vec<String> = std::env::args_os()
        .skip(1)
        .map(|a| a.to_string_lossy().into_owned())
        .filter(|a| a.chars().any(char::is_control))
        .collect();
    if raw.is_empty() || !e.use_stderr() {
        // (Help and version go to standard output, errors to standard error, coloured.)
        let _ = e.print();
    } else {
        // The plain rendering drops escape sequences, the user's too: a quoted value is found
        // as clap shows it and replaced by the whole value escaped.
        let mut text = e.render().to_string();
        for a in &raw {
            let mut styled = clap::builder::StyledStr::new();
            let _ = std::fmt::Write::write_str(&mut styled, a);
            let shown = styled.to_string();
            let escaped = anfis_osl::base::text::escape(a);
            for (open, close) in [("'", "'"), ("`", "`")] {
                text = text.replace(
                    &format!("{open}{shown}{close}"),
                    &format!("{open}{escaped}{close}"),
                );
            }
        }
        errln!("{}", text.trim_end());
    }
    e.exit_code()
}

/// The command line, parsed and run; the process's exit status.
fn run() -> libc::c_int {
    // A closed pipe is a failed write like any other (`outln!` reports it and the exit is 1),
    // not a silent death by SIGPIPE.
    // SAFETY: setting a signal's disposition to "ignore" has no preconditions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_IGN);
    }
    let cli = match Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return command_line_error(&e),
    };
    let result = match cli.command {
        #[cfg(feature = "tui")]
        None => cmd::tui::run(cli.dashboard),
        #[cfg(not(feature = "tui"))]
        None => {
            use clap::CommandFactory;
            let _ = Cli::command().print_help();
            return 2;
        }
        #[cfg(feature = "tui")]
        Some(Command::Tui(args)) => cmd::tui::run(args),
        #[cfg(feature = "tui")]
        Some(Command::Watch(args)) => cmd::watch::run(args),
        #[cfg(feature = "tui")]
        Some(Command::Replay(args)) => cmd::replay::run(args),
        Some(Command::Run(args)) => cmd::run::run(args),
        Some(Command::Eval(args)) => cmd::eval::run(args),
        Some(Command::Generate(args)) => cmd::generate::run(args),
        Some(Command::Merge(args)) => cmd::merge::run(args),
        Some(Command::Fuse(args)) => cmd::fuse::run(args),
        Some(Command::PlumeStats(args)) => cmd::plume_stats::run(args),
        Some(Command::Record(args)) => cmd::record::run(args),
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
        Ok(()) => 0,
        Err(err) => {
            // Control characters of a file name or a quoted value are escaped, not sent to
            // the terminal (`errln!`, base::text).
            errln!("error: {err:#}");
            1
        }
    }
}
