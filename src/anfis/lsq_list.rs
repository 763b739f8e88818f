//! The normal equations of a rule-list model (genfis from clusters): a list's rules share
//! no Kronecker structure, so A^T A and A^T y are formed from A itself, chunk by chunk
//! (A[row, j(d+1)+k] = wbar_j x'_k, x'_{d+1} = 1), each chunk's A^T A added by one gemm.
//! Rows are split into the same fixed segments and chunks as the grid's path, so the
//! result does not depend on the number of threads.

// Index loops mirror the formulas (j rules, k inputs) more clearly than zips here.
#![allow(clippy::needless_range_loop)]

use super::chunks::{CHUNK_ROWS, segments};
use super::eval::fires;
use super::model::Model;
use super::scaling::{NormalEq, Scaling};
use super::simd::clear_upper_simd_state;
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};
use rayon::prelude::*;

/// Form the normal equations of a rule-list model on `x` (row-major, n_inputs columns)
/// and `y`, in the model's input scaling.
pub(crate) fn normal_equations(model: &Model, x: &[f64], y: &[f64]) -> NormalEq {
    let scaling = Scaling::from_model(model);
    let n = model.n_inputs();
    let n1 = model.regressors() + 1;
    let p = model.n_rules() * n1;
    let rows = y.len();
    // Rows per chunk: the chunk of A near 4 MB; depends on the model only.
    let chunk = ((1 << 19) / p.max(1)).clamp(8, CHUNK_ROWS);
    let partials: Vec<(Mat<f64>, Vec<f64>)> = segments(rows)
        .par_iter()
        .map(|&(lo, hi)| {
            let mut a_buf = vec![0.0; p * chunk];
            let mut ata = Mat::<f64>::zeros(p, p);
            let mut aty = vec![0.0; p];
            let mut a = lo;
            while a < hi {
                let b = (a + chunk).min(hi);
                let (xs, ys) = (&x[a * n..b * n], &y[a..b]);
                chunk_sums(model, &scaling, xs, ys, &mut a_buf, ata.as_mut(), &mut aty);
                a = b;
            }
            (ata, aty)
        })
        .collect();
    let mut ata = Mat::<f64>::zeros(p, p);
    let mut aty = vec![0.0; p];
    for (g, v) in &partials {
        ata += g;
        aty.iter_mut().zip(v).for_each(|(s, t)| *s += t);
    }
    NormalEq { ata, aty, scaling }
}

/// Add A^T A and A^T y of one chunk of rows; `buf` holds the chunk's A (column-major,
/// rows x p: one row of A per data row).
fn chunk_sums(
    model: &Model,
    scaling: &Scaling,
    x: &[f64],
    y: &[f64],
    buf: &mut [f64],
    ata: MatMut<'_, f64>,
    aty: &mut [f64],
) {
    clear_upper_simd_state();
    let n = model.n_inputs();
    let d = model.regressors();
    let n1 = d + 1;
    let r = model.n_rules();
    let rows = y.len();
    let p = r * n1;
    let a = &mut buf[..rows * p];
    let mut s = model.scratch();
    let mut xs = vec![0.0; n1];
    for (row, xr) in x.chunks_exact(n).enumerate() {
        let total = model.fire(xr, &mut s);
        if !fires(total) {
            // No rule fires: a zero row of A.
            for c in 0..p {
                a[c * rows + row] = 0.0;
            }
            continue;
        }
        for k in 0..d {
            xs[k] = (xr[k] - scaling.centre[k]) / scaling.half[k];
        }
        xs[d] = 1.0;
        for (j, wj) in s.w.iter().enumerate() {
            let wb = wj / total;
            for (k, xk) in xs.iter().enumerate() {
                a[(j * n1 + k) * rows + row] = wb * xk;
            }
        }
    }
    let am = MatRef::from_column_major_slice(a, rows, p);
    matmul(ata, Accum::Add, am.transpose(), am, 1.0, Par::Seq);
    matmul(
        MatMut::from_column_major_slice_mut(aty, p, 1),
        Accum::Add,
        am.transpose(),
        MatRef::from_column_major_slice(y, rows, 1),
        1.0,
        Par::Seq,
    );
    clear_upper_simd_state();
}
