//! Per-step trace rows and their CSV form (t, x, y, psi, rho, u_x, u_y, phase, psi_c, est_x,
//! est_y).

use std::io::Write;

use crate::nav::Phase;
use crate::sim::Readings;

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceRow {
    /// Time (s), position (m), heading (rad), concentration, wind (m/s).
    pub t: f64,
    pub x: f64,
    pub y: f64,
    pub psi: f64,
    pub rho: f64,
    pub u_x: f64,
    pub u_y: f64,
    pub phase: Phase,
    /// Heading command issued at this step (rad, positive clockwise).
    pub psi_c: f64,
    /// The navigator's source estimate after this step, if it has one (m).
    pub estimate: Option<(f64, f64)>,
}

impl TraceRow {
    pub fn new(r: &Readings, psi_c: f64, phase: Phase, estimate: Option<(f64, f64)>) -> Self {
        Self {
            t: r.t,
            x: r.x,
            y: r.y,
            psi: r.psi,
            rho: r.rho,
            u_x: r.u_x,
            u_y: r.u_y,
            phase,
            psi_c,
            estimate,
        }
    }
}

pub const TRACE_HEADER: &str = "t,x,y,psi,rho,u_x,u_y,phase,psi_c,est_x,est_y";

/// Writes the trace as CSV to `w`.
pub fn write_trace<W: Write>(mut w: W, rows: &[TraceRow]) -> std::io::Result<()> {
    writeln!(w, "{TRACE_HEADER}")?;
    for r in rows {
        let (ex, ey) = r.estimate.map_or((String::new(), String::new()), |(x, y)| {
            (x.to_string(), y.to_string())
        });
        writeln!(
            w,
            "{:.1},{},{},{},{},{},{},{},{},{ex},{ey}",
            r.t,
            r.x,
            r.y,
            r.psi,
            r.rho,
            r.u_x,
            r.u_y,
            r.phase.name(),
            r.psi_c
        )?;
    }
    w.flush()
}
