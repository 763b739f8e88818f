//! Evaluation of a model: MF grades, firing strengths (product AND: a Kronecker product
//! in the grid's rule order, or rule by rule for a list), normalisation and the weighted rule outputs, for one row
//! or a batch; [`Evaluator`] for row-after-row use without allocation.

use super::error::{AnfisError, Result};
use super::kron::kron_into;
use super::model::{Model, Scratch};
use super::rule_base::RuleBase;
use super::rules::list_firing;

impl Model {
    pub(crate) fn scratch(&self) -> Scratch {
        Scratch {
            mu: vec![0.0; self.inputs.iter().map(|v| v.mfs.len()).sum()],
            w: vec![0.0; self.n_rules()],
        }
    }

    /// Grades of all MFs at `x` into `s.mu`, then firing strengths into `s.w`
    /// ([`firing_from_grades`]). Returns the total firing.
    #[inline]
    pub(crate) fn fire(&self, x: &[f64], s: &mut Scratch) -> f64 {
        let mut off = 0;
        for (v, &xi) in self.inputs.iter().zip(x) {
            for (slot, mf) in s.mu[off..off + v.mfs.len()].iter_mut().zip(&v.mfs) {
                *slot = mf.eval(xi);
            }
            off += v.mfs.len();
        }
        firing_from_grades(self, &s.mu, &mut s.w)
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

    /// Normalised firing strengths wbar_j at one row (input units), one per rule in grid
    /// order; all zero if no rule fires.
    pub fn firing_strengths(&self, x: &[f64]) -> Result<Vec<f64>> {
        self.check_row(x.len())?;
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
    ///
    /// ```
    /// use anfis_osl::anfis::{MfKind, Model};
    ///
    /// // Two inputs on [0, 1] with 2 gaussmf each: 4 rules, 3 consequents per rule.
    /// let names = ["a".to_string(), "b".to_string()];
    /// let mut m = Model::grid(&names, &[[0.0, 1.0]; 2], &[2, 2], MfKind::Gauss, "y", [0.0, 1.0])?;
    /// // Every rule says y = 2 a - b + 0.5, so the model does too, wherever it is evaluated.
    /// m.set_consequents([2.0, -1.0, 0.5].repeat(4))?;
    /// let y = m.eval(&[0.25, 0.75])?;
    /// assert!((y - 0.25).abs() < 1e-12);
    /// // The normalised firing strengths sum to 1; the row nearest (0, 1) fires rule 2 most.
    /// let w = m.firing_strengths(&[0.0, 1.0])?;
    /// assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-12);
    /// assert!(w[1] > 0.5);
    /// assert!(m.eval(&[0.5]).is_err(), "a row of the wrong length is an error");
    /// # Ok::<(), anfis_osl::anfis::AnfisError>(())
    /// ```
    pub fn eval(&self, x: &[f64]) -> Result<f64> {
        self.check_row(x.len())?;
        let mut s = self.scratch();
        let total = self.fire(x, &mut s);
        Ok(self.output_from(x, &s.w, total))
    }

    /// Outputs for many rows, `x` row-major with `n_inputs` columns (input units in,
    /// output units out), one per row.
    pub fn eval_batch(&self, x: &[f64]) -> Result<Vec<f64>> {
        self.check_shape()?;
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

    /// A consistent shape and a row of `len` inputs.
    fn check_row(&self, len: usize) -> Result<()> {
        self.check_shape()?;
        self.check_len(len)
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
    /// Whether the model's shape was consistent (checked once: the model is borrowed).
    shape_ok: bool,
}

impl<'m> Evaluator<'m> {
    /// An evaluator of `model` with its work buffers allocated once.
    pub fn new(model: &'m Model) -> Evaluator<'m> {
        let shape_ok = model.check_shape().is_ok();
        Evaluator {
            model,
            scratch: if shape_ok {
                model.scratch()
            } else {
                Scratch {
                    mu: Vec::new(),
                    w: Vec::new(),
                }
            },
            shape_ok,
        }
    }

    /// Same as [`Model::eval`], reusing the work buffers.
    pub fn eval(&mut self, x: &[f64]) -> Result<f64> {
        if !self.shape_ok {
            self.model.check_shape()?;
        }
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
fn rule_output(c: &[f64], x: &[f64]) -> f64 {
    let n = x.len();
    let mut f = c[n];
    for k in 0..n {
        f += c[k] * x[k];
    }
    f
}

/// Firing strengths from the grades `mu` (input by input) into `w`, in rule order; returns
/// the sum of `w`. A grid's are w = mu_1 (x) mu_2 (x) ... (x) mu_n (last input fastest: the
/// rule order); a list's are formed rule by rule.
#[inline]
pub(crate) fn firing_from_grades(model: &Model, mu: &[f64], w: &mut [f64]) -> f64 {
    if let RuleBase::List(t) = &model.rules {
        return list_firing(t, &model.inputs, mu, w);
    }
    let mut end = mu.len();
    let last_input_first = model.inputs.iter().rev().map(move |v| {
        let m = v.mfs.len();
        end -= m;
        &mu[end..end + m]
    });
    let len = kron_into(last_input_first, 1.0, w);
    w[..len].iter().sum()
}
