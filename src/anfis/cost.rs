//! What one training epoch asks of the engine, counted from the sizes alone, before anything
//! is allocated: the rules and parameters of the grid, and the three terms of an epoch's work
//! (forming the normal equations, solving them, the forward and gradient pass). The limits
//! the engine enforces later ([`MAX_RULES`], [`MAX_CONSEQUENTS`]) are checked here too, so a
//! set-up can be refused before it starts. Times are the caller's: the dashboard multiplies
//! these counts by unit costs measured with `anfis-osl bench anfis` (`tui/train_cost.rs`).

use super::error::{Result, invalid_param};
use super::mf::MfKind;
use super::model::checked_rules;
use super::params::{MAX_CONSEQUENTS, MAX_RULES, Method};

/// The sizes and work of one epoch.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EpochCost {
    /// Rules of the grid.
    pub rules: usize,
    /// Consequent parameters: rules x (inputs + 1).
    pub consequents: usize,
    /// Premise parameters: every MF's (2 for gauss, 3 for gbell).
    pub premises: usize,
    /// Rows x consequents^2: forming A^T A (hybrid only, else 0).
    pub form: f64,
    /// consequents^3 / 3: the Cholesky solve (hybrid only, else 0).
    pub solve: f64,
    /// Rows x consequents: the forward pass, the error and the gradient.
    pub pass: f64,
}

/// The cost of an epoch on `rows` rows of `inputs` inputs with `mfs` MFs per input (one
/// count for every input, or one per input); an error names `mfs` when the engine would
/// refuse the grid: a count list of the wrong length, a zero, more than [`MAX_RULES`] rules
/// or more than [`MAX_CONSEQUENTS`] consequents.
pub fn epoch_cost(
    rows: usize,
    inputs: usize,
    mfs: &[usize],
    kind: MfKind,
    method: Method,
) -> Result<EpochCost> {
    let counts = match mfs.len() {
        1 => vec![mfs[0]; inputs],
        k if k == inputs => mfs.to_vec(),
        k => {
            return Err(invalid_param(
                "mfs",
                format!("{k} MF counts given for {inputs} inputs"),
            ));
        }
    };
    if counts.contains(&0) {
        return Err(invalid_param("mfs", "need at least 1 MF per input"));
    }
    let rules = checked_rules(&counts)
        .filter(|&r| r <= MAX_RULES)
        .ok_or_else(|| {
            invalid_param(
                "mfs",
                format!("{counts:?} MFs make more than {MAX_RULES} rules"),
            )
        })?;
    let consequents = rules * (inputs + 1);
    if consequents > MAX_CONSEQUENTS {
        return Err(invalid_param(
            "mfs",
            format!(
                "{rules} rules x {} = {consequents} consequents; at most {MAX_CONSEQUENTS} \
                 are supported",
                inputs + 1
            ),
        ));
    }
    let premises = counts.iter().sum::<usize>() * kind.n_params();
    let (r, p) = (rows as f64, consequents as f64);
    let hybrid = method == Method::Hybrid;
    Ok(EpochCost {
        rules,
        consequents,
        premises,
        form: if hybrid { r * p * p } else { 0.0 },
        solve: if hybrid { p * p * p / 3.0 } else { 0.0 },
        pass: r * p,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_paper_grid_and_the_limits() {
        let c = epoch_cost(1000, 6, &[2], MfKind::Gauss, Method::Hybrid).expect("fits");
        assert_eq!((c.rules, c.consequents, c.premises), (64, 448, 24));
        assert_eq!(c.form, 1000.0 * 448.0 * 448.0);
        let b = epoch_cost(1000, 6, &[2], MfKind::GBell, Method::Backprop).expect("fits");
        assert_eq!((b.premises, b.form, b.solve), (36, 0.0, 0.0));
        assert!(
            epoch_cost(10, 6, &[3], MfKind::Gauss, Method::Hybrid).is_ok(),
            "5103"
        );
        let e = epoch_cost(10, 6, &[4], MfKind::Gauss, Method::Hybrid).unwrap_err();
        assert!(e.to_string().contains("28672 consequents"), "{e}");
        let e = epoch_cost(10, 6, &[10], MfKind::Gauss, Method::Hybrid).unwrap_err();
        assert!(e.to_string().contains("more than 65536 rules"), "{e}");
        assert!(epoch_cost(10, 6, &[2, 2], MfKind::Gauss, Method::Hybrid).is_err());
        assert!(epoch_cost(10, 2, &[2, 0], MfKind::Gauss, Method::Hybrid).is_err());
    }
}
