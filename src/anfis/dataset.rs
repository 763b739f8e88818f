//! The numeric data set: named columns, rows of numbers, the last column the output. One type
//! for what `generate` and `fuse` write, the dashboard generates and `train` reads: it is read
//! by [`read_csv`](super::read_csv), written by [`Dataset::write_csv`] (a header of the column
//! names, then every value in shortest round-trip form), concatenated, split into training and
//! checking rows, and summarised by its column ranges.

use std::fmt::Display;
use std::io::Write;
use std::path::Path;

use super::error::{AnfisError, Result};
use super::train_data::TrainData;

/// A numeric table, row-major: `names.len() == cols` and `values.len()` a multiple of `cols`
/// (what [`Dataset::new`] and the CSV reader build).
#[derive(Debug, Clone, PartialEq)]
pub struct Dataset {
    /// Column names: the header row, or `x1 .. x(n-1), y` without one.
    pub names: Vec<String>,
    /// Whether the file had a header row (a set built in memory has its names).
    pub had_header: bool,
    /// Number of columns of every row.
    pub cols: usize,
    /// rows x cols, row-major.
    pub values: Vec<f64>,
}

impl Dataset {
    /// A set of the columns `names` holding `values` (row-major); refused when there are no
    /// columns or the values do not make whole rows.
    pub fn new(names: Vec<String>, values: Vec<f64>) -> Result<Dataset> {
        let cols = names.len();
        if cols == 0 || !values.len().is_multiple_of(cols) {
            return Err(AnfisError::InvalidData(format!(
                "{} values do not make rows of {cols} columns",
                values.len()
            )));
        }
        Ok(Dataset {
            names,
            had_header: true,
            cols,
            values,
        })
    }

    /// The same rows as a data set (the input names, then the output name).
    pub fn from_train_data(d: &TrainData) -> Dataset {
        let mut names = d.input_names.clone();
        names.push(d.output_name.clone());
        let n = d.n_inputs();
        let mut values = Vec::with_capacity(d.x.len() + d.y.len());
        for (row, &y) in d.x.chunks_exact(n.max(1)).zip(&d.y) {
            values.extend_from_slice(row);
            values.push(y);
        }
        Dataset {
            cols: names.len(),
            names,
            had_header: true,
            values,
        }
    }

    /// Number of data rows (the header not counted).
    pub fn rows(&self) -> usize {
        self.values.len().checked_div(self.cols).unwrap_or(0)
    }

    /// Whether the set has no rows.
    pub fn is_empty(&self) -> bool {
        self.rows() == 0
    }

    /// Row `r` (all columns).
    ///
    /// # Panics
    ///
    /// If `r >= self.rows()`, like slice indexing.
    pub fn row(&self, r: usize) -> &[f64] {
        &self.values[r * self.cols..(r + 1) * self.cols]
    }

    /// Every row, in order.
    pub fn iter_rows(&self) -> impl Iterator<Item = &[f64]> {
        self.values.chunks_exact(self.cols.max(1))
    }

    /// [min, max] of every column (the paper's Table II "universe of discourse"); infinite
    /// bounds for a set without rows.
    pub fn column_ranges(&self) -> Vec<[f64; 2]> {
        let mut r = vec![[f64::INFINITY, f64::NEG_INFINITY]; self.cols];
        for row in self.iter_rows() {
            for (rk, &v) in r.iter_mut().zip(row) {
                rk[0] = rk[0].min(v);
                rk[1] = rk[1].max(v);
            }
        }
        r
    }

    /// Writes the set as CSV: a header of the column names (whether or not the file it came
    /// from had one; a name that begins like a formula guarded, `base::csv_text`), then one
    /// line per row, each value in shortest round-trip form.
    pub fn write_csv<W: Write>(&self, w: W) -> std::io::Result<()> {
        let mut out = crate::base::csv_text::writer(w);
        out.write_record(
            self.names
                .iter()
                .map(|n| crate::base::csv_text::guard(n).into_owned()),
        )?;
        for row in self.iter_rows() {
            out.write_record(row.iter().map(f64::to_string))?;
        }
        out.flush()
    }

    /// Writes the set as CSV ([`Dataset::write_csv`]) to `path` atomically.
    pub fn save_csv(&self, path: &Path) -> Result<()> {
        crate::base::write_atomic(path, |w| self.write_csv(w)).map_err(|source| AnfisError::Io {
            path: path.to_path_buf(),
            source,
        })
    }

    /// Appends `other`'s rows; refused unless it has the same columns.
    pub fn append(&mut self, other: &Dataset) -> Result<()> {
        self.check_columns("this set", other, "the appended set")?;
        self.values.extend_from_slice(&other.values);
        Ok(())
    }

