//! One robot's search, apart from the world it searches in: its navigator, its counters, its
//! trace and how it ended. The robot and the environment are the caller's, so the same rules
//! serve an [`Episode`](crate::experiment::Episode) (one robot in its own world) and the lockstep runs of
//! [`shared`](super::shared) (many robots in one environment).

use nalgebra::Point2;

use super::outcome::{EpisodeResult, Outcome};
use super::preset::Preset;
use super::trace::TraceRow;
use crate::base::Checked;
use crate::nav::{Decision, Navigator, Phase};
use crate::sim::Readings;
use crate::sim::geom::distance;

/// A search in progress.
pub(crate) struct Search {
    nav: Box<dyn Navigator>,
    seed: u64,
    source: Point2<f64>,
    success_radius_m: f64,
    max_steps: usize,
    keep_trace: bool,
    trace: Vec<TraceRow>,
    first_detection_s: Option<f64>,
    path_length_m: f64,
    steps: usize,
    last: Option<(Readings, Decision)>,
    outcome: Option<Outcome>,
}

impl Search {
    /// A search with `nav` on `preset`'s world of `seed`, the robot `start_distance_m` (m) from
    /// the source; it has ended already when that is within the success radius.
    pub fn new(
        preset: &Checked<Preset>,
        nav: Box<dyn Navigator>,
        seed: u64,
        keep_trace: bool,
        start_distance_m: f64,
    ) -> Self {
        let ep = &preset.episode;
        let mut s = Self {
            nav,
            seed,
            source: preset.source.position,
            success_radius_m: ep.success_radius_m,
            max_steps: (ep.time_limit_s / ep.dt).round() as usize,
            keep_trace,
            trace: Vec::new(),
            first_detection_s: None,
            path_length_m: 0.0,
            steps: 0,
            last: None,
            outcome: None,
        };
        s.check_end(start_distance_m);
        s
    }

    pub fn navigator(&self) -> &dyn Navigator {
        self.nav.as_ref()
    }
    pub fn last(&self) -> Option<&(Readings, Decision)> {
        self.last.as_ref()
    }
    pub fn trace(&self) -> &[TraceRow] {
        &self.trace
    }

    /// The steps kept so far, removed (see `Episode::take_trace`).
    pub fn take_trace(&mut self) -> Vec<TraceRow> {
        std::mem::take(&mut self.trace)
    }
    pub fn outcome(&self) -> Option<Outcome> {
        self.outcome
    }
    pub fn first_detection_s(&self) -> Option<f64> {
        self.first_detection_s
    }
    pub fn path_length_m(&self) -> f64 {
        self.path_length_m
    }
    /// Control steps taken: the search's clock is `steps x dt`.
    pub fn steps(&self) -> usize {
        self.steps
    }

    fn check_end(&mut self, distance_to_source_m: f64) {
        if distance_to_source_m <= self.success_radius_m {
            self.outcome = Some(Outcome::Found);
        } else if self.steps >= self.max_steps {
            self.outcome = Some(Outcome::TimeLimit);
        }
    }

    /// The navigator's turn on readings `r`: the heading command (rad) the robot is to step
    /// with, or `None` when the navigator declared the source (the search has then ended).
    /// Only called while the search has not ended.
    pub fn decide(&mut self, r: Readings) -> Option<f64> {
        let d = self.nav.decide(&r);
        let estimate = self.nav.estimate();
        self.apply(r, d, estimate)
    }

    /// Records decision `d` (with the source `estimate` it declares, if any) on readings `r`,
    /// whoever made it: the navigator ([`Search::decide`]) or a caller stepping the episode
    /// from outside (a learning agent). Returns what [`Search::decide`] returns.
    pub fn apply(
        &mut self,
        r: Readings,
        d: Decision,
        estimate: Option<Point2<f64>>,
    ) -> Option<f64> {
        if r.detected && self.first_detection_s.is_none() {
            self.first_detection_s = Some(r.t);
        }
        if self.keep_trace {
            self.trace.push(TraceRow {
                readings: r,
                psi_c: d.psi_c,
                phase: d.phase,
                estimate,
            });
        }
        self.last = Some((r, d));
        if d.phase == Phase::Declared
            && let Some(at) = estimate
        {
            let hit = distance(&at, &self.source) <= self.success_radius_m;
            self.outcome = Some(if hit {
                Outcome::Found
            } else {
                Outcome::WrongDeclaration
            });
            return None;
        }
        Some(d.psi_c)
    }

    /// The robot moved `moved_m` (m) and is now `distance_to_source_m` (m) from the source.
    pub fn moved(&mut self, moved_m: f64, distance_to_source_m: f64) {
        self.path_length_m += moved_m;
        self.steps += 1;
        self.check_end(distance_to_source_m);
    }

    /// The world's recorded plume has run out under its `end` policy: the search ends as at
    /// its time limit (a success on this step stands).
    pub fn plume_ended(&mut self) {
        if self.outcome.is_none() {
            self.outcome = Some(Outcome::TimeLimit);
        }
    }

    /// The result so far, without the trace, the robot at `at` (m) after `time_s` (s): what
    /// [`Search::finish`] would give were the search to end now.
    pub fn result(&self, at: Point2<f64>, time_s: f64) -> EpisodeResult {
        let outcome = self.outcome.unwrap_or(Outcome::TimeLimit);
        EpisodeResult {
            navigator: self.nav.name().to_string(),
            seed: self.seed,
            success: outcome == Outcome::Found,
            outcome,
            time_s,
            first_detection_s: self.first_detection_s,
            path_length_m: self.path_length_m,
            final_x: at.x,
            final_y: at.y,
            steps: self.steps,
            trace: Vec::new(),
        }
    }

    /// The result, the robot at `at` (m) after `time_s` (s); `final_readings` (read only when
    /// the trace is kept) are the sensors' at the end.
    pub fn finish(
        mut self,
        final_readings: impl FnOnce() -> Readings,
        at: Point2<f64>,
        time_s: f64,
    ) -> EpisodeResult {
        if self.keep_trace {
            let phase = self.last.map_or(Phase::Zigzag, |(_, d)| d.phase);
            self.trace.push(TraceRow {
                readings: final_readings(),
                psi_c: 0.0,
                phase,
                estimate: self.nav.estimate(),
            });
        }
        let trace = std::mem::take(&mut self.trace);
        EpisodeResult {
            trace,
            ..self.result(at, time_s)
        }
    }
}
