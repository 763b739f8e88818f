//! The Sugeno model: inputs with their MFs, the rules (the full grid in MATLAB genfis
//! order, or a list: `rules.rs`), constant or linear consequents; grid-partition
//! initialisation, parameter access and validation. Evaluation is in `eval.rs`.

use super::error::{AnfisError, Result, invalid_model};
use super::mf::{Mf, MfKind, grid_mfs};
use super::output::OutputKind;
use super::rule_base::RuleBase;
use serde::{Deserialize, Serialize};

/// One input variable: name, range of the training data (input units) and its MFs.
#[derive(Debug, Clone, PartialEq)]
pub struct InputVar {
    /// Name of the input (a CSV header, `x1`, ...).
    pub name: String,
    /// [min, max] of the training data for this input (input units).
    pub range: [f64; 2],
    /// Its membership functions, in order (all of one kind).
    pub mfs: Vec<Mf>,
    /// One label per MF (MATLAB's default `in1mf1`, ... when not given).
    pub labels: Vec<String>,
}

/// How a model was trained (stored in the model file).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrainingMeta {
    /// "hybrid" or "backprop".
    pub method: String,
    /// Epochs whose RMSE was computed.
    pub epochs_run: usize,
    /// 1-based epoch whose parameters this model holds.
    pub best_epoch: usize,
    /// Step size of the first epoch (premise parameter units).
    pub initial_step: f64,
    /// Step size after the last epoch's step-size update.
    pub final_step: f64,
    /// Training RMSE per epoch (output units).
    pub rmse_train: Vec<f64>,
    /// Checking RMSE per epoch; empty without checking data.
    pub rmse_check: Vec<f64>,
    /// Why training stopped: "epochs", "error_goal" or "cancelled".
    pub stop_reason: String,
}

/// A Sugeno ANFIS: product AND over its rules, weighted-average output.
///
/// With a grid rule base, rule r corresponds to the MF tuple of MATLAB's genfis grid
/// order: the last input varies fastest (rule 0 = (0,..,0), rule 1 = (0,..,0,1), ...;
/// 0-based here, 1-based in the file); a rule list ([`RuleBase::List`], genfis from
/// clusters) names each rule's MFs. Consequents of rule r are `[a_1 .. a_n, const]` (output units
/// per input unit, and output units), so f_r(x) = a . x + const.
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    /// Name of the system (written to .fis files).
    pub name: String,
    /// The inputs in order, each with its MFs.
    pub inputs: Vec<InputVar>,
    /// Name of the output.
    pub output_name: String,
    /// [min, max] of the training outputs; the midpoint is the output when no rule fires.
    pub output_range: [f64; 2],
    /// Constant (zero-order) or linear (first-order) rule outputs.
    pub output: OutputKind,
    /// The rules: the grid of every MF combination, or a list ([`Model::rule_base`]).
    pub(crate) rules: RuleBase,
    /// n_rules x (n_inputs + 1), row-major; a constant model's slopes are 0.
    pub(crate) consequents: Vec<f64>,
    /// How the model was trained; `None` for a model not (yet) trained or imported.
    pub training: Option<TrainingMeta>,
    /// Navigation metadata: a tag the navigation layer gives the model's navigator (what it
    /// runs besides the model) and interprets (`nav::anfis`); the engine only stores it, in
    /// the model file's `finder` field. `None`: no tag.
    pub navigator: Option<String>,
}

/// Per-row work buffers for evaluation (reused to avoid allocation per row).
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    /// Grades of every MF, input by input.
    pub mu: Vec<f64>,
    /// Firing strengths (unnormalised), one per rule.
    pub w: Vec<f64>,
}

