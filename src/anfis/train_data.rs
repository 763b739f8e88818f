//! What training takes: the inputs row-major and the outputs, split apart so the engine reads
//! contiguous input rows. A [`Dataset`](super::Dataset) (a file's table) gives one through
//! [`Dataset::into_train_data`](super::Dataset::into_train_data).

use super::error::{AnfisError, Result};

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
