//! The puffs' step in AVX2 (four puffs a vector) and AVX-512F (eight): the operations of
//! [`super::puff_walk::step_one`] lane by lane, in its order, without fused multiply-adds.
//! Where the scalar code clamps, `max(0, f)` then `min(top, f)` keep its answers for -0.0
//! (a lane whose grid coordinate is NaN is stepped by the scalar code instead), and the
//! truncation to a node index is exact in 32 bits (grids have at most 1002 x 1002 nodes; the
//! caller checks the node count fits). The wind at the corners of the puffs' cells is read
//! by 128-bit loads of neighbouring nodes, not gathers (see [`lerp4`]).

use std::arch::x86_64::*;

use super::config::Area;
use super::puff_walk::{Columns, Walk, step_one};
use super::wind::WindLookup;

/// Steps the first multiple of four puffs of `cols` and keeps those inside `area`
/// ([`Columns`]); returns how many were stepped. `na` and `nb` at least as long as the
/// columns.
///
/// # Safety
/// The CPU must have AVX2.
#[allow(clippy::too_many_arguments)]
#[target_feature(enable = "avx2")]
pub(super) unsafe fn lanes4(
    cols: &mut Columns<'_>,
    na: &[f64],
    nb: &[f64],
    w: &WindLookup<'_>,
    area: &Area,
    walk: &Walk,
) -> usize {
    let n = cols.xs.len() / 4 * 4;
    assert!(cols.ys.len() >= n && cols.r2s.len() >= n && na.len() >= n && nb.len() >= n);
    assert!(cols.keep == 0);
    let s = _mm256_set1_pd;
    let (x0, y0, dx, dy) = (s(w.x0), s(w.y0), s(w.dx), s(w.dy));
    let (fx_top, fy_top) = (s((w.nx - 1) as f64), s((w.ny - 1) as f64));
    let (i_top, j_top) = (
        _mm_set1_epi32(w.nx as i32 - 2),
        _mm_set1_epi32(w.ny as i32 - 2),
    );
    let row = _mm_set1_epi32(w.nx as i32);
    let (dt, spread, grow) = (s(walk.dt), s(walk.spread), s(walk.grow));
    let (x_min, x_max, y_min, y_max) = (s(area.x_min), s(area.x_max), s(area.y_min), s(area.y_max));
    let zero = _mm256_setzero_pd();
    let mut k = 0;
    while k < n {
        // SAFETY: k + 4 <= n <= every slice's length.
        let (x, y) = unsafe {
            (
                _mm256_loadu_pd(cols.xs.as_ptr().add(k)),
                _mm256_loadu_pd(cols.ys.as_ptr().add(k)),
            )
        };
        let fx = _mm256_div_pd(_mm256_sub_pd(x, x0), dx);
        let fy = _mm256_div_pd(_mm256_sub_pd(y, y0), dy);
        if _mm256_movemask_pd(_mm256_cmp_pd::<_CMP_UNORD_Q>(fx, fy)) != 0 {
            for q in k..k + 4 {
                let puff = (cols.xs[q], cols.ys[q], cols.r2s[q]);
                let stepped = step_one(w, walk, puff, (na[q], nb[q]));
                cols.keep_if_inside(area, stepped);
            }
            k += 4;
            continue;
        }
        let fx = _mm256_min_pd(fx_top, _mm256_max_pd(zero, fx));
        let fy = _mm256_min_pd(fy_top, _mm256_max_pd(zero, fy));
        let i = _mm_min_epi32(_mm256_cvttpd_epi32(fx), i_top);
        let j = _mm_min_epi32(_mm256_cvttpd_epi32(fy), j_top);
        let tx = _mm256_sub_pd(fx, _mm256_cvtepi32_pd(i));
        let ty = _mm256_sub_pd(fy, _mm256_cvtepi32_pd(j));
        let c = _mm_add_epi32(_mm_mullo_epi32(j, row), i);
        // SAFETY: c + nx + 1 <= nx * ny - 1, the last node of either component.
        let (u, v) = unsafe { (lerp4(w.u, c, w.nx, tx, ty), lerp4(w.v, c, w.nx, tx, ty)) };
        // SAFETY: k + 4 <= n <= every slice's length.
        let (ga, gb, r2) = unsafe {
            (
                _mm256_loadu_pd(na.as_ptr().add(k)),
                _mm256_loadu_pd(nb.as_ptr().add(k)),
                _mm256_loadu_pd(cols.r2s.as_ptr().add(k)),
            )
        };
        let x = _mm256_add_pd(
            _mm256_add_pd(x, _mm256_mul_pd(u, dt)),
            _mm256_mul_pd(spread, ga),
        );
        let y = _mm256_add_pd(
            _mm256_add_pd(y, _mm256_mul_pd(v, dt)),
            _mm256_mul_pd(spread, gb),
        );
        let r2 = _mm256_add_pd(r2, grow);
        let inx = _mm256_and_pd(
            _mm256_cmp_pd::<_CMP_GE_OQ>(x, x_min),
            _mm256_cmp_pd::<_CMP_LE_OQ>(x, x_max),
        );
        let iny = _mm256_and_pd(
            _mm256_cmp_pd::<_CMP_GE_OQ>(y, y_min),
            _mm256_cmp_pd::<_CMP_LE_OQ>(y, y_max),
        );
        let kept = _mm256_movemask_pd(_mm256_and_pd(inx, iny));
        if kept == 0b1111 {
            let at = cols.keep;
            // SAFETY: at <= k, and k + 4 <= n <= every column's length; the puffs at
            // at.. not yet stepped are at k + 4.. .
            unsafe {
                _mm256_storeu_pd(cols.xs.as_mut_ptr().add(at), x);
                _mm256_storeu_pd(cols.ys.as_mut_ptr().add(at), y);
                _mm256_storeu_pd(cols.r2s.as_mut_ptr().add(at), r2);
            }
            cols.keep += 4;
        } else {
            let (mut lx, mut ly, mut lr) = ([0.0; 4], [0.0; 4], [0.0; 4]);
            // SAFETY: each array holds four f64.
            unsafe {
                _mm256_storeu_pd(lx.as_mut_ptr(), x);
                _mm256_storeu_pd(ly.as_mut_ptr(), y);
                _mm256_storeu_pd(lr.as_mut_ptr(), r2);
            }
            for q in 0..4 {
                cols.keep_if_inside(area, (lx[q], ly[q], lr[q]));
            }
        }
        k += 4;
    }
    n
}

