//! What one step does to one puff: the scalar definition every kernel of the puffs' step
//! follows, and the columns a step compacts in place.

use super::config::Area;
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
