//! Batches of episodes over presets x navigators x start positions x seeds, run in parallel
//! (rayon) and summarised as in the paper's Table III. Each episode depends only on its own
//! (preset, navigator, start, seed), so results do not depend on the thread count.

use rayon::prelude::*;
use serde::Serialize;

use std::sync::Arc;

use super::episode::{EpisodeResult, run_episode};
use super::navigators::{NavigatorKind, build_navigator};
use super::preset::Preset;
use crate::anfis::Model;
use crate::sim::FieldError;

/// What to run: every combination of the lists.
#[derive(Debug, Clone)]
pub struct BatchSpec {
    /// (name for reports, preset).
    pub presets: Vec<(String, Preset)>,
    pub navigators: Vec<NavigatorKind>,
    /// Start positions (m); `None` keeps the preset's.
    pub starts: Vec<Option<(f64, f64)>>,
    pub seeds: Vec<u64>,
    /// The trained model for `NavigatorKind::Anfis`.
    pub model: Option<Arc<Model>>,
}

/// One episode of a batch.
#[derive(Debug, Clone, Serialize)]
pub struct EpisodeRecord {
    pub preset: String,
    pub navigator: String,
    pub start_x: f64,
    pub start_y: f64,
    #[serde(flatten)]
    pub result: EpisodeResult,
}

struct Job<'a> {
    name: &'a str,
    preset: Preset,
    kind: NavigatorKind,
    seed: u64,
}

impl BatchSpec {
    fn jobs(&self) -> Vec<Job<'_>> {
        let starts = if self.starts.is_empty() {
            vec![None]
        } else {
            self.starts.clone()
        };
        let mut jobs = Vec::new();
        for (name, preset) in &self.presets {
            for &kind in &self.navigators {
                for start in &starts {
                    let mut p = preset.clone();
                    if let Some(s) = start {
                        p.robot.start = *s;
                    }
                    for &seed in &self.seeds {
                        jobs.push(Job {
                            name,
                            preset: p.clone(),
                            kind,
                            seed,
                        });
                    }
                }
            }
        }
        jobs
    }

    pub fn episodes(&self) -> usize {
        self.presets.len() * self.navigators.len() * self.starts.len().max(1) * self.seeds.len()
    }

    /// Runs every episode; `tick` is called once per finished episode (from worker threads).
    pub fn run(
        &self,
        tick: &(dyn Fn() + Sync),
    ) -> Result<Vec<EpisodeRecord>, (String, Vec<FieldError>)> {
        let jobs = self.jobs();
        for j in &jobs {
            let errs = j.preset.validate();
            if !errs.is_empty() {
                return Err((j.name.to_string(), errs));
            }
        }
        for &kind in &self.navigators {
            if let Some((name, p)) = self.presets.first() {
                build_navigator(kind, p, self.model.as_ref())
                    .map_err(|e| (name.clone(), vec![FieldError::new("navigator", e)]))?;
            }
        }
        jobs.par_iter()
            .map(|j| {
                let nav = build_navigator(j.kind, &j.preset, self.model.as_ref())
                    .map_err(|e| (j.name.to_string(), vec![FieldError::new("navigator", e)]))?;
                let result = run_episode(&j.preset, nav, j.seed, false)
                    .map_err(|e| (j.name.to_string(), e))?;
                tick();
                Ok(EpisodeRecord {
                    preset: j.name.to_string(),
                    navigator: j.kind.name().to_string(),
                    start_x: j.preset.robot.start.0,
                    start_y: j.preset.robot.start.1,
                    result,
                })
            })
            .collect()
    }
}

/// Table III-style statistics of one (preset, navigator, start) group.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Summary {
    pub preset: String,
    pub navigator: String,
    pub start_x: f64,
    pub start_y: f64,
    pub episodes: usize,
    pub successes: usize,
    pub success_rate: f64,
    /// 95% Wilson score interval of the success rate.
    pub success_ci_low: f64,
    pub success_ci_high: f64,
    /// Search time over the successful episodes (s); `None` without successes.
    pub mean_time_s: Option<f64>,
    pub median_time_s: Option<f64>,
    pub std_time_s: Option<f64>,
    pub wrong_declarations: usize,
}

/// Groups records by (preset, navigator, start) in first-seen order and summarises each.
pub fn summarize(records: &[EpisodeRecord]) -> Vec<Summary> {
    let mut keys: Vec<(String, String, f64, f64)> = Vec::new();
    for r in records {
        let k = (r.preset.clone(), r.navigator.clone(), r.start_x, r.start_y);
        if !keys.contains(&k) {
            keys.push(k);
        }
    }
    keys.into_iter()
        .map(|(preset, navigator, sx, sy)| {
            let group: Vec<&EpisodeRecord> = records
                .iter()
                .filter(|r| {
                    r.preset == preset
                        && r.navigator == navigator
                        && r.start_x == sx
                        && r.start_y == sy
                })
                .collect();
            let n = group.len();
            let mut times: Vec<f64> = group
                .iter()
                .filter(|r| r.result.success)
                .map(|r| r.result.time_s)
                .collect();
            times.sort_by(f64::total_cmp);
            let k = times.len();
            let (lo, hi) = wilson(k, n);
            let wrong = group
                .iter()
                .filter(|r| r.result.outcome == super::episode::Outcome::WrongDeclaration)
                .count();
            Summary {
                preset,
                navigator,
                start_x: sx,
                start_y: sy,
                episodes: n,
                successes: k,
                success_rate: if n > 0 { k as f64 / n as f64 } else { 0.0 },
                success_ci_low: lo,
                success_ci_high: hi,
                mean_time_s: mean(&times),
                median_time_s: median(&times),
                std_time_s: std_dev(&times),
                wrong_declarations: wrong,
            }
        })
        .collect()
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