/// Bilinear in four lanes, as [`WindLookup::at`]: `f` at node c, c + 1, c + row and
/// c + row + 1 of each lane's c. Each pair of neighbours along x is one 128-bit load, two
/// puffs' pairs one vector; unpacking two such vectors gives four puffs' f(c) and f(c + 1)
/// in lane order (cheaper than gathers on this project's AMD EPYC machine).
///
/// # Safety
/// The CPU must have AVX2; every c + row + 1 must index `f`.
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn lerp4(f: &[f64], c: __m128i, row: usize, tx: __m256d, ty: __m256d) -> __m256d {
    let mut cs = [0i32; 4];
    // SAFETY: `cs` holds four i32; the caller's bound on c.
    let (f00, f10, f01, f11) = unsafe {
        _mm_storeu_si128(cs.as_mut_ptr().cast(), c);
        corners4(f.as_ptr(), &cs, row)
    };
    let bottom = _mm256_add_pd(f00, _mm256_mul_pd(tx, _mm256_sub_pd(f10, f00)));
    let top = _mm256_add_pd(f01, _mm256_mul_pd(tx, _mm256_sub_pd(f11, f01)));
    _mm256_add_pd(bottom, _mm256_mul_pd(ty, _mm256_sub_pd(top, bottom)))
}

