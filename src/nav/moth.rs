//! Moth-inspired plume tracing (Li, Farrell, Pang & Arrieta 2006): find the plume by zigzag;
//! surge upwind while detecting; after `lambda_s` without a detection, cast crosswind in
//! alternating legs of growing width around the last detection point; re-surge on detection;
//! declare the source when the last detections of three surges line up across the flow.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::Point2;
use serde::{Deserialize, Serialize};

use super::zigzag::{Zigzag, ZigzagParams};
use super::{Decision, NavContext, Navigator, Phase, command_to_point, command_toward};
use crate::base::{Checked, FieldErrors, Validate};
use crate::sim::Readings;
use crate::sim::geom::{bearing, direction};

/// Moth-inspired parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MothParams {
    /// Time without a detection before the surge gives way to casting (s).
    pub lambda_s: f64,
    /// Surge heading offset from straight upwind, alternating side at each new detection (deg).
    pub surge_offset_deg: f64,
    /// Cast heading from upwind: 90 is straight crosswind, more drifts downwind (deg).
    pub cast_angle_deg: f64,
    /// Half-width of the first cast leg, crosswind from the last detection point (m).
    pub cast_width_m: f64,
    /// Each leg is this much wider than the last.
    pub cast_growth: f64,
    /// Widest cast leg; past it the robot returns to plume finding (zigzag) (m).
    pub cast_max_width_m: f64,
    /// Declare when the three most upwind last-detection points lie within this along the
    /// flow (m); 0 disables declaring.
    pub declare_spread_m: f64,
}

impl Default for MothParams {
    fn default() -> Self {
        Self {
            lambda_s: 2.0,
            surge_offset_deg: 20.0,
            cast_angle_deg: 90.0,
            cast_width_m: 3.0,
            cast_growth: 1.5,
            cast_max_width_m: 30.0,
            declare_spread_m: 4.0,
        }
    }
}

