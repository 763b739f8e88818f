//! Numeric CSV data: one row per sample, the last column the output, an optional header
//! row, read through the `csv` crate. Every malformed value is reported with its file,
//! line and column. [`TrainData`] is what training takes.

use super::error::{AnfisError, Result};
use std::path::{Path, PathBuf};

/// A numeric table read from CSV, row-major.
#[derive(Debug, Clone, PartialEq)]
pub struct Dataset {
    /// Column names: the header row, or `x1 .. x(n-1), y` without one.
    pub names: Vec<String>,
    /// Whether the file had a header row.
    pub had_header: bool,
    /// Number of columns of every row.
    pub cols: usize,
    /// rows x cols, row-major.
    pub values: Vec<f64>,
}

/// Training (or checking) data: inputs row-major and outputs.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainData {
    /// One name per input column (the number of inputs).
    pub input_names: Vec<String>,
    /// Name of the output column.
    pub output_name: String,
    /// rows x n_inputs, row-major (input units).
    pub x: Vec<f64>,
    /// One output per row (output units).
    pub y: Vec<f64>,
}

impl Dataset {
    /// Number of data rows (the header not counted).
    pub fn rows(&self) -> usize {
        self.values.len().checked_div(self.cols).unwrap_or(0)
    }

    /// Row `r` (all columns).
    ///
    /// # Panics
    ///
    /// If `r >= self.rows()`, like slice indexing.
    pub fn row(&self, r: usize) -> &[f64] {
        &self.values[r * self.cols..(r + 1) * self.cols]
    }

    /// Split into inputs (all columns but the last) and output (the last column).
    pub fn into_train_data(self) -> Result<TrainData> {
        if self.cols < 2 {
            return Err(AnfisError::InvalidData(format!(
                "{} column(s): need at least one input and the output",
                self.cols
            )));
        }
        let n = self.cols - 1;
        let rows = self.rows();
        let mut x = Vec::with_capacity(rows * n);
        let mut y = Vec::with_capacity(rows);
        for row in self.values.chunks_exact(self.cols) {
            x.extend_from_slice(&row[..n]);
            y.push(row[n]);
        }
        let mut names = self.names;
        let output_name = names.pop().unwrap_or_else(|| "y".into());
        Ok(TrainData {
            input_names: names,
            output_name,
            x,
            y,
        })
    }
}

impl TrainData {
    /// Build from inputs (row-major) and outputs; names default to x1..xn and y.
    pub fn new(x: Vec<f64>, y: Vec<f64>, n_inputs: usize) -> Result<TrainData> {
        let d = TrainData {
            input_names: (1..=n_inputs).map(|i| format!("x{i}")).collect(),
            output_name: "y".into(),
            x,
            y,
        };
        d.validate()?;
        Ok(d)
    }

    /// Number of inputs (columns of `x`).
    pub fn n_inputs(&self) -> usize {
        self.input_names.len()
    }

    /// Check shapes (x is rows x n_inputs) and that every value is finite.
    pub fn validate(&self) -> Result<()> {
        let n = self.n_inputs();
        if n == 0 || self.x.len() != self.y.len() * n {
            return Err(AnfisError::InvalidData(format!(
                "{} input values and {} outputs do not make rows of {n} inputs",
                self.x.len(),
                self.y.len()
            )));
        }
        if let Some(k) = self.x.iter().position(|v| !v.is_finite()) {
            return Err(AnfisError::InvalidData(format!(
                "row {}, input {} is not finite",
                k / n + 1,
                k % n + 1
            )));
        }
        if let Some(k) = self.y.iter().position(|v| !v.is_finite()) {
            return Err(AnfisError::InvalidData(format!(
                "row {}, output is not finite",
                k + 1
            )));
        }
        Ok(())
    }

    /// Number of rows (samples).
    pub fn rows(&self) -> usize {
        self.y.len()
    }

    /// [min, max] of each input column (input units); empty without inputs.
    pub fn input_ranges(&self) -> Vec<[f64; 2]> {
        let n = self.n_inputs();
        if n == 0 {
            return Vec::new();
        }
        let mut r = vec![[f64::INFINITY, f64::NEG_INFINITY]; n];
        for row in self.x.chunks_exact(n) {
            for (rk, &v) in r.iter_mut().zip(row) {
                rk[0] = rk[0].min(v);
                rk[1] = rk[1].max(v);
            }
        }
        r
    }

    /// [min, max] of the outputs.
    pub fn output_range(&self) -> [f64; 2] {
        self.y
            .iter()
            .fold([f64::INFINITY, f64::NEG_INFINITY], |[lo, hi], &v| {
                [lo.min(v), hi.max(v)]
            })
    }
}

/// Read a numeric CSV file. The first row is a header if none of its fields is a
/// number; a first row mixing numbers and text is an error. Empty lines are skipped.
pub fn read_csv(path: &Path) -> Result<Dataset> {
    parse_csv(&read_text(path)?, path)
}

/// The whole text of `path`, or the I/O error naming it.
pub(crate) fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).map_err(|source| AnfisError::Io {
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
                names = Some(rec.iter().map(str::to_string).collect());
                continue;
            }
            if let Some(c) = numeric.iter().position(|ok| !ok) {
                return Err(err(
                    line,
                    Some(c + 1),
                    format!(
                        "'{}' is not a number (a header row must have no numbers)",
                        &rec[c]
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
            let v: f64 = f
                .parse()
                .map_err(|_| err(line, Some(c + 1), format!("'{f}' is not a number")))?;
            if !v.is_finite() {
                return Err(err(line, Some(c + 1), format!("'{f}' is not finite")));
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
