//! Zigzag plume finding (method.md section 4): legs at upwind +/- theta, flipping sides after a
//! leg time or when the area's border is ahead; when both upwind legs are blocked (the robot
//! has reached the upwind border) it sweeps back downwind the same way.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use super::{Decision, NavContext, Navigator, Phase, command_toward};
use crate::base::{Checked, FieldErrors, Validate};
use crate::sim::Readings;
use crate::sim::geom::{bearing, direction};

/// Zigzag parameters.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ZigzagParams {
    /// Angle of each leg from the upwind direction (deg, 0-90).
    pub theta_deg: f64,
    /// Longest leg before flipping sides (s).
    pub leg_time_s: f64,
    /// A leg is blocked when the point this far ahead lies outside the area shrunk by it (m).
    pub margin_m: f64,
}

impl Default for ZigzagParams {
    fn default() -> Self {
        Self {
            theta_deg: 60.0,
            leg_time_s: 120.0,
            margin_m: 3.0,
        }
    }
}

impl Validate for ZigzagParams {
    fn validate(&self, e: &mut FieldErrors) {
        let (t, l, m) = (self.theta_deg, self.leg_time_s, self.margin_m);
        e.need(
            t.is_finite() && t > 0.0 && t <= 90.0,
            "theta_deg",
            "in (0, 90] deg",
            t,
        );
        e.need(l.is_finite() && l > 0.0, "leg_time_s", "> 0 s", l);
        e.need(m.is_finite() && m >= 0.0, "margin_m", ">= 0 m", m);
        e.at_most("leg_time_s", l, 1e6, "s");
        e.at_most("margin_m", m, 1e4, "m, the largest area");
    }
}

/// The zigzag plume finder.
#[derive(Debug, Clone)]
pub struct Zigzag {
    params: ZigzagParams,
    ctx: NavContext,
    /// +1: leg counter-clockwise of the sweep direction, -1: clockwise; 0 before the first call.
    side: f64,
    /// true: sweeping upwind; false: downwind.
    upwind: bool,
    leg_elapsed_s: f64,
}

impl Zigzag {
    /// A finder that has not started its first leg.
    pub fn new(params: Checked<ZigzagParams>, ctx: NavContext) -> Self {
        Self {
            params: params.into_inner(),
            ctx,
            side: 0.0,
            upwind: true,
            leg_elapsed_s: 0.0,
        }
    }

    fn target(&self, phi: f64, side: f64, upwind: bool) -> f64 {
        let base = if upwind { phi + PI } else { phi };
        base + side * self.params.theta_deg.to_radians()
    }

    fn open(&self, r: &Readings, heading: f64) -> bool {
        let m = self.params.margin_m;
        let a = &self.ctx.area;
        let p = r.position + direction(heading) * m;
        p.x >= a.x_min + m && p.x <= a.x_max - m && p.y >= a.y_min + m && p.y <= a.y_max - m
    }

    /// The heading this step, updating the leg state.
    pub fn heading(&mut self, r: &Readings) -> f64 {
        let centre = self.ctx.area.centre();
        let phi = r.wind_direction();
        if self.side == 0.0 {
            // First leg: the side whose heading points more toward the area's centre.
            let to_c = centre - r.position;
            let score = |h: f64| direction(h).dot(&to_c);
            let plus = score(self.target(phi, 1.0, true));
            let minus = score(self.target(phi, -1.0, true));
            self.side = if plus >= minus { 1.0 } else { -1.0 };
        }
        self.leg_elapsed_s += self.ctx.dt;
        if self.leg_elapsed_s > self.params.leg_time_s {
            self.side = -self.side;
            self.leg_elapsed_s = 0.0;
        }
        let (s, u) = (self.side, self.upwind);
        for (side, upwind) in [(s, u), (-s, u), (s, !u), (-s, !u)] {
            let h = self.target(phi, side, upwind);
            if self.open(r, h) {
                if side != s {
                    self.leg_elapsed_s = 0.0;
                }
                self.side = side;
                self.upwind = upwind;
                return h;
            }
        }
        // Boxed in (a corner inside the margin): head for the centre.
        bearing(&r.position, &centre)
    }
}

impl Navigator for Zigzag {
    fn name(&self) -> &str {
        "zigzag"
    }

    fn decide(&mut self, r: &Readings) -> Decision {
        let h = self.heading(r);
        Decision {
            psi_c: command_toward(r.psi, h),
            phase: Phase::Zigzag,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn readings(x: f64, y: f64, phi: f64) -> Readings {
        Readings::at(0.0, x, y, 0.0, phi.cos(), phi.sin())
    }

    fn zigzag() -> Zigzag {
        Zigzag::new(
            ZigzagParams::default().check().unwrap(),
            NavContext::default(),
        )
    }

    #[test]
    fn first_leg_from_default_start_goes_toward_positive_y() {
        let mut z = zigzag();
        let h = z.heading(&readings(60.0, -40.0, 0.0));
        assert!(
            h.sin() > 0.5 && h.cos() < 0.0,
            "upwind and toward +y, got {h}"
        );
    }

    #[test]
    fn flips_after_leg_time_and_at_the_border() {
        let mut z = zigzag();
        let r = readings(60.0, 0.0, 0.0);
        let first = z.heading(&r).sin().signum();
        for _ in 0..1199 {
            assert_eq!(z.heading(&r).sin().signum(), first);
        }
        assert_eq!(z.heading(&r).sin().signum(), -first, "flips after 120 s");
        // Near the +y border, the +y leg is blocked.
        let mut z = zigzag();
        let h = z.heading(&readings(60.0, 48.0, 0.0));
        assert!(h.sin() < 0.0);
    }

    #[test]
    fn sweeps_downwind_at_the_upwind_border() {
        let mut z = zigzag();
        let h = z.heading(&readings(1.0, 0.0, 0.0));
        assert!(
            h.cos() > 0.0,
            "x_min is upwind in +x wind, so it turns downwind, got {h}"
        );
    }
}
