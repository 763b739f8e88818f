//! Sweeps: every combination of presets x navigators x start positions x seeds, the one
//! expansion behind `eval` (batches of episodes) and `generate` (training data). A job's
//! index gives its place in a fixed order (preset, navigator, start, seed; seeds fastest), so
//! jobs are made on demand, never all held at once, and results in job order do not depend on
//! the thread count.

use std::sync::Arc;

use nalgebra::Point2;
use rayon::prelude::*;

use super::error::ExperimentError;
use super::navigators::NavigatorFactory;
use super::preset::Preset;
use crate::base::Checked;

/// What to run: every combination of the lists.
///
/// ```
/// use anfis_osl::experiment::batch::summarize;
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

/// A sweep whose presets (with every start) and navigators were checked: ready to run.
pub struct Prepared<'a> {
    sweep: &'a Sweep,
    /// Every preset with every start, preset-major.
    variants: Vec<Checked<Preset>>,
    starts: usize,
}

impl Sweep {
    /// Episodes in the sweep (saturating: a count beyond `usize` is `usize::MAX`).
    pub fn len(&self) -> usize {
        [
            self.presets.len(),
            self.navigators.len(),
            self.starts.len().max(1),
            self.seeds.len(),
        ]
        .into_iter()
        .fold(1usize, usize::saturating_mul)
    }

    /// Whether the sweep has no episode.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Checks every preset with every start, and that every navigator can be built on every
    /// preset, before any episode runs: an error names the preset and the navigator.
    pub fn prepare(&self) -> Result<Prepared<'_>, ExperimentError> {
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
            starts: self.starts.len().max(1),
        })
    }
}

impl Prepared<'_> {
    /// Episodes in the sweep.
    pub fn len(&self) -> usize {
        self.sweep.len()
    }

    /// Whether the sweep has no episode.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The job at `index` (< `len()`).
    pub fn job(&self, index: usize) -> Job<'_> {
        let s = self.sweep;
        let seeds = s.seeds.len();
        let (seed_index, rest) = (index % seeds, index / seeds);
        let (start, rest) = (rest % self.starts, rest / self.starts);
        let navs = s.navigators.len();
        let (navigator_index, preset_index) = (rest % navs, rest / navs);
        Job {
            index,
            preset_name: &s.presets[preset_index].0,
            preset: &self.variants[preset_index * self.starts + start],
            navigator: s.navigators[navigator_index].as_ref(),
            seed: s.seeds[seed_index],
            preset_index,
            navigator_index,
            start_index: (!s.starts.is_empty()).then_some(start),
            seed_index,
        }
    }

    /// The index of a job by its place in each list.
    pub fn index_of(&self, preset: usize, navigator: usize, start: usize, seed: usize) -> usize {
        let s = self.sweep;
        ((preset * s.navigators.len() + navigator) * self.starts + start) * s.seeds.len() + seed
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
