//! Evaluation of a model: MF grades, firing strengths by a Kronecker product (product
//! AND, rule order of the grid), normalisation and the weighted rule outputs, for one row
//! or a batch.

use super::error::{AnfisError, Result};
use super::model::{InputVar, Model, Scratch};

impl Model {
    pub(crate) fn scratch(&self) -> Scratch {
        Scratch {
            mu: vec![0.0; self.inputs.iter().map(|v| v.mfs.len()).sum()],
            w: vec![0.0; self.n_rules()],
        }
    }

    /// Grades of all MFs at `x` into `s.mu`, then firing strengths into `s.w` by a
    /// Kronecker product (last input fastest = rule order). Returns the total firing.
    #[inline]
    pub(crate) fn fire(&self, x: &[f64], s: &mut Scratch) -> f64 {
        let mut off = 0;
        for (v, &xi) in self.inputs.iter().zip(x) {
            for (slot, mf) in s.mu[off..off + v.mfs.len()].iter_mut().zip(&v.mfs) {
                *slot = mf.eval(xi);
            }
            off += v.mfs.len();
        }
        kron_expand(&self.inputs, &s.mu, &mut s.w)
    }

    /// Output for a row whose firing strengths are in `w` with total `total`.
    #[inline]
    pub(crate) fn output_from(&self, x: &[f64], w: &[f64], total: f64) -> f64 {
        if !fires(total) {
            return 0.5 * (self.output_range[0] + self.output_range[1]);
        }
        let n1 = self.n_inputs() + 1;
        let mut acc = 0.0;
        for (wj, cj) in w.iter().zip(self.consequents.chunks_exact(n1)) {
            acc += wj * rule_output(cj, x);
        }
        acc / total
    }

    /// Normalised firing strengths at one row (all zero if no rule fires).
    pub fn firing_strengths(&self, x: &[f64]) -> Result<Vec<f64>> {
        self.check_len(x.len())?;
        let mut s = self.scratch();
        let total = self.fire(x, &mut s);
        if total > 0.0 {
            s.w.iter_mut().for_each(|w| *w /= total);
        } else {
            s.w.iter_mut().for_each(|w| *w = 0.0);
        }
        Ok(s.w)
    }

    /// Output for one input row (input units in, output units out). When no rule fires
    /// (all grades underflow) the output is the midpoint of the output range, as
    /// MATLAB's evalfis does.
    pub fn eval(&self, x: &[f64]) -> Result<f64> {
        self.check_len(x.len())?;
        let mut s = self.scratch();
        let total = self.fire(x, &mut s);
        Ok(self.output_from(x, &s.w, total))
    }

    /// Outputs for many rows, `x` row-major with n_inputs columns.
    pub fn eval_batch(&self, x: &[f64]) -> Result<Vec<f64>> {
        let n = self.n_inputs();
        if !x.len().is_multiple_of(n) {
            return Err(AnfisError::InvalidData(format!(
                "{} values is not a whole number of rows of {n} inputs",
                x.len()
            )));
        }
        let mut s = self.scratch();
        Ok(x.chunks_exact(n)
            .map(|row| {
                let total = self.fire(row, &mut s);
                self.output_from(row, &s.w, total)
            })
            .collect())
    }

    fn check_len(&self, len: usize) -> Result<()> {
        if len != self.n_inputs() {
            return Err(AnfisError::InvalidData(format!(
                "row has {len} inputs, the model takes {}",
                self.n_inputs()
            )));
        }
        Ok(())
    }
}

/// Evaluates one model row after row without allocating (for a control loop).
#[derive(Debug, Clone)]
pub struct Evaluator<'m> {
    model: &'m Model,
    scratch: Scratch,
}

impl<'m> Evaluator<'m> {
    pub fn new(model: &'m Model) -> Evaluator<'m> {
        Evaluator {
            model,
            scratch: model.scratch(),
        }
    }

    /// Same as `Model::eval`, reusing the work buffers.
    pub fn eval(&mut self, x: &[f64]) -> Result<f64> {
        self.model.check_len(x.len())?;
        let total = self.model.fire(x, &mut self.scratch);
        Ok(self.model.output_from(x, &self.scratch.w, total))
    }
}

/// Whether a row's total firing strength allows normalisation (false for 0 and NaN).
#[inline]
pub(crate) fn fires(total: f64) -> bool {
    total > 0.0
}

/// f(x) = a . x + const for one rule's consequents `c = [a_1 .. a_n, const]`.
#[inline]
pub(crate) fn rule_output(c: &[f64], x: &[f64]) -> f64 {
    let n = x.len();
    let mut f = c[n];
    for k in 0..n {
        f += c[k] * x[k];
    }
    f
}

/// w = mu_1 (x) mu_2 (x) ... (x) mu_n (Kronecker product, last input fastest), computed
/// in place in `w`; returns the sum of `w`. Built from the last input backwards so that
/// the inner loops run over contiguous blocks (vectorisable).
#[inline]
pub(crate) fn kron_expand(inputs: &[InputVar], mu: &[f64], w: &mut [f64]) -> f64 {
    w[0] = 1.0;
    let mut len = 1;
    let mut off = mu.len();
    for v in inputs.iter().rev() {
        let m = v.mfs.len();
        off -= m;
        let g = &mu[off..off + m];
        let (head, tail) = w.split_at_mut(len);
        for a in 1..m {
            for (t, h) in tail[(a - 1) * len..a * len].iter_mut().zip(head.iter()) {
                *t = h * g[a];
            }
        }
        head.iter_mut().for_each(|h| *h *= g[0]);
        len *= m;
    }
    w[..len].iter().sum()
}
