//! The training log (`anfis-osl train --log`): the one definition of its columns
//! ([`COLUMNS`]: `epoch,rmse_train,rmse_check,step,epochs`) and of its bytes, written and read
//! through the `csv` crate. Numbers are in Rust's shortest round-trip form, `rmse_check`
//! is empty without checking data, `epochs` is the run's planned epochs (so a reader knows
//! how far a run has come). Logs written before that column ([`COLUMNS_V1`]) are still read.
//! A finished log is saved atomically ([`save_log`]); a log written while training runs
//! ([`LogWriter`], `train --log`) gets one whole row per epoch, flushed, into its in-progress
//! sibling `LOG.part`, renamed onto `LOG` when training ends; [`LogTail`] reads such a file as it grows (`anfis-osl watch`), the sibling while it
//! exists, keeping a partial last line until its end arrives.
//!
//! ```
//! use anfis_osl::anfis::EpochReport;
//! use anfis_osl::anfis::log::{LogRow, parse_log, write_log};
//! use std::path::Path;
//!
//! let report = |epoch, rmse_train| EpochReport {
//!     epoch, epochs: 2, rmse_train, rmse_check: None, step: 0.01, seconds: 0.5,
//! };
//! let mut bytes = Vec::new();
//! write_log(&mut bytes, &[report(1, 0.25), report(2, 0.125)])?;
//! let text = String::from_utf8(bytes)?;
//! assert_eq!(text, "epoch,rmse_train,rmse_check,step,epochs\n1,0.25,,0.01,2\n2,0.125,,0.01,2\n");
//! let rows = parse_log(&text, Path::new("log.csv"))?;
//! let epochs = Some(2);
//! assert_eq!(rows[1], LogRow { epoch: 2, rmse_train: 0.125, rmse_check: None, step: 0.01, epochs });
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use super::data::{csv_error, csv_reader, read_text};
use super::error::{AnfisError, Result};
use super::report::EpochReport;
use std::path::Path;

/// The columns of a training log, in order.
pub const COLUMNS: [&str; 5] = ["epoch", "rmse_train", "rmse_check", "step", "epochs"];

/// The columns of a log written before the planned epochs were recorded (2026-12-25): still
/// read, with [`LogRow::epochs`] `None`.
pub const COLUMNS_V1: [&str; 4] = ["epoch", "rmse_train", "rmse_check", "step"];

/// One epoch of a training log.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LogRow {
    /// 1-based epoch.
    pub epoch: usize,
    /// Training RMSE (output units).
    pub rmse_train: f64,
    /// Checking RMSE (output units); `None` without checking data.
    pub rmse_check: Option<f64>,
    /// Step size used for the epoch's gradient step.
    pub step: f64,
    /// The run's planned epochs (`train --epochs`); `None` in a [`COLUMNS_V1`] log.
    pub epochs: Option<usize>,
}

impl From<&EpochReport> for LogRow {
    fn from(r: &EpochReport) -> LogRow {
        LogRow {
            epoch: r.epoch,
            rmse_train: r.rmse_train,
            rmse_check: r.rmse_check,
            step: r.step,
            epochs: Some(r.epochs),
        }
    }
}

/// Writes the log of `history` to `w`: the header, then one row per epoch.
pub fn write_log<W: std::io::Write>(w: W, history: &[EpochReport]) -> std::io::Result<()> {
    let mut out = csv::Writer::from_writer(w);
    out.write_record(COLUMNS)?;
    for r in history {
        out.write_record(record(r))?;
    }
    out.flush()
}

/// One epoch's fields as the log writes them.
fn record(r: &EpochReport) -> [String; 5] {
    let chk = r.rmse_check.map(|c| c.to_string()).unwrap_or_default();
    [
        r.epoch.to_string(),
        r.rmse_train.to_string(),
        chk,
        r.step.to_string(),
        r.epochs.to_string(),
    ]
}

/// A log written while training runs: the header at once, then one row per epoch, each
/// flushed whole, so a reader ([`LogTail`]) follows it. The bytes are those of
/// [`write_log`] for the same epochs. They go to the log's in-progress sibling
/// (`base::live`: `LOG.part`, created exclusively, never through a link); [`finish`]
/// renames it onto the log, and a writer dropped unfinished (training refused or failed)
/// removes it: the log is the old one or a complete new one, never a partial one.
///
/// [`finish`]: LogWriter::finish
pub struct LogWriter {
    out: csv::Writer<crate::base::live::LiveFile>,
    path: std::path::PathBuf,
}

