//! Reading a trace back (`run --trace`'s CSV, `trace.rs` owns its columns): every row whole,
//! each number finite, each phase known, errors naming the file and line. Used by
//! `anfis-osl replay`.

use std::path::Path;

use nalgebra::{Point2, Vector2};

use super::trace::{TRACE_COLUMNS, TraceRow};
use crate::base::read::{MAX_DATA_FILE, read_text};
use crate::experiment::ExperimentError;
use crate::nav::Phase;
use crate::sim::Readings;

/// The trace in `path` (see [`parse_trace`]).
pub fn read_trace(path: &Path) -> Result<Vec<TraceRow>, ExperimentError> {
    let file = crate::base::text::path(path).to_string();
    let text = read_text(path, MAX_DATA_FILE).map_err(|e| ExperimentError::Trace {
        file: file.clone(),
        line: None,
        what: format!(
            "cannot be read: {}",
            crate::base::text::message(&e.to_string())
        ),
    })?;
    parse_trace(&text, &file)
}

/// The rows of trace CSV `text` (`file` names it in errors): the columns [`TRACE_COLUMNS`]
/// in any order among others. `detected` is left false: it depends on the preset's threshold.
pub fn parse_trace(text: &str, file: &str) -> Result<Vec<TraceRow>, ExperimentError> {
    let bad = |line: Option<usize>, what: String| ExperimentError::Trace {
        file: file.to_string(),
        line,
        what,
    };
    let mut r = csv::ReaderBuilder::new().from_reader(text.as_bytes());
    let header = r
        .headers()
        .map_err(|e| bad(Some(1), format!("not CSV: {e}")))?
        .clone();
    let mut at = [0usize; 11];
    for (k, name) in TRACE_COLUMNS.iter().enumerate() {
        at[k] = header.iter().position(|h| h == *name).ok_or_else(|| {
            bad(
                Some(1),
                format!(
                    "no column `{name}`: a trace has {} (anfis-osl run --trace writes it)",
                    TRACE_COLUMNS.join(", ")
                ),
            )
        })?;
    }
    let mut rows = Vec::new();
    for (i, rec) in r.records().enumerate() {
        let line = i + 2;
        let rec = rec.map_err(|e| bad(Some(line), format!("not CSV: {e}")))?;
        let field = |k: usize| rec.get(at[k]).unwrap_or("");
        let num = |k: usize| -> Result<f64, ExperimentError> {
            let s = field(k);
            s.trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| {
                    bad(
                        Some(line),
                        format!(
                            "`{}`: {} is not a finite number",
                            TRACE_COLUMNS[k],
                            crate::base::text::excerpt(s)
                        ),
                    )
                })
        };
        let phase_name = field(7);
        let phase = Phase::from_name(phase_name).ok_or_else(|| {
            let names: Vec<&str> = Phase::ALL.iter().map(|p| p.name()).collect();
            bad(
                Some(line),
                format!(
                    "`phase`: unknown phase {} (expected {})",
                    crate::base::text::excerpt(phase_name),
                    names.join(", ")
                ),
            )
        })?;
        let estimate = match (field(9).is_empty(), field(10).is_empty()) {
            (true, true) => None,
            _ => Some(Point2::new(num(9)?, num(10)?)),
        };
        rows.push(TraceRow {
            readings: Readings {
                t: num(0)?,
                rho: num(4)?,
                wind: Vector2::new(num(5)?, num(6)?),
                position: Point2::new(num(1)?, num(2)?),
                psi: num(3)?,
                detected: false,
            },
            phase,
            psi_c: num(8)?,
            estimate,
        });
    }
    if rows.is_empty() {
        return Err(bad(None, "the trace has no rows".into()));
    }
    Ok(rows)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::write_trace;

    fn row(t: f64, est: Option<(f64, f64)>) -> TraceRow {
        TraceRow {
            readings: Readings {
                t,
                rho: 0.125 + t,
                wind: Vector2::new(1.0 / 3.0, -0.2),
                position: Point2::new(60.0 - t, -40.0 + t / 7.0),
                psi: 1.5,
                detected: false,
            },
            phase: Phase::Surge,
            psi_c: -0.25,
            estimate: est.map(|(x, y)| Point2::new(x, y)),
        }
    }

    #[test]
    fn a_written_trace_reads_back_and_bad_rows_are_located() {
        let rows = vec![row(0.0, None), row(0.1, Some((20.5, -1.0 / 3.0)))];
        let mut text = Vec::new();
        write_trace(&mut text, &rows).unwrap();
        let text = String::from_utf8(text).unwrap();
        assert_eq!(parse_trace(&text, "t.csv").unwrap(), rows);
        let lines: Vec<&str> = text.lines().collect();
        let with = |k: usize, line: &str| {
            let mut l = lines.clone();
            l[k] = line;
            parse_trace(&l.join("\n"), "t.csv").unwrap_err().to_string()
        };
        let e = with(2, "0.1,NaN,1,1,1,1,1,surge,0,,");
        assert!(
            e.starts_with("t.csv:3: `x`: NaN is not a finite number"),
            "{e}"
        );
        let e = with(1, "0.0,1,1,1,1,1,1,fly,0,,");
        assert!(
            e.starts_with("t.csv:2: `phase`: unknown phase fly (expected zigzag"),
            "{e}"
        );
        let e = with(0, "t,x,y");
        assert!(e.starts_with("t.csv:1: no column `psi`"), "{e}");
        let e = with(1, "0.0,1,1");
        assert!(e.starts_with("t.csv:2: not CSV"), "{e}");
        let e = parse_trace(lines[0], "t.csv").unwrap_err().to_string();
        assert_eq!(e, "t.csv: the trace has no rows");
    }
}
