//! The error and premise gradient of a grid model over one chunk of rows, `LANES` rows at a
//! time (`lanes.rs`): each row's arithmetic is `grad::row_pass`'s, in the same order, and
//! the rows' terms are added to the sums in row order, so the result has the same bits.
//! A row that needs one of `row_pass`'s guarded paths (no rule fires, 1 / S overflows, a
//! grade too small to divide by) is handed to `row_pass` itself.

// Lane loops index several arrays at once.
#![allow(clippy::needless_range_loop)]

use super::super::eval::fires;
use super::super::lanes::{LANES, Lanes, add, grid_buckets, grid_firing, mul};
use super::super::mf::MAX_PARAMS;
use super::super::model::Model;
use super::super::simd::wide_fn;
use super::{MU_DIVIDE_MIN, Pass, RowBufs, row_pass};

wide_fn! {
    /// Sum of squared errors and premise gradient of a grid `model` on the rows `x`, `y`
    /// of one chunk, whose rule outputs are `ft` (column-major rules x rows).
    pub(super) fn chunk_pass(model: &Model, x: &[f64], y: &[f64], ft: &[f64]) -> Pass => body
}

/// Work buffers of one chunk, one `Lanes` per value.
struct Bufs {
    mu: Vec<Lanes>,
    /// MAX_PARAMS per MF.
    dmu: Vec<Lanes>,
    w: Vec<Lanes>,
    f: Vec<Lanes>,
    gw: Vec<Lanes>,
    bucket: Vec<Lanes>,
    /// Each premise parameter's term.
    term: Vec<Lanes>,
}

#[inline(always)]
fn body(model: &Model, x: &[f64], y: &[f64], ft: &[f64]) -> Pass {
    let n = model.n_inputs();
    let r = model.n_rules();
    let counts = model.mf_counts();
    let n_mu: usize = counts.iter().sum();
    let mut b = Bufs {
        mu: vec![[0.0; LANES]; n_mu],
        dmu: vec![[0.0; LANES]; n_mu * MAX_PARAMS],
        w: vec![[0.0; LANES]; r],
        f: vec![[0.0; LANES]; r],
        gw: vec![[0.0; LANES]; r],
        bucket: vec![[0.0; LANES]; n_mu],
        term: vec![[0.0; LANES]; model.n_premise_params()],
    };
    let mut out = Pass::zero(model, false);
    let mut row_bufs = RowBufs::new(model);
    let rows = y.len();
    for g0 in (0..rows).step_by(LANES) {
        let live = LANES.min(rows - g0);
        // Lanes past the last row repeat it; their results are dropped.
        let row_of = |l: usize| g0 + l.min(live - 1);
        let mut yl = [0.0; LANES];
        for l in 0..LANES {
            let row = row_of(l);
            yl[l] = y[row];
            grades(model, &x[row * n..(row + 1) * n], l, &mut b);
            for (j, fj) in b.f.iter_mut().enumerate() {
                fj[l] = ft[row * r + j];
            }
        }
        let total = grid_firing(&counts, &b.mu, &mut b.w);
        let (e, slow) = lanes_terms(model, &counts, total, yl, &mut b);
        for l in 0..live {
            let row = g0 + l;
            if slow[l] {
                let f = &ft[row * r..(row + 1) * r];
                row_pass(
                    model,
                    &x[row * n..(row + 1) * n],
                    y[row],
                    f,
                    &mut row_bufs,
                    &mut out,
                );
                continue;
            }
            out.sse += e[l] * e[l];
            for (p, t) in out.premise.iter_mut().zip(&b.term) {
                *p += t[l];
            }
        }
    }
    out
}

/// Grades and their derivatives of one row into lane `l`.
#[inline(always)]
fn grades(model: &Model, xr: &[f64], l: usize, b: &mut Bufs) {
    let mut off = 0;
    for (v, &xi) in model.inputs.iter().zip(xr) {
        for (a, mf) in v.mfs.iter().enumerate() {
            let mut d = [0.0; MAX_PARAMS];
            b.mu[off + a][l] = mf.eval_grad(xi, &mut d);
            for (q, dq) in d.iter().enumerate() {
                b.dmu[(off + a) * MAX_PARAMS + q][l] = *dq;
            }
        }
        off += v.mfs.len();
    }
}

/// Each lane's error and premise terms (into `b.term`), as `row_pass` forms them; a lane is
/// slow where `row_pass` would leave its fast path.
#[inline(always)]
fn lanes_terms(
    model: &Model,
    counts: &[usize],
    total: Lanes,
    y: Lanes,
    b: &mut Bufs,
) -> (Lanes, [bool; LANES]) {
    let mut slow = [false; LANES];
    let mut acc = [-0.0; LANES];
    for (w, f) in b.w.iter().zip(&b.f) {
        acc = add(acc, mul(*w, *f));
    }
    let mut yhat = [0.0; LANES];
    let mut e = [0.0; LANES];
    let mut k = [0.0; LANES];
    for l in 0..LANES {
        yhat[l] = acc[l] / total[l];
        e[l] = y[l] - yhat[l];
        k[l] = -2.0 * e[l] / total[l];
        slow[l] = !fires(total[l]) || !k[l].is_finite();
    }
    // g * 0 is +-0 for every finite g and NaN otherwise: one sum checks them all.
    let mut check = [0.0; LANES];
    for ((g, f), w) in b.gw.iter_mut().zip(&b.f).zip(&b.w) {
        for l in 0..LANES {
            g[l] = k[l] * (f[l] - yhat[l]) * w[l];
            check[l] += g[l] * 0.0;
        }
    }
    let mut bad = [false; LANES];
    for l in 0..LANES {
        bad[l] = check[l] != 0.0;
    }
    grid_buckets(counts, &b.gw, &mut b.bucket);
    let mut poff = 0;
    for (f, mf) in model.inputs.iter().flat_map(|v| v.mfs.iter()).enumerate() {
        let np = mf.kind().n_params();
        let mut de = [0.0; LANES];
        for l in 0..LANES {
            let mu = b.mu[f][l];
            de[l] = b.bucket[f][l] / mu;
            let divides = mu > MU_DIVIDE_MIN && de[l].is_finite();
            bad[l] |= !divides;
        }
        for q in 0..np {
            b.term[poff + q] = mul(de, b.dmu[f * MAX_PARAMS + q]);
        }
        poff += np;
    }
    for l in 0..LANES {
        slow[l] |= bad[l];
    }
    (e, slow)
}
