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

/// Why a text is not a point `X,Y`: it names the part at fault.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum PointError {
    /// No comma between the two numbers.
    #[error("expected X,Y, got `{0}`")]
    NotAPair(String),
    /// One side is not a finite number.
    #[error("`{0}` is not a finite number")]
    NotFinite(String),
}

/// Parses `X,Y`, two finite numbers around a comma (spaces allowed around each): a point (m)
/// on the command line (`--source`, `--start`) and in the dashboard's start list.
///
/// ```
/// use anfis_osl::sim::geom::{PointError, parse_point};
///
/// assert_eq!(parse_point(" 20, -5.5")?, anfis_osl::sim::Point2::new(20.0, -5.5));
/// assert_eq!(parse_point("20"), Err(PointError::NotAPair("20".into())));
/// assert_eq!(parse_point("20,inf"), Err(PointError::NotFinite("inf".into())));
/// # Ok::<(), PointError>(())
/// ```
pub fn parse_point(s: &str) -> Result<Point2<f64>, PointError> {
    let (x, y) = s
        .split_once(',')
        .ok_or_else(|| PointError::NotAPair(s.to_string()))?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| PointError::NotFinite(t.to_string()))
    };
    Ok(Point2::new(num(x)?, num(y)?))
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
