//! Rows in lanes: `LANES` rows side by side, every per-row value an array of `LANES`, so
//! that a grid's firing strengths and bucket sums run as vector operations over rows while
//! each row keeps its own operations in its own order: the same bits as row by row, without
//! the long chains of dependent additions (a 64-rule sum is 64 additions in a row) that
//! otherwise bound the speed.

// Lane loops index several arrays at once.
#![allow(clippy::needless_range_loop)]

use super::model::Model;

/// Rows per lane group: one AVX-512 register of f64.
pub(crate) const LANES: usize = 8;

/// One value of each of `LANES` rows.
pub(crate) type Lanes = [f64; LANES];

/// `a * b`, lane by lane.
#[inline(always)]
pub(crate) fn mul(a: Lanes, b: Lanes) -> Lanes {
    let mut o = [0.0; LANES];
    for l in 0..LANES {
        o[l] = a[l] * b[l];
    }
    o
}

/// `a + b`, lane by lane.
#[inline(always)]
pub(crate) fn add(a: Lanes, b: Lanes) -> Lanes {
    let mut o = [0.0; LANES];
    for l in 0..LANES {
        o[l] = a[l] + b[l];
    }
    o
}

/// A grid's firing strengths from the grades `mu` (input by input, `counts[i]` MFs of
/// input i) into `w` (one per rule, the last input fastest), and their sum: in each lane
/// exactly `eval::firing_from_grades` (the Kronecker product built from the last input on,
/// then `Iterator::sum`, which starts at -0.0).
#[inline(always)]
pub(crate) fn grid_firing(counts: &[usize], mu: &[Lanes], w: &mut [Lanes]) -> Lanes {
    w[0] = [1.0; LANES];
    let mut len = 1;
    let mut end = mu.len();
    for &m in counts.iter().rev() {
        end -= m;
        let g = &mu[end..end + m];
        let (head, tail) = w.split_at_mut(len);
        for a in 1..m {
            for (t, h) in tail[(a - 1) * len..a * len].iter_mut().zip(head.iter()) {
                *t = mul(*h, g[a]);
            }
        }
        for h in head.iter_mut() {
            *h = mul(*h, g[0]);
        }
        len *= m;
    }
    let mut total = [-0.0; LANES];
    for v in &w[..len] {
        total = add(total, *v);
    }
    total
}

/// The bucket sums of a grid (`grad.rs`'s `grid_buckets` in each lane): for each MF a of
/// input i, the sum of `gw` over the rules using it, block by block in index order.
#[inline(always)]
pub(crate) fn grid_buckets(counts: &[usize], gw: &[Lanes], bucket: &mut [Lanes]) {
    bucket.fill([0.0; LANES]);
    let r = gw.len();
    let mut inner = r;
    let mut off = 0;
    for &m in counts {
        inner /= m;
        let outer = r / (inner * m);
        for o in 0..outer {
            for a in 0..m {
                let base = (o * m + a) * inner;
                let mut acc = [0.0; LANES];
                for g in &gw[base..base + inner] {
                    acc = add(acc, *g);
                }
                bucket[off + a] = add(bucket[off + a], acc);
            }
        }
        off += m;
    }
}

/// The grades (`Mf::eval`) and firing strengths of the rows `g0..g0 + LANES` of a grid
/// `model` on `x` (row-major, `rows` rows; lanes past the last row repeat it) into `mu` and
/// `w`, with `counts` its MFs per input: in each lane exactly `Model::fire`. Returns the
/// total firing of each lane.
#[inline(always)]
pub(crate) fn fire_grid(
    model: &Model,
    counts: &[usize],
    x: &[f64],
    (g0, rows): (usize, usize),
    mu: &mut [Lanes],
    w: &mut [Lanes],
) -> Lanes {
    let n = model.n_inputs();
    for l in 0..LANES {
        let row = (g0 + l).min(rows - 1);
        let mut off = 0;
        for (v, &xi) in model.inputs.iter().zip(&x[row * n..(row + 1) * n]) {
            for (a, mf) in v.mfs.iter().enumerate() {
                mu[off + a][l] = mf.eval(xi);
            }
            off += v.mfs.len();
        }
    }
    grid_firing(counts, mu, w)
}
