//! The normal equations of the consequents' least squares: A^T A and A^T y formed from
//! their Kronecker structure (never the 16823 x 448 matrix A), and the internal input
//! scaling they are formed in. Solving them is `solve.rs`'s job.
//!
//! A[row, j(n+1)+k] = wbar_j x_k (x_{n+1} = 1; a constant-output model has only the
//! x_{n+1} column, and every "n + 1" below is 1), so
//! (A^T A)[(j,k),(l,m)] = sum_rows wbar_j wbar_l x_k x_m. The product wbar_j wbar_l only
//! depends, input by input, on the unordered pair of MF indices of rules j and l, so it
//! takes Q = prod_i m_i(m_i+1)/2 distinct values per row (729 for 6 inputs x 2 MFs,
//! against 2080 distinct rule pairs). With V (rows x Q) those products and Z (rows x
//! (n+1)(n+2)/2) the distinct x_k x_m, A^T A is a scatter of G = V^T Z: 0.34 G
//! multiply-adds on the fused set instead of 1.7 G for one triangle of A^T A.
//! Inputs are centred and scaled internally (x' = (x - mid) / half-range) for
//! conditioning; the solution is mapped back, so the model's meaning is unchanged.
//! Rows are processed in fixed segments and chunks (`chunks.rs`) whose sums are added in
//! order, so the result does not depend on the number of threads.

// Index loops mirror the formulas (j rules, k inputs) more clearly than zips here.
#![allow(clippy::needless_range_loop)]

use super::chunks::{CHUNK_ROWS, segments};
use super::eval::fires;
use super::kron::kron_into;
use super::lanes::{LANES, fire_grid};
use super::lsq_wide::WIDE_Q;
use super::model::Model;
use super::rule_base::RuleBase;
use super::scaling::{NormalEq, Scaling};
use super::simd::{clear_upper_simd_state, wide_fn};
use faer::linalg::matmul::matmul;
use faer::{Accum, Mat, MatMut, MatRef, Par};
use rayon::prelude::*;

/// Index tables of the Kronecker structure for one model.
struct Layout {
    n: usize,
    /// Regressors per rule output: n (linear) or 0 (constant).
    d: usize,
    /// Per input: pair index of (a, b), m x m, symmetric.
    pair: Vec<Vec<usize>>,
    /// Per input: number of unordered pairs m(m+1)/2.
    npairs: Vec<usize>,
    /// Distinct wbar_j wbar_l patterns.
    q: usize,
    /// Distinct x_k x_m products, (d+1)(d+2)/2.
    nz: usize,
}

impl Layout {
    fn new(model: &Model) -> Layout {
        let mut pair = Vec::new();
        let mut npairs = Vec::new();
        for v in &model.inputs {
            let (t, count) = pair_index(v.mfs.len());
            pair.push(t);
            npairs.push(count);
        }
        let n = model.n_inputs();
        let d = model.regressors();
        Layout {
            n,
            d,
            q: npairs.iter().product(),
            pair,
            npairs,
            nz: (d + 1) * (d + 2) / 2,
        }
    }
}

/// Form the normal equations for the model's current premises (a rule list's by
/// `lsq_list.rs`) on `x` (row-major,
/// n_inputs columns) and `y`.
pub(crate) fn normal_equations(model: &Model, x: &[f64], y: &[f64]) -> NormalEq {
    normal_equations_with(model, x, y, WIDE_Q)
}

