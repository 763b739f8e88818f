//! Which rules a model has: the full grid partition (every combination of the inputs' MFs,
//! in MATLAB genfis's grid order, the last input fastest; nothing stored) or a list (genfis
//! from clusters, a .fis file whose rules are not the grid). `rules.rs` holds the model's
//! methods on it.

/// The rules of a model.
#[derive(Debug, Clone, PartialEq, Default)]
pub enum RuleBase {
    /// Every combination of the inputs' MFs (the product of the MF counts).
    #[default]
    Grid,
    /// The listed rules only: n_rules x n_inputs 0-based MF indices, row-major.
    List(Vec<usize>),
}
