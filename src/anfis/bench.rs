//! Speed of the ANFIS engine, measured the same way by `anfis-osl bench anfis` and the
//! criterion bench (`benches/anfis.rs`), as `experiment::measure::speed` is for the simulator.
//!
//! The data set is synthetic and deterministic ([`fused_like`]): shaped like the paper's
//! fused training set (16823 rows of u_x, u_y, rho, x, y, psi and a heading command in
//! rad). [`measure`] times whole hybrid epochs and reports where the time goes; [`Phases`]
//! runs each phase of an epoch alone, for a benchmark harness to repeat.

use super::bound;
use super::dataset::Dataset;
use super::error::Result;
use super::grad;
use super::lsq::normal_equations;
use super::mf::MfKind;
use super::model::Model;
use super::params::{TrainParams, ValidParams};
use super::report::{Control, TrainOutcome};
use super::scaling::NormalEq;
use super::solve::{least_squares, solve_cholesky};
use super::synth;
use super::train_data::TrainData;
use std::path::Path;
use std::time::Instant;

/// Rows of the paper's fused training set (Table II), the default size of the data set.
pub const FUSED_ROWS: usize = synth::FUSED_ROWS;

/// `rows` synthetic samples with `inputs` columns from `seed`: the first six as in the
/// paper (u_x, u_y in m/s, rho, x, y in m, psi in rad; named `ux uy rho x y psi`), further
/// ones uniform in [0, 1] (`x7`, ...); the output `psi_c` is a smooth nonlinear heading
/// command (rad). The same arguments give the same data on every machine.
pub fn fused_like(rows: usize, inputs: usize, seed: u64) -> TrainData {
    synth::fused_like(rows, inputs, seed)
}

/// Writes `data` as CSV to `path` atomically: a header of the input names and the output
/// name, then one row per sample in shortest round-trip form (what `read_csv` reads and
/// `anfis-osl train --data` takes).
pub fn write_csv(data: &TrainData, path: &Path) -> Result<()> {
    data.validate()?;
    Dataset::from_train_data(data).save_csv(path)
}

/// The figures of one [`measure`] run (seconds are wall-clock seconds).
#[derive(Debug, Clone, PartialEq)]
pub struct AnfisSpeed {
    /// Rows of the data set.
    pub rows: usize,
    /// Inputs of the data set.
    pub inputs: usize,
    /// MFs per input.
    pub mfs: usize,
    /// Rules of the model (mfs^inputs).
    pub rules: usize,
    /// Consequent parameters, rules x (inputs + 1).
    pub consequents: usize,
    /// Hybrid epochs run.
    pub epochs: usize,
    /// Rayon threads available.
    pub threads: usize,
    /// The whole training run.
    pub seconds: f64,
    /// The whole run per epoch.
    pub seconds_per_epoch: f64,
    /// The fastest epoch of the run (least squares and gradient pass): on a loaded machine
    /// the figure to set beside [`AnfisSpeed::bound_seconds`], which is also a fastest run.
    pub fastest_epoch_seconds: f64,
    /// Forward pass, error only (grades, firing, outputs), best of 5.
    pub forward_seconds: f64,
    /// The gemms of forming A^T A alone (G = V^T Z per chunk of rows), 1 thread, best of 3.
    pub gemm_only_seconds: f64,
    /// Forming A^T A and A^T y (forward pass included), per epoch.
    pub form_seconds_per_epoch: f64,
    /// Solving the normal equations, per epoch.
    pub solve_seconds_per_epoch: f64,
    /// Forward pass, error and premise gradient, per epoch.
    pub gradient_seconds_per_epoch: f64,
    /// How the initial model's consequents were solved: `Cholesky`, `QrFallback` or `Dual`.
    pub solve_method: &'static str,
    /// Flops of one epoch's least squares as formed and solved ([`bound::lsq_flops`]).
    pub lsq_flops: bound::LsqFlops,
    /// Side of the square GEMM timed for the rate.
    pub gemm_side: usize,
    /// Flops per second of faer's square GEMM on the same threads ([`bound::gemm_rate`]).
    pub gemm_flops_per_s: f64,
    /// The floating-point bound: the least squares' flops over the GEMM rate (s).
    pub bound_seconds: f64,
    /// Training RMSE of the first epoch (output units).
    pub rmse_train_first: f64,
    /// Lowest training RMSE of the run (output units).
    pub rmse_train_best: f64,
}

