//! Batches of episodes over a [`Sweep`] of presets x navigators x start positions x seeds,
//! run in parallel (rayon) and summarised as in the paper's Table III. Each episode depends only
//! on its own (preset, navigator, start, seed), so results do not depend on the thread count.

use std::cmp::Ordering;
use std::collections::{BTreeMap, HashMap};
use std::io::Write;

use nalgebra::Point2;
use serde::Serialize;

use super::outcome::{EpisodeResult, Outcome};
use super::sweep::{RunOptions, Sweep};
use crate::experiment::error::ExperimentError;

/// One episode of a batch (a row of `eval --csv`).
#[derive(Debug, Clone, Serialize)]
pub struct EpisodeRecord {
    /// The preset's name.
    pub preset: String,
    /// The navigator's name.
    pub navigator: String,
    /// Start position, x (m).
    pub start_x: f64,
    /// Start position, y (m).
    pub start_y: f64,
    /// What happened.
    #[serde(flatten)]
    pub result: EpisodeResult,
}

impl EpisodeRecord {
    /// The start position (m).
    pub fn start(&self) -> Point2<f64> {
        Point2::new(self.start_x, self.start_y)
    }
}

impl Sweep {
    /// Runs every episode (sharing one world per (preset, seed)); `tick` is called once per
    /// finished episode (from worker threads). Records come in the sweep's job order.
    pub fn run(&self, tick: &(dyn Fn() + Sync)) -> Result<Vec<EpisodeRecord>, ExperimentError> {
        self.run_with(&RunOptions::default(), tick)
    }

    /// Runs the episodes of `opts.shard`, in job order; the records are the same with and
    /// without `opts.share_world`, whatever the thread count.
    pub fn run_with(
        &self,
        opts: &RunOptions,
        tick: &(dyn Fn() + Sync),
    ) -> Result<Vec<EpisodeRecord>, ExperimentError> {
        let prepared = self.prepare()?;
        prepared.run_episodes(
            opts,
            false,
            |job| Ok((job.build_navigator()?, ())),
            |job, mut result, ()| {
                // The factory names the navigator in reports (a user's may wrap a built-in one).
                result.navigator = job.navigator.name().to_string();
                tick();
                let start = job.preset.robot.start;
                Ok(EpisodeRecord {
                    preset: job.preset_name.to_string(),
                    navigator: job.navigator.name().to_string(),
                    start_x: start.x,
                    start_y: start.y,
                    result,
                })
            },
        )
    }
}

/// The columns of a batch's per-episode CSV (`eval --csv`).
pub const RECORD_COLUMNS: [&str; 12] = [
    "preset",
    "navigator",
    "start_x",
    "start_y",
    "seed",
    "success",
    "outcome",
    "time_s",
    "first_detection_s",
    "path_length_m",
    "final_x",
    "final_y",
];

/// Writes one CSV row per episode (names quoted when they need it, so any preset name
/// round-trips; a name that begins like a spreadsheet formula guarded, `base::csv_text`).
pub fn write_records_csv<W: Write>(w: W, records: &[EpisodeRecord]) -> std::io::Result<()> {
    let mut out = crate::base::csv_text::writer(w);
    out.write_record(RECORD_COLUMNS)?;
    for r in records {
        let e = &r.result;
        let first = e
            .first_detection_s
            .map_or(String::new(), |t| format!("{t:.1}"));
        out.write_record([
            crate::base::csv_text::guard(&r.preset).into_owned(),
            crate::base::csv_text::guard(&r.navigator).into_owned(),
            r.start_x.to_string(),
            r.start_y.to_string(),
            e.seed.to_string(),
            e.success.to_string(),
            e.outcome.name().to_string(),
            format!("{:.1}", e.time_s),
            first,
            format!("{:.3}", e.path_length_m),
            format!("{:.3}", e.final_x),
            format!("{:.3}", e.final_y),
        ])?;
    }
    out.flush()
}

