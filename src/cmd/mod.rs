//! Subcommand implementations: each file turns parsed arguments into calls on the library.

pub mod bench_anfis;
pub mod bench_sim;
pub mod common;
pub mod eval;
pub mod fis;
pub mod fuse;
pub mod generate;
#[cfg(feature = "plot")]
pub mod plot;
pub mod plume_stats;
pub mod predict;
pub mod run;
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
