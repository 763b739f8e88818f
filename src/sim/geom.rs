//! The geometry vocabulary: positions are nalgebra `Point2<f64>` (m), velocities and wind
//! `Vector2<f64>` (m/s), headings angles in rad counter-clockwise from +x (the navigators
//! command turns and the ANFIS models read angles, so an angle is what they share). Helpers
//! here turn one into the other, and keep preset files writing points as `(x, y)` tuples.

use nalgebra::{Point2, Vector2};

/// The unit vector of heading `psi` (rad, counter-clockwise from +x).
#[inline]
pub fn direction(psi: f64) -> Vector2<f64> {
    let (s, c) = psi.sin_cos();
    Vector2::new(c, s)
}

/// The angle of `v` (rad, counter-clockwise from +x, in [-pi, pi]); 0 for the zero vector.
#[inline]
pub fn angle_of(v: &Vector2<f64>) -> f64 {
    v.y.atan2(v.x)
}

/// The length of `v` (m or m/s), by `hypot` (no overflow or underflow in the squares).
#[inline]
pub fn length(v: &Vector2<f64>) -> f64 {
    v.x.hypot(v.y)
}

/// The distance between two points (m).
#[inline]
pub fn distance(a: &Point2<f64>, b: &Point2<f64>) -> f64 {
    length(&(a - b))
}

/// The heading from `from` toward `to` (rad).
#[inline]
pub fn bearing(from: &Point2<f64>, to: &Point2<f64>) -> f64 {
    angle_of(&(to - from))
}

/// Serde for a `Point2<f64>` written as an `(x, y)` tuple, as preset files have it.
pub mod point_tuple {
    use nalgebra::Point2;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Writes `(x, y)`.
    pub fn serialize<S: Serializer>(p: &Point2<f64>, s: S) -> Result<S::Ok, S::Error> {
        (p.x, p.y).serialize(s)
    }

    /// Reads `(x, y)`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Point2<f64>, D::Error> {
        let (x, y) = <(f64, f64)>::deserialize(d)?;
        Ok(Point2::new(x, y))
    }
}

/// Serde for a `Vector2<f64>` written as a `(u, v)` tuple, as preset files have it.
pub mod vector_tuple {
    use nalgebra::Vector2;
    use serde::{Deserialize, Deserializer, Serialize, Serializer};

    /// Writes `(u, v)`.
    pub fn serialize<S: Serializer>(v: &Vector2<f64>, s: S) -> Result<S::Ok, S::Error> {
        (v.x, v.y).serialize(s)
    }

    /// Reads `(u, v)`.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Vector2<f64>, D::Error> {
        let (x, y) = <(f64, f64)>::deserialize(d)?;
        Ok(Vector2::new(x, y))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    #[test]
    fn angles_and_vectors_agree() {
        let v = direction(FRAC_PI_2);
        assert!(v.x.abs() < 1e-15 && (v.y - 1.0).abs() < 1e-15);
        assert_eq!(angle_of(&Vector2::new(-1.0, 0.0)), std::f64::consts::PI);
        assert_eq!(angle_of(&Vector2::zeros()), 0.0);
        let (a, b) = (Point2::new(1.0, 1.0), Point2::new(4.0, 5.0));
        assert_eq!(distance(&a, &b), 5.0);
        assert!((bearing(&a, &b) - (4.0f64).atan2(3.0)).abs() < 1e-15);
    }
}
