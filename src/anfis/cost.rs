//! What training costs, estimated before it starts: one hybrid epoch's CPU time
//! ([`epoch`], [`epoch_for`]) and the memory training holds ([`bytes`]), from the sizes
//! that drive them and unit costs measured by `anfis-osl bench anfis` (docs/benchmarks.md,
//! "Unit costs"). `train`, `bench anfis`, the dashboard's training dialog and the Python
//! package ask here; the ceilings are `base::cost`'s.
//!
//! An epoch forms the normal equations (G = V^T Z over rows x Q x Z distinct products,
//! `lsq.rs`, and their scatter into the P x P system, P = rules x (inputs + 1)), solves
//! them (a Cholesky factorisation, P^3 / 3 multiply-adds) and takes a gradient step over
//! every row and rule. A backprop epoch skips the first two, so the hybrid figure bounds it.

use super::error::{Result as AnfisResult, invalid_param};
use super::mf::MfKind;
use super::model::checked_rules;
use super::params::{MAX_CONSEQUENTS, MAX_RULES};
use super::recipe::Prepared;
use crate::base::cost::{Allow, Estimate, TooCostly, check, seconds_text};

/// One multiply-add of forming G = V^T Z, one thread (s): `bench anfis` on the fused set
/// (the gemms alone, 16.3-17.5 ms for 0.34 G multiply-adds).
pub const FORM_MAC_S: f64 = 55e-12;
/// One distinct MF-pair product of V, built per row (s): `bench anfis`'s form time less its
/// gemms, over rows x Q.
pub const KRON_S: f64 = 1.2e-9;
/// One entry of the P x P system scattered from G, and its share of the ridge (s): `bench
/// anfis --rows 20 --mfs 3` (the form phase, 617 ms for 2.6e7 entries under load).
pub const SCATTER_S: f64 = 15e-9;
/// One multiply-add of the Cholesky factorisation (s): `bench anfis --rows 20 --mfs 3`
/// (P = 5103), the solve's time over P^3 / 3 (3.03 s for 4.4e10, 68 ps, under load).
pub const SOLVE_MAC_S: f64 = 80e-12;
/// One rule-input term of the forward pass, error and gradient, per row (s): `bench anfis`'s
/// gradient phase on one thread (9.9 ms for 16823 x 64 x 7 terms).
pub const GRAD_TERM_S: f64 = 1.5e-9;

/// What every epoch costs whatever its size (s): the step's bookkeeping, the threads' hand-off
/// and the epoch's report; `train --data D --epochs 20000` on 20 rows of 2 inputs (4 rules)
/// took 0.768 s, 38 us an epoch, where the terms below come to 3 us.
pub const EPOCH_FIXED_S: f64 = 40e-6;

/// The CPU time (s, one thread) of one hybrid epoch on `rows` rows of `inputs` inputs with
/// `mfs` MFs of family `kind` on each: what the training dialog's time estimate and the
/// commands' checks multiply by the epochs. Saturates to infinity, never overflows.
pub fn epoch(rows: usize, inputs: usize, mfs: usize, kind: MfKind) -> f64 {
    epoch_for(rows, &vec![mfs; inputs.min(4096)], kind)
}

/// [`epoch`] with an MF count per input.
pub fn epoch_for(rows: usize, mfs: &[usize], kind: MfKind) -> f64 {
    let s = Sizes::of(rows, mfs, kind);
    let form = s.rows * s.q * (s.z * FORM_MAC_S + KRON_S) + s.p * s.p * SCATTER_S;
    let solve = s.p * s.p * s.p / 3.0 * SOLVE_MAC_S;
    let grad = s.rows * s.rules * (s.inputs + 1.0 + s.mf_params) * GRAD_TERM_S;
    EPOCH_FIXED_S + form + solve + grad
}

/// The memory (bytes) training holds: the data, the P x P system and its factor, the
/// per-chunk V and Z of each thread, the model.
pub fn bytes(rows: usize, mfs: &[usize], kind: MfKind) -> f64 {
    let s = Sizes::of(rows, mfs, kind);
    let chunk = 512.0_f64.min(s.rows);
    8.0 * (s.rows * (s.inputs + 2.0) * 2.0
        + 2.0 * s.p * s.p
        + 2.0 * chunk * (s.q + s.z + s.rules)
        + s.q * s.z)
}

/// [`epoch_for`] times `epochs`, with [`bytes`].
pub fn training(rows: usize, mfs: &[usize], kind: MfKind, epochs: usize) -> Estimate {
    Estimate::new(
        epoch_for(rows, mfs, kind) * epochs as f64,
        bytes(rows, mfs, kind),
    )
}

/// Training `rows` rows with `mfs` MFs per input for `epochs` epochs, checked against the
/// ceilings; `names` are how the caller names the epochs, the MF counts and the data
/// (`--epochs`, `--mfs`, `--data`).
pub fn check_training(
    rows: usize,
    mfs: &[usize],
    kind: MfKind,
    epochs: usize,
    names: [&str; 3],
    allow: Allow,
) -> Result<Estimate, TooCostly> {
    let e = training(rows, mfs, kind, epochs);
    check(
        format!("training {epochs} epochs"),
        e,
        || {
            let s = Sizes::of(rows, mfs, kind);
            format!(
                "{epochs} epochs ({}) x {} per epoch: {rows} rows ({}) x {:.0} rules from {:?} MFs per input ({}), {:.0} consequents solved each epoch",
                names[0],
                seconds_text(epoch_for(rows, mfs, kind)),
                names[2],
                s.rules,
                mfs,
                names[1],
                s.p
            )
        },
        allow,
    )
}

