//! Sweeps: every combination of presets x navigators x start positions x seeds, the one
//! expansion behind `eval` (batches of episodes) and `generate` (training data). A job's
//! index gives its place in a fixed order (preset, navigator, start, seed; seeds fastest), so
//! jobs are made on demand, never all held at once, and results in job order do not depend on
//! the thread count. The jobs of one (preset, seed) pair run in lockstep against one world
//! (module `shared`) unless told otherwise; a [`Shard`] runs some pairs only.

use std::sync::Arc;

use nalgebra::Point2;
use rayon::prelude::*;

use super::episode::run_episode;
use super::navigators::NavigatorFactory;
use super::outcome::EpisodeResult;
use super::preset::Preset;
use super::schedule::{estimated_s, longest_first, run_greedy};
use super::shape::{Place, Shape};
use super::shard::Shard;
use super::shared::{Entrant, run_shared};
use crate::base::Checked;
use crate::experiment::error::ExperimentError;
use crate::nav::Navigator;

/// How a sweep's episodes run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunOptions {
    /// Which share of the sweep to run.
    pub shard: Shard,
    /// Run the episodes of one (preset, seed) in lockstep against one world (the default);
    /// `false` gives each episode its own world. Results are the same either way.
    pub share_world: bool,
}

impl Default for RunOptions {
    fn default() -> Self {
        Self {
            shard: Shard::WHOLE,
            share_world: true,
        }
    }
}

/// What to run: every combination of the lists.
///
/// ```
/// use anfis_osl::experiment::summarize;
/// use anfis_osl::experiment::{NavigatorKind, Preset, Sweep};
///
/// // The paper's Test 2 wind, a short warm-up; moth and Bayes, three seeds each.
/// let test2 = Preset::parse("(wind: (u0: (1.0, 0.0)), episode: (warmup_s: 60.0))", "t2")?;
/// let sweep = Sweep {
///     presets: vec![("test2".into(), test2)],
///     navigators: vec![NavigatorKind::Moth.factory(None), NavigatorKind::Bayes.factory(None)],
///     starts: Vec::new(),
///     seeds: vec![1, 2, 3],
/// };
/// let records = sweep.run(&|| {})?;
/// assert_eq!(records.len(), 6);
/// let table = summarize(&records);
/// assert_eq!(table.len(), 2);
/// assert!(table.iter().all(|row| row.episodes == 3));
/// # Ok::<(), anfis_osl::experiment::ExperimentError>(())
/// ```
#[derive(Clone)]
pub struct Sweep {
    /// (name for reports, preset).
    pub presets: Vec<(String, Checked<Preset>)>,
    /// The navigators, each making a fresh one per episode.
    pub navigators: Vec<Arc<dyn NavigatorFactory>>,
    /// Start positions (m); empty keeps each preset's own.
    pub starts: Vec<Point2<f64>>,
    /// Seeds of the wind and plume noise.
    pub seeds: Vec<u64>,
}

/// One episode of a sweep.
#[derive(Clone, Copy)]
pub struct Job<'a> {
    /// Place in the sweep's order.
    pub index: usize,
    /// The preset's name in reports.
    pub preset_name: &'a str,
    /// The preset, with the job's start.
    pub preset: &'a Checked<Preset>,
    /// Makes the job's navigator.
    pub navigator: &'a dyn NavigatorFactory,
    /// The seed.
    pub seed: u64,
    /// Index into [`Sweep::presets`].
    pub preset_index: usize,
    /// Index into [`Sweep::navigators`].
    pub navigator_index: usize,
    /// Index into [`Sweep::starts`] (`None`: the preset's own start).
    pub start_index: Option<usize>,
    /// Index into [`Sweep::seeds`].
    pub seed_index: usize,
}

impl Job<'_> {
    /// A fresh navigator for the job (an error names the preset and the navigator).
    pub fn build_navigator(&self) -> Result<Box<dyn Navigator>, ExperimentError> {
        self.navigator
            .build(self.preset)
            .map_err(|source| ExperimentError::Navigator {
                preset: self.preset_name.to_string(),
                navigator: self.navigator.name().to_string(),
                source,
            })
    }
}