/// The four corners of four cells (`cs[..4]`, node indices of their lower-left corners):
/// f(c), f(c + 1), f(c + row), f(c + row + 1), each a vector in the cells' order.
///
/// # Safety
/// The CPU must have AVX2; every c + row + 1 must index the values behind `f`.
#[inline]
#[target_feature(enable = "avx2")]
unsafe fn corners4(f: *const f64, cs: &[i32], row: usize) -> (__m256d, __m256d, __m256d, __m256d) {
    // SAFETY: the caller's bound on every c.
    unsafe {
        let p = |k: usize| f.add(cs[k] as usize);
        // Lane pairs [cell 0 | cell 2] and [cell 1 | cell 3]: unpacking them interleaves
        // the cells back into order 0, 1, 2, 3.
        let (a, b) = (
            _mm256_loadu2_m128d(p(2), p(0)),
            _mm256_loadu2_m128d(p(3), p(1)),
        );
        let at = _mm256_loadu2_m128d(p(2).add(row), p(0).add(row));
        let bt = _mm256_loadu2_m128d(p(3).add(row), p(1).add(row));
        (
            _mm256_unpacklo_pd(a, b),
            _mm256_unpackhi_pd(a, b),
            _mm256_unpacklo_pd(at, bt),
            _mm256_unpackhi_pd(at, bt),
        )
    }
}

/// [`lanes4`] eight puffs a vector.
///
/// # Safety
/// The CPU must have AVX-512F.
#[allow(clippy::too_many_arguments)]
#[target_feature(enable = "avx512f,avx2")]
pub(super) unsafe fn lanes8(
    cols: &mut Columns<'_>,
    na: &[f64],
    nb: &[f64],
    w: &WindLookup<'_>,
    area: &Area,
    walk: &Walk,
) -> usize {
    let n = cols.xs.len() / 8 * 8;
    assert!(cols.ys.len() >= n && cols.r2s.len() >= n && na.len() >= n && nb.len() >= n);
    assert!(cols.keep == 0);
    let s = _mm512_set1_pd;
    let (x0, y0, dx, dy) = (s(w.x0), s(w.y0), s(w.dx), s(w.dy));
    let (fx_top, fy_top) = (s((w.nx - 1) as f64), s((w.ny - 1) as f64));
    let (i_top, j_top) = (
        _mm256_set1_epi32(w.nx as i32 - 2),
        _mm256_set1_epi32(w.ny as i32 - 2),
    );
    let row = _mm256_set1_epi32(w.nx as i32);
    let (dt, spread, grow) = (s(walk.dt), s(walk.spread), s(walk.grow));
    let (x_min, x_max, y_min, y_max) = (s(area.x_min), s(area.x_max), s(area.y_min), s(area.y_max));
    let zero = _mm512_setzero_pd();
    let mut k = 0;
    while k < n {
        // SAFETY: k + 8 <= n <= every slice's length.
        let (x, y) = unsafe {
            (
                _mm512_loadu_pd(cols.xs.as_ptr().add(k)),
                _mm512_loadu_pd(cols.ys.as_ptr().add(k)),
            )
        };
        let fx = _mm512_div_pd(_mm512_sub_pd(x, x0), dx);
        let fy = _mm512_div_pd(_mm512_sub_pd(y, y0), dy);
        if _mm512_cmp_pd_mask::<_CMP_UNORD_Q>(fx, fy) != 0 {
            for q in k..k + 8 {
                let puff = (cols.xs[q], cols.ys[q], cols.r2s[q]);
                let stepped = step_one(w, walk, puff, (na[q], nb[q]));
                cols.keep_if_inside(area, stepped);
            }
            k += 8;
            continue;
        }
        let fx = _mm512_min_pd(fx_top, _mm512_max_pd(zero, fx));
        let fy = _mm512_min_pd(fy_top, _mm512_max_pd(zero, fy));
        let i = _mm256_min_epi32(_mm512_cvttpd_epi32(fx), i_top);
        let j = _mm256_min_epi32(_mm512_cvttpd_epi32(fy), j_top);
        let tx = _mm512_sub_pd(fx, _mm512_cvtepi32_pd(i));
        let ty = _mm512_sub_pd(fy, _mm512_cvtepi32_pd(j));
        let c = _mm256_add_epi32(_mm256_mullo_epi32(j, row), i);
        // SAFETY: c + nx + 1 <= nx * ny - 1, the last node of either component.
        let (u, v) = unsafe { (lerp8(w.u, c, w.nx, tx, ty), lerp8(w.v, c, w.nx, tx, ty)) };
        // SAFETY: k + 8 <= n <= every slice's length.
        let (ga, gb, r2) = unsafe {
            (
                _mm512_loadu_pd(na.as_ptr().add(k)),
                _mm512_loadu_pd(nb.as_ptr().add(k)),
                _mm512_loadu_pd(cols.r2s.as_ptr().add(k)),
            )
        };
        let x = _mm512_add_pd(
            _mm512_add_pd(x, _mm512_mul_pd(u, dt)),
            _mm512_mul_pd(spread, ga),
        );
        let y = _mm512_add_pd(
            _mm512_add_pd(y, _mm512_mul_pd(v, dt)),
            _mm512_mul_pd(spread, gb),
        );
        let r2 = _mm512_add_pd(r2, grow);
        let inx =
            _mm512_cmp_pd_mask::<_CMP_GE_OQ>(x, x_min) & _mm512_cmp_pd_mask::<_CMP_LE_OQ>(x, x_max);
        let iny =
            _mm512_cmp_pd_mask::<_CMP_GE_OQ>(y, y_min) & _mm512_cmp_pd_mask::<_CMP_LE_OQ>(y, y_max);
        if inx & iny == 0xff {
            let at = cols.keep;
            // SAFETY: at <= k, and k + 8 <= n <= every column's length; the puffs at
            // at.. not yet stepped are at k + 8.. .
            unsafe {
                _mm512_storeu_pd(cols.xs.as_mut_ptr().add(at), x);
                _mm512_storeu_pd(cols.ys.as_mut_ptr().add(at), y);
                _mm512_storeu_pd(cols.r2s.as_mut_ptr().add(at), r2);
            }
            cols.keep += 8;
        } else {
            let (mut lx, mut ly, mut lr) = ([0.0; 8], [0.0; 8], [0.0; 8]);
            // SAFETY: each array holds eight f64.
            unsafe {
                _mm512_storeu_pd(lx.as_mut_ptr(), x);
                _mm512_storeu_pd(ly.as_mut_ptr(), y);
                _mm512_storeu_pd(lr.as_mut_ptr(), r2);
            }
            for q in 0..8 {
                cols.keep_if_inside(area, (lx[q], ly[q], lr[q]));
            }
        }
        k += 8;
    }
    n
}

