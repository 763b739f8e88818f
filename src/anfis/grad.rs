//! Premise (and, for backprop, consequent) gradients of E = sum of squared errors,
//! computed together with E itself in one pass over the rows.
//!
//! dE/dw_j = -2 e (f_j - yhat) / S (e = y - yhat, S = sum of firing strengths), and
//! dE/dmu_{i,a} = sum over rules j using MF a of input i of dE/dw_j * prod_{i' != i} mu.
//! Rows are processed in fixed chunks (`chunks.rs`) summed in chunk order, so the result
//! does not depend on the number of threads.

// Index loops mirror the formulas (j rules, k inputs) more clearly than zips here.
#![allow(clippy::needless_range_loop)]

use super::chunks::{CHUNK_ROWS, chunk, n_chunks};
use super::eval::{fires, firing_from_grades};
use super::mf::MAX_PARAMS;
use super::model::{Model, Scratch};
use super::rule_base::RuleBase;
use super::simd::clear_upper_simd_state;
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use rayon::prelude::*;

mod grid;

/// Below this grade, w_j / mu is not trusted and the product of the other grades is
/// formed explicitly.
pub(super) const MU_DIVIDE_MIN: f64 = 1e-150;

/// Sum of squared errors and gradients for one pass.
#[derive(Debug, Clone)]
pub(crate) struct Pass {
    /// Sum of squared errors (output units squared).
    pub sse: f64,
    /// dE/d(premise parameter), inputs in order, MFs in order, MATLAB parameter order.
    pub premise: Vec<f64>,
    /// dE/d(consequent), same layout as `Model::consequents`; empty unless requested.
    pub consequent: Vec<f64>,
}

/// E and its gradients at the model's current parameters on (x, y).
pub(crate) fn pass(model: &Model, x: &[f64], y: &[f64], with_consequents: bool) -> Pass {
    let n = model.n_inputs();
    let rows = y.len();
    let chunks: Vec<usize> = (0..n_chunks(rows)).collect();
    // Per-thread buffers for [x; 1] and the rule outputs F (overwritten per chunk).
    let cap = (n + 1).max(model.n_rules()) * CHUNK_ROWS;
    let parts: Vec<Pass> = chunks
        .par_iter()
        .map_init(
            || (vec![0.0; cap], vec![0.0; cap]),
            |(xt, ft), &ci| {
                let (lo, hi) = chunk(ci, rows);
                let (xs, ys) = (&x[lo * n..hi * n], &y[lo..hi]);
                chunk_pass(model, xs, ys, with_consequents, xt, ft)
            },
        )
        .collect();
    let mut total = Pass::zero(model, with_consequents);
    for p in &parts {
        total.sse += p.sse;
        add(&mut total.premise, &p.premise);
        add(&mut total.consequent, &p.consequent);
    }
    // A constant-output model has no slopes to learn: they stay 0.
    if model.regressors() == 0 && !total.consequent.is_empty() {
        for c in total.consequent.chunks_exact_mut(n + 1) {
            c[..n].fill(0.0);
        }
    }
    total
}

/// Sum of squared errors only (e.g. on checking data), chunked like `pass`.
pub(crate) fn sse(model: &Model, x: &[f64], y: &[f64]) -> f64 {
    let n = model.n_inputs();
    let rows = y.len();
    let chunks: Vec<usize> = (0..n_chunks(rows)).collect();
    let parts: Vec<f64> = chunks
        .par_iter()
        .map(|&ci| {
            let (lo, hi) = chunk(ci, rows);
            clear_upper_simd_state();
            let mut s = model.scratch();
            let mut acc = 0.0;
            for (xr, &yr) in x[lo * n..hi * n].chunks_exact(n).zip(&y[lo..hi]) {
                let total = model.fire(xr, &mut s);
                let e = yr - model.output_from(xr, &s.w, total);
                acc += e * e;
            }
            acc
        })
        .collect();
    parts.iter().sum()
}

fn add(acc: &mut [f64], v: &[f64]) {
    acc.iter_mut().zip(v).for_each(|(a, b)| *a += b);
}