/// Table III-style statistics of one (preset, navigator, start) group (a row of
/// `eval --json`).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    /// The preset's name.
    pub preset: String,
    /// The navigator's name.
    pub navigator: String,
    /// Start position, x (m).
    pub start_x: f64,
    /// Start position, y (m).
    pub start_y: f64,
    /// Episodes in the group.
    pub episodes: usize,
    /// Episodes that found the source.
    pub successes: usize,
    /// successes / episodes.
    pub success_rate: f64,
    /// 95% Wilson score interval of the success rate: lower end.
    pub success_ci_low: f64,
    /// Upper end of the interval.
    pub success_ci_high: f64,
    /// Mean search time over the successful episodes (s); `None` without successes.
    pub mean_time_s: Option<f64>,
    /// Median search time of the successful episodes (s).
    pub median_time_s: Option<f64>,
    /// Sample standard deviation of those times (s).
    pub std_time_s: Option<f64>,
    /// Declarations farther than the success radius from the source.
    pub wrong_declarations: usize,
}

/// Groups records by (preset, navigator, start) in first-seen order and summarises each: a
/// fold over [`Summaries`].
pub fn summarize(records: &[EpisodeRecord]) -> Vec<Summary> {
    let mut table = Summaries::default();
    for r in records {
        table.add(r);
    }
    table.rows()
}

/// Table III statistics kept up to date as episodes end: [`Summaries::add`] costs O(log n)
/// whatever was counted before (the dashboard adds each episode once), and [`Summaries::rows`]
/// equals [`summarize`] of the records added, to the bit. The mean and the standard deviation
/// are sums over the sorted success times, so a row is computed from them when asked
/// (O(successes of that group)); [`Summaries::row`] asks for one group only.
#[derive(Debug, Clone, Default)]
pub struct Summaries {
    /// The groups in first-seen order.
    groups: Vec<Group>,
    /// Each group's index in `groups`, by [`group_key`].
    index: HashMap<GroupKey, usize>,
}

/// The counts of one (preset, navigator, start) group.
#[derive(Debug, Clone)]
struct Group {
    preset: String,
    navigator: String,
    start_x: f64,
    start_y: f64,
    episodes: usize,
    wrong_declarations: usize,
    /// The successes' times (s), sorted, each with how often it occurred.
    times: BTreeMap<Time, usize>,
    successes: usize,
}

/// A time ordered by [`f64::total_cmp`], the order `summarize` sorts in.
#[derive(Debug, Clone, Copy)]
struct Time(f64);

impl PartialEq for Time {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}
impl Eq for Time {}
impl PartialOrd for Time {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Time {
    fn cmp(&self, other: &Self) -> Ordering {
        self.0.total_cmp(&other.0)
    }
}

/// The bits of a start coordinate as a group key: equal coordinates (0 and -0 too) give equal
/// keys, as `==` groups them. Starts lie in the area, so none is NaN.
fn key_bits(v: f64) -> u64 {
    (v + 0.0).to_bits()
}

/// What tells one (preset, navigator, start) group from another.
pub type GroupKey = (String, String, u64, u64);

/// The group of an episode of `navigator` on `preset` from `start`: (preset, navigator, start
/// x and y as bits, -0 as 0), the one grouping of [`summarize`] and of those who count
/// episodes beside it (the dashboard's episodes cut short).
pub fn group_key(preset: &str, navigator: &str, start: Point2<f64>) -> GroupKey {
    (
        preset.to_string(),
        navigator.to_string(),
        key_bits(start.x),
        key_bits(start.y),
    )
}

impl Summaries {
    /// Counts one episode into its group (a new group after the others).
    pub fn add(&mut self, r: &EpisodeRecord) {
        let key = group_key(&r.preset, &r.navigator, r.start());
        let groups = &mut self.groups;
        let at = *self.index.entry(key).or_insert_with(|| {
            groups.push(Group {
                preset: r.preset.clone(),
                navigator: r.navigator.clone(),
                start_x: r.start_x,
                start_y: r.start_y,
                episodes: 0,
                wrong_declarations: 0,
                times: BTreeMap::new(),
                successes: 0,
            });
            groups.len() - 1
        });
        let g = &mut self.groups[at];
        g.episodes += 1;
        if r.result.success {
            g.successes += 1;
            *g.times.entry(Time(r.result.time_s)).or_insert(0) += 1;
        }
        if r.result.outcome == Outcome::WrongDeclaration {
            g.wrong_declarations += 1;
        }
    }

