//! The range checks of the world's parameters: [`Validate`] for [`WorldConfig`], every
//! out-of-range field reported at once.

use nalgebra::Point2;

use super::config::{Area, WorldConfig};
use super::movie::{MovieConfig, open_shared};
use crate::base::{Allow, FieldErrors, Validate};

fn positive(e: &mut FieldErrors, path: &str, v: f64) {
    e.need(v.is_finite() && v > 0.0, path, "a finite number > 0", v);
}

fn non_negative(e: &mut FieldErrors, path: &str, v: f64) {
    e.need(v.is_finite() && v >= 0.0, path, "a finite number >= 0", v);
}

fn finite(e: &mut FieldErrors, path: &str, v: f64) {
    e.need(v.is_finite(), path, "a finite number", v);
}

/// A position (m) that must lie in the area.
fn inside(e: &mut FieldErrors, area: &Area, path: &str, p: &Point2<f64>) {
    e.require(area.contains(p), path, || {
        format!("({}, {}) lies outside the area", p.x, p.y)
    });
}

/// A field's lower bound.
#[derive(Clone, Copy)]
enum Floor {
    /// A finite number > 0.
    Positive,
    /// A finite number >= 0.
    NonNegative,
}

/// Checks each field's floor, then each field's ceiling (`max`, with its reason in words), in
/// that order: (path, value, floor, max, reason).
fn bounded(e: &mut FieldErrors, fields: &[(&str, f64, Floor, f64, &str)]) {
    for &(path, v, floor, _, _) in fields {
        match floor {
            Floor::Positive => positive(e, path, v),
            Floor::NonNegative => non_negative(e, path, v),
        }
    }
    for &(path, v, _, max, why) in fields {
        e.at_most(path, v, max, why);
    }
}

