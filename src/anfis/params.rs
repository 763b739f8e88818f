//! Training parameters and their check, in the manner of linfa: [`TrainParams`] ->
//! [`TrainParams::check`] -> [`ValidParams`], whose `fit` trains (`train.rs`).

use super::error::{AnfisError, Result, invalid_param};
use super::genfis::Genfis;
use super::mf::MfKind;
use super::model::{Model, checked_rules};
use super::output::OutputKind;
use super::train_data::TrainData;
use crate::base::{FieldErrors, Validate};

/// Largest number of consequent parameters trained (A^T A is this squared, in f64,
/// with copies for the ridge and the Cholesky factor: 3 MFs on 6 inputs, 5103
/// consequents, peaked at 1.0 GB).
pub const MAX_CONSEQUENTS: usize = 6000;

/// Largest number of rules a parameter set may ask for (checked before any allocation).
pub const MAX_RULES: usize = 1 << 16;

/// Learning method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// Least squares for the consequents, gradient descent for the premises.
    Hybrid,
    /// Gradient descent for all parameters (consequents start at 0).
    Backprop,
}

impl Method {
    /// Every method, in the order the command line and the dashboard list them.
    pub const ALL: [Method; 2] = [Method::Hybrid, Method::Backprop];

    /// The name stored in model files: `hybrid` or `backprop`.
    pub fn name(self) -> &'static str {
        match self {
            Method::Hybrid => "hybrid",
            Method::Backprop => "backprop",
        }
    }
}

/// Training parameters; defaults are MATLAB's (10 epochs, error goal 0, step 0.01,
/// decrease 0.9, increase 1.1, hybrid) except 2 gaussmf per input.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainParams {
    /// How the initial rules are made: a grid of `mfs` MFs per input (MATLAB's default) or
    /// one rule per cluster.
    pub genfis: Genfis,
    /// MFs per input of a grid: one value for every input, or one per input.
    pub mfs: Vec<usize>,
    /// The MF family of every input.
    pub mf_kind: MfKind,
    /// Maximum number of epochs (at least 1).
    pub epochs: usize,
    /// Stop when the training RMSE is <= this (output units, >= 0).
    pub error_goal: f64,
    /// Initial step size k0: the length of the first normalised gradient step
    /// (premise parameter units, > 0).
    pub initial_step: f64,
    /// Factor applied to the step size by the decrease rule, in (0, 1).
    pub step_decrease: f64,
    /// Factor applied to the step size by the increase rule, > 1.
    pub step_increase: f64,
    /// Hybrid (least squares + gradient) or backprop only.
    pub method: Method,
    /// Constant (zero-order) or linear (first-order) rule outputs, MATLAB's
    /// `OutputMembershipFunctionType`.
    pub output: OutputKind,
}

impl Default for TrainParams {
    fn default() -> Self {
        TrainParams {
            genfis: Genfis::Grid,
            mfs: vec![2],
            mf_kind: MfKind::Gauss,
            epochs: 10,
            error_goal: 0.0,
            initial_step: 0.01,
            step_decrease: 0.9,
            step_increase: 1.1,
            method: Method::Hybrid,
            output: OutputKind::Linear,
        }
    }
}

/// Parameters that passed [`TrainParams::check`]: the only way to train.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidParams(TrainParams);

impl Validate for TrainParams {
    fn validate(&self, e: &mut FieldErrors) {
        let mfs_given = !(self.mfs.is_empty() || self.mfs.contains(&0));
        e.require(mfs_given, "mfs", || "need at least 1 MF per input".into());
        e.require(
            !mfs_given || checked_rules(&self.mfs).is_some_and(|r| r <= MAX_RULES),
            "mfs",
            || "more than 65536 rules".into(),
        );
        match &self.genfis {
            Genfis::Grid => {}
            Genfis::Subclust(o) => e.extend(o.errors(o.radii.len())),
            Genfis::Fcm(o) => o.validate(e),
        }
        e.require(
            self.genfis == Genfis::Grid || self.mf_kind == MfKind::Gauss,
            "mf",
            || {
                format!(
                    "{}: clustering makes gaussmf inputs (genfis's), not {}",
                    self.genfis.name(),
                    self.mf_kind.matlab_name()
                )
            },
        );
        e.require(self.epochs > 0, "epochs", || "must be at least 1".into());
        e.require(
            self.error_goal >= 0.0 && self.error_goal.is_finite(),
            "error_goal",
            || "must be finite and >= 0".into(),
        );
        e.require(
            self.initial_step > 0.0 && self.initial_step.is_finite(),
            "initial_step",
            || "must be finite and > 0".into(),
        );
        e.require(
            self.step_decrease > 0.0 && self.step_decrease < 1.0,
            "step_decrease",
            || "must be in (0, 1)".into(),
        );
        e.require(
            self.step_increase > 1.0 && self.step_increase.is_finite(),
            "step_increase",
            || "must be finite and > 1".into(),
        );
    }
}

impl TrainParams {
    /// Validate every field ([`Validate`]): the error ([`AnfisError::InvalidParam`]) names the
    /// first field at fault and holds every one.
    pub fn check(self) -> Result<ValidParams> {
        let errors = self.errors();
        match errors.iter().next() {
            Some(first) => Err(AnfisError::InvalidParam {
                field: first.path.clone(),
                message: first.message.clone(),
                errors: errors.clone(),
            }),
            None => Ok(ValidParams(self)),
        }
    }
}

impl ValidParams {
    /// The checked parameters.
    pub fn params(&self) -> &TrainParams {
        &self.0
    }

    /// The initial model for `train`: a grid partition (MF counts from the parameters,
    /// ranges from the data; see [`Model::grid`]) or one rule per cluster
    /// ([`Model::from_subclust`], [`Model::from_fcm`]), with the parameters' outputs.
    pub fn initial_model(&self, train: &TrainData) -> Result<Model> {
        train.validate()?;
        if train.rows() == 0 {
            return Err(AnfisError::InvalidData("no training rows".into()));
        }
        match &self.0.genfis {
            Genfis::Grid => {}
            Genfis::Subclust(o) => {
                return Ok(Model::from_subclust(train, o)?.with_output(self.0.output));
            }
            Genfis::Fcm(o) => return Ok(Model::from_fcm(train, o)?.with_output(self.0.output)),
        }
        let n = train.n_inputs();
        let mfs = match self.0.mfs.len() {
            1 => vec![self.0.mfs[0]; n],
            k if k == n => self.0.mfs.clone(),
            k => {
                return Err(invalid_param(
                    "mfs",
                    format!("{k} MF counts given for {n} inputs"),
                ));
            }
        };
        // One MF count for many inputs can still make an enormous grid: refuse it
        // before allocating its consequents.
        if checked_rules(&mfs).is_none_or(|r| r > MAX_RULES) {
            return Err(invalid_param(
                "mfs",
                format!(
                    "{} MFs on {n} inputs make more than {MAX_RULES} rules",
                    self.0.mfs[0]
                ),
            ));
        }
        Ok(Model::grid(
            &train.input_names,
            &train.input_ranges(),
            &mfs,
            self.0.mf_kind,
            &train.output_name,
            train.output_range(),
        )?
        .with_output(self.0.output))
    }
}