impl Model {
    /// Grid-partition initialisation (MATLAB genfis1's `genparam`, per family; see
    /// docs/anfis.md): for input i with m MFs, centres linspace(min_i, max_i, m); gaussmf
    /// sigma = (max-min)/(2(m-1)sqrt(2 ln 2)) so that neighbours cross at 0.5; gbellmf
    /// a = (max-min)/(2(m-1)), b = 2; trimf, trapmf, ... as genparam places them. With
    /// m = 1 the single MF is centred at the midpoint (our choice; its firing strength
    /// normalises to 1 anyway). Consequents start at 0.
    pub fn grid(
        names: &[String],
        ranges: &[[f64; 2]],
        mfs: &[usize],
        kind: MfKind,
        output_name: &str,
        output_range: [f64; 2],
    ) -> Result<Model> {
        if names.len() != ranges.len() || names.len() != mfs.len() || names.is_empty() {
            return Err(invalid_model(
                "inputs",
                format!(
                    "{} names, {} ranges and {} MF counts given; need the same non-zero number",
                    names.len(),
                    ranges.len(),
                    mfs.len()
                ),
            ));
        }
        let mut inputs = Vec::with_capacity(names.len());
        for (i, ((name, &[lo, hi]), &m)) in names.iter().zip(ranges).zip(mfs).enumerate() {
            if m == 0 {
                return Err(invalid_model(format!("inputs[{i}]"), "needs at least 1 MF"));
            }
            if !(lo.is_finite() && hi.is_finite()) || lo > hi {
                return Err(invalid_model(
                    format!("inputs[{i}].range"),
                    format!("[{lo}, {hi}] is not a finite range"),
                ));
            }
            if hi == lo {
                return Err(AnfisError::DegenerateInput {
                    column: i + 1,
                    name: name.clone(),
                    value: lo,
                });
            }
            let list = grid_mfs(kind, lo, hi, m);
            inputs.push(InputVar {
                name: name.clone(),
                range: [lo, hi],
                labels: (1..=m).map(|a| format!("in{}mf{a}", i + 1)).collect(),
                mfs: list,
            });
        }
        let n_cons = checked_rules(mfs)
            .and_then(|r| r.checked_mul(names.len() + 1))
            .ok_or_else(|| {
                invalid_model(
                    "inputs",
                    format!("the grid of {mfs:?} MFs has too many rules"),
                )
            })?;
        Ok(Model {
            name: "anfis".to_string(),
            inputs,
            output_name: output_name.to_string(),
            output_range,
            output: OutputKind::Linear,
            rules: RuleBase::Grid,
            consequents: vec![0.0; n_cons],
            training: None,
            navigator: None,
        })
    }

    /// Number of inputs.
    pub fn n_inputs(&self) -> usize {
        self.inputs.len()
    }

    /// The same model with constant or linear rule outputs; to constant, the slopes are
    /// dropped (set to 0).
    pub fn with_output(mut self, output: OutputKind) -> Model {
        self.output = output;
        if output == OutputKind::Constant {
            let n = self.n_inputs();
            for c in self.consequents.chunks_exact_mut(n + 1) {
                c[..n].fill(0.0);
            }
        }
        self
    }

    /// Regressors of the inputs per rule output: n (linear) or 0 (constant); each rule
    /// has this many + 1 free consequents.
    pub fn regressors(&self) -> usize {
        self.output.regressors(self.n_inputs())
    }

    /// Number of MFs of each input.
    pub fn mf_counts(&self) -> Vec<usize> {
        self.inputs.iter().map(|v| v.mfs.len()).collect()
    }

    /// Number of premise parameters (all MF parameters).
    pub fn n_premise_params(&self) -> usize {
        self.inputs
            .iter()
            .flat_map(|v| v.mfs.iter())
            .map(|mf| mf.kind().n_params())
            .sum()
    }

    /// All premise parameters: inputs in order, MFs in order, MATLAB parameter order
    /// (gaussmf `[sigma c]`, gbellmf `[a b c]`, trimf `[a b c]`, ...).
    pub fn premise_params(&self) -> Vec<f64> {
        self.inputs
            .iter()
            .flat_map(|v| v.mfs.iter())
            .flat_map(|mf| mf.params())
            .collect()
    }

    /// Replace all premise parameters (layout of `premise_params`); each MF's constraints
    /// (finite, widths > 0, ordered breakpoints) must hold.
    pub fn set_premise_params(&mut self, p: &[f64]) -> Result<()> {
        if p.len() != self.n_premise_params() {
            return Err(invalid_model(
                "premise parameters",
                format!(
                    "{} values given, {} needed",
                    p.len(),
                    self.n_premise_params()
                ),
            ));
        }
        let mut off = 0;
        for (i, v) in self.inputs.iter_mut().enumerate() {
            for (a, mf) in v.mfs.iter_mut().enumerate() {
                let np = mf.kind().n_params();
                let new = Mf::from_params(mf.kind(), &p[off..off + np]);
                match new.map(|m| (m, m.check())) {
                    Some((m, None)) => *mf = m,
                    Some((_, Some((k, message)))) => {
                        return Err(invalid_model(
                            format!("inputs[{i}].mfs[{a}].params[{k}]"),
                            message,
                        ));
                    }
                    None => {
                        return Err(invalid_model(
                            format!("inputs[{i}].mfs[{a}].params"),
                            format!("{np} values needed"),
                        ));
                    }
                }
                off += np;
            }
        }
        Ok(())
    }

    /// All consequents, n_rules x (n_inputs + 1), row-major: `[a_1 .. a_n, const]` per rule.
    pub fn consequents(&self) -> &[f64] {
        &self.consequents
    }

