//! The floating-point bound of a hybrid epoch's least squares, for `bench anfis`: the
//! flops of forming and solving the system in the formulation the size takes, divided by
//! the rate faer's GEMM reaches on this machine (measured here, on the threads the epoch
//! gets). A flop is one multiply or one add (a multiply-add is 2).

use super::dual::uses_dual;
use super::model::Model;
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, Par};
use std::time::Instant;

/// Flops of one epoch's least squares.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LsqFlops {
    /// Forming the system: G = V^T Z and A^T y (normal equations), or the Gram matrix
    /// A A^T and theta = A^T alpha (dual).
    pub form: f64,
    /// Solving it: the Cholesky factorisation (n^3 / 3) and the two triangular solves.
    pub solve: f64,
    /// The formulation counted: `normal` or `dual`.
    pub formulation: &'static str,
}

/// The flops of the least squares of a grid `model` on `rows` rows, as formed and solved.
pub fn lsq_flops(model: &Model, rows: usize) -> LsqFlops {
    let rows_f = rows as f64;
    let n1 = (model.regressors() + 1) as f64;
    let r = model.n_rules() as f64;
    let p = r * n1;
    if uses_dual(model, rows) {
        let feats: f64 = model.mf_counts().iter().sum::<usize>() as f64 + n1;
        return LsqFlops {
            // Lower triangle: a multiply-add per feature, a multiply per input and two for
            // 1 / (S_r S_s); then A^T alpha.
            form: rows_f * (rows_f + 1.0) / 2.0 * (2.0 * feats + model.n_inputs() as f64 + 2.0)
                + 2.0 * rows_f * p,
            solve: rows_f.powi(3) / 3.0 + 2.0 * rows_f * rows_f,
            formulation: "dual",
        };
    }
    let q: f64 = model
        .mf_counts()
        .iter()
        .map(|&m| (m * (m + 1) / 2) as f64)
        .product();
    let nz = n1 * (n1 + 1.0) / 2.0;
    LsqFlops {
        form: 2.0 * rows_f * q * nz + 2.0 * rows_f * p,
        solve: p.powi(3) / 3.0 + 2.0 * p * p,
        formulation: "normal",
    }
}

/// Side of the square GEMM [`gemm_rate`] times for a system of `p` unknowns.
pub fn gemm_side(p: usize) -> usize {
    p.clamp(512, 2048)
}

/// Flops per second of faer's square `n` x `n` GEMM on the current rayon threads: the
/// best of enough repetitions to fill about 0.3 s.
pub fn gemm_rate(n: usize) -> f64 {
    let a = Mat::<f64>::from_fn(n, n, |i, j| ((i * 31 + j * 17) % 97) as f64 * 1e-2);
    let b = Mat::<f64>::from_fn(n, n, |i, j| ((i * 13 + j * 7) % 89) as f64 * 1e-2);
    let mut c = Mat::<f64>::zeros(n, n);
    let par = match rayon::current_num_threads() {
        0 | 1 => Par::Seq,
        t => Par::rayon(t),
    };
    let flops = 2.0 * (n as f64).powi(3);
    let mut best = f64::INFINITY;
    let start = Instant::now();
    for i in 0.. {
        let t = Instant::now();
        matmul(c.as_mut(), Accum::Replace, a.as_ref(), b.as_ref(), 1.0, par);
        best = best.min(t.elapsed().as_secs_f64());
        if i >= 2 && start.elapsed().as_secs_f64() > 0.3 {
            break;
        }
    }
    super::simd::clear_upper_simd_state();
    std::hint::black_box(&c);
    flops / best
}
