//! What a training set-up will cost, shown in the dialog before `enter`: the rules and
//! parameters (`anfis::epoch_cost`, which also refuses a grid over the engine's limits; fcm's
//! clusters with `anfis::cost_cluster`'s rule-list epoch; subclust's rules are found by its
//! clustering, so only the clustering's time is known before), the
//! rows (counted from a CSV file's first 64 KiB, or about [`ROWS_PER_SEARCH`] a generated
//! search), and the time of an epoch and of the run: the cost model's (`anfis::cost`, one
//! thread, from unit costs measured with `anfis-osl bench anfis`); once this dashboard has
//! run epochs, their mean time, scaled by the ratio of the two estimates, replaces it
//! ("measured"). Above [`CONFIRM_S`] enter asks again.

use std::io::Read;
use std::path::Path;

use crate::anfis::cost_cluster::{clustering_seconds, list_epoch};
use crate::anfis::{EpochCost, Genfis, MfKind, OutputKind, TrainParams, epoch_cost};
use crate::base::read::{MAX_DATA_FILE, check_readable, open_regular};

/// Rows one generated search gives, about (10 moth searches of presets/default.ron gave
/// 3974 rows: the steps after the first detection of the successful ones).
pub const ROWS_PER_SEARCH: usize = 400;
/// A run estimated above this (s) starts only on a second `enter`.
pub const CONFIRM_S: f64 = 120.0;
/// How much of a CSV file is read to count its columns and rows.
const HEAD_BYTES: u64 = 64 << 10;

/// The last run's epochs on this machine: their mean wall time and what the unit costs
/// estimated for them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    pub epoch_s: f64,
    pub estimated_s: f64,
}

/// A set-up's sizes and times.
#[derive(Debug, Clone, PartialEq)]
pub struct Preview {
    /// `grid`, `subclust` or `fcm`.
    pub genfis: &'static str,
    /// The rules' sizes and one epoch's estimate; `None` for subclust, whose rules are
    /// found by its clustering (the job checks their epochs' cost once they are).
    pub cost: Option<EpochCost>,
    /// The clustering's estimated time (s; 0 for a grid).
    pub cluster_s: f64,
    /// Rows trained on (about, unless `exact`).
    pub rows: usize,
    pub exact: bool,
    pub epoch_s: f64,
    pub total_s: f64,
    /// The times scaled from this machine's last epochs.
    pub measured: bool,
}

/// The columns and data rows of a CSV file (rows counted when the file is at most
/// [`HEAD_BYTES`], else extrapolated from its size); `None` if it cannot be read.
pub fn csv_shape(path: &Path) -> Option<(usize, usize, bool)> {
    let size = check_readable(path, Some(MAX_DATA_FILE)).ok()?;
    let mut head = Vec::new();
    open_regular(path)
        .ok()?
        .take(HEAD_BYTES)
        .read_to_end(&mut head)
        .ok()?;
    let text = String::from_utf8_lossy(&head);
    let mut lines = text.lines();
    let header = lines.next()?;
    let columns = header.split(',').count();
    let exact = size <= HEAD_BYTES;
    let body: Vec<&str> = if exact {
        lines.filter(|l| !l.trim().is_empty()).collect()
    } else {
        // The last line of the head may be cut.
        let mut v: Vec<&str> = lines.collect();
        v.pop();
        v
    };
    let rows = if exact || body.is_empty() {
        body.len()
    } else {
        let per = body.iter().map(|l| l.len() + 1).sum::<usize>() as f64 / body.len() as f64;
        ((size as f64 - header.len() as f64 - 1.0) / per).round() as usize
    };
    Some((columns, rows, exact))
}

/// The sizes and one epoch's estimate (s, one thread) of `clusters` rules from clustering on
/// `rows` rows of `inputs` inputs (one gaussmf per input and rule).
pub fn cluster_cost(rows: usize, inputs: usize, clusters: usize, output: OutputKind) -> EpochCost {
    let d = output.regressors(inputs);
    EpochCost {
        rules: clusters,
        consequents: clusters * (d + 1),
        premises: clusters * inputs * MfKind::Gauss.n_params(),
        seconds: list_epoch(rows, clusters, inputs, d, MfKind::Gauss.n_params()),
    }
}

