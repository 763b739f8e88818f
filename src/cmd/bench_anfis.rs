//! `anfis-osl bench anfis`: seconds per hybrid epoch on a deterministic synthetic set
//! (16823 x 6 by default) and where the time goes.

use anfis_osl::anfis::{Control, MfKind, TrainParams, grad, lsq, synth};
use std::time::Instant;

/// Arguments of `bench anfis`.
#[derive(clap::Args)]
pub struct Args {
    /// Rows of the synthetic data set.
    #[arg(long, default_value_t = synth::FUSED_ROWS)]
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
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.rows > 0 && args.inputs > 0,
        "--rows and --inputs must be > 0"
    );
    let data = synth::fused_like(args.rows, args.inputs, args.seed);
    if let Some(path) = &args.write_csv {
        let mut s = data.input_names.join(",");
        s.push(',');
        s.push_str(&data.output_name);
        s.push('\n');
        for (row, y) in data.x.chunks_exact(args.inputs).zip(&data.y) {
            for v in row {
                s.push_str(&format!("{v},"));
            }
            s.push_str(&format!("{y}\n"));
        }
        anfis_osl::base::write_atomic_bytes(path, s.as_bytes())
            .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", path.display()))?;
    }
    let params = TrainParams {
        mfs: vec![args.mfs],
        mf_kind: MfKind::Gauss,
        epochs: args.epochs,
        ..TrainParams::default()
    }
    .check()?;
    let model = params.initial_model(&data)?;
    // Forward pass alone (grades, firing, outputs, error), best of 5.
    let mut forward = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        std::hint::black_box(grad::sse(&model, &data.x, &data.y));
        forward = forward.min(t.elapsed().as_secs_f64());
    }
    let gemm = gemm_only(&model, args.rows);
    let t = Instant::now();
    let out = params.fit_from(model.clone(), &data, None, |_| Control::Continue)?;
    let total = t.elapsed().as_secs_f64();
    let e = out.history.len() as f64;
    let per = total / e;
    let tm = out.times;
    let (_, how) = lsq::least_squares(&model, &data.x, &data.y)?;
    let threads = rayon::current_num_threads();
    if args.json {
        let v = serde_json::json!({
            "rows": args.rows, "inputs": args.inputs, "mfs": args.mfs,
            "rules": model.n_rules(), "consequents": model.consequents().len(),
            "epochs": out.history.len(), "threads": threads,
            "seconds": total, "seconds_per_epoch": per,
            "forward_seconds": forward,
            "gemm_only_seconds": gemm,
            "form_seconds_per_epoch": tm.form / e,
            "solve_seconds_per_epoch": tm.solve / e,
            "gradient_seconds_per_epoch": tm.gradient / e,
            "solve_method": format!("{how:?}"),
            "rmse_train_first": out.history[0].rmse_train,
            "rmse_train_best": out.history.iter().map(|r| r.rmse_train).fold(f64::INFINITY, f64::min),
        });
        println!("{}", serde_json::to_string_pretty(&v)?);
    } else {
        println!(
            "{} x {} data, {} MFs per input, {} rules, {} consequents, {} threads",
            args.rows,
            args.inputs,
            args.mfs,
            model.n_rules(),
            model.consequents().len(),
            threads
        );
        println!(
            "{} hybrid epochs in {total:.3} s: {:.2} ms per epoch",
            out.history.len(),
            per * 1e3
        );
        println!(
            "  form A^T A, A^T y (incl. forward) {:8.2} ms",
            tm.form / e * 1e3
        );
        println!(
            "  solve ({how:?})                 {:8.2} ms",
            tm.solve / e * 1e3
        );
        println!(
            "  forward + error + gradient        {:8.2} ms",
            tm.gradient / e * 1e3
        );
        println!(
            "  (forward pass alone               {:8.2} ms)",
            forward * 1e3
        );
        println!("  (G = V^T Z gemms alone, 1 thread  {:8.2} ms)", gemm * 1e3);
        println!(
            "  training RMSE {:.6} -> {:.6}",
            out.history[0].rmse_train,
            out.history
                .iter()
                .map(|r| r.rmse_train)
                .fold(f64::INFINITY, f64::min)
        );
    }
    Ok(())
}

/// Seconds for the gemms of forming A^T A alone (G = V^T Z per chunk of rows, the same
/// shapes as `lsq::normal_equations`), on one thread, best of 3.
fn gemm_only(model: &anfis_osl::anfis::Model, rows: usize) -> f64 {
    use faer::{Accum, Mat, Par, linalg::matmul::matmul};
    let q: usize = model.mf_counts().iter().map(|m| m * (m + 1) / 2).product();
    let nz = (model.n_inputs() + 1) * (model.n_inputs() + 2) / 2;
    let chunk = lsq::CHUNK_ROWS;
    let vt = Mat::<f64>::from_fn(q, chunk, |i, j| ((i * 31 + j * 17) % 97) as f64 * 1e-2);
    let zt = Mat::<f64>::from_fn(nz, chunk, |i, j| ((i * 13 + j * 7) % 89) as f64 * 1e-2);
    let mut g = Mat::<f64>::zeros(q, nz);
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let t = Instant::now();
        for c in 0..rows.div_ceil(chunk) {
            let cols = chunk.min(rows - c * chunk);
            let (v, z) = (vt.subcols(0, cols), zt.subcols(0, cols));
            matmul(g.as_mut(), Accum::Replace, v, z.transpose(), 1.0, Par::Seq);
        }
        best = best.min(t.elapsed().as_secs_f64());
    }
    std::hint::black_box(&g);
    best
}
