//! Reading numeric CSV data: one row per sample, the last column the output, an optional
//! header row, read through the `csv` crate into a [`Dataset`]. Every malformed value is
//! reported with its file, line and column. The engine's other CSV readers (training logs)
//! share [`csv_reader`] and [`csv_error`].

use super::dataset::Dataset;
use super::error::{AnfisError, Result};
use crate::base::text::excerpt;
use std::path::{Path, PathBuf};

/// Read a numeric CSV file. The first row is a header if none of its fields is a
/// number; a first row mixing numbers and text is an error. Empty lines are skipped.
pub fn read_csv(path: &Path) -> Result<Dataset> {
    parse_csv(&read_text(path, crate::base::read::MAX_DATA_FILE)?, path)
}

/// The whole text of `path` if it is a regular file of at most `cap` bytes, or the I/O error
/// naming it.
pub(crate) fn read_text(path: &Path, cap: u64) -> Result<String> {
    crate::base::read_text(path, cap).map_err(|source| AnfisError::Io {
        path: path.to_path_buf(),
        source,
    })
}

/// The engine's CSV reader: raw records of any length (the caller checks the header and the
/// widths), fields trimmed.
pub(crate) fn csv_reader(text: &str) -> csv::Reader<&[u8]> {
    csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .from_reader(text.as_bytes())
}

/// A CSV error of `path` at `line` (1-based) and `column` (1-based, when known).
pub(crate) fn csv_error(
    path: &Path,
    line: u64,
    column: Option<usize>,
    message: String,
) -> AnfisError {
    AnfisError::Csv {
        path: PathBuf::from(path),
        line,
        column,
        message,
    }
}

/// Parse CSV text; `path` only names the source in errors.
pub fn parse_csv(text: &str, path: &Path) -> Result<Dataset> {
    let err = |line, column, message| csv_error(path, line, column, message);
    let mut reader = csv_reader(text);
    let mut names: Option<Vec<String>> = None;
    let mut had_header = false;
    let mut cols = 0;
    let mut values = Vec::new();
    let mut first = true;
    for rec in reader.records() {
        let rec = rec.map_err(|e| {
            let line = e.position().map(|p| p.line()).unwrap_or(0);
            err(line, None, e.to_string())
        })?;
        let line = rec.position().map(|p| p.line()).unwrap_or(0);
        if rec.iter().all(|f| f.is_empty()) {
            continue;
        }
        if first {
            first = false;
            cols = rec.len();
            let numeric: Vec<bool> = rec.iter().map(|f| f.parse::<f64>().is_ok()).collect();
            if numeric.iter().all(|ok| !ok) {
                had_header = true;
                // Names our writers guarded against formula injection read back as they were.
                let name = |f: &str| crate::base::csv_text::unguard(f).to_string();
                names = Some(rec.iter().map(name).collect());
                continue;
            }
            if let Some(c) = numeric.iter().position(|ok| !ok) {
                return Err(err(
                    line,
                    Some(c + 1),
                    format!(
                        "'{}' is not a number (a header row must have no numbers)",
                        excerpt(&rec[c])
                    ),
                ));
            }
        }
        if rec.len() != cols {
            // The column is the first missing or the first extra field.
            return Err(err(
                line,
                Some(rec.len().min(cols) + 1),
                format!("{} fields, expected {cols} like the first row", rec.len()),
            ));
        }
        for (c, f) in rec.iter().enumerate() {
            let v: f64 = f.parse().map_err(|_| {
                err(
                    line,
                    Some(c + 1),
                    format!("'{}' is not a number", excerpt(f)),
                )
            })?;
            if !v.is_finite() {
                return Err(err(
                    line,
                    Some(c + 1),
                    format!("'{}' is not finite", excerpt(f)),
                ));
            }
            values.push(v);
        }
    }
    if values.is_empty() {
        let last = text.lines().count().max(1) as u64;
        return Err(err(last, None, "no data rows in the file".into()));
    }
    let names = names.unwrap_or_else(|| {
        let mut v: Vec<String> = (1..cols).map(|i| format!("x{i}")).collect();
        v.push("y".into());
        v
    });
    Ok(Dataset {
        names,
        had_header,
        cols,
        values,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(t: &str) -> Result<Dataset> {
        parse_csv(t, Path::new("t.csv"))
    }

    #[test]
    fn header_and_rows() {
        let d = p("a,b,out\n1,2,3\n4,5,6\n").unwrap();
        assert!(d.had_header);
        assert_eq!(d.names, ["a", "b", "out"]);
        assert_eq!(d.rows(), 2);
        assert_eq!(d.row(1), [4.0, 5.0, 6.0]);
        let d = p("1,2\n3,4\n").unwrap();
        assert_eq!(d.names, ["x1", "y"]);
    }

    #[test]
    fn located_errors() {
        let e = p("1,2,3\n4,5\n").unwrap_err().to_string();
        assert!(
            e.contains("line 2, column 3") && e.contains("2 fields"),
            "{e}"
        );
        let e = p("1,2\n3,4,5\n").unwrap_err().to_string();
        assert!(
            e.contains("line 2, column 3") && e.contains("3 fields"),
            "{e}"
        );
        let e = p("a,b\n1,2\n3,zz\n").unwrap_err().to_string();
        assert!(e.contains("line 3, column 2") && e.contains("zz"), "{e}");
        let e = p("1,2\n3,NaN\n").unwrap_err().to_string();
        assert!(
            e.contains("line 2, column 2") && e.contains("not finite"),
            "{e}"
        );
        let e = p("1,2\ninf,3\n").unwrap_err().to_string();
        assert!(e.contains("line 2, column 1"), "{e}");
        let e = p("a,2\n1,2\n").unwrap_err().to_string();
        assert!(e.contains("line 1, column 1"), "{e}");
        assert!(p("a,b\n").is_err());
    }
}
