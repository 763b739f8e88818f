//! `anfis-osl bench anfis`: seconds per hybrid epoch on a deterministic synthetic set
//! (16823 x 6 by default) and where the time goes, measured by `anfis::bench`.

use anfis_osl::anfis::bench::{self, FUSED_ROWS};

use super::train::cannot_write;

/// Arguments of `bench anfis`.
#[derive(clap::Args)]
pub struct Args {
    /// Rows of the synthetic data set.
    #[arg(long, default_value_t = FUSED_ROWS)]
    rows: usize,
    /// Inputs (columns besides the output).
    #[arg(long, default_value_t = 6)]
    inputs: usize,
    /// MFs per input.
    #[arg(long, default_value_t = 2)]
    mfs: usize,
    /// Hybrid epochs to time.
    #[arg(long, default_value_t = 20)]
    epochs: usize,
    /// Seed of the synthetic data.
    #[arg(long, default_value_t = 1)]
    seed: u64,
    /// Print one JSON object instead of text.
    #[arg(long)]
    json: bool,
    /// Also write the synthetic data set to this CSV file (header ux,uy,rho,x,y,psi,psi_c),
    /// e.g. to time `anfis-osl train` on it.
    #[arg(long)]
    write_csv: Option<std::path::PathBuf>,
    #[command(flatten)]
    cost: super::cost::AllowLong,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.rows > 0 && args.inputs > 0,
        "--rows and --inputs must be > 0"
    );
    // The data set is held in memory: check its size before making it.
    const MAX_VALUES: usize = 100_000_000;
    let values = args.rows.checked_mul(args.inputs + 1);
    anyhow::ensure!(
        values.is_some_and(|v| v <= MAX_VALUES),
        "--rows {} x (--inputs {} + 1) values is more than {MAX_VALUES} (800 MB): use fewer rows or inputs",
        args.rows,
        args.inputs
    );
    // The epochs timed, and the phases timed alone (a forward pass five times, the gemms
    // three: about two epochs more).
    anfis_osl::anfis::cost::check_training(
        args.rows,
        &vec![args.mfs; args.inputs],
        anfis_osl::anfis::MfKind::Gauss,
        args.epochs.saturating_add(2),
        ["--epochs", "--mfs", "--rows"],
        args.cost.allow(),
    )?;
    let data = bench::fused_like(args.rows, args.inputs, args.seed);
    if let Some(path) = &args.write_csv {
        bench::write_csv(&data, path).map_err(cannot_write)?;
    }
    let s = bench::measure(&data, args.mfs, args.epochs)?;
    if args.json {
        let v = serde_json::json!({
            "rows": s.rows, "inputs": s.inputs, "mfs": s.mfs,
            "rules": s.rules, "consequents": s.consequents,
            "epochs": s.epochs, "threads": s.threads,
            "seconds": s.seconds, "seconds_per_epoch": s.seconds_per_epoch,
            "forward_seconds": s.forward_seconds,
            "gemm_only_seconds": s.gemm_only_seconds,
            "form_seconds_per_epoch": s.form_seconds_per_epoch,
            "solve_seconds_per_epoch": s.solve_seconds_per_epoch,
            "gradient_seconds_per_epoch": s.gradient_seconds_per_epoch,
            "solve_method": s.solve_method,
            "formulation": s.lsq_flops.formulation,
            "form_flops": s.lsq_flops.form,
            "solve_flops": s.lsq_flops.solve,
            "gemm_side": s.gemm_side,
            "gemm_flops_per_s": s.gemm_flops_per_s,
            "bound_seconds": s.bound_seconds,
            "epoch_over_bound": s.seconds_per_epoch / s.bound_seconds,
            "fastest_epoch_seconds": s.fastest_epoch_seconds,
            "fastest_epoch_over_bound": s.fastest_epoch_seconds / s.bound_seconds,
            "rmse_train_first": s.rmse_train_first,
            "rmse_train_best": s.rmse_train_best,
        });
        outln!("{}", serde_json::to_string_pretty(&v)?)?;
    } else {
        let how = s.solve_method;
        outln!(
            "{} x {} data, {} MFs per input, {} rules, {} consequents, {} threads",
            s.rows,
            s.inputs,
            s.mfs,
            s.rules,
            s.consequents,
            s.threads
        )?;
        outln!(
            "{} hybrid epochs in {:.3} s: {:.2} ms per epoch",
            s.epochs,
            s.seconds,
            s.seconds_per_epoch * 1e3
        )?;
        outln!(
            "  form A^T A, A^T y (incl. forward) {:8.2} ms",
            s.form_seconds_per_epoch * 1e3
        )?;
        outln!(
            "  solve ({how})                 {:8.2} ms",
            s.solve_seconds_per_epoch * 1e3
        )?;
        outln!(
            "  forward + error + gradient        {:8.2} ms",
            s.gradient_seconds_per_epoch * 1e3
        )?;
        outln!(
            "  (forward pass alone               {:8.2} ms)",
            s.forward_seconds * 1e3
        )?;
        outln!(
            "  (G = V^T Z gemms alone, 1 thread  {:8.2} ms)",
            s.gemm_only_seconds * 1e3
        )?;
        let f = s.lsq_flops;
        outln!(
            "  bound: {:.3e} flops ({}: form {:.3e}, solve {:.3e}) / {:.1} GFLOP/s (faer gemm {}^2, {} threads) = {:.2} ms; epoch / bound = {:.2}",
            f.form + f.solve,
            f.formulation,
            f.form,
            f.solve,
            s.gemm_flops_per_s / 1e9,
            s.gemm_side,
            s.threads,
            s.bound_seconds * 1e3,
            s.seconds_per_epoch / s.bound_seconds
        )?;
        outln!(
            "  fastest epoch {:.2} ms: fastest epoch / bound = {:.2}",
            s.fastest_epoch_seconds * 1e3,
            s.fastest_epoch_seconds / s.bound_seconds
        )?;
        outln!(
            "  training RMSE {:.6} -> {:.6}",
            s.rmse_train_first,
            s.rmse_train_best
        )?;
    }
    Ok(())
}
