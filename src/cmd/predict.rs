//! `anfis-osl predict`: evaluate a saved model on the rows of a CSV file.

use anfis_osl::anfis::{load_model, read_csv};
use std::io::Write;
use std::path::PathBuf;

/// Arguments of `predict`.
#[derive(clap::Args)]
pub struct Args {
    /// Model file (RON) written by `train`.
    #[arg(long)]
    model: PathBuf,
    /// Numeric CSV with the model's inputs in order, optionally followed by the output
    /// column (ignored); a header row is allowed. One prediction per row on stdout.
    #[arg(long)]
    data: PathBuf,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let model = load_model(&args.model)?;
    let data = read_csv(&args.data)?;
    let n = model.n_inputs();
    anyhow::ensure!(
        data.cols == n || data.cols == n + 1,
        "{}: {} columns; the model takes {n} inputs (give {n} columns, or {} with the output last)",
        args.data.display(),
        data.cols,
        n + 1
    );
    let mut x = Vec::with_capacity(data.rows() * n);
    for r in 0..data.rows() {
        x.extend_from_slice(&data.row(r)[..n]);
    }
    let y = model.eval_batch(&x)?;
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    for v in y {
        writeln!(out, "{v}").map_err(super::stdout_error)?;
    }
    out.flush().map_err(super::stdout_error)?;
    Ok(())
}
