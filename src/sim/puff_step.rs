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

/// The columns as they are stepped and compacted in place: entries `..keep` are the puffs
/// kept so far, with their new values; `keep` is never past the next puff to step, so a write
/// never reaches a puff not yet read.
pub(super) struct Columns<'a> {
    pub xs: &'a mut [f64],
    pub ys: &'a mut [f64],
    pub r2s: &'a mut [f64],
    pub keep: usize,
}

impl Columns<'_> {
    /// Keeps a stepped puff (centre m, squared radius m^2) if it is inside `area`.
    #[inline(always)]
    pub fn keep_if_inside(&mut self, area: &Area, (x, y, r2): (f64, f64, f64)) {
        if inside(area, x, y) {
            let k = self.keep;
            (self.xs[k], self.ys[k], self.r2s[k]) = (x, y, r2);
            self.keep += 1;
        }
    }
}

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
