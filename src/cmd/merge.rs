//! `anfis-osl merge`: shard files of one `eval` or `generate` sweep joined into exactly what
//! one unsharded run writes and prints.

use std::path::{Path, PathBuf};

use anfis_osl::base::write_atomic;
use anfis_osl::experiment::cluster::merge::{Merged, merge};
use anfis_osl::experiment::cluster::shard_file::ShardKind;
use anfis_osl::experiment::{summarize, write_records_csv};

use super::generate::write_data;
use super::summary::{Swept, print_summary};

#[derive(clap::Args)]
pub struct Args {
    /// The shard files (`eval --shard K/N --csv` or `generate --shard K/N --out`), in any
    /// order; every shard of the sweep, each once.
    #[arg(required = true, value_name = "SHARD")]
    pub shards: Vec<PathBuf>,
    /// The joined file: `eval --csv`'s episode rows, or `generate`'s data.
    #[arg(long, value_name = "FILE.csv")]
    pub out: PathBuf,
    /// Print an eval's summary as JSON (as `eval --json`).
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let shards: Vec<&Path> = args.shards.iter().map(PathBuf::as_path).collect();
    super::common::check_outputs(&[&args.out], &shards)?;
    match merge(&args.shards)? {
        Merged::Eval { of, records } => {
            write_atomic(&args.out, |w| write_records_csv(w, &records))
                .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", args.out.display()))?;
            print_summary(
                &summarize(&records),
                args.json,
                !of.starts.is_empty(),
                &Swept::of(&of),
            )
        }
        Merged::Generate { of, data } => {
            let include_failures = matches!(
                of.kind,
                ShardKind::Generate {
                    include_failures: true,
                    ..
                }
            );
            write_data(&args.out, &data, include_failures)
        }
    }
}
