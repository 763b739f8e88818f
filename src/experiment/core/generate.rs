//! Training data for ANFIS from the instructors (the paper's section II.B): run an instructor in
//! many simulated searches and record, for every control step after the first detection, the
//! six sensor inputs and the heading command it chose: u_x, u_y, rho, x, y, psi, psi_c
//! (or any other input row: [`GenerateSpec::inputs`]).
//!
//! The columns are the ANFIS navigator's input row ([`InputRow`], psi in [0, 2 pi)), then
//! psi_c: the instructor's command (positive = clockwise), wrapped into [-pi, pi] and, by
//! default, saturated where the robot's response saturates
//! (`sim::Robot::command_saturation`: +/-1 rad with the shipped presets' 1 rad/s limit and
//! 1 s heading time constant). A saturated row asks for exactly the turn the raw command gave,
//! so the data describe the same searches; what changes is the regression. A turn towards a
//! target behind the robot is a command near +pi or -pi, which side depending on a hair's
//! difference in heading; raw, such rows are the largest errors any fit makes, they dominate
//! the least-squares fit, and their average is about 0 ("straight on"). Saturated, they weigh
//! no more than any full-rate turn. `raw_command` keeps the commands as issued (the paper's
//! Table II range [-pi, 3.03]).

use std::sync::Arc;

use serde::{Deserialize, Serialize};

use super::navigators::{NavigatorKind, build_navigator};
use super::shape::Shape;
use super::sweep::{Prepared, RunOptions, Sweep};
use crate::anfis::{Dataset, Model, TrainData};
use crate::experiment::error::ExperimentError;
use crate::nav::{InputRow, RowBuilder, Shadowed};
use crate::sim::Robot;

/// What to run: every instructor x preset x start x seed of `sweep` (its navigators are the
/// instructors), and which rows to keep.
#[derive(Clone)]
pub struct GenerateSpec {
    /// The searches; the navigators are the instructors.
    pub sweep: Sweep,
    /// Record every `every`-th control step after the first detection.
    pub every: usize,
    /// Keep the rows of failed searches too (by default only successful searches teach).
    pub include_failures: bool,
    /// Record psi_c as issued instead of saturated at the robot's full-rate command.
    pub raw_command: bool,
    /// Drive the searches with this ANFIS model while the instructor only labels the states
    /// the model visits (`nav::Shadowed`, DAgger); `None`: the instructor drives.
    pub driver: Option<Arc<Model>>,
    /// The inputs each row records ([`InputRow::PAPER`], the paper's six, by default): each
    /// search's trace is replayed through a [`RowBuilder`] from its first step, as the ANFIS
    /// navigator builds its rows.
    pub inputs: InputRow,
}

/// The generated rows and what they came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Generated {
    /// The inputs of each row (then psi_c).
    pub inputs: InputRow,
    /// The rows: columns `inputs.columns()` (the inputs, then psi_c).
    pub data: Dataset,
    /// The searches behind them.
    pub tally: Tally,
}

/// The rows one search gave.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchRows {
    /// The search's job index in the sweep.
    pub job: usize,
    /// Whether it found the source.
    pub success: bool,
    /// Rows of `inputs.len() + 1` values, row-major.
    pub values: Vec<f64>,
}

impl GenerateSpec {
    /// The instructors whose commands make training data (`generate --instructor`, the
    /// dashboard's training dialog): the moth, the Bayesian instructor and infotaxis.
    pub const INSTRUCTORS: [NavigatorKind; 3] = [
        NavigatorKind::Moth,
        NavigatorKind::Bayes,
        NavigatorKind::Infotaxis,
    ];

    /// Searches to run.
    pub fn episodes(&self) -> usize {
        self.sweep.len()
    }

    /// Runs every search in parallel (sharing one world per (preset, seed)); rows come out in
    /// a fixed order (instructor, preset, start, seed), whatever the thread count. `tick` is
    /// called once per finished search.
    pub fn run(&self, tick: &(dyn Fn() + Sync)) -> Result<Generated, ExperimentError> {
        self.run_with(&RunOptions::default(), tick)
    }

    /// Runs the searches of `opts.shard`: their rows in the data's order. The same with and
    /// without `opts.share_world`, whatever the thread count.
    pub fn run_with(
        &self,
        opts: &RunOptions,
        tick: &(dyn Fn() + Sync),
    ) -> Result<Generated, ExperimentError> {
        Ok(self.run_kept(opts, tick)?.into_generated())
    }

    /// Runs the searches of `opts.shard`: the rows kept, by search, and the tally (what a
    /// shard file holds).
    pub fn run_kept(
        &self,
        opts: &RunOptions,
        tick: &(dyn Fn() + Sync),
    ) -> Result<Kept, ExperimentError> {
        let prepared = self.sweep.prepare()?;
        let searches = self.searches(&prepared, opts, tick)?;
        let tally = searches
            .iter()
            .map(|s| Tally::of(s.success, s.success || self.include_failures))
            .sum();
        let rows = searches
            .into_iter()
            .filter(|s| s.success || self.include_failures)
            .map(|s| (s.job, s.values))
            .collect();
        Ok(Kept::new(self.inputs, &prepared.shape(), rows, tally))
    }