fn chunk_pass(
    model: &Model,
    x: &[f64],
    y: &[f64],
    with_consequents: bool,
    xt: &mut [f64],
    ft: &mut [f64],
) -> Pass {
    let n = model.n_inputs();
    let n1 = n + 1;
    let r = model.n_rules();
    // Rule outputs of every row at once: F (r x rows) = C (r x (n+1)) [x; 1] (gemm).
    let rows = y.len();
    let xt = &mut xt[..n1 * rows];
    for (col, xr) in xt.chunks_exact_mut(n1).zip(x.chunks_exact(n)) {
        col[..n].copy_from_slice(xr);
        col[n] = 1.0;
    }
    let ft = &mut ft[..r * rows];
    matmul(
        MatMut::from_column_major_slice_mut(ft, r, rows),
        Accum::Replace,
        MatRef::from_row_major_slice(model.consequents(), r, n1),
        MatRef::from_column_major_slice(xt, n1, rows),
        1.0,
        Par::Seq,
    );
    clear_upper_simd_state();
    if !with_consequents && matches!(model.rules, RuleBase::Grid) {
        return grid::chunk_pass(model, x, y, ft);
    }
    let mut out = Pass::zero(model, with_consequents);
    let mut bufs = RowBufs::new(model);
    for (row, (xr, &yr)) in x.chunks_exact(n).zip(y).enumerate() {
        let f = &ft[row * r..(row + 1) * r];
        row_pass(model, xr, yr, f, &mut bufs, &mut out);
    }
    out
}

impl Pass {
    /// Zero error and gradients for `model` (consequent gradients only if asked for).
    pub(super) fn zero(model: &Model, with_consequents: bool) -> Pass {
        Pass {
            sse: 0.0,
            premise: vec![0.0; model.n_premise_params()],
            consequent: if with_consequents {
                vec![0.0; model.consequents().len()]
            } else {
                Vec::new()
            },
        }
    }
}

/// One worker's buffers for [`row_pass`].
pub(super) struct RowBufs {
    s: Scratch,
    counts: Vec<usize>,
    /// dmu/dparam, MAX_PARAMS slots per MF.
    dmu: Vec<f64>,
    /// dE/dw_j * w_j.
    gw: Vec<f64>,
    /// Sum of gw_j per MF.
    bucket: Vec<f64>,
}

impl RowBufs {
    pub(super) fn new(model: &Model) -> RowBufs {
        let counts = model.mf_counts();
        let n_mu: usize = counts.iter().sum();
        RowBufs {
            s: model.scratch(),
            counts,
            dmu: vec![0.0; n_mu * MAX_PARAMS],
            gw: vec![0.0; model.n_rules()],
            bucket: vec![0.0; n_mu],
        }
    }
}

/// Adds one row's squared error and gradients to `out`; `f` holds its rule outputs.
pub(super) fn row_pass(
    model: &Model,
    xr: &[f64],
    yr: f64,
    f: &[f64],
    bufs: &mut RowBufs,
    out: &mut Pass,
) {
    let n = model.n_inputs();
    let n1 = n + 1;
    let RowBufs {
        s,
        counts,
        dmu,
        gw,
        bucket,
    } = bufs;
    let counts = &counts[..];
    // Grades and their parameter derivatives.
    let mut off = 0;
    for (v, &xi) in model.inputs.iter().zip(xr) {
        for (a, mf) in v.mfs.iter().enumerate() {
            let mut d = [0.0; MAX_PARAMS];
            s.mu[off + a] = mf.eval_grad(xi, &mut d);
            let at = (off + a) * MAX_PARAMS;
            dmu[at..at + MAX_PARAMS].copy_from_slice(&d);
        }
        off += v.mfs.len();
    }
    let total = firing_from_grades(model, &s.mu, &mut s.w);
    if !fires(total) {
        // No rule fires: the output is the range midpoint and nothing can be learned.
        let e = yr - 0.5 * (model.output_range[0] + model.output_range[1]);
        out.sse += e * e;
        return;
    }
    let yhat = s.w.iter().zip(f).map(|(w, f)| w * f).sum::<f64>() / total;
    let e = yr - yhat;
    out.sse += e * e;
    // gw_j = dE/dw_j * w_j = -2 e (f_j - yhat) w_j / S.
    let k = -2.0 * e / total;
    for ((g, f), w) in gw.iter_mut().zip(f).zip(&s.w) {
        *g = k * (f - yhat) * w;
    }
    if !k.is_finite() || gw.iter().any(|g| !g.is_finite()) {
        // A total firing so small that 1 / S overflows (far from every rule, as in
        // many clustered inputs): the same quantity from the normalised strengths.
        for ((g, f), w) in gw.iter_mut().zip(f).zip(&s.w) {
            *g = -2.0 * e * (f - yhat) * (w / total);
        }
    }
    if !out.consequent.is_empty() {
        for (j, gc) in out.consequent.chunks_exact_mut(n1).enumerate() {
            let t = -2.0 * e * s.w[j] / total;
            for kk in 0..n {
                gc[kk] += t * xr[kk];
            }
            gc[n] += t;
        }
    }
    // Bucket sums of dE/dw_j * w_j over the rules using each MF.
    bucket.iter_mut().for_each(|b| *b = 0.0);
    if let RuleBase::List(t) = &model.rules {
        for (g, rule) in gw.iter().zip(t.chunks_exact(n)) {
            let mut off = 0;
            for (&a, &m) in rule.iter().zip(counts) {
                bucket[off + a] += g;
                off += m;
            }
        }
    } else {
        grid_buckets(counts, gw, bucket);
    }
    let mut off = 0;
    let mut poff = 0;
    for (i, v) in model.inputs.iter().enumerate() {
        for (a, mf) in v.mfs.iter().enumerate() {
            let mu = s.mu[off + a];
            let np = mf.kind().n_params();
            let dm = &dmu[(off + a) * MAX_PARAMS..(off + a) * MAX_PARAMS + np];
            let de_dmu = if mu > MU_DIVIDE_MIN {
                bucket[off + a] / mu
            } else {
                others_product_sum(model, counts, &s.mu, f, (k, yhat), i, a)
            };
            if de_dmu.is_finite() {
                for q in 0..np {
                    out.premise[poff + q] += de_dmu * dm[q];
                }
            } else {
                // k (f_j - yhat) overflowed (1 / S near the largest float, far from
                // every rule, as in many clustered inputs): each parameter's term with
                // its derivative inside the product, divided by S last.
                for (q, &d) in dm.iter().enumerate() {
                    let t = (-2.0 * e, yhat, total, d);
                    out.premise[poff + q] += overflow_sum(model, counts, &s.mu, f, t, i, a);
                }
            }
            poff += np;
        }
        off += v.mfs.len();
    }
}

