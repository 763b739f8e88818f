//! One control step of every live puff, over the plume's columns: the bilinear wind lookup,
//! advection, the random walk and growth, four puffs at a time where the CPU has AVX2 (eight
//! with AVX-512F), one at a time elsewhere. Each puff gets the same operations in the same
//! order as [`WindLookup::at`] and the scalar step ([`super::puff_walk`]; no fused multiply-adds), so the positions
//! are the same to the bit on every CPU; the tests pin it to the scalar loop it replaced.

use super::config::Area;
use super::normals::NormalPairs;
use super::puff_walk::{Columns, Walk, step_one};
use super::wind::WindLookup;

/// Moves and grows every puff (`normals` holds a pair per puff) and keeps those inside
/// `area`, in their order, at the columns' start; returns how many were kept.
pub(super) fn advance(
    xs: &mut [f64],
    ys: &mut [f64],
    r2s: &mut [f64],
    normals: &NormalPairs,
    wind: &WindLookup<'_>,
    area: &Area,
    walk: &Walk,
) -> usize {
    let n = xs.len();
    let mut cols = Columns {
        xs,
        ys: &mut ys[..n],
        r2s: &mut r2s[..n],
        keep: 0,
    };
    let (na, nb) = (&normals.a[..n], &normals.b[..n]);
    let mut done = 0;
    #[cfg(target_arch = "x86_64")]
    if wind.u.len() <= i32::MAX as usize && wind.v.len() == wind.u.len() {
        use super::puff_step_x86::{lanes4, lanes8};
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the CPU has AVX-512F (checked just above).
            done = unsafe { lanes8(&mut cols, na, nb, wind, area, walk) };
        } else if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above).
            done = unsafe { lanes4(&mut cols, na, nb, wind, area, walk) };
        }
    }
    for k in done..n {
        let puff = (cols.xs[k], cols.ys[k], cols.r2s[k]);
        let stepped = step_one(wind, walk, puff, (na[k], nb[k]));
        cols.keep_if_inside(area, stepped);
    }
    cols.keep
}