/// Trains a grid model of `mfs` gaussmf per input on `data` for `epochs` hybrid epochs
/// (MATLAB's other defaults) and times it, with its phases and the forward pass alone.
pub fn measure(data: &TrainData, mfs: usize, epochs: usize) -> Result<AnfisSpeed> {
    let params = bench_params(mfs, epochs)?;
    let model = params.initial_model(data)?;
    let mut forward = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        std::hint::black_box(grad::sse(&model, &data.x, &data.y));
        forward = forward.min(t.elapsed().as_secs_f64());
    }
    let gemm = gemm_only(&model, data.rows());
    let flops = bound::lsq_flops(&model, data.rows());
    let side = bound::gemm_side(model.consequents().len());
    let rate = bound::gemm_rate(side);
    let t = Instant::now();
    let out = params.fit_from(model.clone(), data, None, |_, _| Control::Continue)?;
    let total = t.elapsed().as_secs_f64();
    let e = out.history.len() as f64;
    let (_, how) = least_squares(&model, &data.x, &data.y)?;
    let tm = out.times;
    Ok(AnfisSpeed {
        rows: data.rows(),
        inputs: data.n_inputs(),
        mfs,
        rules: model.n_rules(),
        consequents: model.consequents().len(),
        epochs: out.history.len(),
        threads: rayon::current_num_threads(),
        seconds: total,
        seconds_per_epoch: total / e,
        fastest_epoch_seconds: out
            .history
            .iter()
            .map(|r| r.seconds)
            .fold(f64::INFINITY, f64::min),
        forward_seconds: forward,
        gemm_only_seconds: gemm,
        form_seconds_per_epoch: tm.form / e,
        solve_seconds_per_epoch: tm.solve / e,
        gradient_seconds_per_epoch: tm.gradient / e,
        solve_method: how.name(),
        lsq_flops: flops,
        gemm_side: side,
        gemm_flops_per_s: rate,
        bound_seconds: (flops.form + flops.solve) / rate,
        rmse_train_first: out.history.first().map_or(f64::NAN, |r| r.rmse_train),
        rmse_train_best: out
            .history
            .iter()
            .map(|r| r.rmse_train)
            .fold(f64::INFINITY, f64::min),
    })
}

/// The phases of one hybrid epoch, each runnable alone (for criterion), on one data set
/// and its grid-initialised model.
pub struct Phases {
    params: ValidParams,
    model: Model,
    data: TrainData,
    /// Formed on the first [`Phases::solve_cholesky`] (5103 unknowns at 729 rules: 208 MB).
    normal: std::sync::OnceLock<NormalEq>,
}

impl Phases {
    /// Phases on `data` with `mfs` gaussmf per input (the normal equations formed once,
    /// on the first [`Phases::solve_cholesky`]).
    pub fn new(data: TrainData, mfs: usize) -> Result<Phases> {
        let params = bench_params(mfs, 1)?;
        let model = params.initial_model(&data)?;
        Ok(Phases {
            params,
            model,
            data,
            normal: std::sync::OnceLock::new(),
        })
    }

    /// One whole hybrid epoch from the initial model.
    pub fn hybrid_epoch(&self) -> Result<TrainOutcome> {
        let m = self.model.clone();
        self.params
            .fit_from(m, &self.data, None, |_, _| Control::Continue)
    }

    /// Forming A^T A and A^T y (forward pass included).
    pub fn form_normal_equations(&self) {
        std::hint::black_box(normal_equations(&self.model, &self.data.x, &self.data.y));
    }

    /// The Cholesky solve of the normal equations; whether it succeeded.
    pub fn solve_cholesky(&self) -> bool {
        let ne = self
            .normal
            .get_or_init(|| normal_equations(&self.model, &self.data.x, &self.data.y));
        solve_cholesky(ne).is_some()
    }

    /// Forward pass, error and premise gradient; returns the sum of squared errors.
    pub fn forward_error_gradient(&self) -> f64 {
        grad::pass(&self.model, &self.data.x, &self.data.y, false).sse
    }

    /// Forward pass and error only; returns the sum of squared errors.
    pub fn forward_only(&self) -> f64 {
        grad::sse(&self.model, &self.data.x, &self.data.y)
    }
}

fn bench_params(mfs: usize, epochs: usize) -> Result<ValidParams> {
    TrainParams {
        mfs: vec![mfs],
        mf_kind: MfKind::Gauss,
        epochs,
        ..TrainParams::default()
    }
    .check()
}

/// Seconds for the gemms of forming A^T A alone (G = V^T Z per chunk of rows, the shapes
/// of `lsq::normal_equations`), on one thread, best of 3.
fn gemm_only(model: &Model, rows: usize) -> f64 {
    use faer::{Accum, Mat, Par, linalg::matmul::matmul};
    let q: usize = model.mf_counts().iter().map(|m| m * (m + 1) / 2).product();
    let nz = (model.n_inputs() + 1) * (model.n_inputs() + 2) / 2;
    let chunk = super::lsq::chunk_rows(q);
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
