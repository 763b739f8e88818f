//! `anfis-osl generate`: ANFIS training data from the instructors' searches; with
//! `--shard K/N`, one share of the searches written as a shard file for `merge`.

use std::path::{Path, PathBuf};

use anfis_osl::base::write_atomic;
use anfis_osl::experiment::cluster::shard_file::{
    ShardHeader, ShardKind, SweepId, write_generate_shard,
};
use anfis_osl::experiment::model_fingerprint;
use anfis_osl::experiment::{GenerateSpec, Generated};
use anfis_osl::experiment::{NavigatorKind, RunOptions, Shard, Sweep};
use anfis_osl::nav::InputRow;
use anfis_osl::sim::Point2;

use super::common::{
    PresetArgs, SweepCounts, check_outputs, check_sweep_size, load_model_arg, parse_point,
    seed_range, with_progress,
};
use super::cost::{AllowLong, BatchArgs, check_batch};

#[derive(clap::Args)]
pub struct Args {
    /// Instructor (moth, bayes or infotaxis); repeat several to generate a fused set in one file.
    #[arg(long = "instructor", required = true)]
    pub instructors: Vec<NavigatorKind>,
    #[command(flatten)]
    pub presets: PresetArgs,
    /// Searches per (instructor, preset, start), seeds seed .. seed + N - 1.
    #[arg(long, default_value_t = 50)]
    pub episodes: u64,
    /// The first seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Start position X,Y (m) instead of the preset's; repeat for several.
    #[arg(long = "start", value_parser = parse_point, allow_hyphen_values = true)]
    pub starts: Vec<Point2<f64>>,
    /// Keep every N-th control step after the first detection.
    #[arg(long, default_value_t = 1)]
    pub every: usize,
    /// Keep the rows of failed searches too (default: successful searches only).
    #[arg(long)]
    pub include_failures: bool,
    /// Record psi_c as the instructor issued it (in [-pi, pi]) instead of saturated at the
    /// command that already turns the robot at its full rate (+/-1 rad with the shipped
    /// presets); see docs/navigators.md.
    #[arg(long)]
    pub raw_command: bool,
    /// Drive every search with this trained ANFIS model (the ANFIS navigator) while the
    /// instructor only labels the states it visits with its own commands (DAgger's data
    /// step; docs/navigators.md). Searches are kept by the model's success, so pass
    /// --include-failures to learn from the searches it lost.
    #[arg(long, value_name = "MODEL.ron")]
    pub driver: Option<PathBuf>,
    /// Run only shard K of N (1-based): the searches of every N-th (preset, seed) pair, written
    /// to --out as a shard file for `anfis-osl merge` (docs/cluster.md).
    #[arg(long, value_name = "K/N")]
    pub shard: Option<Shard>,
    /// Give every search its own simulated world instead of running the searches of one
    /// (preset, seed) in lockstep against one (the data are the same; only the time differs).
    #[arg(long)]
    pub no_share_world: bool,
    /// Worker threads [default: one per core]. The data do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// The model inputs recorded, by name, comma-separated (docs/navigators.md, "Model
    /// inputs"); the command psi_c follows them.
    #[arg(long, value_parser = super::common::parse_inputs, default_value = "u_x,u_y,rho,x,y,psi")]
    pub inputs: InputRow,
    /// Output CSV: header of the inputs (u_x,u_y,rho,x,y,psi by default) then psi_c, one row
    /// per recorded step (with --shard: the shard file).
    #[arg(long, value_name = "FILE.csv")]
    pub out: PathBuf,
    #[command(flatten)]
    pub cost: AllowLong,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.every >= 1, "--every must be at least 1");
    let shard = args.shard.unwrap_or(Shard::WHOLE);
    let seeds = seed_range(args.seed, args.episodes, ("--seed", "--episodes"))?;
    let mut inputs = args.presets.files();
    inputs.extend(args.driver.clone());
    let inputs: Vec<&Path> = inputs.iter().map(PathBuf::as_path).collect();
    check_outputs(&[&args.out], &inputs)?;
    let loaded = args.presets.load()?;
    check_sweep_size(
        &SweepCounts {
            presets: (loaded.presets.len(), "presets (--preset, --set, --sweep)"),
            navigators: (args.instructors.len(), "--instructor"),
            starts: (args.starts.len().max(1), "--start"),
            seeds: (usize::try_from(args.episodes)?, "--episodes"),
        },
        shard,
    )?;
    let driver = load_model_arg(args.driver.as_deref())?;
    check_batch(
        &BatchArgs {
            presets: &loaded.presets,
            navigators: &args.instructors,
            model: None,
            starts: args.starts.len().max(1),
            seeds: usize::try_from(args.episodes)?,
            shard,
            share_world: !args.no_share_world,
            threads: args.threads,
            // Each recorded step keeps a row of the inputs and psi_c (f64 each).
            bytes_per_step: 8.0 * (args.inputs.names().len() + 1) as f64 / args.every as f64,
            keep_trace: true,
        },
        "generate",
        [
            "--preset, --set, --sweep, --source",
            "--instructor",
            "--start",
            "--episodes",
        ],
        args.cost,
    )?;
    let spec = GenerateSpec {
        sweep: Sweep {
            presets: loaded.presets,
            navigators: args.instructors.iter().map(|k| k.factory(None)).collect(),
            starts: args.starts.clone(),
            seeds: seeds.collect(),
        },
        every: args.every,
        include_failures: args.include_failures,
        raw_command: args.raw_command,
        driver,
        inputs: args.inputs,
    };
    let opts = RunOptions {
        shard,
        share_world: !args.no_share_world,
    };
    let searches = spec.sweep.shape().shard_len(shard)?;
    let kept = with_progress(searches, "searches", args.threads, |tick| {
        spec.run_kept(&opts, tick)
    })??;
    let Some(shard) = args.shard else {
        let data = kept.into_generated();
        return write_data(&args.out, &data, args.include_failures);
    };
    let header = ShardHeader::new(
        shard,
        SweepId::new(
            &spec.sweep,
            ShardKind::Generate {
                every: spec.every,
                include_failures: spec.include_failures,
                raw_command: spec.raw_command,
                driver: spec.driver.as_deref().map(model_fingerprint),
                inputs: spec.inputs.names().iter().map(|n| n.to_string()).collect(),
            },
            loaded.fields,
            loaded.labels.as_deref(),
        ),
        Some(kept.tally),
    );
    write_atomic(&args.out, |w| write_generate_shard(w, &header, &kept))
        .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", args.out.display()))?;
    let rows = kept.row_count();
    outln!(
        "{}: shard {shard}: {rows} rows from {} of {} searches ({} successful); join the shards \
         with `anfis-osl merge`",
        args.out.display(),
        kept.tally.used,
        kept.tally.episodes,
        kept.tally.successes
    )?;
    Ok(())
}

/// Writes the data set to `out` and prints its size and column ranges (what `generate` and a
/// merge of its shards print); an empty set is refused.
pub fn write_data(out: &Path, data: &Generated, include_failures: bool) -> anyhow::Result<()> {
    anyhow::ensure!(
        !data.data.is_empty(),
        "no rows: no search detected the plume{}",
        if include_failures {
            ""
        } else {
            " and succeeded"
        }
    );
    data.data
        .save_csv(out)
        .map_err(super::train::cannot_write)?;
    let columns = &data.data.names;
    outln!(
        "{}: {} rows x {} columns from {} of {} searches ({} successful)",
        out.display(),
        data.data.rows(),
        columns.len(),
        data.tally.used,
        data.tally.episodes,
        data.tally.successes
    )?;
    for (name, [lo, hi]) in columns.iter().zip(data.data.column_ranges()) {
        outln!("  {name:<6} [{lo:.2}, {hi:.2}]")?;
    }
    Ok(())
}
