//! `anfis-osl eval`: many episodes in parallel, summarised as in the paper's Table III; with
//! `--shard K/N`, one share of them written as a shard file for `merge`.

use std::path::{Path, PathBuf};

use anfis_osl::base::write_atomic;
use anfis_osl::experiment::cluster::shard_file::{
    ShardHeader, ShardKind, SweepId, write_eval_shard,
};
use anfis_osl::experiment::{NavigatorKind, RunOptions, Shard, Sweep};
use anfis_osl::experiment::{summarize, write_records_csv};
use anfis_osl::sim::Point2;

use super::common::{
    PresetArgs, SweepCounts, check_outputs, check_sweep_size, load_model_arg, parse_point,
    seed_range, with_progress,
};
use super::cost::{AllowLong, BatchArgs, check_batch};
use super::summary::{Swept, print_summary};

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub presets: PresetArgs,
    /// Navigator (zigzag, moth, bayes, infotaxis, anfis); repeat for several.
    #[arg(long = "navigator", required = true)]
    pub navigators: Vec<NavigatorKind>,
    /// Trained ANFIS model (RON) for --navigator anfis.
    #[arg(long, value_name = "MODEL.ron")]
    pub model: Option<PathBuf>,
    /// Episodes per (preset, navigator, start): seeds first-seed .. first-seed + N - 1.
    #[arg(long, default_value_t = 50)]
    pub seeds: u64,
    /// The first seed.
    #[arg(long, default_value_t = 1)]
    pub first_seed: u64,
    /// Start position X,Y (m) instead of the preset's; repeat for several (the paper's Fig. 9).
    #[arg(long = "start", value_parser = parse_point, allow_hyphen_values = true)]
    pub starts: Vec<Point2<f64>>,
    /// Run only shard K of N (1-based): the episodes of every N-th (preset, seed) pair, written
    /// to --csv as a shard file for `anfis-osl merge` (docs/cluster.md).
    #[arg(long, value_name = "K/N", requires = "csv")]
    pub shard: Option<Shard>,
    /// Give every episode its own simulated world instead of running the episodes of one
    /// (preset, seed) in lockstep against one (the results are the same; only the time differs).
    #[arg(long)]
    pub no_share_world: bool,
    /// Worker threads [default: one per core]. Results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Print the summary as a JSON array instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also write one row per episode to this CSV file (with --shard: the shard file).
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
    #[command(flatten)]
    pub cost: AllowLong,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let shard = args.shard.unwrap_or(Shard::WHOLE);
    let seeds = seed_range(args.first_seed, args.seeds, ("--first-seed", "--seeds"))?;
    if let Some(csv) = &args.csv {
        let mut inputs = args.presets.files();
        inputs.extend(args.model.clone());
        let inputs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
        check_outputs(&[csv], &inputs)?;
    }
    let loaded = args.presets.load()?;
    check_sweep_size(
        &SweepCounts {
            presets: (loaded.presets.len(), "presets (--preset, --set, --sweep)"),
            navigators: (args.navigators.len(), "--navigator"),
            starts: (args.starts.len().max(1), "--start"),
            seeds: (usize::try_from(args.seeds)?, "--seeds"),
        },
        shard,
    )?;
    let model = load_model_arg(args.model.as_deref())?;
    check_batch(
        &BatchArgs {
            presets: &loaded.presets,
            navigators: &args.navigators,
            model: model.as_deref(),
            starts: args.starts.len().max(1),
            seeds: usize::try_from(args.seeds)?,
            shard,
            share_world: !args.no_share_world,
            threads: args.threads,
            bytes_per_step: 0.0,
            keep_trace: false,
        },
        "eval",
        [
            "--preset, --set, --sweep, --source",
            "--navigator",
            "--start",
            "--seeds",
        ],
        args.cost,
    )?;
    let sweep = Sweep {
        presets: loaded.presets,
        navigators: args
            .navigators
            .iter()
            .map(|k| k.factory(model.clone()))
            .collect(),
        starts: args.starts.clone(),
        seeds: seeds.collect(),
    };
    let opts = RunOptions {
        shard,
        share_world: !args.no_share_world,
    };
    let episodes = sweep.shape().shard_len(shard)?;
    let records = with_progress(episodes, "episodes", args.threads, |tick| {
        sweep.run_with(&opts, tick)
    })??;
    if let Some(path) = &args.csv {
        let written = if let Some(shard) = args.shard {
            let of = SweepId::new(
                &sweep,
                ShardKind::Eval,
                loaded.fields.clone(),
                loaded.labels.as_deref(),
            );
            let header = ShardHeader::new(shard, of, None);
            let jobs = sweep.shape().shard_jobs(shard);
            write_atomic(path, |w| write_eval_shard(w, &header, &jobs, &records))
        } else {
            write_atomic(path, |w| write_records_csv(w, &records))
        };
        written.map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", path.display()))?;
        if let Some(shard) = args.shard {
            errln!(
                "{}: shard {shard}, {} of {} episodes; join the shards with `anfis-osl merge`",
                path.display(),
                records.len(),
                sweep.len()
            );
        }
    }
    let names = sweep.presets.iter().map(|(n, _)| n.clone());
    let swept = Swept::new(loaded.fields, names, loaded.labels.as_deref());
    print_summary(
        &summarize(&records),
        args.json,
        !args.starts.is_empty(),
        &swept,
    )
}
