//! One puff's concentration kernel: what a puff adds at a point and how far it reaches. The
//! plume's direct sum and the puff index ([`super::puff_index`]) both sum these terms, so the
//! two agree to the bit.

/// (2 pi)^(3/2).
pub(super) const TWO_PI_POW_1_5: f64 = 15.749_609_945_722_419;

/// Contributions beyond this many squared radii are below exp(-25) of a puff's peak and are
/// skipped.
pub(super) const CUTOFF_R2: f64 = 50.0;

/// The contribution of the puff at (px, py) with squared radius r2 to the concentration at
/// (x, y), before the factor Q / (2 pi)^(3/2); `None` beyond its reach. The direct sum and
/// the index sum these same terms.
#[inline]
pub(super) fn contribution(x: f64, y: f64, px: f64, py: f64, r2: f64) -> Option<f64> {
    let (dx, dy) = (x - px, y - py);
    let d2 = dx * dx + dy * dy;
    (d2 < CUTOFF_R2 * r2).then(|| (-0.5 * d2 / r2).exp() / (r2 * r2.sqrt()))
}