impl Validate for MothParams {
    fn validate(&self, e: &mut FieldErrors) {
        let finite_above = |v: f64, lo: f64| v.is_finite() && v > lo;
        e.need(
            finite_above(self.lambda_s, 0.0),
            "lambda_s",
            "> 0 s",
            self.lambda_s,
        );
        let o = self.surge_offset_deg;
        e.need(
            (0.0..90.0).contains(&o),
            "surge_offset_deg",
            "in [0, 90) deg",
            o,
        );
        let c = self.cast_angle_deg;
        e.need(
            (45.0..=135.0).contains(&c),
            "cast_angle_deg",
            "in [45, 135] deg",
            c,
        );
        let w = self.cast_width_m;
        e.need(finite_above(w, 0.0), "cast_width_m", "> 0 m", w);
        let g = self.cast_growth;
        e.need(g.is_finite() && g >= 1.0, "cast_growth", ">= 1", g);
        let m = self.cast_max_width_m;
        e.need(
            m.is_finite() && m >= w,
            "cast_max_width_m",
            ">= cast_width_m",
            m,
        );
        let d = self.declare_spread_m;
        e.need(d.is_finite() && d >= 0.0, "declare_spread_m", ">= 0 m", d);
        e.at_most("lambda_s", self.lambda_s, 1e4, "s");
        e.at_most("cast_width_m", w, 1e4, "m, the largest area");
        e.at_most("cast_growth", g, 100.0, "per leg");
        e.at_most("cast_max_width_m", m, 1e5, "m");
        e.at_most("declare_spread_m", d, 1e4, "m, the largest area");
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Mode {
    Finding,
    Surge,
    Cast,
    Declared,
}

/// The moth-inspired instructor.
#[derive(Debug, Clone)]
pub struct Moth {
    p: MothParams,
    zigzag: Zigzag,
    mode: Mode,
    /// Time (s) and place (m) of the latest detection.
    last_detection: Option<(f64, Point2<f64>)>,
    was_detecting: bool,
    /// +1 / -1: side of the surge offset, flipped at each new detection.
    surge_side: f64,
    /// Cast state: current side (+1 left of upwind, -1 right), leg number.
    cast_side: f64,
    cast_leg: u32,
    /// The last detection point of every surge so far (m).
    surge_ends: Vec<Point2<f64>>,
    declared: Option<Point2<f64>>,
}

impl Moth {
    /// A moth that has not detected anything yet.
    pub fn new(p: Checked<MothParams>, zigzag: Checked<ZigzagParams>, ctx: NavContext) -> Self {
        Self {
            p: p.into_inner(),
            zigzag: Zigzag::new(zigzag, ctx),
            mode: Mode::Finding,
            last_detection: None,
            was_detecting: false,
            surge_side: 1.0,
            cast_side: 1.0,
            cast_leg: 0,
            surge_ends: Vec::new(),
            declared: None,
        }
    }

    /// Crosswind offset of the robot from the last detection point, positive to the left of
    /// upwind (m).
    fn crosswind_offset(r: &Readings, from: &Point2<f64>) -> f64 {
        let left = direction(r.wind_direction() + PI + FRAC_PI_2);
        (r.position - from).dot(&left)
    }

    fn start_cast(&mut self, r: &Readings) {
        self.mode = Mode::Cast;
        self.cast_leg = 0;
        if let Some((_, at)) = self.last_detection {
            self.surge_ends.push(at);
            // First leg back across the point where the plume was last seen.
            let off = Self::crosswind_offset(r, &at);
            self.cast_side = if off > 0.0 { -1.0 } else { 1.0 };
        }
        self.try_declare(r);
    }

    /// The declare rule: the three most upwind surge ends within `declare_spread_m` along the
    /// flow; the most upwind of them is the source.
    fn try_declare(&mut self, r: &Readings) {
        if self.p.declare_spread_m <= 0.0 || self.surge_ends.len() < 3 {
            return;
        }
        let up = direction(r.wind_direction() + PI);
        let along = |p: &Point2<f64>| p.coords.dot(&up);
        let mut ends = self.surge_ends.clone();
        ends.sort_by(|a, b| along(b).total_cmp(&along(a)));
        if along(&ends[0]) - along(&ends[2]) <= self.p.declare_spread_m {
            self.declared = Some(ends[0]);
            self.mode = Mode::Declared;
        }
    }

    fn cast_heading(&mut self, r: &Readings) -> f64 {
        let Some((_, at)) = self.last_detection else {
            return self.zigzag.heading(r);
        };
        let width = self.p.cast_width_m * self.p.cast_growth.powi(self.cast_leg as i32);
        if width > self.p.cast_max_width_m {
            self.mode = Mode::Finding;
            return self.zigzag.heading(r);
        }
        let off = Self::crosswind_offset(r, &at);
        if off * self.cast_side >= width {
            self.cast_side = -self.cast_side;
            self.cast_leg += 1;
        }
        r.wind_direction() + PI + self.cast_side * self.p.cast_angle_deg.to_radians()
    }
}

impl Navigator for Moth {
    fn name(&self) -> &str {
        "moth"
    }

    fn decide(&mut self, r: &Readings) -> Decision {
        if let Some(target) = self.declared {
            return Decision {
                psi_c: command_to_point(r, &target),
                phase: Phase::Declared,
            };
        }
        if r.detected {
            if !self.was_detecting {
                self.surge_side = -self.surge_side;
            }
            self.last_detection = Some((r.t, r.position));
            self.mode = Mode::Surge;
        } else if self.mode == Mode::Surge {
            let since = self.last_detection.map_or(f64::INFINITY, |(t, _)| r.t - t);
            if since > self.p.lambda_s {
                self.start_cast(r);
            }
        }
        self.was_detecting = r.detected;
        let (heading, phase) = match self.mode {
            Mode::Finding => (self.zigzag.heading(r), Phase::Zigzag),
            Mode::Surge => (
                r.wind_direction() + PI + self.surge_side * self.p.surge_offset_deg.to_radians(),
                Phase::Surge,
            ),
            Mode::Cast => {
                let h = self.cast_heading(r);
                (
                    h,
                    if self.mode == Mode::Cast {
                        Phase::Cast
                    } else {
                        Phase::Zigzag
                    },
                )
            }
            Mode::Declared => {
                let t = self.declared.unwrap_or(r.position);
                (bearing(&r.position, &t), Phase::Declared)
            }
        };
        Decision {
            psi_c: command_toward(r.psi, heading),
            phase,
        }
    }

    fn estimate(&self) -> Option<Point2<f64>> {
        self.declared
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::sim::angle::wrap;

    /// Wind blowing toward +x (upwind is pi), robot facing upwind.
    fn reading(t: f64, x: f64, y: f64, detected: bool) -> Readings {
        Readings {
            detected,
            rho: if detected { 1.0 } else { 0.0 },
            ..Readings::at(t, x, y, PI, 1.0, 0.0)
        }
    }

    fn moth() -> Moth {
        Moth::new(
            MothParams::default().check().unwrap(),
            ZigzagParams::default().check().unwrap(),
            NavContext::default(),
        )
    }

    fn heading(r: &Readings, d: &Decision) -> f64 {
        wrap(r.psi - d.psi_c)
    }

    #[test]
    fn zigzag_until_detection_then_surge_upwind() {
        let mut m = moth();
        let r = reading(0.0, 60.0, -40.0, false);
        assert_eq!(m.decide(&r).phase, Phase::Zigzag);
        let r = reading(0.1, 60.0, -39.9, true);
        let d = m.decide(&r);
        assert_eq!(d.phase, Phase::Surge);
        let off = wrap(heading(&r, &d) - PI).abs().to_degrees();
        assert!(
            (off - 20.0).abs() < 1e-9,
            "upwind with the 20 deg offset, got {off}"
        );
    }

    #[test]
    fn surge_offset_alternates_with_each_new_detection() {
        let mut m = moth();
        let r1 = reading(0.0, 50.0, 0.0, true);
        let h1 = wrap(heading(&r1, &m.decide(&r1)) - PI);
        let r2 = reading(0.1, 49.9, 0.0, false);
        m.decide(&r2);
        let r3 = reading(0.2, 49.8, 0.0, true);
        let h3 = wrap(heading(&r3, &m.decide(&r3)) - PI);
        assert!(h1 * h3 < 0.0, "sides flip: {h1} then {h3}");
    }

    #[test]
    fn casts_crosswind_after_lambda_and_resurges() {
        let mut m = moth();
        m.decide(&reading(10.0, 50.0, 0.0, true));
        // Within lambda (2 s) of the last detection: still surging.
        assert_eq!(
            m.decide(&reading(11.9, 48.1, 0.0, false)).phase,
            Phase::Surge
        );
        let r = reading(12.1, 47.9, 0.0, false);
        let d = m.decide(&r);
        assert_eq!(d.phase, Phase::Cast);
        let from_upwind = wrap(heading(&r, &d) - PI).abs().to_degrees();
        assert!(
            (from_upwind - 90.0).abs() < 1e-9,
            "crosswind, got {from_upwind}"
        );
        assert_eq!(
            m.decide(&reading(12.2, 47.9, 1.0, true)).phase,
            Phase::Surge
        );
    }

    #[test]
    fn cast_legs_grow_around_the_last_detection() {
        let mut m = moth();
        m.decide(&reading(0.0, 50.0, 0.0, true));
        let mut y = 0.0;
        let mut turns = Vec::new();
        let mut side = 0.0;
        for k in 0..400 {
            let r = reading(3.0 + k as f64 * 0.1, 50.0, y, false);
            let d = m.decide(&r);
            let h = heading(&r, &d);
            let s = h.sin().signum();
            if side != 0.0 && s != side {
                turns.push(y);
            }
            side = s;
            y += 0.1 * h.sin();
        }
        assert!(turns.len() >= 3, "several legs: {turns:?}");
        let widths: Vec<f64> = turns.iter().map(|t: &f64| t.abs()).collect();
        assert!(
            (widths[0] - 3.0).abs() < 0.2 && (widths[1] - 4.5).abs() < 0.2,
            "{widths:?}"
        );
        assert!(widths[2] > widths[1]);
    }

    #[test]
    fn declares_when_three_surge_ends_line_up() {
        let mut m = moth();
        let mut t = 0.0;
        // Three surges whose last detections are at x = 24, 22, 23 (within 4 m along the flow).
        for x in [24.0, 22.0, 23.0] {
            m.decide(&reading(t, x, 0.5, true));
            t += 2.5;
            m.decide(&reading(t, x - 2.5, 0.5, false));
            t += 1.0;
        }
        assert_eq!(
            m.estimate(),
            Some(Point2::new(22.0, 0.5)),
            "the most upwind surge end"
        );
        assert_eq!(
            m.decide(&reading(t, 20.0, 0.0, false)).phase,
            Phase::Declared
        );
    }
}