/// The unit costs' estimate of one epoch (s) on `rows` rows of `inputs` inputs with `p`:
/// a grid's, or fcm's clusters'; `None` for subclust (its rules are not known before) or a
/// grid the engine refuses.
pub fn epoch_estimate(rows: usize, inputs: usize, p: &TrainParams) -> Option<f64> {
    match &p.genfis {
        Genfis::Grid => epoch_cost(rows, inputs, &p.mfs, p.mf_kind)
            .ok()
            .map(|c| c.seconds),
        Genfis::Fcm(o) => Some(cluster_cost(rows, inputs, o.clusters, p.output).seconds),
        Genfis::Subclust(_) => None,
    }
}

/// The preview of training `rows` rows of `inputs` inputs with these parameters for their
/// epochs (a hybrid epoch: a backprop one skips the solve, so this bounds it); an error
/// (naming the MFs) when the engine would refuse the grid.
pub fn preview(
    rows: (usize, bool),
    inputs: usize,
    p: &TrainParams,
    measured: Option<Measured>,
) -> Result<Preview, String> {
    let cost = match &p.genfis {
        Genfis::Grid => {
            Some(epoch_cost(rows.0, inputs, &p.mfs, p.mf_kind).map_err(|e| e.to_string())?)
        }
        Genfis::Fcm(o) => Some(cluster_cost(rows.0, inputs, o.clusters, p.output)),
        Genfis::Subclust(_) => None,
    };
    let estimate = cost.map_or(0.0, |c| c.seconds);
    let (epoch_s, is_measured) = match measured.filter(|m| m.estimated_s > 0.0) {
        Some(m) => (estimate * m.epoch_s / m.estimated_s, true),
        None => (estimate, false),
    };
    let cluster_s = clustering_seconds(&p.genfis, rows.0, inputs + 1);
    Ok(Preview {
        genfis: p.genfis.name(),
        cost,
        cluster_s,
        rows: rows.0,
        exact: rows.1,
        epoch_s,
        total_s: cluster_s + epoch_s * p.epochs as f64,
        measured: is_measured,
    })
}

/// A duration as people read it: `0.05 s`, `12 s`, `4.2 min`, `1.5 h`.
pub fn duration(s: f64) -> String {
    if s < 1.0 {
        format!("{s:.2} s")
    } else if s < 120.0 {
        format!("{s:.0} s")
    } else if s < 7200.0 {
        format!("{:.1} min", s / 60.0)
    } else {
        format!("{:.1} h", s / 3600.0)
    }
}

