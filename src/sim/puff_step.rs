//! One control step of every live puff, over the plume's columns: the bilinear wind lookup,
//! advection, the random walk and growth, four puffs at a time where the CPU has AVX2 (eight
//! with AVX-512F), one at a time elsewhere. Each puff gets the same operations in the same
//! order as [`WindLookup::at`] and the scalar step (no fused multiply-adds), so the positions
//! are the same to the bit on every CPU; the tests pin it to the scalar loop it replaced.

use super::config::Area;
use super::normals::NormalPairs;
use super::wind::WindLookup;

/// What one step does to a puff: advection over `dt` (s), a random walk of `spread` (m) per
/// unit normal, `grow` (m^2) added to the squared radius.
#[derive(Debug, Clone, Copy)]
pub(super) struct Walk {
    pub dt: f64,
    pub spread: f64,
    pub grow: f64,
}

/// Whether (x, y) (m) is inside `area`, edges included; false for NaN.
#[inline(always)]
pub(super) fn inside(area: &Area, x: f64, y: f64) -> bool {
    x >= area.x_min && x <= area.x_max && y >= area.y_min && y <= area.y_max
}

/// One puff's step: its new centre (m) and squared radius (m^2), given its pair of normals.
#[inline(always)]
pub(super) fn step_one(
    wind: &WindLookup<'_>,
    walk: &Walk,
    (x, y, r2): (f64, f64, f64),
    (nx, ny): (f64, f64),
) -> (f64, f64, f64) {
    let (u, v) = wind.at(x, y);
    (
        x + u * walk.dt + walk.spread * nx,
        y + v * walk.dt + walk.spread * ny,
        r2 + walk.grow,
    )
}

/// Moves and grows every puff in place (`normals` holds a pair per puff); returns whether
/// any puff is now outside `area` (they are still in the columns: see [`retain_inside`]).
pub(super) fn advance(
    xs: &mut [f64],
    ys: &mut [f64],
    r2s: &mut [f64],
    normals: &NormalPairs,
    wind: &WindLookup<'_>,
    area: &Area,
    walk: &Walk,
) -> bool {
    let n = xs.len();
    let (ys, r2s) = (&mut ys[..n], &mut r2s[..n]);
    let (na, nb) = (&normals.a[..n], &normals.b[..n]);
    let (mut done, mut left) = (0, false);
    #[cfg(target_arch = "x86_64")]
    if wind.u.len() <= i32::MAX as usize && wind.v.len() == wind.u.len() {
        if std::arch::is_x86_feature_detected!("avx512f") {
            // SAFETY: the CPU has AVX-512F (checked just above).
            (done, left) =
                unsafe { super::puff_step_x86::lanes8(xs, ys, r2s, na, nb, wind, area, walk) };
        } else if std::arch::is_x86_feature_detected!("avx2") {
            // SAFETY: the CPU has AVX2 (checked just above).
            (done, left) =
                unsafe { super::puff_step_x86::lanes4(xs, ys, r2s, na, nb, wind, area, walk) };
        }
    }
    for k in done..n {
        let (x, y, r2) = step_one(wind, walk, (xs[k], ys[k], r2s[k]), (na[k], nb[k]));
        left |= !inside(area, x, y);
        (xs[k], ys[k], r2s[k]) = (x, y, r2);
    }
    left
}

/// Keeps the puffs inside `area`, in their order; returns how many (the columns' first
/// entries; the rest is left over).
pub(super) fn retain_inside(xs: &mut [f64], ys: &mut [f64], r2s: &mut [f64], area: &Area) -> usize {
    let mut keep = 0;
    for k in 0..xs.len() {
        if inside(area, xs[k], ys[k]) {
            (xs[keep], ys[keep], r2s[keep]) = (xs[k], ys[k], r2s[k]);
            keep += 1;
        }
    }
    keep
}