/// [`normal_equations`], G formed by `lsq_wide.rs` when Q is above `wide_q` (tests compare
/// the two ways).
pub(crate) fn normal_equations_with(
    model: &Model,
    x: &[f64],
    y: &[f64],
    wide_q: usize,
) -> NormalEq {
    if matches!(model.rules, RuleBase::List(_)) {
        return super::lsq_list::normal_equations(model, x, y);
    }
    let lay = Layout::new(model);
    let scaling = Scaling::from_model(model);
    let n = lay.n;
    // Free consequents per rule: d slopes and the constant.
    let n1 = lay.d + 1;
    let r = model.n_rules();
    let p = r * n1;
    let (g, aty) = if lay.q > wide_q {
        let (g, aty) = super::lsq_wide::sums(model, &lay.npairs, lay.nz, &scaling, x, y);
        (
            MatRef::from_column_major_slice(&g, lay.q, lay.nz).to_owned(),
            aty,
        )
    } else {
        whole_sums(model, &lay, &scaling, x, y)
    };
    // Scatter G into the full A^T A.
    let tuples: Vec<Vec<usize>> = (0..r).map(|j| model.rule(j)).collect();
    let (zidx, _) = pair_index(n1);
    let mut ata = Mat::<f64>::zeros(p, p);
    // G row-major: a pattern's nz values in a few cache lines (G can be 10 MB).
    let gt: Vec<f64> = (0..lay.q)
        .flat_map(|q| (0..lay.nz).map(move |z| (q, z)))
        .map(|(q, z)| g[(q, z)])
        .collect();
    // Block column outer: A^T A is column-major, so its writes run down the columns.
    for l in 0..r {
        for j in 0..r {
            let mut pat = 0;
            // First input fastest, as `chunk_sums` lays V out.
            for i in (0..n).rev() {
                let m = model.inputs[i].mfs.len();
                pat = pat * lay.npairs[i] + lay.pair[i][tuples[j][i] * m + tuples[l][i]];
            }
            for k in 0..n1 {
                for m in 0..n1 {
                    ata[(j * n1 + k, l * n1 + m)] = gt[pat * lay.nz + zidx[k * n1 + m]];
                }
            }
        }
    }
    NormalEq { ata, aty, scaling }
}

/// G = V^T Z and A^T y with V's rows written whole (Q at most `WIDE_Q`).
fn whole_sums(
    model: &Model,
    lay: &Layout,
    scaling: &Scaling,
    x: &[f64],
    y: &[f64],
) -> (Mat<f64>, Vec<f64>) {
    let n = lay.n;
    let r = model.n_rules();
    let p = r * (lay.d + 1);
    let rows = y.len();
    // Fixed row segments, each summed sequentially chunk by chunk, then the segment sums
    // added in segment order: the result does not depend on the thread count, and memory
    // stays at one G per segment even when G is large.
    let chunk = chunk_rows(lay.q);
    let partials: Vec<(Mat<f64>, Vec<f64>)> = segments(rows)
        .par_iter()
        .map(|&(lo, hi)| {
            let mut buf = ChunkBuf::new(lay, r, chunk);
            let mut g = Mat::<f64>::zeros(lay.q, lay.nz);
            let mut aty = vec![0.0; p];
            let mut a = lo;
            while a < hi {
                let b = (a + chunk).min(hi);
                let (xs, ys) = (&x[a * n..b * n], &y[a..b]);
                chunk_sums(
                    (model, lay, scaling),
                    xs,
                    ys,
                    &mut buf,
                    g.as_mut(),
                    &mut aty,
                );
                a = b;
            }
            (g, aty)
        })
        .collect();
    let mut g = Mat::<f64>::zeros(lay.q, lay.nz);
    let mut aty = vec![0.0; p];
    for (gc, ac) in &partials {
        g += gc;
        aty.iter_mut().zip(ac).for_each(|(s, v)| *s += v);
    }
    (g, aty)
}

/// Reusable buffers of one worker, column-major with one column per row of the chunk:
/// V^T, Z^T, (wbar y)^T and the scaled inputs [x'; 1].
struct ChunkBuf {
    vt: Vec<f64>,
    zt: Vec<f64>,
    wyt: Vec<f64>,
    xt: Vec<f64>,
}

impl ChunkBuf {
    fn new(lay: &Layout, rules: usize, rows: usize) -> ChunkBuf {
        ChunkBuf {
            vt: vec![0.0; lay.q * rows],
            zt: vec![0.0; lay.nz * rows],
            wyt: vec![0.0; rules * rows],
            xt: vec![0.0; (lay.d + 1) * rows],
        }
    }
}

/// Rows per chunk when forming: CHUNK_ROWS, fewer when V is wide (keeps the V buffer
/// near 4 MB); depends on the model only, never on the thread count.
pub(crate) fn chunk_rows(q: usize) -> usize {
    ((1 << 19) / q.max(1)).clamp(8, CHUNK_ROWS)
}

wide_fn! {
    /// Add V^T Z to `g` and A^T y to `aty` for one chunk of rows.
    fn chunk_sums(
        ctx: (&Model, &Layout, &Scaling),
        x: &[f64],
        y: &[f64],
        buf: &mut ChunkBuf,
        g: MatMut<'_, f64>,
        aty: &mut [f64],
    ) -> () => chunk_sums_body
}

