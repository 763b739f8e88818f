//! The sums of [`Belief::outcomes`] over every cell outside a point's capture disk (the mass,
//! sum p ln p and sum p d), for up to [`LANES`] points in one pass over the belief: each cell
//! is loaded once and added to every point's sums, the points side by side in vector lanes.
//! Each point's sums add the same terms in the same (cell) order as the straightforward loop
//! (`reference`), so they are equal to the bit; a cell that does not count adds +0, which
//! leaves a sum as it is (none is ever -0: they start at +0).

use nalgebra::Point2;

use super::Belief;

/// Points measured in one pass.
pub(super) const LANES: usize = 8;

/// Per point: the mass, sum p ln p and (if asked) sum p d of the cells that count.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Totals {
    pub m: [f64; LANES],
    pub s: [f64; LANES],
    pub d: [f64; LANES],
}

/// The totals of the points `qs` (at most [`LANES`]; the other lanes are junk) with capture
/// disks of squared radius `r2` (m^2); sum p d only if `DIST`. AVX2 where the CPU has it (the
/// same operations, lane by lane).
pub(super) fn totals<const DIST: bool>(b: &Belief, qs: &[Point2<f64>], r2: f64) -> Totals {
    let mut qx = [0.0; LANES];
    let mut qy = [0.0; LANES];
    for (l, q) in qs.iter().take(LANES).enumerate() {
        (qx[l], qy[l]) = (q.x, q.y);
    }
    #[cfg(target_arch = "x86_64")]
    if std::arch::is_x86_feature_detected!("avx2") {
        // SAFETY: the CPU has AVX2 (checked just above).
        return unsafe { totals_avx2::<DIST>(b, &qx, &qy, r2) };
    }
    totals_any::<DIST>(b, &qx, &qy, r2)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn totals_avx2<const DIST: bool>(
    b: &Belief,
    qx: &[f64; LANES],
    qy: &[f64; LANES],
    r2: f64,
) -> Totals {
    totals_any::<DIST>(b, qx, qy, r2)
}

/// The reference's tests and sums: a cell counts unless p <= 0 or d^2 <= r2 (so a NaN
/// counts, as there).
#[allow(clippy::neg_cmp_op_on_partial_ord)]
#[inline(always)]
fn totals_any<const DIST: bool>(
    b: &Belief,
    qx: &[f64; LANES],
    qy: &[f64; LANES],
    r2: f64,
) -> Totals {
    let g = b.cells;
    let mut t = Totals::default();
    // The centres of the columns, as `Cells::centre` computes them.
    let xs: Vec<f64> = (0..g.nx)
        .map(|i| g.x_min + (i as f64 + 0.5) * g.cell_m)
        .collect();
    for (j, (p, lp)) in
        b.p.chunks_exact(g.nx)
            .zip(b.ln_p.chunks_exact(g.nx))
            .enumerate()
    {
        let cy = g.y_min + (j as f64 + 0.5) * g.cell_m;
        let mut dy2 = [0.0; LANES];
        for l in 0..LANES {
            let dy = qy[l] - cy;
            dy2[l] = dy * dy;
        }
        for ((&cx, &p), &lp) in xs.iter().zip(p).zip(lp) {
            let pl = p * lp;
            let pos = !(p <= 0.0);
            for l in 0..LANES {
                let dx = qx[l] - cx;
                let d2 = dx * dx + dy2[l];
                let keep = pos && !(d2 <= r2);
                t.m[l] += if keep { p } else { 0.0 };
                t.s[l] += if keep { pl } else { 0.0 };
                if DIST {
                    t.d[l] += if keep { p * d2.sqrt() } else { 0.0 };
                }
            }
        }
    }
    t
}
