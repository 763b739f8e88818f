//! What a training set-up will cost, shown in the dialog before `enter`: the rules and
//! parameters (`anfis::epoch_cost`, which also refuses a grid over the engine's limits), the
//! rows (counted from a CSV file's first 64 KiB, or about [`ROWS_PER_SEARCH`] a generated
//! search), and the time of an epoch and of the run: the cost model's (`anfis::cost`, one
//! thread, from unit costs measured with `anfis-osl bench anfis`); once this dashboard has
//! run epochs, their mean time, scaled by the ratio of the two estimates, replaces it
//! ("measured"). Above [`CONFIRM_S`] enter asks again.

use std::io::Read;
use std::path::Path;

use crate::anfis::{EpochCost, MfKind, epoch_cost};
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
    pub cost: EpochCost,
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

/// The preview of training `rows` rows of `inputs` inputs with these parameters for `epochs`
/// epochs (a hybrid epoch: a backprop one skips the solve, so this bounds it); an error
/// (naming the MFs) when the engine would refuse the grid.
pub fn preview(
    rows: (usize, bool),
    inputs: usize,
    mfs: &[usize],
    kind: MfKind,
    epochs: usize,
    measured: Option<Measured>,
) -> Result<Preview, String> {
    let cost = epoch_cost(rows.0, inputs, mfs, kind).map_err(|e| e.to_string())?;
    let estimate = cost.seconds;
    let (epoch_s, is_measured) = match measured.filter(|m| m.estimated_s > 0.0) {
        Some(m) => (estimate * m.epoch_s / m.estimated_s, true),
        None => (estimate, false),
    };
    Ok(Preview {
        cost,
        rows: rows.0,
        exact: rows.1,
        epoch_s,
        total_s: epoch_s * epochs as f64,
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
        [
            format!(
                "{} rules, {} + {} parameters, {about}{} rows",
                self.cost.rules, self.cost.consequents, self.cost.premises, self.rows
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
        let p = preview((4000, false), 6, &[3], MfKind::Gauss, 2000, None).expect("fits");
        assert_eq!(p.cost.rules, 729);
        assert!(p.needs_confirm(), "{p:?}");
        assert!(p.lines()[0].starts_with("729 rules, 5103 + 36 parameters, ~4000 rows"));
        let m = Measured {
            epoch_s: 2.0 * p.epoch_s,
            estimated_s: p.epoch_s,
        };
        let q = preview((4000, false), 6, &[3], MfKind::Gauss, 2000, Some(m)).expect("fits");
        assert!((q.epoch_s - 2.0 * p.epoch_s).abs() < 1e-12 && q.measured);
        assert!(q.lines()[1].ends_with("(measured here)"), "{:?}", q.lines());
        let e = preview((10, true), 6, &[10], MfKind::Gauss, 1, None);
        assert!(e.unwrap_err().contains("65536 rules"));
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