    /// Every search of `opts.shard` and the rows it gave, in job order.
    pub fn searches(
        &self,
        prepared: &Prepared<'_>,
        opts: &RunOptions,
        tick: &(dyn Fn() + Sync),
    ) -> Result<Vec<SearchRows>, ExperimentError> {
        let inputs = self.inputs;
        let every = self.every.max(1);
        prepared.run_episodes(
            opts,
            true,
            |job| {
                let teacher = job.build_navigator()?;
                Ok(match &self.driver {
                    Some(model) => {
                        let driver = build_navigator(NavigatorKind::Anfis, job.preset, Some(model))
                            .map_err(|source| ExperimentError::Navigator {
                                preset: job.preset_name.to_string(),
                                navigator: "driver".to_string(),
                                source,
                            })?;
                        let (nav, labels) = Shadowed::new(driver, teacher);
                        (Box::new(nav) as Box<_>, Some(labels))
                    }
                    None => (teacher, None),
                })
            },
            |job, r, labels| {
                // One label per decision, as the trace has one row per decision (plus the end).
                let labels: Option<Vec<Option<f64>>> = labels.map(|l| match l.lock() {
                    Ok(v) => v.clone(),
                    Err(p) => p.into_inner().clone(),
                });
                tick();
                let mut values = Vec::new();
                let Some(first) = r.first_detection_s else {
                    return Ok(SearchRows {
                        job: job.index,
                        success: r.success,
                        values,
                    });
                };
                // The last trace row is the final state, with no command issued.
                let steps = &r.trace[..r.trace.len().saturating_sub(1)];
                let lim = if self.raw_command {
                    std::f64::consts::PI
                } else {
                    Robot::new(&job.preset.robot).command_saturation(job.preset.episode.dt)
                };
                let mut builder = RowBuilder::new(inputs);
                // Every step goes through the builder (the inputs that remember need them
                // all); every `every`-th from the first detection on is kept.
                let mut since_first = 0usize;
                for (i, t) in steps.iter().enumerate() {
                    let row = builder.observe(&t.readings);
                    if t.readings.t < first - 1e-9 {
                        continue;
                    }
                    since_first += 1;
                    if !(since_first - 1).is_multiple_of(every) {
                        continue;
                    }
                    let c = match &labels {
                        Some(l) => match l.get(i).copied().flatten() {
                            Some(c) => c,
                            None => continue,
                        },
                        None => t.psi_c,
                    };
                    values.extend_from_slice(row);
                    values.push(c.clamp(-lim, lim));
                }
                Ok(SearchRows {
                    job: job.index,
                    success: r.success,
                    values,
                })
            },
        )
    }
}

/// How many searches ran, found the source, and had their rows kept.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Tally {
    /// Searches run.
    pub episodes: usize,
    /// Searches that found the source.
    pub successes: usize,
    /// Searches whose rows were kept.
    pub used: usize,
}

impl Tally {
    /// One search: whether it found the source and whether its rows were kept.
    pub fn of(success: bool, used: bool) -> Tally {
        Tally {
            episodes: 1,
            successes: usize::from(success),
            used: usize::from(used),
        }
    }
}

impl std::ops::AddAssign for Tally {
    fn add_assign(&mut self, other: Tally) {
        self.episodes += other.episodes;
        self.successes += other.successes;
        self.used += other.used;
    }
}

impl std::ops::Add for Tally {
    type Output = Tally;
    fn add(mut self, other: Tally) -> Tally {
        self += other;
        self
    }
}

impl std::iter::Sum for Tally {
    fn sum<I: Iterator<Item = Tally>>(iter: I) -> Tally {
        iter.fold(Tally::default(), |a, b| a + b)
    }
}

/// The rows some searches kept, by search in the data's order, and their tally.
#[derive(Debug, Clone, PartialEq)]
pub struct Kept {
    /// The inputs of each row (then psi_c).
    pub inputs: InputRow,
    /// (job, rows of `inputs.len() + 1` values), in [`data_rank`] order.
    pub rows: Vec<(usize, Vec<f64>)>,
    /// The searches behind them.
    pub tally: Tally,
}

impl Kept {
    /// Puts `rows` (one entry per search) of a sweep of `shape` in the data's order.
    pub fn new(
        inputs: InputRow,
        shape: &Shape,
        mut rows: Vec<(usize, Vec<f64>)>,
        tally: Tally,
    ) -> Self {
        rows.sort_by_cached_key(|(job, _)| data_rank(shape, *job));
        Self {
            inputs,
            rows,
            tally,
        }
    }

    /// Rows kept, over every search.
    pub fn row_count(&self) -> usize {
        let width = self.inputs.len() + 1;
        self.rows.iter().map(|(_, v)| v.len()).sum::<usize>() / width
    }

    /// The data set.
    pub fn into_generated(self) -> Generated {
        let names: Vec<String> = self
            .inputs
            .columns()
            .iter()
            .map(|s| s.to_string())
            .collect();
        Generated {
            inputs: self.inputs,
            data: Dataset {
                cols: names.len(),
                names,
                had_header: true,
                values: self.rows.into_iter().flat_map(|(_, v)| v).collect(),
            },
            tally: self.tally,
        }
    }
}

/// A job's place in the data: instructor-major (instructor, preset, start, seed), so that a
/// fused set is the instructors' sets one after another.
pub fn data_rank(shape: &Shape, job: usize) -> usize {
    let at = shape.place(job);
    ((at.navigator * shape.presets + at.preset) * shape.starts + at.start) * shape.seeds + at.seed
}

impl Generated {
    /// Appends `other`'s rows and adds its tally; refused unless it has the same columns.
    pub fn append(&mut self, other: &Generated) -> crate::anfis::Result<()> {
        self.data.append(&other.data)?;
        self.tally += other.tally;
        Ok(())
    }

    /// The rows as ANFIS training data, the columns named.
    pub fn train_data(&self) -> crate::anfis::Result<TrainData> {
        self.data.clone().into_train_data()
    }
}
