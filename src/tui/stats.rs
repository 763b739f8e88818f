//! Statistics of the episodes the dashboard ran, per (preset, navigator, start), the anfis
//! navigator named with its model (`anfis:fu-anfis.ron`), an edited preset with its edit
//! (`default.ron*2`), so no row mixes two of them: the same
//! records and Table III summary as `anfis-osl eval` (`experiment::core::batch`), so the CSV export
//! reads like `eval --csv`. Beside them, per group, the episodes cut short (a reset, a
//! navigator switch, another preset or model before the episode ended): counted, never in the
//! summary nor the export (they have no outcome).

use std::cell::OnceCell;
use std::collections::HashMap;
use std::path::Path;

use nalgebra::Point2;

use crate::experiment::core::batch::{
    EpisodeRecord, GroupKey, Summaries, Summary, group_key, write_records_csv,
};

/// One group of the statistics panel's table.
#[derive(Debug, Clone, PartialEq)]
pub struct Row {
    /// The preset's name.
    pub preset: String,
    /// The navigator's name (the anfis navigator with its model).
    pub navigator: String,
    /// The ended episodes' statistics; `None` while every episode of the group was cut short.
    pub summary: Option<Summary>,
    /// Episodes cut short before they ended.
    pub cut: usize,
}

/// A group as first seen: its names, where its summary is in the table, its cuts.
#[derive(Debug, Clone)]
struct Group {
    preset: String,
    navigator: String,
    /// Its row in `Summaries` (first-seen order of the ended episodes).
    summary: Option<usize>,
    cut: usize,
}

/// Every ended episode and the running statistics of their groups.
#[derive(Debug, Clone, Default)]
pub struct Stats {
    records: Vec<EpisodeRecord>,
    table: Summaries,
    /// The groups of ended or cut episodes, first-seen order.
    groups: Vec<Group>,
    index: HashMap<GroupKey, usize>,
    /// The table's rows since the last episode, made when first asked for (a frame).
    summaries: OnceCell<Vec<Summary>>,
    rows: OnceCell<Vec<Row>>,
}

impl Stats {
    /// The group of (preset, navigator, start), made when first seen.
    fn group(&mut self, preset: &str, navigator: &str, start: Point2<f64>) -> &mut Group {
        let groups = &mut self.groups;
        let at = *self
            .index
            .entry(group_key(preset, navigator, start))
            .or_insert_with(|| {
                groups.push(Group {
                    preset: preset.to_string(),
                    navigator: navigator.to_string(),
                    summary: None,
                    cut: 0,
                });
                groups.len() - 1
            });
        &mut self.groups[at]
    }

    /// Adds an ended episode, counted once into its group: O(log n), the same with 10 or
    /// 10,000 episodes before it.
    pub fn push(&mut self, record: EpisodeRecord) {
        let before = self.table.len();
        self.table.add(&record);
        let added = self.table.len() > before;
        let g = self.group(&record.preset, &record.navigator, record.start());
        if added {
            g.summary = Some(before);
        }
        self.records.push(record);
        self.summaries.take();
        self.rows.take();
    }
    /// Counts an episode of (preset, navigator, start) cut short before it ended.
    pub fn push_cut(&mut self, preset: &str, navigator: &str, start: Point2<f64>) {
        self.group(preset, navigator, start).cut += 1;
        self.rows.take();
    }
    /// Every ended episode, in order.
    pub fn records(&self) -> &[EpisodeRecord] {
        &self.records
    }
    /// One row per (preset, navigator, start) group of ended episodes, in first-seen order:
    /// what `summarize(records())` gives, made from the counts once per new episode, when
    /// the next frame asks (O(successes)).
    pub fn summary(&self) -> &[Summary] {
        self.summaries.get_or_init(|| self.table.rows())
    }
    /// One row per group of ended or cut episodes, in first-seen order.
    pub fn rows(&self) -> &[Row] {
        self.rows.get_or_init(|| {
            let summary = self.summary();
            self.groups
                .iter()
                .map(|g| Row {
                    preset: g.preset.clone(),
                    navigator: g.navigator.clone(),
                    summary: g.summary.and_then(|i| summary.get(i).cloned()),
                    cut: g.cut,
                })
                .collect()
        })
    }
    /// Episodes cut short, in every group.
    pub fn cut(&self) -> usize {
        self.groups.iter().map(|g| g.cut).sum()
    }
    /// Writes the episodes as `eval --csv` does, atomically.
    pub fn export(&self, path: &Path) -> std::io::Result<()> {
        crate::base::write_atomic(path, |w| write_records_csv(w, &self.records))
    }
}

/// A time (s) in at most 4 characters below 10,000 s: one decimal below 100 s; `-` for none.
pub fn secs(t: Option<f64>) -> String {
    match t {
        Some(t) if t < 99.95 => format!("{t:.1}"),
        Some(t) => format!("{t:.0}"),
        None => "-".into(),
    }
}

/// A row's cells after the navigator's name: found (`16/85`), rate (%), its 95% Wilson
/// interval (%), mean and median time of the successes (s), cut short.
pub fn cells(r: &Row) -> [String; 6] {
    let pct = |v: f64| format!("{:.0}", 100.0 * v);
    let cut = r.cut.to_string();
    match &r.summary {
        Some(s) => [
            format!("{}/{}", s.successes, s.episodes),
            pct(s.success_rate),
            format!("{}-{}", pct(s.success_ci_low), pct(s.success_ci_high)),
            secs(s.mean_time_s),
            secs(s.median_time_s),
            cut,
        ],
        None => [
            "0/0".into(),
            "-".into(),
            "-".into(),
            "-".into(),
            "-".into(),
            cut,
        ],
    }
}
