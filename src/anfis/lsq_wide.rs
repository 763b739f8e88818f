//! G = V^T Z of the grid's normal equations (`lsq.rs`) when V is wide (Q above
//! [`WIDE_Q`], e.g. 46656 for 3 MFs on 6 inputs): V's row is never written whole.
//!
//! V's row is the Kronecker product of the inputs' pair products, first input fastest;
//! split after input s into an inner part I (the first s inputs, Qi values) and an outer
//! part O (the others, Qo), V_q = I_qi O_qo with q = qi + Qi qo. Column-major G (Q x nz)
//! is then, read as a Qi x (Qo nz) matrix, I^T W with W[row, qo + Qo z] = O_qo Z_z: one
//! well-shaped gemm per chunk of rows, whose operands are Qi + Qo nz values a row instead
//! of Q (46656 -> 2304 at 729 rules), and whose output is read and written once a chunk of
//! 227 rows at 729 rules instead of once every 11. Rows are summed in the same fixed segments
//! and chunks (`chunks.rs`), so the result does not depend on the thread count.

use super::chunks::{CHUNK_ROWS, segments};
use super::eval::fires;
use super::kron::kron_into;
use super::model::Model;
use super::scaling::Scaling;
use super::simd::clear_upper_simd_state;
use faer::linalg::matmul::matmul;
use faer::{Accum, MatMut, MatRef, Par};
use rayon::prelude::*;

/// Q above which G is formed here; at or below it `lsq.rs` forms it whole (and keeps its
/// exact bytes): G then fits in a core's cache.
pub(crate) const WIDE_Q: usize = 1024;

/// The split: inner inputs `s`, their Qi and the outer Qo.
struct Split {
    s: usize,
    qi: usize,
    qo: usize,
}

impl Split {
    /// The split point with the fewest operand values a row, Qi + Qo nz.
    fn best(npairs: &[usize], nz: usize) -> Split {
        let q: usize = npairs.iter().product();
        let mut best = Split { s: 0, qi: 1, qo: q };
        for s in 1..=npairs.len() {
            let qi: usize = npairs[..s].iter().product();
            let qo = q / qi;
            if qi + qo * nz < best.qi + best.qo * nz {
                best = Split { s, qi, qo };
            }
        }
        best
    }
}

/// G (column-major Q x nz) and A^T y (rules x (d + 1), row-major) on (x, y), formed in
/// `scaling` with `npairs` MF pairs per input, `nz` distinct regressor products and `d`
/// regressors.
pub(crate) fn sums(
    model: &Model,
    npairs: &[usize],
    nz: usize,
    scaling: &Scaling,
    x: &[f64],
    y: &[f64],
) -> (Vec<f64>, Vec<f64>) {
    let q: usize = npairs.iter().product();
    let split = Split::best(npairs, nz);
    let width = split.qo * nz;
    let n1 = model.regressors() + 1;
    let p = model.n_rules() * n1;
    let n = model.n_inputs();
    // Rows per chunk: the operands near 4 MB; depends on the model only.
    let chunk = ((1 << 19) / (split.qi + width)).clamp(8, CHUNK_ROWS);
    let partials: Vec<(Vec<f64>, Vec<f64>)> = segments(y.len())
        .par_iter()
        .map(|&(lo, hi)| {
            let mut buf = Buf::new(&split, width, model.n_rules(), n1, chunk);
            let mut g = vec![0.0; q * nz];
            let mut aty = vec![0.0; p];
            let mut a = lo;
            while a < hi {
                let b = (a + chunk).min(hi);
                let (xs, ys) = (&x[a * n..b * n], &y[a..b]);
                let ctx = (model, npairs, nz, scaling, &split);
                chunk_sums(ctx, xs, ys, &mut buf, &mut g, &mut aty);
                a = b;
            }
            (g, aty)
        })
        .collect();
    let mut g = vec![0.0; q * nz];
    let mut aty = vec![0.0; p];
    for (gc, ac) in &partials {
        g.iter_mut().zip(gc).for_each(|(s, v)| *s += v);
        aty.iter_mut().zip(ac).for_each(|(s, v)| *s += v);
    }
    (g, aty)
}

/// One worker's operands, column-major with one column per row of the chunk: I^T, W^T,
/// (wbar y)^T and [x'; 1].
struct Buf {
    it: Vec<f64>,
    wt: Vec<f64>,
    wyt: Vec<f64>,
    xt: Vec<f64>,
}