/// A sweep whose presets (with every start) and navigators were checked: ready to run.
pub struct Prepared<'a> {
    sweep: &'a Sweep,
    /// Every preset with every start, preset-major.
    variants: Vec<Checked<Preset>>,
    shape: Shape,
}

impl Sweep {
    /// The sizes of its lists.
    pub fn shape(&self) -> Shape {
        Shape {
            presets: self.presets.len(),
            navigators: self.navigators.len(),
            starts: self.starts.len().max(1),
            seeds: self.seeds.len(),
        }
    }

    /// Episodes in the sweep (saturating: a count beyond `usize` is `usize::MAX`).
    pub fn len(&self) -> usize {
        self.shape().len()
    }

    /// Whether the sweep has no episode.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Checks the sweep's size (it must fit in a count), every preset with every start, and
    /// that every navigator can be built on every preset, before any episode runs: an error
    /// names the preset and the navigator.
    pub fn prepare(&self) -> Result<Prepared<'_>, ExperimentError> {
        let shape = self.shape();
        shape.checked_len()?;
        // Statistics group by these names: a repeat would count the same searches twice.
        once("preset", self.presets.iter().map(|(n, _)| n.clone()))?;
        once(
            "navigator",
            self.navigators.iter().map(|n| n.name().to_string()),
        )?;
        once(
            "start",
            self.starts.iter().map(|s| format!("({}, {})", s.x, s.y)),
        )?;
        once("seed", self.seeds.iter().map(u64::to_string))?;
        let mut variants = Vec::new();
        for (name, preset) in &self.presets {
            for nav in &self.navigators {
                nav.build(preset)
                    .map_err(|source| ExperimentError::Navigator {
                        preset: name.clone(),
                        navigator: nav.name().to_string(),
                        source,
                    })?;
            }
            if self.starts.is_empty() {
                variants.push(preset.clone());
            }
            for &s in &self.starts {
                let with = preset.with_start(s).map_err(|e| {
                    ExperimentError::invalid(format!("{name} (start {}, {})", s.x, s.y), e)
                })?;
                variants.push(with);
            }
        }
        Ok(Prepared {
            sweep: self,
            variants,
            shape,
        })
    }
}

