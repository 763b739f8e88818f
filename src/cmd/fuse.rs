//! `anfis-osl fuse`: concatenates data sets with the same columns (the paper's fused set is the
//! moth set followed by the Bayesian set).

use std::path::PathBuf;

use anfis_osl::anfis::{Dataset, read_csv};

#[derive(clap::Args)]
pub struct Args {
    /// Data sets (CSV) to concatenate, in order; all must have the same columns.
    #[arg(required = true, num_args = 2..)]
    pub inputs: Vec<PathBuf>,
    /// The fused CSV (header of the first input, then every row of each input).
    #[arg(long, value_name = "FILE.csv")]
    pub out: PathBuf,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let inputs: Vec<&std::path::Path> = args.inputs.iter().map(PathBuf::as_path).collect();
    super::common::check_outputs(&[&args.out], &inputs)?;
    let mut sets = Vec::new();
    for path in &args.inputs {
        sets.push((path.display(), read_csv(path)?));
    }
    let files = sets.len();
    let fused = Dataset::concat(sets)?;
    fused
        .save_csv(&args.out)
        .map_err(super::train::cannot_write)?;
    outln!(
        "{}: {} rows x {} columns from {files} files",
        args.out.display(),
        fused.rows(),
        fused.cols
    )?;
    Ok(())
}
