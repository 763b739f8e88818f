//! Per-step trace rows and their CSV form: one definition of the columns (`t, x, y, psi, rho,
//! u_x, u_y, phase, psi_c, est_x, est_y`), written through the `csv` crate.

use std::io::Write;

use nalgebra::Point2;

use crate::nav::Phase;
use crate::sim::Readings;

/// One control step: what the robot read, what the navigator decided, and its estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TraceRow {
    /// The readings of this step.
    pub readings: Readings,
    /// What the navigator was doing.
    pub phase: Phase,
    /// Heading command issued at this step (rad, positive clockwise).
    pub psi_c: f64,
    /// The navigator's source estimate after this step, if it has one (m).
    pub estimate: Option<Point2<f64>>,
}

/// The trace's CSV columns, in order.
pub const TRACE_COLUMNS: [&str; 11] = [
    "t", "x", "y", "psi", "rho", "u_x", "u_y", "phase", "psi_c", "est_x", "est_y",
];

/// Writes the trace as CSV to `w` (time to 0.1 s, every other number in full).
pub fn write_trace<W: Write>(w: W, rows: &[TraceRow]) -> std::io::Result<()> {
    let mut out = TraceWriter::new(w)?;
    out.rows(rows)?;
    out.finish()
}

/// A trace written as it is made: the header first, then rows as they come, the same bytes
/// as [`write_trace`] of the whole (`run --trace` streams a long episode to disk this way).
pub struct TraceWriter<W: Write> {
    out: csv::Writer<W>,
}

impl<W: Write> TraceWriter<W> {
    /// Writes the header.
    pub fn new(w: W) -> std::io::Result<Self> {
        let mut out = csv::Writer::from_writer(w);
        out.write_record(TRACE_COLUMNS)?;
        Ok(Self { out })
    }

    /// Flushes what is written.
    pub fn finish(mut self) -> std::io::Result<()> {
        self.out.flush()
    }

    /// Writes `rows`.
    pub fn rows(&mut self, rows: &[TraceRow]) -> std::io::Result<()> {
        let out = &mut self.out;
        for row in rows {
            let r = &row.readings;
            let (ex, ey) = row.estimate.map_or((String::new(), String::new()), |p| {
                (p.x.to_string(), p.y.to_string())
            });
            out.write_record([
                format!("{:.1}", r.t),
                r.position.x.to_string(),
                r.position.y.to_string(),
                r.psi.to_string(),
                r.rho.to_string(),
                r.wind.x.to_string(),
                r.wind.y.to_string(),
                row.phase.name().to_string(),
                row.psi_c.to_string(),
                ex,
                ey,
            ])?;
        }
        Ok(())
    }
}
