//! The internal input scaling the consequents' least squares is formed in, and the normal
//! equations it yields (formed by `lsq.rs` for a grid, `lsq_list.rs` for a rule list;
//! solved by `solve.rs`).

use super::model::Model;
use faer::Mat;

/// Internal affine scaling of the inputs, x' = (x - centre) / half.
#[derive(Debug, Clone)]
pub(crate) struct Scaling {
    /// Per input: the midpoint of its range (input units).
    pub centre: Vec<f64>,
    /// Per input: half its range (input units; 1 for a zero-width range).
    pub half: Vec<f64>,
}

impl Scaling {
    /// From the model's input ranges (the training data's ranges), for the inputs its
    /// rule outputs regress on (all for linear outputs, none for constant ones).
    pub(crate) fn from_model(model: &Model) -> Scaling {
        let regressed = &model.inputs[..model.regressors()];
        let centre = regressed.iter().map(|v| 0.5 * (v.range[0] + v.range[1]));
        let half = regressed.iter().map(|v| {
            let h = 0.5 * (v.range[1] - v.range[0]);
            if h > 0.0 { h } else { 1.0 }
        });
        Scaling {
            centre: centre.collect(),
            half: half.collect(),
        }
    }

    /// No scaling (x' = x).
    #[cfg(test)]
    pub(crate) fn identity(n: usize) -> Scaling {
        Scaling {
            centre: vec![0.0; n],
            half: vec![1.0; n],
        }
    }

    /// Map consequents solved in scaled coordinates back to input units.
    // The index loop mirrors c_k / half_k and the shift sum more clearly than a zip.
    #[allow(clippy::needless_range_loop)]
    pub(crate) fn unscale(&self, theta: &mut [f64]) {
        let n = self.centre.len();
        for c in theta.chunks_exact_mut(n + 1) {
            let mut shift = 0.0;
            for k in 0..n {
                c[k] /= self.half[k];
                shift += c[k] * self.centre[k];
            }
            c[n] -= shift;
        }
    }
}

/// The normal equations in scaled coordinates: `ata` (full, symmetric) and `aty`.
pub(crate) struct NormalEq {
    /// A^T A, p x p with p = n_rules (regressors + 1), both triangles filled.
    pub ata: Mat<f64>,
    /// A^T y, p values.
    pub aty: Vec<f64>,
    /// The input scaling A was formed in.
    pub scaling: Scaling,
}
