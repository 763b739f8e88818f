//! Statistics of the episodes the dashboard ran, per (preset, navigator, start), the anfis
//! navigator named with its model (`anfis:fu-anfis.ron`), an edited preset with its edit
//! (`default.ron*2`), so no row mixes two of them: the same
//! records and Table III summary as `anfis-osl eval` (`experiment::core::batch`), so the CSV export
//! reads like `eval --csv`.

use std::cell::OnceCell;
use std::path::Path;

use crate::experiment::core::batch::{EpisodeRecord, Summaries, Summary, write_records_csv};

/// Every ended episode and the running statistics of their groups.
#[derive(Debug, Clone, Default)]
pub struct Stats {
    records: Vec<EpisodeRecord>,
    table: Summaries,
    /// The table's rows since the last episode, made when first asked for (a frame).
    rows: OnceCell<Vec<Summary>>,
}

impl Stats {
    /// Adds an ended episode, counted once into its group: O(log n), the same with 10 or
    /// 10,000 episodes before it.
    pub fn push(&mut self, record: EpisodeRecord) {
        self.table.add(&record);
        self.records.push(record);
        self.rows.take();
    }
    /// Every ended episode, in order.
    pub fn records(&self) -> &[EpisodeRecord] {
        &self.records
    }
    /// One row per (preset, navigator, start) group, in first-seen order: what
    /// `summarize(records())` gives, made from the counts once per new episode, when the
    /// next frame asks (O(successes)).
    pub fn summary(&self) -> &[Summary] {
        self.rows.get_or_init(|| self.table.rows())
    }
    /// Writes the episodes as `eval --csv` does, atomically.
    pub fn export(&self, path: &Path) -> std::io::Result<()> {
        crate::base::write_atomic(path, |w| write_records_csv(w, &self.records))
    }
}

/// A summary row in words, for a panel `width` columns wide: the group, then the counts and
/// the success rate with its 95% interval, then the mean and median time of the successes.
pub fn describe(s: &Summary) -> [String; 3] {
    let pct = |v: f64| format!("{:.0}", 100.0 * v);
    let times = match (s.mean_time_s, s.median_time_s) {
        (Some(m), Some(md)) => format!("mean {m:.1} s, median {md:.1} s"),
        _ => "time: no success yet".to_string(),
    };
    [
        format!("{} · {}", s.preset, s.navigator),
        format!(
            "{}/{} found {}% [{}-{}%]",
            s.successes,
            s.episodes,
            pct(s.success_rate),
            pct(s.success_ci_low),
            pct(s.success_ci_high)
        ),
        times,
    ]
}
