//! Subcommand implementations: each file turns parsed arguments into calls on the library.
//! They print through [`outln!`], which returns a failing standard output (a full disk, a
//! closed pipe: SIGPIPE is ignored in `main`) as an error instead of panicking as `println!`
//! does; a standard output closed before the start is refused by `main` (main.rs).

/// `println!` that returns an error instead of panicking when the standard output fails;
/// control characters (of a file or preset name) are escaped (`base::text`).
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let text = format!($($arg)*);
        writeln!(
            std::io::stdout().lock(),
            "{}",
            anfis_osl::base::text::escape_message(&text)
        )
        .map_err($crate::cmd::stdout_error)
    }};
}

/// `eprintln!` that ignores a failing standard error (nothing is left to tell it on) and
/// escapes control characters as [`outln!`] does.
macro_rules! errln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        let text = format!($($arg)*);
        let _ = writeln!(
            std::io::stderr().lock(),
            "{}",
            anfis_osl::base::text::escape_message(&text)
        );
    }};
}

pub mod bench_anfis;
pub mod bench_sim;
pub mod common;
pub mod cost;
pub mod eval;
pub mod fis;
pub mod fuse;
pub mod generate;
pub mod merge;
#[cfg(feature = "plot")]
pub mod plot;
pub mod plume_stats;
pub mod predict;
pub mod record;
#[cfg(feature = "tui")]
pub mod replay;
pub mod run;
pub mod summary;
pub mod train;
#[cfg(feature = "tui")]
pub mod tui;
#[cfg(feature = "tui")]
pub mod watch;
pub mod wind_stats;

use clap::Subcommand;

/// What `anfis-osl bench` measures.
#[derive(Subcommand)]
pub enum BenchTarget {
    /// Simulator speed: wall seconds per simulated second, live puffs, picture cost.
    Sim(bench_sim::Args),
    /// ANFIS engine speed: seconds per hybrid epoch and where the time goes.
    Anfis(bench_anfis::Args),
}

pub fn bench(target: BenchTarget) -> anyhow::Result<()> {
    match target {
        BenchTarget::Sim(args) => bench_sim::run(args),
        BenchTarget::Anfis(args) => bench_anfis::run(args),
    }
}

/// The error of a failing standard output.
pub fn stdout_error(e: std::io::Error) -> anyhow::Error {
    anyhow::anyhow!("cannot write to the standard output: {e}")
}