    /// Replace the consequents (length must be n_rules * (n_inputs + 1), all finite).
    pub fn set_consequents(&mut self, c: Vec<f64>) -> Result<()> {
        let want = self.n_rules().saturating_mul(self.n_inputs() + 1);
        if c.len() != want {
            return Err(invalid_model(
                "consequents",
                format!("{} values given, {want} needed", c.len()),
            ));
        }
        if let Some(k) = c.iter().position(|v| !v.is_finite()) {
            return Err(invalid_model(format!("consequents[{k}]"), "not finite"));
        }
        check_constant(self.output, self.n_inputs(), &c)?;
        self.consequents = c;
        Ok(())
    }

    /// Check every shape and value: at least one input, one MF per input, labels per MF,
    /// finite parameters, positive widths, ordered breakpoints, finite ranges, consequent
    /// count.
    pub fn validate(&self) -> Result<()> {
        if self.inputs.is_empty() {
            return Err(invalid_model("inputs", "no inputs"));
        }
        for (i, v) in self.inputs.iter().enumerate() {
            let mut kind = None;
            if v.mfs.is_empty() {
                return Err(invalid_model(format!("inputs[{i}].mfs"), "no MFs"));
            }
            if v.labels.len() != v.mfs.len() {
                return Err(invalid_model(
                    format!("inputs[{i}].labels"),
                    format!("{} labels for {} MFs", v.labels.len(), v.mfs.len()),
                ));
            }
            if !v.range.iter().all(|x| x.is_finite()) || v.range[0] > v.range[1] {
                return Err(invalid_model(
                    format!("inputs[{i}].range"),
                    "must be finite with min <= max",
                ));
            }
            for (a, mf) in v.mfs.iter().enumerate() {
                if *kind.get_or_insert(mf.kind()) != mf.kind() {
                    return Err(invalid_model(
                        format!("inputs[{i}].mfs[{a}]"),
                        "all MFs of an input must be of one type",
                    ));
                }
                if let Some((k, message)) = mf.check() {
                    return Err(invalid_model(
                        format!("inputs[{i}].mfs[{a}].params[{k}]"),
                        message,
                    ));
                }
            }
        }
        if !self.output_range.iter().all(|x| x.is_finite()) {
            return Err(invalid_model("output.range", "not finite"));
        }
        self.check_consequent_count()?;
        self.check_distinct_rules()?;
        if let Some(k) = self.consequents.iter().position(|v| !v.is_finite()) {
            return Err(invalid_model(format!("consequents[{k}]"), "not finite"));
        }
        check_constant(self.output, self.n_inputs(), &self.consequents)
    }

    /// The shape evaluation relies on (inputs, MFs per input, rule and consequent counts),
    /// checked in O(n_inputs) (O(rules x inputs) for a rule list): the fields are public, so a model changed in memory may
    /// have lost it, and evaluating it must be an error rather than a panic.
    pub(crate) fn check_shape(&self) -> Result<()> {
        if self.inputs.is_empty() {
            return Err(invalid_model("inputs", "no inputs"));
        }
        if let Some(i) = self.inputs.iter().position(|v| v.mfs.is_empty()) {
            return Err(invalid_model(format!("inputs[{i}].mfs"), "no MFs"));
        }
        self.check_consequent_count()
    }

    /// The rules are sound (a grid's count fits in a `usize`, a list's indices name MFs)
    /// and there are (n_inputs + 1) consequents per rule.
    fn check_consequent_count(&self) -> Result<()> {
        self.check_rules()?;
        let rules = match self.rules {
            RuleBase::Grid => checked_rules(&self.mf_counts()),
            RuleBase::List(_) => Some(self.n_rules()),
        };
        let want = rules
            .and_then(|r| r.checked_mul(self.n_inputs() + 1))
            .ok_or_else(|| {
                invalid_model(
                    "inputs",
                    format!("the grid of {:?} MFs has too many rules", self.mf_counts()),
                )
            })?;
        if self.consequents.len() != want {
            return Err(invalid_model(
                "consequents",
                format!("{} values, {want} needed", self.consequents.len()),
            ));
        }
        Ok(())
    }
}

/// The number of rules of a grid of `mfs` MFs per input, `None` if it overflows.
pub(crate) fn checked_rules(mfs: &[usize]) -> Option<usize> {
    mfs.iter().try_fold(1usize, |acc, &m| acc.checked_mul(m))
}

/// A constant-output model's slopes are all 0 (the layout keeps n + 1 values per rule).
fn check_constant(output: OutputKind, n: usize, c: &[f64]) -> Result<()> {
    if output == OutputKind::Linear {
        return Ok(());
    }
    for (j, rule) in c.chunks_exact(n + 1).enumerate() {
        if let Some(k) = rule[..n].iter().position(|v| *v != 0.0) {
            return Err(invalid_model(
                format!("consequents[{j}][{k}]"),
                format!("{}: a constant-output rule has no slopes", rule[k]),
            ));
        }
    }
    Ok(())
}