impl Preview {
    /// The dialog's lines: sizes, then times.
    pub fn lines(&self) -> [String; 2] {
        let about = if self.exact { "" } else { "~" };
        let how = if self.measured {
            "measured here"
        } else {
            "estimated"
        };
        let Some(c) = self.cost else {
            return [
                format!(
                    "rules found by clustering (subclust), {about}{} rows",
                    self.rows
                ),
                format!(
                    "clustering about {} (estimated); epochs checked once rules are found",
                    duration(self.cluster_s)
                ),
            ];
        };
        let rules = match self.genfis {
            "fcm" => format!("{} rules (fcm: one per cluster)", c.rules),
            _ => format!("{} rules", c.rules),
        };
        [
            format!(
                "{rules}, {} + {} parameters, {about}{} rows",
                c.consequents, c.premises, self.rows
            ),
            format!(
                "about {} an epoch, {} in all ({how})",
                duration(self.epoch_s),
                duration(self.total_s)
            ),
        ]
    }
    /// Whether enter must be pressed twice.
    pub fn needs_confirm(&self) -> bool {
        self.total_s > CONFIRM_S
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_benchmark_grid_is_estimated_near_its_measured_time() {
        let c = epoch_cost(16823, 6, &[2], MfKind::Gauss).expect("fits");
        let s = c.seconds;
        // bench anfis: 40 ms on one thread, 24-36 ms on two; within a factor of 2.
        assert!((0.02..0.08).contains(&s), "{s}");
    }

    #[test]
    fn three_mfs_on_six_inputs_needs_a_confirmation_and_measured_times_scale() {
        let grid = |mfs: usize| TrainParams {
            mfs: vec![mfs],
            epochs: 2000,
            ..TrainParams::default()
        };
        let p = preview((4000, false), 6, &grid(3), None).expect("fits");
        assert_eq!(p.cost.map(|c| c.rules), Some(729));
        assert!(p.needs_confirm(), "{p:?}");
        assert!(p.lines()[0].starts_with("729 rules, 5103 + 36 parameters, ~4000 rows"));
        let m = Measured {
            epoch_s: 2.0 * p.epoch_s,
            estimated_s: p.epoch_s,
        };
        let q = preview((4000, false), 6, &grid(3), Some(m)).expect("fits");
        assert!((q.epoch_s - 2.0 * p.epoch_s).abs() < 1e-12 && q.measured);
        assert!(q.lines()[1].ends_with("(measured here)"), "{:?}", q.lines());
        let e = preview((10, true), 6, &grid(10), None);
        assert!(e.unwrap_err().contains("65536 rules"));
    }

    #[test]
    fn fcm_shows_its_clusters_as_rules_and_subclust_says_they_are_found() {
        let fcm = TrainParams {
            genfis: Genfis::Fcm(crate::anfis::cluster::FcmOptions::new(5)),
            epochs: 100,
            ..TrainParams::default()
        };
        let p = preview((4000, false), 6, &fcm, None).expect("fcm");
        // 5 rules of 7 consequents, 5 gaussmf (2 parameters) on each of 6 inputs.
        assert_eq!(
            p.lines()[0],
            "5 rules (fcm: one per cluster), 35 + 60 parameters, ~4000 rows"
        );
        assert!(p.cluster_s > 0.0 && p.total_s > p.cluster_s, "{p:?}");
        let constant = TrainParams {
            output: OutputKind::Constant,
            ..fcm.clone()
        };
        let c = preview((4000, false), 6, &constant, None).expect("fcm");
        assert_eq!(c.cost.map(|c| c.consequents), Some(5));
        let sub = TrainParams {
            genfis: Genfis::Subclust(crate::anfis::cluster::SubclustOptions::default()),
            ..TrainParams::default()
        };
        let s = preview((4000, true), 6, &sub, None).expect("subclust");
        assert_eq!(s.cost, None);
        assert_eq!(
            s.lines()[0],
            "rules found by clustering (subclust), 4000 rows"
        );
        assert!(
            s.lines()[1].starts_with("clustering about "),
            "{:?}",
            s.lines()
        );
        assert_eq!(epoch_estimate(4000, 6, &sub), None);
        assert_eq!(epoch_estimate(4000, 6, &fcm), Some(p.epoch_s));
    }

    #[test]
    fn a_csv_files_shape() {
        let dir = tempfile::tempdir().expect("tmp");
        let p = dir.path().join("d.csv");
        std::fs::write(&p, "a,b,z\n1,2,3\n4,5,6\n\n").expect("write");
        assert_eq!(csv_shape(&p), Some((3, 2, true)));
        let mut big = String::from("a,b,c,z\n");
        for i in 0..20000 {
            big.push_str(&format!("{i},1.5,2.5,0.25\n"));
        }
        std::fs::write(&p, big).expect("write");
        let (cols, rows, exact) = csv_shape(&p).expect("shape");
        assert_eq!((cols, exact), (4, false));
        assert!((19000..21000).contains(&rows), "{rows}");
        assert_eq!(csv_shape(&dir.path().join("none.csv")), None);
    }
}
