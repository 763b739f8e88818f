//! The dual form of the consequents' ridge least squares, for a grid with fewer rows than
//! consequents: theta = A^T (A A^T + lambda I)^-1 y, the same solution as the normal
//! equations' (A^T A + lambda I)^-1 A^T y (lambda the same, as trace(A A^T) = trace(A^T A)),
//! from a rows x rows system instead of a P x P one.
//!
//! A's row r is wbar(r) (x) [x'(r); 1], and wbar = mu_1 (x) ... (x) mu_n / S, so
//! (A A^T)[r, s] = ([x'_r; 1] . [x'_s; 1]) prod_i (mu_i(r) . mu_i(s)) / (S_r S_s): the
//! Gram matrix costs rows^2 / 2 x (sum of MF counts + regressors + 1) multiply-adds, never
//! A itself. Rows are handled in fixed chunks summed in order, so the result does not
//! depend on the number of threads.

use super::cholesky::{RIDGE, cholesky_solve_in_place};
use super::chunks::{CHUNK_ROWS, chunk, n_chunks};
use super::eval::fires;
use super::model::Model;
use super::rule_base::RuleBase;
use super::scaling::Scaling;
use super::simd::clear_upper_simd_state;
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use rayon::prelude::*;

/// Consequents at or above which a grid with fewer rows than consequents is solved in the
/// dual form; smaller systems keep the normal equations (and their exact bytes).
pub(crate) const DUAL_MIN_CONSEQUENTS: usize = 2048;

/// Whether the consequents of `model` on `rows` rows are solved in the dual form.
pub(crate) fn uses_dual(model: &Model, rows: usize) -> bool {
    let p = model.n_rules() * (model.regressors() + 1);
    matches!(model.rules, RuleBase::Grid) && p >= DUAL_MIN_CONSEQUENTS && rows < p
}

/// The Gram matrix A A^T and the scaled regressors of its rows.
pub(crate) struct DualEq {
    rows: usize,
    /// [x'; 1], (d + 1) x rows.
    xs: Vec<f64>,
    /// The lower triangle of A A^T (column-major rows x rows; the upper part is not read).
    gram: Vec<f64>,
    /// The input scaling A is formed in.
    pub(crate) scaling: Scaling,
}

/// Form the Gram matrix A A^T of the model's current premises on `x` (row-major).
pub(crate) fn gram(model: &Model, x: &[f64]) -> DualEq {
    let n = model.n_inputs();
    let d = model.regressors();
    let rows = x.len() / n;
    let scaling = Scaling::from_model(model);
    let n_mu: usize = model.mf_counts().iter().sum();
    let mut mu = vec![0.0; n_mu * rows];
    let mut xs = vec![0.0; (d + 1) * rows];
    let mut inv = vec![0.0; rows];
    let mut s = model.scratch();
    for (r, xr) in x.chunks_exact(n).enumerate() {
        let total = model.fire(xr, &mut s);
        if !fires(total) {
            // A zero row of A: zero features.
            continue;
        }
        inv[r] = 1.0 / total;
        for (f, g) in s.mu.iter().enumerate() {
            mu[f * rows + r] = *g;
        }
        for k in 0..d {
            xs[k * rows + r] = (xr[k] - scaling.centre[k]) / scaling.half[k];
        }
        xs[d * rows + r] = 1.0;
    }
    let counts = model.mf_counts();
    // Column c (column-major, rows x rows) holds K[c.., c], the lower triangle; the upper
    // part stays 0 and is never read.
    let mut gram = vec![0.0; rows * rows];
    gram.par_chunks_mut(rows.max(1))
        .enumerate()
        .for_each(|(c, col)| {
            let out = &mut col[c..];
            for f in 0..=d {
                let v = xs[f * rows + c];
                for (o, xf) in out.iter_mut().zip(&xs[f * rows + c..(f + 1) * rows]) {
                    *o += v * xf;
                }
            }
            let mut dot = vec![0.0; rows - c];
            let mut off = 0;
            for &m in &counts {
                dot.fill(0.0);
                for a in off..off + m {
                    let v = mu[a * rows + c];
                    for (t, g) in dot.iter_mut().zip(&mu[a * rows + c..(a + 1) * rows]) {
                        *t += v * g;
                    }
                }
                out.iter_mut().zip(&dot).for_each(|(o, t)| *o *= t);
                off += m;
            }
            let v = inv[c];
            out.iter_mut().zip(&inv[c..]).for_each(|(o, i)| *o *= v * i);
        });
    DualEq {
        rows,
        xs,
        gram,
        scaling,
    }
}

/// Solve (A A^T + lambda I) alpha = y by Cholesky and return theta = A^T alpha (scaled
/// coordinates, d + 1 per rule); `None` if the factorisation fails or is not finite.
pub(crate) fn solve(model: &Model, x: &[f64], y: &[f64], de: DualEq) -> Option<Vec<f64>> {
    let n = model.n_inputs();
    let d = model.regressors();
    let n1 = d + 1;
    let r = model.n_rules();
    let p = r * n1;
    let rows = de.rows;
    let mut k = de.gram;
    let trace: f64 = (0..rows).map(|i| k[i * rows + i]).sum();
    let lambda = RIDGE * (trace / p as f64).max(f64::MIN_POSITIVE);
    for i in 0..rows {
        k[i * rows + i] += lambda;
    }
    let mut alpha = y.to_vec();
    if !cholesky_solve_in_place(
        MatMut::from_column_major_slice_mut(&mut k, rows, rows),
        &mut alpha,
    ) {
        return None;
    }
    drop(k);
    // theta (r x n1, row-major) = sum over rows of (wbar alpha)(r) [x'; 1](r)^T, chunk by
    // chunk in order.
    let mut theta = vec![0.0; p];
    let parts: Vec<Vec<f64>> = (0..n_chunks(rows))
        .into_par_iter()
        .map(|ci| {
            let (lo, hi) = chunk(ci, rows);
            let len = hi - lo;
            let mut wt = vec![0.0; r * CHUNK_ROWS];
            let mut xt = vec![0.0; n1 * CHUNK_ROWS];
            let mut s = model.scratch();
            for (i, xr) in x[lo * n..hi * n].chunks_exact(n).enumerate() {
                let total = model.fire(xr, &mut s);
                if !fires(total) {
                    continue;
                }
                let a = alpha[lo + i] / total;
                for (t, w) in wt[i * r..(i + 1) * r].iter_mut().zip(&s.w) {
                    *t = w * a;
                }
                for f in 0..n1 {
                    xt[i * n1 + f] = de.xs[f * rows + lo + i];
                }
            }
            let mut part = vec![0.0; p];
            matmul(
                MatMut::from_row_major_slice_mut(&mut part, r, n1),
                Accum::Replace,
                MatRef::from_column_major_slice(&wt[..r * len], r, len),
                MatRef::from_column_major_slice(&xt[..n1 * len], n1, len).transpose(),
                1.0,
                Par::Seq,
            );
            clear_upper_simd_state();
            part
        })
        .collect();
    for part in &parts {
        theta.iter_mut().zip(part).for_each(|(t, v)| *t += v);
    }
    theta.iter().all(|v| v.is_finite()).then_some(theta)
}
