//! The rule output order, as MATLAB's `OutputMembershipFunctionType`: constant
//! (zero-order Sugeno, f_j = b_j) or linear (first-order, f_j = a_j . x + b_j).

/// Whether rule outputs are constants or linear in the inputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum OutputKind {
    /// First-order Sugeno: f_j(x) = a_j1 x_1 + .. + a_jn x_n + b_j (MATLAB's `linear`).
    #[default]
    Linear,
    /// Zero-order Sugeno: f_j(x) = b_j (MATLAB's `constant`); the slopes stay 0.
    Constant,
}

impl OutputKind {
    /// Both, in the order the command line lists them.
    pub const ALL: [OutputKind; 2] = [OutputKind::Linear, OutputKind::Constant];

    /// MATLAB's name of the output MF type: `linear` or `constant`.
    pub fn name(self) -> &'static str {
        match self {
            OutputKind::Linear => "linear",
            OutputKind::Constant => "constant",
        }
    }

    /// Parse MATLAB's name.
    pub fn from_name(name: &str) -> Option<OutputKind> {
        OutputKind::ALL.into_iter().find(|k| k.name() == name)
    }

    /// How many regressors of the inputs a rule output has: n (linear) or 0 (constant).
    pub fn regressors(self, n_inputs: usize) -> usize {
        match self {
            OutputKind::Linear => n_inputs,
            OutputKind::Constant => 0,
        }
    }
}
