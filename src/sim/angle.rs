//! Angle helpers (rad).

use std::f64::consts::{PI, TAU};

/// Wraps an angle into [-pi, pi] (rad).
pub fn wrap(a: f64) -> f64 {
    if (-PI..=PI).contains(&a) {
        return a;
    }
    let w = (a + PI).rem_euclid(TAU) - PI;
    // rem_euclid can land exactly on -pi for inputs at +pi + k tau; both ends are valid.
    if w < -PI { w + TAU } else { w }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wraps_into_range() {
        for k in -5..=5 {
            for a in [-3.0, -1.0, 0.0, 0.5, 3.1] {
                let w = wrap(a + k as f64 * TAU);
                assert!((w - a).abs() < 1e-9, "{a} + {k} tau -> {w}");
            }
        }
        assert!((wrap(3.5 * PI) + 0.5 * PI).abs() < 1e-12);
    }
}
