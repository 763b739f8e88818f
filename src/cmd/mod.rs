//! Subcommand implementations: each file turns parsed arguments into calls on the library.
//! They print through [`outln!`], which returns a failing standard output (a full disk, a
//! closed pipe: SIGPIPE is ignored in `main`) as an error instead of panicking as `println!`
//! does; a standard output closed before the start is refused by [`check_standard_streams`].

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
pub mod eval;
pub mod fis;
pub mod fuse;
pub mod generate;
pub mod merge;
#[cfg(feature = "plot")]
pub mod plot;
pub mod plume_stats;
pub mod predict;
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

/// Refuses a standard output that was closed when the command started (`>&-`): everything
/// the command prints would be lost. Rust's runtime reopens a closed standard stream on
/// `/dev/null` before `main` (so no file the command opens takes its number), read-write,
/// where a shell's `>/dev/null` opens it write-only: that is how a closed one is told apart.
pub fn check_standard_streams() -> anyhow::Result<()> {
    // SAFETY: fcntl and fstat only read the state of descriptor 1 into a zeroed struct.
    let (mode, st) = unsafe {
        let mode = libc::fcntl(1, libc::F_GETFL);
        let mut st: libc::stat = std::mem::zeroed();
        let ok = libc::fstat(1, &mut st) == 0;
        (mode, ok.then_some(st))
    };
    let null = std::fs::metadata("/dev/null").ok();
    let reopened = match (st, null) {
        (Some(st), Some(null)) => {
            use std::os::unix::fs::MetadataExt;
            (st.st_mode & libc::S_IFMT) == libc::S_IFCHR
                && st.st_rdev == null.rdev()
                && mode != -1
                && (mode & libc::O_ACCMODE) == libc::O_RDWR
        }
        _ => false,
    };
    anyhow::ensure!(
        mode != -1 && !reopened,
        "the standard output is closed: nothing the command prints could be read (give it a \
         file or a pipe, or `>/dev/null` to drop it)"
    );
    Ok(())
}