/// [`others_product_sum`] times one parameter's derivative `d` of the grade, where k =
/// -2 e / S overflows: sum over rules j with MF a on input i of
/// -2 e (f_j - yhat) (d prod_{i' != i} mu_{i', j_i'}) / S, the derivative inside so that the
/// tiny products meet before the division.
fn overflow_sum(
    model: &Model,
    counts: &[usize],
    mu: &[f64],
    f: &[f64],
    (m2e, yhat, total, d): (f64, f64, f64, f64),
    i: usize,
    a: usize,
) -> f64 {
    let mut acc = 0.0;
    for (j, fj) in f.iter().enumerate() {
        let t = model.rule(j);
        if t[i] != a {
            continue;
        }
        let mut off = 0;
        let mut others = d;
        for (ii, (&ti, &m)) in t.iter().zip(counts).enumerate() {
            if ii != i {
                others *= mu[off + ti];
            }
            off += m;
        }
        acc += m2e * (fj - yhat) * (others / total);
    }
    acc
}

/// The bucket sums of a grid: for each MF a of input i, the sum of `gw` over the rules using
/// it (Kronecker layout, the last input fastest).
fn grid_buckets(counts: &[usize], gw: &[f64], bucket: &mut [f64]) {
    let r = gw.len();
    let mut inner = r;
    let mut off = 0;
    for &m in counts {
        inner /= m;
        let outer = r / (inner * m);
        for o in 0..outer {
            for a in 0..m {
                // One bounds check per block; summed in index order as before.
                let base = (o * m + a) * inner;
                let mut acc = 0.0;
                for g in &gw[base..base + inner] {
                    acc += g;
                }
                bucket[off + a] += acc;
            }
        }
        off += m;
    }
}

/// sum over rules j with MF a on input i of dE/dw_j * prod_{i' != i} mu_{i', j_i'},
/// with dE/dw_j = k (f_j - yhat); the slow path for grades too small to divide by.
fn others_product_sum(
    model: &Model,
    counts: &[usize],
    mu: &[f64],
    f: &[f64],
    (k, yhat): (f64, f64),
    i: usize,
    a: usize,
) -> f64 {
    let offs: Vec<usize> = counts
        .iter()
        .scan(0, |acc, &m| {
            let o = *acc;
            *acc += m;
            Some(o)
        })
        .collect();
    let mut acc = 0.0;
    for (j, fj) in f.iter().enumerate() {
        let t = model.rule(j);
        if t[i] != a {
            continue;
        }
        let mut prod = k * (fj - yhat);
        for (ii, &ti) in t.iter().enumerate() {
            if ii != i {
                prod *= mu[offs[ii] + ti];
            }
        }
        acc += prod;
    }
    acc
}