impl Prepared {
    /// The MF count of each input the model will have.
    pub fn mfs_per_input(&self) -> Vec<usize> {
        let n = self.train.n_inputs();
        let mfs = &self.params.params().mfs;
        if mfs.len() == 1 {
            vec![mfs[0]; n]
        } else {
            mfs.clone()
        }
    }

    /// Training as prepared, checked against the ceilings (the checking rows add a forward
    /// pass each epoch, counted as rows).
    /// A clustered start's clustering is checked here, its epochs by
    /// [`Prepared::check_model_cost`] once its rules are known.
    pub fn check_cost(&self, names: [&str; 3], allow: Allow) -> Result<Estimate, TooCostly> {
        let p = self.params.params();
        if p.genfis != super::genfis::Genfis::Grid {
            return self.check_clustering(allow);
        }
        let rows = self.train.rows() + self.check.as_ref().map_or(0, |c| c.rows());
        // A grid over the engine's limits is no cost --allow-long could lift: the engine
        // refuses it with its own message before the first epoch.
        if epoch_cost(rows, self.train.n_inputs(), &p.mfs, p.mf_kind).is_err() {
            return Ok(Estimate::new(0.0, 0.0));
        }
        check_training(
            rows,
            &self.mfs_per_input(),
            p.mf_kind,
            p.epochs,
            names,
            allow,
        )
    }
}

/// A grid's sizes and one epoch's estimated time, checked against the engine's limits before
/// anything is allocated (the training dialog shows them before `enter`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EpochCost {
    /// Rules of the grid.
    pub rules: usize,
    /// Consequent parameters: rules x (inputs + 1).
    pub consequents: usize,
    /// Premise parameters: every MF's (2 for gauss, 3 for gbell).
    pub premises: usize,
    /// One hybrid epoch's CPU time on one thread (s), [`epoch_for`].
    pub seconds: f64,
}

/// The sizes and time of an epoch on `rows` rows of `inputs` inputs with `mfs` MFs per input
/// (one count for every input, or one per input); an error names `mfs` when the engine would
/// refuse the grid: a count list of the wrong length, a zero, more than [`MAX_RULES`] rules
/// or more than [`MAX_CONSEQUENTS`] consequents.
pub fn epoch_cost(
    rows: usize,
    inputs: usize,
    mfs: &[usize],
    kind: MfKind,
) -> AnfisResult<EpochCost> {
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
    Ok(EpochCost {
        rules,
        consequents,
        premises: counts.iter().sum::<usize>() * kind.n_params(),
        seconds: epoch_for(rows, &counts, kind),
    })
}

/// The sizes an epoch's cost is made of, as floats (they can pass any integer).
struct Sizes {
    rows: f64,
    inputs: f64,
    rules: f64,
    /// Consequents, rules x (inputs + 1).
    p: f64,
    /// Distinct MF-pair products per row.
    q: f64,
    /// Distinct input-pair products per row.
    z: f64,
    /// Parameters of one MF.
    mf_params: f64,
}

impl Sizes {
    fn of(rows: usize, mfs: &[usize], kind: MfKind) -> Self {
        let inputs = mfs.len() as f64;
        let rules: f64 = mfs.iter().map(|&m| m as f64).product();
        let q: f64 = mfs
            .iter()
            .map(|&m| m as f64 * (m as f64 + 1.0) / 2.0)
            .product();
        Self {
            rows: rows as f64,
            inputs,
            rules,
            p: rules * (inputs + 1.0),
            q,
            z: (inputs + 1.0) * (inputs + 2.0) / 2.0,
            mf_params: kind.n_params() as f64,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_epoch_grows_with_rows_rules_and_consequents() {
        let fused = epoch(16823, 6, 2, MfKind::Gauss);
        // bench anfis measures 40 ms on one thread: the estimate is within a factor of 2.
        assert!((0.02..0.08).contains(&fused), "{fused}");
        // 20 rows, 3 MFs on 6 inputs: 5103 consequents, seconds of Cholesky.
        let wide = epoch(20, 6, 3, MfKind::Gauss);
        assert!(wide > 1.0, "{wide}");
        assert!(epoch(100, 6, 2, MfKind::Gauss) < epoch(200, 6, 2, MfKind::Gauss));
        assert!(epoch(usize::MAX, 4096, usize::MAX, MfKind::GBell).is_infinite());
        let t = training(16823, &[2; 6], MfKind::Gauss, 500);
        assert!(t.cpu_s < 60.0 && t.bytes < 200e6, "{t:?}");
    }

    #[test]
    fn the_paper_grid_and_the_limits() {
        let c = epoch_cost(1000, 6, &[2], MfKind::Gauss).expect("fits");
        assert_eq!((c.rules, c.consequents, c.premises), (64, 448, 24));
        assert_eq!(c.seconds, epoch(1000, 6, 2, MfKind::Gauss));
        let b = epoch_cost(1000, 6, &[2], MfKind::GBell).expect("fits");
        assert_eq!(b.premises, 36);
        assert!(epoch_cost(10, 6, &[3], MfKind::Gauss).is_ok(), "5103");
        let e = epoch_cost(10, 6, &[4], MfKind::Gauss).unwrap_err();
        assert!(e.to_string().contains("28672 consequents"), "{e}");
        let e = epoch_cost(10, 6, &[10], MfKind::Gauss).unwrap_err();
        assert!(e.to_string().contains("more than 65536 rules"), "{e}");
        assert!(epoch_cost(10, 6, &[2, 2], MfKind::Gauss).is_err());
        assert!(epoch_cost(10, 2, &[2, 0], MfKind::Gauss).is_err());
    }
}
