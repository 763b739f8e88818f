//! Zigzag plume finding (method.md section 4): legs at upwind +/- theta, flipping sides after a
//! leg time or when the area's border is ahead; when both upwind legs are blocked (the robot
//! has reached the upwind border) it sweeps back downwind the same way.

use std::f64::consts::PI;

use serde::{Deserialize, Serialize};

use super::{Decision, NavContext, Navigator, Phase, command_toward};
use crate::sim::Readings;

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

impl ZigzagParams {
    /// Range errors as (field, message).
    pub fn validate(&self) -> Vec<(&'static str, String)> {
        let mut e = Vec::new();
        if !(self.theta_deg.is_finite() && self.theta_deg > 0.0 && self.theta_deg <= 90.0) {
            e.push((
                "theta_deg",
                format!("must be in (0, 90] deg, got {}", self.theta_deg),
            ));
        }
        if !(self.leg_time_s.is_finite() && self.leg_time_s > 0.0) {
            e.push((
                "leg_time_s",
                format!("must be > 0 s, got {}", self.leg_time_s),
            ));
        }
        if !(self.margin_m.is_finite() && self.margin_m >= 0.0) {
            e.push(("margin_m", format!("must be >= 0 m, got {}", self.margin_m)));
        }
        e
    }
}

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
    pub fn new(params: ZigzagParams, ctx: NavContext) -> Self {
        Self {
            params,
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
        let (x, y) = (r.x + m * heading.cos(), r.y + m * heading.sin());
        x >= a.x_min + m && x <= a.x_max - m && y >= a.y_min + m && y <= a.y_max - m
    }

    /// The heading this step, updating the leg state.
    pub fn heading(&mut self, r: &Readings) -> f64 {
        let a = &self.ctx.area;
        if self.side == 0.0 {
            // First leg: the side whose heading points more toward the area's centre.
            let to_c = (
                (a.x_min + a.x_max) / 2.0 - r.x,
                (a.y_min + a.y_max) / 2.0 - r.y,
            );
            let score = |h: f64| h.cos() * to_c.0 + h.sin() * to_c.1;
            let plus = score(self.target(r.phi, 1.0, true));
            let minus = score(self.target(r.phi, -1.0, true));
            self.side = if plus >= minus { 1.0 } else { -1.0 };
        }
        self.leg_elapsed_s += self.ctx.dt;
        if self.leg_elapsed_s > self.params.leg_time_s {
            self.side = -self.side;
            self.leg_elapsed_s = 0.0;
        }
        let (s, u) = (self.side, self.upwind);
        for (side, upwind) in [(s, u), (-s, u), (s, !u), (-s, !u)] {
            let h = self.target(r.phi, side, upwind);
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
        ((a.y_min + a.y_max) / 2.0 - r.y).atan2((a.x_min + a.x_max) / 2.0 - r.x)
    }
}

impl Navigator for Zigzag {
    fn name(&self) -> &'static str {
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
    use crate::sim::Area;

    fn readings(x: f64, y: f64, phi: f64) -> Readings {
        Readings {
            x,
            y,
            phi,
            u: 1.0,
            u_x: phi.cos(),
            u_y: phi.sin(),
            ..Readings::default()
        }
    }

    fn zigzag() -> Zigzag {
        Zigzag::new(
            ZigzagParams::default(),
            NavContext {
                area: Area::default(),
                dt: 0.1,
            },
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
