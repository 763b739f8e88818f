//! The cost checks the commands share: the `--allow-long` flag and the batch estimate of
//! `eval` and `generate`, both from the library's cost model (`base::cost`,
//! `experiment::cost`).

use anfis_osl::anfis::Model;
use anfis_osl::base::Allow;
use anfis_osl::base::Checked;
use anfis_osl::experiment::cost::{Batch, NavCost};
use anfis_osl::experiment::{NavigatorKind, Preset, Shard};

/// `--allow-long`, on every command the cost model can refuse.
#[derive(clap::Args, Clone, Copy, Debug)]
pub struct AllowLong {
    /// Run even when the estimate passes the ceilings (an hour of CPU or 8 GB of memory;
    /// docs/reliability.md, "The cost model").
    #[arg(long)]
    pub allow_long: bool,
}

impl AllowLong {
    /// The library's form.
    pub fn allow(self) -> Allow {
        Allow::flag(self.allow_long)
    }
}

/// What `eval` or `generate` runs, for its estimate.
pub struct BatchArgs<'a> {
    pub presets: &'a [(String, Checked<Preset>)],
    pub navigators: &'a [NavigatorKind],
    pub model: Option<&'a Model>,
    pub starts: usize,
    pub seeds: usize,
    pub shard: Shard,
    pub share_world: bool,
    pub threads: Option<usize>,
    pub bytes_per_step: f64,
    pub keep_trace: bool,
}

/// Checks a batch's estimate before anything is built; the refusal names `job` and the
/// flags in `drivers` (presets, navigators, starts, seeds).
pub fn check_batch(
    b: &BatchArgs<'_>,
    job: &str,
    drivers: [&str; 4],
    allow: AllowLong,
) -> anyhow::Result<()> {
    // A thread count is refused as such, before it multiplies the memory held.
    let threads =
        anfis_osl::base::check_threads(b.threads).map_err(|e| anyhow::anyhow!("--threads {e}"))?;
    let pairs = b.presets.len().saturating_mul(b.seeds).max(1);
    let share = b.shard.pairs_of(pairs) as f64 / pairs as f64;
    let batch = Batch {
        presets: b.presets.iter().map(|(_, p)| &**p).collect(),
        navigators: b
            .navigators
            .iter()
            .map(|&kind| NavCost {
                kind,
                model: b.model,
            })
            .collect(),
        starts: b.starts,
        seeds: b.seeds,
        share,
        share_world: b.share_world,
        threads,
        bytes_per_step: b.bytes_per_step,
        keep_trace: b.keep_trace,
    };
    batch.check(job, drivers, allow.allow())?;
    Ok(())
}