impl Buf {
    fn new(split: &Split, width: usize, rules: usize, n1: usize, rows: usize) -> Buf {
        Buf {
            it: vec![0.0; split.qi * rows],
            wt: vec![0.0; width * rows],
            wyt: vec![0.0; rules * rows],
            xt: vec![0.0; n1 * rows],
        }
    }
}

/// Add one chunk's I^T W to `g` and its A^T y to `aty`.
fn chunk_sums(
    (model, npairs, nz, scaling, split): (&Model, &[usize], usize, &Scaling, &Split),
    x: &[f64],
    y: &[f64],
    buf: &mut Buf,
    g: &mut [f64],
    aty: &mut [f64],
) {
    clear_upper_simd_state();
    let n = model.n_inputs();
    let d = model.regressors();
    let n1 = d + 1;
    let r = model.n_rules();
    let rows = y.len();
    let (qi, qo) = (split.qi, split.qo);
    let width = qo * nz;
    let mut s = model.scratch();
    let it = &mut buf.it[..qi * rows];
    let wt = &mut buf.wt[..width * rows];
    let wyt = &mut buf.wyt[..r * rows];
    let xt = &mut buf.xt[..n1 * rows];
    let mut pp = vec![0.0; npairs.iter().sum()];
    let mut z = vec![0.0; nz];
    let mut outer = vec![0.0; qo];
    for (row, (xr, &yr)) in x.chunks_exact(n).zip(y).enumerate() {
        let total = model.fire(xr, &mut s);
        if !fires(total) {
            // No rule fires: a zero row of A.
            it[row * qi..(row + 1) * qi].fill(0.0);
            wt[row * width..(row + 1) * width].fill(0.0);
            wyt[row * r..(row + 1) * r].fill(0.0);
            xt[row * n1..(row + 1) * n1].fill(0.0);
            continue;
        }
        let xs = &mut xt[row * n1..(row + 1) * n1];
        for k in 0..d {
            xs[k] = (xr[k] - scaling.centre[k]) / scaling.half[k];
        }
        xs[d] = 1.0;
        let mut idx = 0;
        for k in 0..n1 {
            for m in k..n1 {
                z[idx] = xs[k] * xs[m];
                idx += 1;
            }
        }
        // Pair products per input, as `lsq.rs` forms them.
        let mut off = 0;
        let mut poff = 0;
        for v in &model.inputs {
            let m = v.mfs.len();
            let gr = &s.mu[off..off + m];
            for a in 0..m {
                for b in a..m {
                    pp[poff] = gr[a] * gr[b];
                    poff += 1;
                }
            }
            off += m;
        }
        let (inner_pp, outer_pp) = pp.split_at(npairs[..split.s].iter().sum());
        kron_into(
            factors(inner_pp, &npairs[..split.s]),
            1.0,
            &mut it[row * qi..(row + 1) * qi],
        );
        kron_into(
            factors(outer_pp, &npairs[split.s..]),
            1.0 / (total * total),
            &mut outer,
        );
        let wc = &mut wt[row * width..(row + 1) * width];
        for (wz, zv) in wc.chunks_exact_mut(qo).zip(&z) {
            wz.iter_mut().zip(&outer).for_each(|(w, o)| *w = o * zv);
        }
        let inv = yr / total;
        for (t, wj) in wyt[row * r..(row + 1) * r].iter_mut().zip(&s.w) {
            *t = wj * inv;
        }
    }
    matmul(
        MatMut::from_row_major_slice_mut(aty, r, n1),
        Accum::Add,
        MatRef::from_column_major_slice(wyt, r, rows),
        MatRef::from_column_major_slice(xt, n1, rows).transpose(),
        1.0,
        Par::Seq,
    );
    matmul(
        MatMut::from_column_major_slice_mut(g, qi, width),
        Accum::Add,
        MatRef::from_column_major_slice(it, qi, rows),
        MatRef::from_column_major_slice(wt, width, rows).transpose(),
        1.0,
        Par::Seq,
    );
    clear_upper_simd_state();
}

/// The per-input runs of `pp` (`counts[i]` values each), in input order.
fn factors<'a>(pp: &'a [f64], counts: &'a [usize]) -> impl Iterator<Item = &'a [f64]> {
    let mut off = 0;
    counts.iter().map(move |&c| {
        let f = &pp[off..off + c];
        off += c;
        f
    })
}