impl LogWriter {
    /// Creates the in-progress sibling of `path` and writes the header; `path` itself is
    /// not touched until [`finish`](Self::finish).
    pub fn create(path: &Path) -> Result<LogWriter> {
        let file = crate::base::live::LiveFile::create(path).map_err(|source| AnfisError::Io {
            path: crate::base::live::live_path(path),
            source,
        })?;
        let mut w = LogWriter {
            out: csv::Writer::from_writer(file),
            path: path.to_path_buf(),
        };
        w.write(COLUMNS.map(String::from))?;
        Ok(w)
    }

    /// Appends one epoch's row.
    pub fn append(&mut self, r: &EpochReport) -> Result<()> {
        self.write(record(r))
    }

    /// The training ended: the log, now complete, replaces `path`.
    pub fn finish(self) -> Result<()> {
        let io = |source| AnfisError::Io {
            path: self.path.clone(),
            source,
        };
        let file = self
            .out
            .into_inner()
            .map_err(|e| io(std::io::Error::other(e.to_string())))?;
        file.commit().map_err(io)
    }

    fn write(&mut self, fields: [String; 5]) -> Result<()> {
        let io = |source| AnfisError::Io {
            path: crate::base::live::live_path(&self.path),
            source,
        };
        self.out
            .write_record(fields)
            .map_err(|e| io(std::io::Error::other(e)))?;
        self.out.flush().map_err(io)
    }
}