impl Prepared<'_> {
    /// The sweep.
    pub fn sweep(&self) -> &Sweep {
        self.sweep
    }

    /// Episodes in the sweep.
    pub fn len(&self) -> usize {
        self.sweep.len()
    }

    /// Whether the sweep has no episode.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The sizes of the sweep's lists.
    pub fn shape(&self) -> Shape {
        self.shape
    }

    /// The job at `index` (< `len()`).
    pub fn job(&self, index: usize) -> Job<'_> {
        let s = self.sweep;
        let at = self.shape.place(index);
        Job {
            index,
            preset_name: &s.presets[at.preset].0,
            preset: &self.variants[at.preset * self.shape.starts + at.start],
            navigator: s.navigators[at.navigator].as_ref(),
            seed: s.seeds[at.seed],
            preset_index: at.preset,
            navigator_index: at.navigator,
            start_index: (!s.starts.is_empty()).then_some(at.start),
            seed_index: at.seed,
        }
    }

    /// The index of a job by its place in each list.
    pub fn index_of(&self, preset: usize, navigator: usize, start: usize, seed: usize) -> usize {
        self.shape.index(Place {
            preset,
            navigator,
            start,
            seed,
        })
    }

    /// Runs the episodes of `opts.shard` in parallel, each with the navigator (and a state
    /// `S`) that `start` makes for its job; `end` turns each result into a `T`. The worlds
    /// estimated costliest start first (module `schedule`); results come in job order
    /// whatever the thread count, and are the same with or without `opts.share_world`. The
    /// first error stops the run.
    pub fn run_episodes<S, T>(
        &self,
        opts: &RunOptions,
        keep_trace: bool,
        start: impl Fn(Job<'_>) -> Result<(Box<dyn Navigator>, S), ExperimentError> + Sync,
        end: impl Fn(Job<'_>, EpisodeResult, S) -> Result<T, ExperimentError> + Sync,
    ) -> Result<Vec<T>, ExperimentError>
    where
        S: Send,
        T: Send,
    {
        self.shape.shard_len(opts.shard)?;
        let navigators: Vec<&dyn NavigatorFactory> =
            self.sweep.navigators.iter().map(|n| n.as_ref()).collect();
        if !opts.share_world {
            // Each job's world and navigator, by (preset with start, navigator).
            let costs: Vec<f64> = self
                .variants
                .iter()
                .flat_map(|p| navigators.iter().map(|&n| estimated_s(p, 1.0, &[n], 1.0)))
                .collect();
            let jobs = longest_first(self.shape.shard_jobs(opts.shard), |i| {
                let at = self.shape.place(i);
                costs[(at.preset * self.shape.starts + at.start) * self.shape.navigators
                    + at.navigator]
            });
            let mut all = run_greedy(jobs, |i| {
                let job = self.job(i);
                let (nav, state) = start(job)?;
                let r = run_episode(job.preset, nav, job.seed, keep_trace);
                Ok(vec![(i, end(job, r, state)?)])
            })?;
            all.sort_unstable_by_key(|(i, _)| *i);
            return Ok(all.into_iter().map(|(_, t)| t).collect());
        }
        // A pair's world, with every navigator driving a robot from every start.
        let starts = self.shape.starts as f64;
        let costs: Vec<f64> = (0..self.shape.presets)
            .map(|p| {
                let preset = &self.variants[p * self.shape.starts];
                estimated_s(preset, 1.0, &navigators, starts)
            })
            .collect();
        let pairs = longest_first(
            (0..self.shape.pairs())
                .filter(|&g| opts.shard.holds(g))
                .collect(),
            |g| costs[g / self.shape.seeds],
        );
        // Each pair's results are appended to its worker's list at once, so that a run holds
        // one copy of them (and briefly a second while the lists are joined).
        let mut all: Vec<(usize, T)> = run_greedy(pairs, |g| {
            let jobs: Vec<Job<'_>> = self.shape.pair_jobs(g).map(|i| self.job(i)).collect();
            let seed = self.sweep.seeds[g % self.sweep.seeds.len()];
            // A preset with a `layout` draws its source and start from the seed, the same
            // for every search of the pair (as `Episode::new` does for one).
            let placed: Vec<_> = jobs.iter().map(|j| j.preset.for_seed(seed)).collect();
            let mut states = Vec::with_capacity(jobs.len());
            let mut entrants: Vec<Entrant<'_>> = Vec::with_capacity(jobs.len());
            for (job, preset) in jobs.iter().zip(&placed) {
                let (nav, state) = start(*job)?;
                entrants.push((preset, nav));
                states.push(state);
            }
            let results = run_shared(entrants, seed, keep_trace);
            jobs.into_iter()
                .zip(results.into_iter().zip(states))
                .map(|(job, (r, state))| Ok((job.index, end(job, r, state)?)))
                .collect()
        })?;
        all.sort_unstable_by_key(|(i, _)| *i);
        Ok(all.into_iter().map(|(_, t)| t).collect())
    }

    /// Runs `f` on every job in parallel; the results come in job order, whatever the thread
    /// count. The first error stops the run.
    pub fn par_map<T, F>(&self, f: F) -> Result<Vec<T>, ExperimentError>
    where
        T: Send,
        F: Fn(Job<'_>) -> Result<T, ExperimentError> + Sync + Send,
    {
        (0..self.len())
            .into_par_iter()
            .map(|i| f(self.job(i)))
            .collect()
    }
}

/// Refuses a `what` given twice in `names` (the summaries would count its searches twice).
fn once(what: &str, names: impl Iterator<Item = String>) -> Result<(), ExperimentError> {
    let mut seen = std::collections::HashSet::new();
    for n in names {
        if !seen.insert(n.clone()) {
            return Err(ExperimentError::BadSweep {
                what: format!(
                    "{what} `{n}` is given twice: its searches would be counted twice in the summary"
                ),
            });
        }
    }
    Ok(())
}