    /// The sets one after another (the first's header), each named by its label in an error:
    /// refused unless every set has the first's columns, or when there is none.
    pub fn concat<N: Display>(sets: impl IntoIterator<Item = (N, Dataset)>) -> Result<Dataset> {
        let mut sets = sets.into_iter();
        let Some((first_name, mut all)) = sets.next() else {
            return Err(AnfisError::InvalidData(
                "no data sets to concatenate".into(),
            ));
        };
        let first_name = first_name.to_string();
        for (name, d) in sets {
            all.check_columns(&first_name, &d, &name.to_string())?;
            all.values.extend_from_slice(&d.values);
        }
        Ok(all)
    }

    fn check_columns(&self, name: &str, other: &Dataset, other_name: &str) -> Result<()> {
        if other.names == self.names {
            return Ok(());
        }
        Err(AnfisError::ColumnsDiffer {
            set: other_name.to_string(),
            columns: other.names.join(","),
            first: name.to_string(),
            expected: self.names.join(","),
        })
    }

    /// Splits the rows: every `k`-th (rows k-1, 2k-1, ...) to the second set (checking data),
    /// the rest to the first (training data), both in order. With `k` = 1 every row is
    /// checking data; `k` = 0 is refused.
    pub fn split_every(&self, k: usize) -> Result<(Dataset, Dataset)> {
        if k == 0 {
            return Err(AnfisError::InvalidData(
                "a checking split takes every k-th row: k must be at least 1".into(),
            ));
        }
        let (mut train, mut check) = (self.clone_header(), self.clone_header());
        for (i, row) in self.iter_rows().enumerate() {
            let side = if i % k == k - 1 {
                &mut check
            } else {
                &mut train
            };
            side.values.extend_from_slice(row);
        }
        Ok((train, check))
    }

    /// The same columns, no rows.
    fn clone_header(&self) -> Dataset {
        Dataset {
            names: self.names.clone(),
            had_header: self.had_header,
            cols: self.cols,
            values: Vec::new(),
        }
    }

    /// Split into inputs (all columns but the last) and output (the last column), checked
    /// ([`TrainData::validate`]).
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
        let d = TrainData {
            input_names: names,
            output_name,
            x,
            y,
        };
        d.validate()?;
        Ok(d)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn set(names: &[&str], values: &[f64]) -> Dataset {
        Dataset::new(
            names.iter().map(|s| s.to_string()).collect(),
            values.to_vec(),
        )
        .unwrap()
    }

    #[test]
    fn writes_a_header_and_round_trip_values() {
        let d = set(&["a", "y"], &[0.1, 2.0, -3.5, 0.30000000000000004]);
        let mut out = Vec::new();
        d.write_csv(&mut out).unwrap();
        assert_eq!(
            String::from_utf8(out).unwrap(),
            "a,y\n0.1,2\n-3.5,0.30000000000000004\n"
        );
    }

    #[test]
    fn concat_and_split_keep_the_rows_in_order() {
        let a = set(&["a", "y"], &[1.0, 2.0, 3.0, 4.0]);
        let b = set(&["a", "y"], &[5.0, 6.0]);
        let all = Dataset::concat([("a.csv", a.clone()), ("b.csv", b)]).unwrap();
        assert_eq!(all.values, [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        assert_eq!(all.column_ranges(), [[1.0, 5.0], [2.0, 6.0]]);
        let (t, c) = all.split_every(3).unwrap();
        assert_eq!(
            (t.values, c.values),
            (vec![1.0, 2.0, 3.0, 4.0], vec![5.0, 6.0])
        );
        let e = Dataset::concat([
            ("a.csv", a.clone()),
            ("c.csv", set(&["b", "y"], &[1.0, 2.0])),
        ])
        .unwrap_err()
        .to_string();
        assert_eq!(e, "c.csv: columns b,y differ from a.csv's a,y");
        let mut x = a.clone();
        assert!(x.append(&set(&["a"], &[1.0])).is_err());
        x.append(&a).unwrap();
        assert_eq!(x.rows(), 4);
        assert!(a.split_every(0).is_err());
        assert!(Dataset::new(vec!["a".into(), "y".into()], vec![1.0]).is_err());
    }

    #[test]
    fn train_data_round_trips() {
        let d = set(&["a", "b", "out"], &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let t = d.clone().into_train_data().unwrap();
        assert_eq!(
            (t.x.as_slice(), t.y.as_slice()),
            (&[1.0, 2.0, 4.0, 5.0][..], &[3.0, 6.0][..])
        );
        assert_eq!(Dataset::from_train_data(&t), d);
    }
}