/// [`lerp4`] in eight lanes: two halves of four cells each, joined.
///
/// # Safety
/// The CPU must have AVX-512F; every c + row + 1 must index `f`.
#[inline]
#[target_feature(enable = "avx512f,avx2")]
unsafe fn lerp8(f: &[f64], c: __m256i, row: usize, tx: __m512d, ty: __m512d) -> __m512d {
    let mut cs = [0i32; 8];
    // SAFETY: `cs` holds eight i32; the caller's bound on c.
    let (f00, f10, f01, f11) = unsafe {
        _mm256_storeu_si256(cs.as_mut_ptr().cast(), c);
        let (a0, a1, a2, a3) = corners4(f.as_ptr(), &cs[..4], row);
        let (b0, b1, b2, b3) = corners4(f.as_ptr(), &cs[4..], row);
        let join = |a: __m256d, b: __m256d| _mm512_insertf64x4::<1>(_mm512_castpd256_pd512(a), b);
        (join(a0, b0), join(a1, b1), join(a2, b2), join(a3, b3))
    };
    let bottom = _mm512_add_pd(f00, _mm512_mul_pd(tx, _mm512_sub_pd(f10, f00)));
    let top = _mm512_add_pd(f01, _mm512_mul_pd(tx, _mm512_sub_pd(f11, f01)));
    _mm512_add_pd(bottom, _mm512_mul_pd(ty, _mm512_sub_pd(top, bottom)))
}
