//! Which cells of a row the expected-entropy pass (`outcomes`) gathers: those that count (p >
//! 0, outside the capture disk) and lie in the plume's cone from the point, tested as the
//! straightforward loop (`reference`) tests them, a block of a row at a time; and a cheap
//! bound that skips the blocks the cone cannot reach.

use nalgebra::Point2;

use super::PlumeLikelihood;

/// Cells of a row tested at once.
pub(super) const BLOCK: usize = 32;

/// Whether the plume's cone from `q` may hold a cell of the row at `cy` between the columns
/// at `x0` and `x1` (m): false only if every cell is, with a metre to spare, downwind of
/// the near field or beyond 5 widths across (`PlumeLikelihood::lambda`). The offsets are
/// linear along a row, so their extremes are at the ends.
pub(super) fn may_reach(q: &Point2<f64>, lik: &PlumeLikelihood, x0: f64, x1: f64, cy: f64) -> bool {
    const SLACK_M: f64 = 1.0;
    let a = lik.along;
    let offset = |cx: f64| {
        let (dx, dy) = (q.x - cx, q.y - cy);
        (dx * a.x + dy * a.y, dy * a.x - dx * a.y)
    };
    let ((xa, ya), (xb, yb)) = (offset(x0), offset(x1));
    let sizes = [xa, ya, xb, yb, lik.near_m, lik.spread_m, lik.meander];
    if !sizes.iter().all(|v| v.is_finite()) {
        return true;
    }
    if xa.max(xb) < -(5.0 * lik.near_m + SLACK_M) {
        return false;
    }
    // The least |y| over the block, and the widest the plume gets there.
    let y_min = if (ya <= 0.0) != (yb <= 0.0) {
        0.0
    } else {
        ya.abs().min(yb.abs())
    };
    let (x_pos, x_abs) = (xa.max(xb).max(0.0), xa.abs().max(xb.abs()));
    let mx = lik.meander * x_abs;
    let w2 = lik.near_m * lik.near_m + lik.spread_m.max(0.0) * x_pos + mx * mx;
    let w_max = w2.sqrt();
    y_min <= 5.0 * w_max + SLACK_M
}

/// Marks in `sel` the cells of a block of a row (probabilities `p`, column centres `xs`,
/// row centre `cy`, m) that count and lie in the plume's cone from `q`; whether any does.
/// AVX2 where the CPU has it (the same operations, four at a time).
#[inline]
pub(super) fn select(
    sel: &mut [bool; BLOCK],
    p: &[f64],
    xs: &[f64],
    cy: f64,
    q: &Point2<f64>,
    lik: &PlumeLikelihood,
    r2: f64,
) -> bool {
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return unsafe { select_avx2(sel, p, xs, cy, q, lik, r2) };
    }
    select_any(sel, p, xs, cy, q, lik, r2)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn select_avx2(
    sel: &mut [bool; BLOCK],
    p: &[f64],
    xs: &[f64],
    cy: f64,
    q: &Point2<f64>,
    lik: &PlumeLikelihood,
    r2: f64,
) -> bool {
    select_any(sel, p, xs, cy, q, lik, r2)
}

/// The cell tests and `PlumeLikelihood::lambda`'s cone test, as the reference computes them.
/// The tests are the negations of the reference's `continue` conditions, so that a NaN goes
/// where it goes there.
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[inline(always)]
fn select_any(
    sel: &mut [bool; BLOCK],
    p: &[f64],
    xs: &[f64],
    cy: f64,
    q: &Point2<f64>,
    lik: &PlumeLikelihood,
    r2: f64,
) -> bool {
    let n2 = lik.near_m * lik.near_m;
    let a = lik.along;
    let mut any = false;
    for ((s, &p), &cx) in sel.iter_mut().zip(p).zip(xs) {
        let (dx, dy) = (q.x - cx, q.y - cy);
        let d2 = dx * dx + dy * dy;
        let keep = !(p <= 0.0) && !(d2 <= r2);
        let (x, y) = (dx * a.x + dy * a.y, dy * a.x - dx * a.y);
        let du = x * x + y * y;
        let mx = lik.meander * x;
        let w2 = n2 + lik.spread_m * x + mx * mx;
        let cone = if x <= 0.0 {
            !(du > 25.0 * n2)
        } else {
            !(y * y > 25.0 * w2)
        };
        *s = keep && cone;
        any |= *s;
    }
    any
}