/// Saves the log of `history` to `path` atomically.
pub fn save_log(path: &Path, history: &[EpochReport]) -> Result<()> {
    crate::base::write_atomic(path, |w| write_log(w, history)).map_err(|source| AnfisError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// Reads a training log file.
pub fn read_log(path: &Path) -> Result<Vec<LogRow>> {
    parse_log(&read_text(path, crate::base::read::MAX_DATA_FILE)?, path)
}

/// Parses training-log text: the header must be [`COLUMNS`] (or [`COLUMNS_V1`]), every row
/// as long as the header; `path` only names the source in errors ([`AnfisError::Csv`], with
/// line and column).
pub fn parse_log(text: &str, path: &Path) -> Result<Vec<LogRow>> {
    let err = |line, column, message| csv_error(path, line, column, message);
    let mut reader = csv_reader(text);
    let mut rows = Vec::new();
    let mut columns = COLUMNS.len();
    for (k, rec) in reader.records().enumerate() {
        let rec = rec.map_err(|e| {
            let line = e.position().map_or(0, |p| p.line());
            err(line, None, e.to_string())
        })?;
        let line = rec.position().map_or(k as u64 + 1, |p| p.line());
        if k == 0 {
            columns = check_header(&rec, line, path)?;
            continue;
        }
        rows.push(row_from_record(&rec, columns, line, path)?);
    }
    if rows.is_empty() {
        return Err(err(1, None, "no epochs in the log".into()));
    }
    Ok(rows)
}

/// The header record (at `line` of `path`): it must be [`COLUMNS`] or [`COLUMNS_V1`];
/// returns how many columns the rows have.
fn check_header(rec: &csv::StringRecord, line: u64, path: &Path) -> Result<usize> {
    if rec.iter().eq(COLUMNS) {
        return Ok(COLUMNS.len());
    }
    if rec.iter().eq(COLUMNS_V1) {
        return Ok(COLUMNS_V1.len());
    }
    let got: Vec<&str> = rec.iter().collect();
    let message = format!("header {}, expected {}", got.join(","), COLUMNS.join(","));
    Err(csv_error(path, line, None, message))
}

/// One data row of a log with `columns` columns (the record at `line` of `path`).
fn row_from_record(
    rec: &csv::StringRecord,
    columns: usize,
    line: u64,
    path: &Path,
) -> Result<LogRow> {
    if rec.len() != columns {
        let message = format!("{} fields, expected {columns}", rec.len());
        return Err(csv_error(path, line, None, message));
    }
    let bad = |c: usize| AnfisError::LogValue {
        path: path.to_path_buf(),
        line,
        column: c + 1,
        value: crate::base::text::excerpt(&rec[c]),
    };
    let number = |c: usize| -> Result<f64> {
        rec[c]
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(c))
    };
    let epoch = rec[0].parse::<usize>().map_err(|_| bad(0))?;
    // A run's planned epochs are at least the epoch it has reached.
    let epochs = match rec.get(4) {
        Some(e) => Some(
            e.parse::<usize>()
                .ok()
                .filter(|&n| n >= epoch)
                .ok_or_else(|| bad(4))?,
        ),
        None => None,
    };
    Ok(LogRow {
        epoch,
        rmse_train: number(1)?,
        rmse_check: if rec[2].is_empty() {
            None
        } else {
            Some(number(2)?)
        },
        step: number(3)?,
        epochs,
    })
}

mod tail;
pub use tail::{LogTail, TailState};

#[cfg(test)]
mod tests {
    use super::*;

    fn report(epoch: usize, rmse_train: f64, rmse_check: Option<f64>, step: f64) -> EpochReport {
        EpochReport {
            epoch,
            epochs: 3,
            rmse_train,
            rmse_check,
            step,
            seconds: 0.0,
        }
    }

    #[test]
    fn same_bytes_as_the_hand_formatted_log_and_back() {
        let h = [
            report(1, 0.1 + 0.2, Some(1e-7), 0.01),
            report(2, 1e21, None, 0.011000000000000001),
            report(3, 5e-324, Some(123.0), 0.0099),
        ];
        // The format `train --log` wrote before the log had a module of its own, and the
        // planned epochs after it.
        let mut text = String::from("epoch,rmse_train,rmse_check,step,epochs\n");
        for r in &h {
            let chk = r.rmse_check.map(|c| c.to_string()).unwrap_or_default();
            text.push_str(&format!(
                "{},{},{},{},{}\n",
                r.epoch, r.rmse_train, chk, r.step, r.epochs
            ));
        }
        let mut bytes = Vec::new();
        write_log(&mut bytes, &h).unwrap();
        assert_eq!(String::from_utf8(bytes).unwrap(), text);
        let back = parse_log(&text, Path::new("l.csv")).unwrap();
        assert_eq!(back, h.iter().map(LogRow::from).collect::<Vec<_>>());
        assert!(back.iter().all(|r| r.epochs == Some(3)));
    }

    #[test]
    fn a_log_written_before_the_epochs_column_is_still_read() {
        let old = "epoch,rmse_train,rmse_check,step\n1,0.5,,0.01\n2,0.25,0.5,0.02\n";
        let rows = parse_log(old, Path::new("old.csv")).unwrap();
        let want = LogRow {
            epoch: 2,
            rmse_train: 0.25,
            rmse_check: Some(0.5),
            step: 0.02,
            epochs: None,
        };
        assert_eq!(rows.len(), 2);
        assert_eq!(rows[1], want);
    }

    #[test]
    fn malformed_logs_give_located_errors() {
        let p = |t: &str| parse_log(t, Path::new("l.csv")).unwrap_err().to_string();
        let e = p("epoch,rmse,step\n1,0.5,0.01\n");
        assert!(e.contains("l.csv: line 1") && e.contains("header"), "{e}");
        let e = p("epoch,rmse_train,rmse_check,step\n1,0.5,,0.01\n2,x,,0.01\n");
        assert!(e.contains("line 3, column 2") && e.contains("'x'"), "{e}");
        let e = p("epoch,rmse_train,rmse_check,step\n1,0.5,0.01\n");
        assert!(e.contains("line 2") && e.contains("3 fields"), "{e}");
        assert!(p("epoch,rmse_train,rmse_check,step\n").contains("no epochs"));
        // Rows as long as their header; planned epochs a count no less than the epoch.
        let e = p("epoch,rmse_train,rmse_check,step,epochs\n1,0.5,,0.01\n");
        assert!(
            e.contains("line 2") && e.contains("4 fields, expected 5"),
            "{e}"
        );
        let e = p("epoch,rmse_train,rmse_check,step,epochs\n1,0.5,,0.01,9\n4,0.4,,0.01,3\n");
        assert!(e.contains("line 3, column 5") && e.contains("'3'"), "{e}");
        let e = p("epoch,rmse_train,rmse_check,step,epochs\n1,0.5,,0.01,-1\n");
        assert!(e.contains("line 2, column 5"), "{e}");
    }
}
