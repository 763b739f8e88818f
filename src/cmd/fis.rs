//! `anfis-osl export` and `anfis-osl import`: MATLAB .fis files.

use std::path::PathBuf;

use anfis_osl::anfis::{load_model, read_fis, save_model, to_fis};
use anfis_osl::base::write_atomic;

#[derive(clap::Args)]
pub struct ExportArgs {
    /// Model to export (RON).
    #[arg(long, value_name = "MODEL.ron")]
    pub model: PathBuf,
    /// The .fis file to write.
    #[arg(long, value_name = "OUT.fis")]
    pub fis: PathBuf,
}

#[derive(clap::Args)]
pub struct ImportArgs {
    /// MATLAB .fis file (first-order Sugeno, gaussmf or gbellmf inputs, linear outputs).
    #[arg(long, value_name = "IN.fis")]
    pub fis: PathBuf,
    /// The model to write (RON).
    #[arg(long, value_name = "MODEL.ron")]
    pub out: PathBuf,
}

pub fn export(args: ExportArgs) -> anyhow::Result<()> {
    super::common::check_outputs(&[&args.fis], &[&args.model])?;
    let mut model = load_model(&args.model)?;
    if let Some(stem) = args.model.file_stem() {
        model.name = stem.to_string_lossy().into_owned();
    }
    // A model of the paper's six inputs gets its fuzzy-set names (Table I).
    anfis_osl::nav::name_paper_sets(&mut model);
    let text = to_fis(&model);
    write_atomic(&args.fis, |w| std::io::Write::write_all(w, text.as_bytes()))
        .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", args.fis.display()))?;
    outln!(
        "{}: {} inputs, {} rules",
        args.fis.display(),
        model.n_inputs(),
        model.n_rules()
    )?;
    Ok(())
}

pub fn import(args: ImportArgs) -> anyhow::Result<()> {
    super::common::check_outputs(&[&args.out], &[&args.fis])?;
    let model = read_fis(&args.fis)?;
    save_model(&model, &args.out)?;
    outln!(
        "{}: {} inputs, {} rules",
        args.out.display(),
        model.n_inputs(),
        model.n_rules()
    )?;
    Ok(())
}