#[inline(always)]
fn chunk_sums_body(
    (model, lay, scaling): (&Model, &Layout, &Scaling),
    x: &[f64],
    y: &[f64],
    buf: &mut ChunkBuf,
    g: MatMut<'_, f64>,
    aty: &mut [f64],
) {
    clear_upper_simd_state();
    let (n, d) = (lay.n, lay.d);
    let n1 = d + 1;
    let rows = y.len();
    let counts = model.mf_counts();
    // Column-major q x rows and nz x rows: column r holds row r of V and of Z.
    let r = model.n_rules();
    let vt = &mut buf.vt[..lay.q * rows];
    let zt = &mut buf.zt[..lay.nz * rows];
    let wyt = &mut buf.wyt[..r * rows];
    let xt = &mut buf.xt[..n1 * rows];
    let mut pp = vec![0.0; lay.npairs.iter().sum()];
    let mut mu = vec![[0.0; LANES]; counts.iter().sum()];
    let mut w = vec![[0.0; LANES]; r];
    for g0 in (0..rows).step_by(LANES) {
        // Firing strengths LANES rows at a time, as `Model::fire` row by row.
        let totals = fire_grid(model, &counts, x, (g0, rows), &mut mu, &mut w);
        for l in 0..LANES.min(rows - g0) {
            let row = g0 + l;
            let (xr, yr, total) = (&x[row * n..(row + 1) * n], y[row], totals[l]);
            if !fires(total) {
                // No rule fires: a zero row of A.
                vt[row * lay.q..(row + 1) * lay.q].fill(0.0);
                zt[row * lay.nz..(row + 1) * lay.nz].fill(0.0);
                wyt[row * r..(row + 1) * r].fill(0.0);
                continue;
            }
            let xs = &mut xt[row * n1..(row + 1) * n1];
            for k in 0..d {
                xs[k] = (xr[k] - scaling.centre[k]) / scaling.half[k];
            }
            xs[d] = 1.0;
            let zc = &mut zt[row * lay.nz..(row + 1) * lay.nz];
            let mut idx = 0;
            for k in 0..n1 {
                for m in k..n1 {
                    zc[idx] = xs[k] * xs[m];
                    idx += 1;
                }
            }
            // Pair products per input, then their Kronecker product scaled by 1/total^2.
            let mut off = 0;
            let mut poff = 0;
            for &m in &counts {
                for a in 0..m {
                    for b in a..m {
                        pp[poff] = mu[off + a][l] * mu[off + b][l];
                        poff += 1;
                    }
                }
                off += m;
            }
            // V's row: the Kronecker product of the pair products, first input fastest.
            let vc = &mut vt[row * lay.q..(row + 1) * lay.q];
            let mut poff = 0;
            let first_input_first = lay.npairs.iter().map(|&q| {
                let g = &pp[poff..poff + q];
                poff += q;
                g
            });
            kron_into(first_input_first, 1.0 / (total * total), vc);
            let inv = yr / total;
            for (t, wj) in wyt[row * r..(row + 1) * r].iter_mut().zip(&w) {
                *t = wj[l] * inv;
            }
        }
    }
    // A^T y as an r x (d+1) row-major block: (wbar y)^T [x'; 1]^T.
    matmul(
        MatMut::from_row_major_slice_mut(aty, r, n1),
        Accum::Add,
        MatRef::from_column_major_slice(wyt, r, rows),
        MatRef::from_column_major_slice(xt, n1, rows).transpose(),
        1.0,
        Par::Seq,
    );
    matmul(
        g,
        Accum::Add,
        MatRef::from_column_major_slice(vt, lay.q, rows),
        MatRef::from_column_major_slice(zt, lay.nz, rows).transpose(),
        1.0,
        Par::Seq,
    );
    clear_upper_simd_state();
}

/// The index of each unordered pair (a, b) of 0..m, as an m x m symmetric table (row-major),
/// pairs numbered a-major with b >= a; and the number of pairs, m (m + 1) / 2.
fn pair_index(m: usize) -> (Vec<usize>, usize) {
    let mut t = vec![0; m * m];
    let mut idx = 0;
    for a in 0..m {
        for b in a..m {
            t[a * m + b] = idx;
            t[b * m + a] = idx;
            idx += 1;
        }
    }
    (t, idx)
}
