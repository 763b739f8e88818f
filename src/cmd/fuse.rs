//! `anfis-osl fuse`: concatenates data sets with the same columns (the paper's fused set is the
//! moth set followed by the Bayesian set).

use std::path::PathBuf;

use anfis_osl::anfis::read_csv;
use anfis_osl::base::write_atomic;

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
        sets.push((path, read_csv(path)?));
    }
    let (first_path, first) = &sets[0];
    for (path, d) in &sets[1..] {
        anyhow::ensure!(
            d.names == first.names,
            "{}: columns {} differ from {}'s {}",
            path.display(),
            d.names.join(","),
            first_path.display(),
            first.names.join(",")
        );
    }
    let cols = first.cols;
    let mut rows = 0;
    write_atomic(&args.out, |w| {
        let mut out = csv::Writer::from_writer(w);
        out.write_record(&first.names)?;
        for (_, d) in &sets {
            for row in d.values.chunks_exact(cols) {
                out.write_record(row.iter().map(|v| v.to_string()))?;
                rows += 1;
            }
        }
        out.flush()
    })
    .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", args.out.display()))?;
    outln!(
        "{}: {rows} rows x {cols} columns from {} files",
        args.out.display(),
        sets.len()
    )?;
    Ok(())
}