impl Validate for WorldConfig {
    fn validate(&self, e: &mut FieldErrors) {
        let a = &self.area;
        for (p, v) in [
            ("area.x_min", a.x_min),
            ("area.x_max", a.x_max),
            ("area.y_min", a.y_min),
            ("area.y_max", a.y_max),
        ] {
            finite(e, p, v);
            e.at_most(
                p,
                v.abs(),
                1e6,
                "|coordinate| in m: positions stay exact to a micron",
            );
        }
        e.at_most(
            "area.x_max",
            a.width(),
            1e4,
            "a width of 10 km: the grid and maps scale with it",
        );
        e.at_most(
            "area.y_max",
            a.height(),
            1e4,
            "a height of 10 km: the grid and maps scale with it",
        );
        e.require(a.x_max > a.x_min, "area.x_max", || {
            format!("must exceed area.x_min ({})", a.x_min)
        });
        e.require(a.y_max > a.y_min, "area.y_max", || {
            format!("must exceed area.y_min ({})", a.y_min)
        });
        let s = &self.source;
        inside(e, a, "source", &s.position);
        non_negative(e, "source.release_rate", s.release_rate);
        e.at_most(
            "source.release_rate",
            s.release_rate,
            1e3,
            "puffs/s: each is simulated",
        );
        let w = &self.wind;
        finite(e, "wind.u0", w.u0.x);
        finite(e, "wind.u0", w.u0.y);
        let storm = "m/s per component, a storm: the wind's sub-steps grow with |U0|";
        e.at_most("wind.u0", w.u0.x.abs().max(w.u0.y.abs()), 30.0, storm);
        e.require(
            w.nodes.0 >= 2 && w.nodes.1 >= 2 && w.nodes.0 <= 1000 && w.nodes.1 <= 1000,
            "wind.nodes",
            || format!("needs 2 to 1000 nodes per axis, got {:?}", w.nodes),
        );
        non_negative(e, "wind.k_x", w.k_x);
        non_negative(e, "wind.k_y", w.k_y);
        let noisy = self.noise.is_on();
        for (path, k) in [("wind.k_x", w.k_x), ("wind.k_y", w.k_y)] {
            e.require(!noisy || k != 0.0, path, || {
                "must be > 0 while the boundary noise is on (noise.zeta and noise.gain > 0): \
                 without diffusion the centred scheme is unstable"
                    .to_string()
            });
        }
        let k = "m^2/s (Farrell: 1-30); the wind's sub-steps grow with K";
        e.at_most("wind.k_x", w.k_x, 1e3, k);
        e.at_most("wind.k_y", w.k_y, 1e3, k);
        let n = &self.noise;
        use Floor::{NonNegative, Positive};
        bounded(
            e,
            &[
                (
                    "noise.zeta",
                    n.zeta,
                    NonNegative,
                    100.0,
                    "the paper uses 3 and 5",
                ),
                (
                    "noise.gain",
                    n.gain,
                    NonNegative,
                    50.0,
                    "m/s per unit noise",
                ),
                (
                    "noise.damping",
                    n.damping,
                    Positive,
                    100.0,
                    "a damping ratio",
                ),
                ("noise.bandwidth", n.bandwidth, Positive, 100.0, "rad/s"),
            ],
        );
        let std = "m/s, the corners' wind std gain sqrt(zeta) sqrt(bandwidth / (4 damping))";
        e.at_most("noise.gain", n.corner_std(), 10.0, std);
        let p = &self.plume;
        bounded(
            e,
            &[
                (
                    "plume.r0_sq",
                    p.r0_sq,
                    Positive,
                    100.0,
                    "m^2: a release 20 m across",
                ),
                ("plume.growth", p.growth, NonNegative, 100.0, "m^2/s"),
                ("plume.sigma", p.sigma, NonNegative, 100.0, "m/s^0.5"),
                ("plume.q", p.q, Positive, 1e9, "concentration units x m^3"),
            ],
        );
        e.require(
            p.max_puffs >= 1 && p.max_puffs <= 10_000_000,
            "plume.max_puffs",
            || format!("must be 1 to 10000000, got {}", p.max_puffs),
        );
        let r = &self.robot;
        inside(e, a, "robot.start", &r.start);
        finite(e, "robot.heading", r.heading);
        e.at_most(
            "robot.heading",
            r.heading.abs(),
            1e3,
            "|rad|: any angle is one in [-pi, pi]",
        );
        positive(e, "robot.speed", r.speed);
        e.at_most(
            "robot.speed",
            r.speed,
            50.0,
            "m/s, faster than any ground robot",
        );
        if let Some(rate) = r.max_turn_rate {
            positive(e, "robot.max_turn_rate", rate);
            e.at_most("robot.max_turn_rate", rate, 1e3, "rad/s");
        }
        if let Some(tau) = r.turn_time_constant_s {
            positive(e, "robot.turn_time_constant_s", tau);
            e.at_most("robot.turn_time_constant_s", tau, 1e4, "s");
        }
        let s = &self.sensor;
        non_negative(e, "sensor.threshold", s.threshold);
        e.at_most("sensor.threshold", s.threshold, 1e9, "concentration units");
        e.at_most(
            "sensor.max_reading",
            s.max_reading,
            1e12,
            "concentration units",
        );
        e.require(
            s.max_reading.is_finite() && s.max_reading > s.threshold,
            "sensor.max_reading",
            || {
                format!(
                    "must be a finite number above sensor.threshold ({}), got {}",
                    s.threshold, s.max_reading
                )
            },
        );
        e.require(
            self.dt.is_finite() && self.dt > 0.0 && self.dt <= 10.0,
            "dt",
            || format!("must be in (0, 10] s, got {}", self.dt),
        );
        if let Some(m) = &self.movie {
            movie(e, m, &self.area);
        }
    }
}

/// A movie's settings, then the movie itself opened (once per process) and its extent
/// against the search area, reported at `plume_movie.path`.
fn movie(e: &mut FieldErrors, m: &MovieConfig, area: &Area) {
    let own = m.errors();
    let fine = own.is_empty() && e.is_empty();
    e.nested("plume_movie", m);
    if !fine {
        return;
    }
    // The scan of a movie is bounded by the ceilings; a movie past them is refused here
    // (it would take over an hour to read).
    let opened = open_shared(&m.path, Allow::flag(false))
        .and_then(|movie| movie.check_covers(area, m.m_per_unit));
    if let Err(err) = opened {
        e.push(
            "plume_movie.path",
            crate::base::text::message(&err.to_string()),
        );
    }
}
