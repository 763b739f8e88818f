//! Training data for ANFIS from the instructors (the paper's section II.B): run an instructor in
//! many simulated searches and record, for every control step after the first detection, the
//! six sensor inputs and the heading command it chose: u_x, u_y, rho, x, y, psi, psi_c.
//!
//! psi is written in [0, 2 pi), the convention of the ANFIS navigator's input (see
//! `nav::anfis::anfis_heading`). psi_c is the instructor's command (positive = clockwise),
//! wrapped into [-pi, pi] and, by default, saturated where the robot's response saturates
//! (`sim::Robot::command_saturation`: +/-1 rad with the shipped presets' 1 rad/s limit and
//! 1 s heading time constant). A saturated row asks for exactly the turn the raw command gave,
//! so the data describe the same searches; what changes is the regression. A turn towards a
//! target behind the robot is a command near +pi or -pi, which side depending on a hair's
//! difference in heading; raw, such rows are the largest errors any fit makes, they dominate
//! the least-squares fit, and their average is about 0 ("straight on"). Saturated, they weigh
//! no more than any full-rate turn. `raw_command` keeps the commands as issued (the paper's
//! Table II range [-pi, 3.03]).

use std::sync::Arc;

use rayon::prelude::*;

use super::episode::Episode;
use super::navigators::{NavigatorKind, build_navigator};
use super::preset::Preset;
use crate::anfis::Model;
use crate::nav::Shadowed;
use crate::nav::anfis::anfis_heading;
use crate::sim::{FieldError, Robot};

/// Column names, in order: the six ANFIS inputs, then the output.
pub const COLUMNS: [&str; 7] = ["u_x", "u_y", "rho", "x", "y", "psi", "psi_c"];

/// What to run: every instructor x preset x start x seed.
#[derive(Debug, Clone)]
pub struct GenerateSpec {
    pub instructors: Vec<NavigatorKind>,
    pub presets: Vec<(String, Preset)>,
    /// Start positions (m); empty keeps each preset's.
    pub starts: Vec<(f64, f64)>,
    pub seeds: Vec<u64>,
    /// Record every `every`-th control step after the first detection.
    pub every: usize,
    /// Keep the rows of failed searches too (by default only successful searches teach).
    pub include_failures: bool,
    /// Record psi_c as issued instead of saturated at the robot's full-rate command.
    pub raw_command: bool,
    /// Drive the searches with this ANFIS model while the instructor only labels the states
    /// the model visits (`nav::shadow`, DAgger); `None`: the instructor drives.
    pub driver: Option<Arc<Model>>,
}

/// The generated rows and what they came from.
#[derive(Debug, Clone, PartialEq)]
pub struct Generated {
    pub rows: Vec<[f64; 7]>,
    pub episodes: usize,
    pub successes: usize,
    /// Episodes whose rows were kept.
    pub used: usize,
}

impl GenerateSpec {
    pub fn episodes(&self) -> usize {
        self.instructors.len() * self.presets.len() * self.starts.len().max(1) * self.seeds.len()
    }

    /// Runs every search in parallel; rows come out in a fixed order (instructor, preset,
    /// start, seed), whatever the thread count. `tick` is called once per finished search.
    pub fn run(&self, tick: &(dyn Fn() + Sync)) -> Result<Generated, (String, Vec<FieldError>)> {
        let starts: Vec<Option<(f64, f64)>> = if self.starts.is_empty() {
            vec![None]
        } else {
            self.starts.iter().map(|&s| Some(s)).collect()
        };
        let mut jobs = Vec::new();
        for &kind in &self.instructors {
            for (name, preset) in &self.presets {
                for start in &starts {
                    let mut p = preset.clone();
                    if let Some(s) = start {
                        p.robot.start = *s;
                    }
                    let errs = p.validate();
                    if !errs.is_empty() {
                        return Err((name.clone(), errs));
                    }
                    for &seed in &self.seeds {
                        jobs.push((name.as_str(), p.clone(), kind, seed));
                    }
                }
            }
        }
        let every = self.every.max(1);
        let raw = self.raw_command;
        let per_episode: Vec<(bool, Vec<[f64; 7]>)> = jobs
            .par_iter()
            .map(|(name, p, kind, seed)| {
                let teacher = build_navigator(*kind, p, None)
                    .map_err(|e| (name.to_string(), vec![FieldError::new("instructor", e)]))?;
                let (nav, labels) = match &self.driver {
                    Some(model) => {
                        let driver = build_navigator(NavigatorKind::Anfis, p, Some(model))
                            .map_err(|e| (name.to_string(), vec![FieldError::new("driver", e)]))?;
                        let (nav, labels) = Shadowed::new(driver, teacher);
                        (Box::new(nav) as Box<_>, Some(labels))
                    }
                    None => (teacher, None),
                };
                let ep = Episode::new(p, nav, *seed, true).map_err(|e| (name.to_string(), e))?;
                let r = ep.finish();
                // One label per decision, as the trace has one row per decision (plus the end).
                let labels: Option<Vec<Option<f64>>> = labels.map(|l| match l.lock() {
                    Ok(v) => v.clone(),
                    Err(p) => p.into_inner().clone(),
                });
                tick();
                let Some(first) = r.first_detection_s else {
                    return Ok((r.success, Vec::new()));
                };
                // The last trace row is the final state, with no command issued.
                let steps = &r.trace[..r.trace.len().saturating_sub(1)];
                let lim = if raw {
                    std::f64::consts::PI
                } else {
                    Robot::new(&p.robot).command_saturation(p.episode.dt)
                };
                let rows = steps
                    .iter()
                    .enumerate()
                    .filter(|(_, t)| t.t >= first - 1e-9)
                    .step_by(every)
                    .filter_map(|(i, t)| {
                        let c = match &labels {
                            Some(l) => l.get(i).copied().flatten()?,
                            None => t.psi_c,
                        };
                        let h = anfis_heading(t.psi);
                        Some([t.u_x, t.u_y, t.rho, t.x, t.y, h, c.clamp(-lim, lim)])
                    })
                    .collect();
                Ok((r.success, rows))
            })
            .collect::<Result<_, _>>()?;
        let successes = per_episode.iter().filter(|(s, _)| *s).count();
        let mut rows = Vec::new();
        let mut used = 0;
        for (success, r) in per_episode {
            if success || self.include_failures {
                used += 1;
                rows.extend(r);
            }
        }
        Ok(Generated {
            rows,
            episodes: self.episodes(),
            successes,
            used,
        })
    }
}

/// (min, max) of every column: the paper's Table II "discourse of universe".
pub fn column_ranges(rows: &[[f64; 7]]) -> [(f64, f64); 7] {
    let mut r = [(f64::INFINITY, f64::NEG_INFINITY); 7];
    for row in rows {
        for (c, &v) in row.iter().enumerate() {
            r[c].0 = r[c].0.min(v);
            r[c].1 = r[c].1.max(v);
        }
    }
    r
}