    /// How many groups there are.
    pub fn len(&self) -> usize {
        self.groups.len()
    }

    /// Whether no episode was added.
    pub fn is_empty(&self) -> bool {
        self.groups.is_empty()
    }

    /// The summary of group `i` (first-seen order); `None` past the last.
    pub fn row(&self, i: usize) -> Option<Summary> {
        self.groups.get(i).map(Group::summary)
    }

    /// Every group's summary, in first-seen order.
    pub fn rows(&self) -> Vec<Summary> {
        self.groups.iter().map(Group::summary).collect()
    }
}

impl Group {
    fn summary(&self) -> Summary {
        let times: Vec<f64> = self
            .times
            .iter()
            .flat_map(|(t, &count)| std::iter::repeat_n(t.0, count))
            .collect();
        let (n, k) = (self.episodes, self.successes);
        let (lo, hi) = wilson(k, n);
        Summary {
            preset: self.preset.clone(),
            navigator: self.navigator.clone(),
            start_x: self.start_x,
            start_y: self.start_y,
            episodes: n,
            successes: k,
            success_rate: if n > 0 { k as f64 / n as f64 } else { 0.0 },
            success_ci_low: lo,
            success_ci_high: hi,
            mean_time_s: mean(&times),
            median_time_s: median(&times),
            std_time_s: std_dev(&times),
            wrong_declarations: self.wrong_declarations,
        }
    }
}

fn mean(v: &[f64]) -> Option<f64> {
    (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
}

/// Median of sorted values.
fn median(v: &[f64]) -> Option<f64> {
    let n = v.len();
    (n > 0).then(|| {
        if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        }
    })
}

/// Sample standard deviation (n - 1); 0 for a single value.
fn std_dev(v: &[f64]) -> Option<f64> {
    let m = mean(v)?;
    if v.len() < 2 {
        return Some(0.0);
    }
    Some((v.iter().map(|x| (x - m).powi(2)).sum::<f64>() / (v.len() - 1) as f64).sqrt())
}

/// 95% Wilson score interval for k successes in n trials.
pub fn wilson(k: usize, n: usize) -> (f64, f64) {
    if n == 0 {
        return (0.0, 1.0);
    }
    let z = 1.959_963_984_540_054;
    let (nf, p) = (n as f64, k as f64 / n as f64);
    let denom = 1.0 + z * z / nf;
    let centre = (p + z * z / (2.0 * nf)) / denom;
    let half = z * ((p * (1.0 - p) + z * z / (4.0 * nf)) / nf).sqrt() / denom;
    ((centre - half).max(0.0), (centre + half).min(1.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn statistics() {
        assert_eq!(median(&[1.0, 2.0, 10.0]), Some(2.0));
        assert_eq!(median(&[1.0, 2.0, 3.0, 10.0]), Some(2.5));
        let s = std_dev(&[2.0, 4.0, 4.0, 4.0, 5.0, 5.0, 7.0, 9.0]).unwrap();
        assert!((s - 2.138_089_935_299_395).abs() < 1e-12);
        // Wilson interval for 45 / 50: (0.7864, 0.9565).
        let (lo, hi) = wilson(45, 50);
        assert!(
            (lo - 0.7864).abs() < 1e-3 && (hi - 0.9565).abs() < 1e-3,
            "{lo} {hi}"
        );
        assert_eq!(wilson(0, 0), (0.0, 1.0));
    }
}
