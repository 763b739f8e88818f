//! The model's methods on its rule base (`rule_base.rs`): counting, listing and checking
//! the rules, replacing them, and the firing strengths of a rule list.

use super::error::{Result, invalid_model};
use super::model::{InputVar, Model, checked_rules};
use super::rule_base::RuleBase;
use std::collections::HashMap;

impl Model {
    /// The model's rules: the full grid or a list.
    pub fn rule_base(&self) -> &RuleBase {
        &self.rules
    }

    /// Number of rules: the product of the MF counts for a grid, the list's length otherwise.
    pub fn n_rules(&self) -> usize {
        match &self.rules {
            // Saturating: a grid too large to count (only in a model that fails `validate`)
            // must not overflow here.
            RuleBase::Grid => self
                .inputs
                .iter()
                .fold(1usize, |acc, v| acc.saturating_mul(v.mfs.len())),
            RuleBase::List(t) => t.len().checked_div(self.n_inputs()).unwrap_or(0),
        }
    }

    /// 0-based MF index of every input for rule `r` (for a grid, last input fastest); `r` is
    /// taken modulo the number of rules.
    pub fn rule(&self, r: usize) -> Vec<usize> {
        let n = self.n_inputs();
        match &self.rules {
            RuleBase::List(t) if !t.is_empty() && n > 0 => {
                let r = r % (t.len() / n).max(1);
                t[r * n..(r + 1) * n].to_vec()
            }
            _ => {
                let mut r = r;
                let mut t = vec![0; n];
                for (i, v) in self.inputs.iter().enumerate().rev() {
                    // An input without MFs (an invalid model) gives index 0 rather than a panic.
                    let m = v.mfs.len().max(1);
                    t[i] = r % m;
                    r /= m;
                }
                t
            }
        }
    }

    /// The same inputs with the rules `rules` (per rule, the 0-based MF index of every
    /// input) and zero consequents; a list that is the grid in grid order becomes
    /// [`RuleBase::Grid`]. Errors name the rule and input at fault.
    pub fn with_rules(mut self, rules: &[Vec<usize>]) -> Result<Model> {
        let n = self.n_inputs();
        let flat: Vec<usize> = rules.iter().flatten().copied().collect();
        if let Some(j) = rules.iter().position(|r| r.len() != n) {
            return Err(invalid_model(
                format!("rules[{j}]"),
                format!("{} MF indices for {n} inputs", rules[j].len()),
            ));
        }
        self.rules = RuleBase::List(flat);
        self.check_rules()?;
        self.check_distinct_rules()?;
        if self.is_grid_order() {
            self.rules = RuleBase::Grid;
        }
        self.consequents = vec![0.0; self.n_rules() * (n + 1)];
        Ok(self)
    }

    /// Whether a rule list names every grid rule in grid order.
    fn is_grid_order(&self) -> bool {
        let RuleBase::List(t) = &self.rules else {
            return true;
        };
        let n = self.n_inputs();
        let Some(grid) = checked_rules(&self.mf_counts()) else {
            return false;
        };
        if n == 0 || t.len() != grid.saturating_mul(n) {
            return false;
        }
        let grid_model = Model {
            rules: RuleBase::Grid,
            ..self.clone()
        };
        t.chunks_exact(n)
            .enumerate()
            .all(|(j, r)| r == grid_model.rule(j).as_slice())
    }

    /// A rule list's shape: whole rules, at least one, every index within its input's MFs
    /// (what evaluation relies on; O(rules x inputs)).
    pub(crate) fn check_rules(&self) -> Result<()> {
        let RuleBase::List(t) = &self.rules else {
            return Ok(());
        };
        let n = self.n_inputs();
        if n == 0 || t.is_empty() || !t.len().is_multiple_of(n) {
            return Err(invalid_model(
                "rules",
                format!("{} MF indices do not make rules of {n} inputs", t.len()),
            ));
        }
        for (j, r) in t.chunks_exact(n).enumerate() {
            for (i, (&a, v)) in r.iter().zip(&self.inputs).enumerate() {
                if a >= v.mfs.len() {
                    return Err(invalid_model(
                        format!("rules[{j}][{i}]"),
                        format!("MF {} of input {} which has {}", a + 1, i + 1, v.mfs.len()),
                    ));
                }
            }
        }
        Ok(())
    }

    /// No two listed rules with the same antecedents (a sound list, [`Model::check_rules`]).
    pub(crate) fn check_distinct_rules(&self) -> Result<()> {
        let (RuleBase::List(t), n) = (&self.rules, self.n_inputs()) else {
            return Ok(());
        };
        let mut seen: HashMap<&[usize], usize> = HashMap::new();
        for (j, r) in t.chunks_exact(n.max(1)).enumerate() {
            if let Some(k) = seen.insert(r, j) {
                return Err(invalid_model(
                    format!("rules[{j}]"),
                    format!("the same antecedents as rules[{k}]"),
                ));
            }
        }
        Ok(())
    }
}

/// Firing strengths of a rule list from the grades `mu` (input by input) into `w`:
/// w_j = prod_i mu_{i, t_ji}, the first input first; returns the sum of `w`.
#[inline]
pub(crate) fn list_firing(t: &[usize], inputs: &[InputVar], mu: &[f64], w: &mut [f64]) -> f64 {
    let n = inputs.len();
    let mut total = 0.0;
    for (wj, r) in w.iter_mut().zip(t.chunks_exact(n)) {
        let mut off = 0;
        let mut p = 1.0;
        for (&a, v) in r.iter().zip(inputs) {
            p *= mu[off + a];
            off += v.mfs.len();
        }
        *wj = p;
        total += p;
    }
    total
}
