//! A recorded search replayed: the world of its preset and seed simulated again (the plume
//! does not depend on the robot, so it is the plume the search met), and the trace's rows
//! at any step. Checkpoints of the world every [`CHECKPOINT_STEPS`] steps make going back
//! cheap. `anfis-osl replay` and its screen read it.

use super::preset::Preset;
use super::trace::TraceRow;
use crate::base::{Allow, Checked, Estimate};
use crate::experiment::ExperimentError;
use crate::sim::World;
use crate::sim::geom::distance;
use nalgebra::Vector2;

/// Steps between the kept copies of the world.
pub const CHECKPOINT_STEPS: usize = 100;

/// A trace and its world at one of its steps.
#[derive(Debug, Clone)]
pub struct Replay {
    rows: Vec<TraceRow>,
    /// The world after `k * CHECKPOINT_STEPS` steps, for every k reached so far.
    checkpoints: Vec<World>,
    world: World,
    /// Steps the world has advanced since the warm-up: the row it shows.
    at: usize,
}

impl Replay {
    /// The trace `rows` (of `file`) in the world of `preset` (called `name` in messages) and
    /// `seed`, at its first row.
    /// Refused when the trace is longer than the preset's episodes, or does not start where
    /// the preset (with the seed's layout) starts the robot: then it is not a search of them.
    pub fn new(
        preset: &Checked<Preset>,
        name: &str,
        seed: u64,
        mut rows: Vec<TraceRow>,
        file: &str,
    ) -> Result<Self, ExperimentError> {
        let bad = |line: Option<usize>, what: String| ExperimentError::Trace {
            file: file.to_string(),
            line,
            what,
        };
        if rows.is_empty() {
            return Err(bad(None, "the trace has no rows".into()));
        }
        let p = preset.for_seed(seed);
        let ep = &p.episode;
        let most = (ep.time_limit_s / ep.dt).ceil() as usize + 1;
        if rows.len() > most {
            return Err(bad(
                None,
                format!(
                    "{} rows: a search of {} (episode.time_limit_s {} s at dt {} s) has at most {most}",
                    rows.len(),
                    name,
                    ep.time_limit_s,
                    ep.dt
                ),
            ));
        }
        let start = p.robot.start;
        let first = rows[0].readings.position;
        if distance(&first, &start) > 1e-6 {
            return Err(bad(
                Some(2),
                format!(
                    "the trace starts at ({}, {}) m, but {} with seed {seed} starts the robot at ({}, {}) m: give the --preset, --seed, --source and --random-layout it ran with",
                    first.x, first.y, name, start.x, start.y
                ),
            ));
        }
        // Simulating the world to the trace's end, and the copies kept of it, checked before
        // any of it is done.
        let whole = super::cost::world(&p);
        let share = (ep.warmup_s + rows.len() as f64 * ep.dt) / (ep.warmup_s + ep.time_limit_s);
        let copies = (rows.len() / CHECKPOINT_STEPS + 2) as f64;
        let estimate = Estimate::new(whole.cpu_s * share.min(1.0), whole.bytes * copies);
        crate::base::cost::check(
            format!("replaying {file}"),
            estimate,
            || {
                format!(
                    "{} rows, and a copy of the world every {CHECKPOINT_STEPS} steps",
                    rows.len()
                )
            },
            Allow::flag(false),
        )
        .map_err(|e| bad(None, e.to_string()))?;
        let threshold = p.sensor.threshold;
        for r in &mut rows {
            r.readings.detected = r.readings.rho > threshold;
        }
        let mut world = World::new(p.world(), seed);
        world.warm_up(ep.warmup_s);
        let mut replay = Self {
            rows,
            checkpoints: vec![world.clone()],
            world,
            at: 0,
        };
        // Every row's readings against the world's at its step (this also keeps the
        // checkpoints): a trace of another preset, seed or movie is refused, not shown over
        // a plume it never met.
        for k in 0..replay.rows.len() {
            replay.seek(k);
            if let Some((rho, wind)) = replay.mismatch() {
                let r = &replay.rows[k].readings;
                return Err(bad(
                    Some(k + 2),
                    format!(
                        "at t {:.1} s the trace read rho {} and wind ({}, {}) m/s at ({}, {}) m, where {name} with seed {seed} gives rho {rho} and wind ({}, {}) m/s: it is not a search of this world (give the --preset, --seed, --source, --random-layout and --plume-movie it ran with)",
                        r.t, r.rho, r.wind.x, r.wind.y, r.position.x, r.position.y, wind.x, wind.y
                    ),
                ));
            }
        }
        replay.seek(0);
        Ok(replay)
    }

    /// The trace's rows.
    pub fn rows(&self) -> &[TraceRow] {
        &self.rows
    }
    /// The row the world shows.
    pub fn at(&self) -> usize {
        self.at
    }
    /// The world at that row's step.
    pub fn world(&self) -> &World {
        &self.world
    }
    /// That row.
    pub fn row(&self) -> &TraceRow {
        &self.rows[self.at]
    }

    /// Moves to row `k` (clamped to the trace): forward by stepping the world, back from the
    /// nearest checkpoint before it.
    pub fn seek(&mut self, k: usize) {
        let k = k.min(self.rows.len() - 1);
        if k < self.at {
            let c = (k / CHECKPOINT_STEPS).min(self.checkpoints.len() - 1);
            self.world = self.checkpoints[c].clone();
            self.at = c * CHECKPOINT_STEPS;
        }
        while self.at < k {
            self.world.advance_environment();
            self.at += 1;
            if self.at.is_multiple_of(CHECKPOINT_STEPS)
                && self.checkpoints.len() == self.at / CHECKPOINT_STEPS
            {
                self.checkpoints.push(self.world.clone());
            }
        }
    }

    /// The row whose time is nearest `t_s` (s since the search started).
    pub fn row_at(&self, t_s: f64) -> usize {
        let dt = self.world.config().dt;
        ((t_s / dt).round().max(0.0) as usize).min(self.rows.len() - 1)
    }

    /// What the world's sensors read where the row's robot was (concentration, saturated as
    /// the sensor saturates, and wind in m/s), when it differs from the row's readings: never
    /// for a trace of this world.
    fn mismatch(&self) -> Option<(f64, Vector2<f64>)> {
        let r = &self.row().readings;
        let cfg = self.world.config();
        let rho = (self.world.concentration_at(&r.position)).min(cfg.sensor.max_reading);
        let wind = self.world.environment().sense_wind(&r.position);
        let near = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0);
        let same = near(rho, r.rho) && near(wind.x, r.wind.x) && near(wind.y, r.wind.y);
        (!same).then_some((rho, wind))
    }
}
