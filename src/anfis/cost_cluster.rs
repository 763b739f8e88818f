//! What a clustered start costs, estimated before it is made: the clustering itself
//! (subtractive clustering's rows^2 potentials, FCM's iterations) and the epochs of a
//! rule-list model, whose normal equations are formed from A itself (`lsq_list.rs`). Unit
//! costs measured as `cost.rs`'s are (docs/benchmarks.md, "Unit costs").

use super::cost::{EPOCH_FIXED_S, GRAD_TERM_S, SOLVE_MAC_S};
use super::genfis::{Genfis, MAX_CLUSTER_ROWS};
use super::model::Model;
use super::recipe::Prepared;
use super::rule_base::RuleBase;
use crate::base::cost::{Allow, Estimate, TooCostly, check, seconds_text};

/// One row pair and column of subtractive clustering's potentials (s, one thread):
/// `train --genfis subclust` on 20,000 of 126,476 rows of 13 columns took 4.9 s for its
/// clustering, 0.94 ns a term (docs/benchmarks.md, "Unit costs").
pub const SUBCLUST_TERM_S: f64 = 2.0e-9;
/// One iteration, row, cluster and column of FCM (s): `train --genfis fcm --clusters 8` on
/// the same rows, 1.1 s for at most 100 iterations, at least 5.3 ns a term.
pub const FCM_TERM_S: f64 = 10e-9;
/// One multiply-add of a rule list's A^T A, one thread (s): `train --genfis subclust` (15
/// rules of 12 inputs, P = 195) and `--genfis fcm --clusters 8` (P = 104) on 126,476 rows,
/// 1.41 and 0.55 s an epoch, 0.22-0.27 ns a multiply-add once the grades are taken off
/// (the grid's Kronecker-reduced gemm runs at `FORM_MAC_S`).
pub const LIST_FORM_MAC_S: f64 = 0.3e-9;

/// The clustering's CPU time (s) on `rows` rows of `dims` columns (inputs and output).
pub fn clustering_seconds(genfis: &Genfis, rows: usize, dims: usize) -> f64 {
    let r = rows.min(MAX_CLUSTER_ROWS) as f64;
    let d = dims as f64;
    match genfis {
        Genfis::Grid => 0.0,
        // The potentials, and as many reductions as rows at most (each rows x dims).
        Genfis::Subclust(_) => r * r * d * SUBCLUST_TERM_S,
        Genfis::Fcm(o) => o.max_iterations as f64 * r * o.clusters as f64 * d * FCM_TERM_S,
    }
}

/// One hybrid epoch (s, one thread) of a rule-list model of `rules` rules on `rows` rows
/// of `inputs` inputs with `d` regressors per rule output (inputs or 0) and `mf_params`
/// parameters per MF: A^T A by gemm (rows x P^2), its Cholesky (P^3 / 3), and the grades
/// (one MF per rule and input, three passes) with the gradient.
pub fn list_epoch(rows: usize, rules: usize, inputs: usize, d: usize, mf_params: usize) -> f64 {
    let (rows, rules, inputs) = (rows as f64, rules as f64, inputs as f64);
    let p = rules * (d as f64 + 1.0);
    let form = rows * p * p * LIST_FORM_MAC_S;
    let solve = p * p * p / 3.0 * SOLVE_MAC_S;
    let grad = rows * rules * (3.0 * inputs + 1.0 + mf_params as f64) * GRAD_TERM_S;
    EPOCH_FIXED_S + form + solve + grad
}

/// The memory (bytes) a rule-list model's training holds: the data, the P x P system and
/// its factor, the chunks of A (one per segment).
pub fn list_bytes(rows: usize, rules: usize, inputs: usize, d: usize) -> f64 {
    let (rows, rules, inputs) = (rows as f64, rules as f64, inputs as f64);
    let p = rules * (d as f64 + 1.0);
    8.0 * (rows * (inputs + 2.0) * 2.0 + 3.0 * p * p + 8.0 * (1u64 << 19) as f64)
}

impl Prepared {
    /// The clustering's cost, checked against the ceilings (zero for a grid).
    pub(crate) fn check_clustering(&self, allow: Allow) -> Result<Estimate, TooCostly> {
        let g = &self.params.params().genfis;
        let rows = self.train.rows();
        let dims = self.train.n_inputs() + 1;
        let e = Estimate::new(clustering_seconds(g, rows, dims), 0.0);
        check(
            format!("{} clustering", g.name()),
            e,
            || {
                format!(
                    "{} rows (of {rows}; at most {MAX_CLUSTER_ROWS} are clustered) x {dims} columns",
                    rows.min(MAX_CLUSTER_ROWS)
                )
            },
            allow,
        )
    }

    /// Training `model` (a clustered start, [`Prepared::initial_model`]) for the
    /// parameters' epochs, checked against the ceilings; a grid was checked by
    /// [`Prepared::check_cost`] and passes. `names` name the epochs, the rules' source and
    /// the data.
    pub fn check_model_cost(
        &self,
        model: &Model,
        names: [&str; 3],
        allow: Allow,
    ) -> Result<Estimate, TooCostly> {
        if *model.rule_base() == RuleBase::Grid {
            return Ok(Estimate::new(0.0, 0.0));
        }
        let epochs = self.params.params().epochs;
        let rows = self.train.rows() + self.check_rows();
        let (r, n, d) = (model.n_rules(), model.n_inputs(), model.regressors());
        let mf_params = model
            .inputs
            .first()
            .and_then(|v| v.mfs.first())
            .map_or(2, |m| m.kind().n_params());
        let epoch = list_epoch(rows, r, n, d, mf_params);
        let e = Estimate::new(epoch * epochs as f64, list_bytes(rows, r, n, d));
        check(
            format!("training {epochs} epochs"),
            e,
            || {
                format!(
                    "{epochs} epochs ({}) x {} per epoch: {rows} rows ({}) x {r} rules from {} clustering, {} consequents solved each epoch",
                    names[0],
                    seconds_text(epoch),
                    names[2],
                    self.params.params().genfis.name(),
                    r * (d + 1)
                )
            },
            allow,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::anfis::cluster::{FcmOptions, SubclustOptions};

    #[test]
    fn the_estimates_follow_the_measured_runs() {
        // The two measured epochs (docs/benchmarks.md): within a factor of 1.5.
        let sub = list_epoch(126_476, 15, 12, 12, 2);
        assert!((1.41 / 1.5..1.41 * 1.5).contains(&sub), "{sub}");
        let fcm = list_epoch(126_476, 8, 12, 12, 2);
        assert!((0.55 / 1.5..0.55 * 1.5).contains(&fcm), "{fcm}");
        // Clustering: at or above the measured 4.9 s; capped at MAX_CLUSTER_ROWS.
        let g = Genfis::Subclust(SubclustOptions::default());
        assert!(clustering_seconds(&g, 126_476, 13) >= 4.9);
        assert_eq!(
            clustering_seconds(&g, 126_476, 13),
            clustering_seconds(&g, MAX_CLUSTER_ROWS, 13)
        );
        assert!(clustering_seconds(&Genfis::Fcm(FcmOptions::new(8)), 126_476, 13) >= 1.1);
        assert_eq!(clustering_seconds(&Genfis::Grid, 126_476, 13), 0.0);
    }
}
