//! One search episode: warm the plume up, then sense, decide and step until the robot reaches
//! the source or the time runs out. [`Episode`] steps one control step at a time (the
//! dashboard drives it); [`run_episode`] runs one to the end.

use super::outcome::{EpisodeResult, Outcome};
use super::preset::Preset;
use super::search::Search;
use super::trace::TraceRow;
use crate::base::Checked;
use crate::nav::{Decision, Navigator};
use crate::sim::{Point2, Readings, World};

/// An episode in progress: the world, the navigator and what has happened so far.
pub struct Episode {
    world: World,
    search: Search,
    /// What the sensors read now (sensing sums over the puffs, so it is done once a step).
    readings: Readings,
}

impl Episode {
    /// Builds the world for `seed` (with the seed's layout, if the preset draws one), warms it
    /// up, and places the robot at its start.
    pub fn new(
        preset: &Checked<Preset>,
        nav: Box<dyn Navigator>,
        seed: u64,
        keep_trace: bool,
    ) -> Self {
        // A preset with a `layout` draws its source and start from the seed.
        let preset = preset.for_seed(seed);
        let mut world = World::new(preset.world(), seed);
        world.warm_up(preset.episode.warmup_s);
        let search = Search::new(&preset, nav, seed, keep_trace, world.distance_to_source());
        let readings = world.sense();
        Self {
            world,
            search,
            readings,
        }
    }

    /// Another search of the same `preset` and `seed` by `nav`, in a copy of this episode's
    /// world, or `None` once this one has taken a step. The world depends only on the
    /// preset and the seed (the robot changes neither wind nor plume), so the copy is the
    /// world [`Episode::new`] would build, without its warm-up: the new episode is bit for
    /// bit the one `Episode::new(preset, nav, seed, keep_trace)` gives (the dashboard's race).
    pub fn beside(
        &self,
        preset: &Checked<Preset>,
        nav: Box<dyn Navigator>,
        seed: u64,
        keep_trace: bool,
    ) -> Option<Self> {
        if self.world.time_s() > 0.0 || self.search.last().is_some() {
            return None;
        }
        let preset = preset.for_seed(seed);
        let world = self.world.clone();
        let search = Search::new(&preset, nav, seed, keep_trace, world.distance_to_source());
        let readings = world.sense();
        Some(Self {
            world,
            search,
            readings,
        })
    }

    /// The world.
    pub fn world(&self) -> &World {
        &self.world
    }
    /// The navigator.
    pub fn navigator(&self) -> &dyn Navigator {
        self.search.navigator()
    }
    /// The readings and the decision of the latest step.
    pub fn last(&self) -> Option<&(Readings, Decision)> {
        self.search.last()
    }
    /// Every step so far, when the trace is kept (since the last [`Episode::take_trace`]).
    pub fn trace(&self) -> &[TraceRow] {
        self.search.trace()
    }
    /// The steps kept so far, removed from the episode: a caller that writes them as they
    /// come holds only the latest ones. The result's trace then starts after them.
    pub fn take_trace(&mut self) -> Vec<TraceRow> {
        self.search.take_trace()
    }
    /// `Some` once the episode has ended.
    pub fn outcome(&self) -> Option<Outcome> {
        self.search.outcome()
    }
    /// Time of the first detection (s).
    pub fn first_detection_s(&self) -> Option<f64> {
        self.search.first_detection_s()
    }
    /// Distance travelled so far (m).
    pub fn path_length_m(&self) -> f64 {
        self.search.path_length_m()
    }

    /// One control step: sense, decide, move. Does nothing once the episode has ended;
    /// returns the outcome when it has.
    pub fn step(&mut self) -> Option<Outcome> {
        if self.search.outcome().is_none()
            && let Some(psi_c) = self.search.decide(self.readings)
        {
            self.advance(psi_c);
        }
        self.search.outcome()
    }

    /// The robot turns by `psi_c` (rad) and moves; the world advances and is sensed.
    fn advance(&mut self, psi_c: f64) {
        let moved = self.world.step(psi_c);
        self.search.moved(moved, self.world.distance_to_source());
        if self.world.environment().movie().is_some_and(|m| m.ended()) {
            self.search.plume_ended();
        }
        self.readings = self.world.sense();
    }

    /// One control step with a decision made outside the episode (a learning agent's): the
    /// robot turns by `d.psi_c` (rad, positive clockwise) and moves, as if the navigator had
    /// decided `d` on [`Episode::readings`]; a `d` in phase [`Phase::Declared`] with an
    /// `estimate` (m) declares the source there instead, ending the episode. The navigator
    /// is not asked. Does nothing once the episode has ended; returns the outcome when it has.
    ///
    /// [`Phase::Declared`]: crate::nav::Phase::Declared
    pub fn step_with(&mut self, d: Decision, estimate: Option<Point2<f64>>) -> Option<Outcome> {
        if self.search.outcome().is_none()
            && let Some(psi_c) = self.search.apply(self.readings, d, estimate)
        {
            self.advance(psi_c);
        }
        self.search.outcome()
    }

    /// What the sensors read now: the readings the next step decides on.
    pub fn readings(&self) -> Readings {
        self.readings
    }

    /// The result so far, without the trace: what [`Episode::finish`] gives once the episode
    /// has ended (its JSON form is `run --json`'s).
    pub fn result(&self) -> EpisodeResult {
        self.search
            .result(self.world.robot().position, self.world.time_s())
    }

    /// Runs to the end and returns the result.
    pub fn finish(mut self) -> EpisodeResult {
        while self.step().is_none() {}
        let (world, now) = (&self.world, self.readings);
        self.search
            .finish(|| now, world.robot().position, world.time_s())
    }
}

/// Runs `nav` in the preset's world with `seed` to the end. With `keep_trace`, every step is
/// recorded.
pub fn run_episode(
    preset: &Checked<Preset>,
    nav: Box<dyn Navigator>,
    seed: u64,
    keep_trace: bool,
) -> EpisodeResult {
    Episode::new(preset, nav, seed, keep_trace).finish()
}

#[cfg(test)]
mod tests {
    use super::super::navigators::{NavigatorKind, build_navigator};
    use super::super::trace::{TraceWriter, write_trace};
    use super::*;

    /// A search beside another (the dashboard's race) is the search built on its own: the
    /// same trace bytes and result; none is built once the first has stepped.
    #[test]
    fn a_search_beside_another_is_the_one_built_alone() {
        let p = Preset::parse("(episode: (warmup_s: 20.0, time_limit_s: 60.0))", "t").unwrap();
        let nav = |k| build_navigator(k, &p, None).unwrap();
        let mut first = Episode::new(&p, nav(NavigatorKind::Moth), 3, true);
        let beside = first
            .beside(&p, nav(NavigatorKind::Bayes), 3, true)
            .unwrap();
        let alone = run_episode(&p, nav(NavigatorKind::Bayes), 3, true);
        let raced = beside.finish();
        let bytes = |r: &EpisodeResult| {
            let mut b = Vec::new();
            write_trace(&mut b, &r.trace).unwrap();
            b
        };
        assert_eq!(bytes(&raced), bytes(&alone));
        assert_eq!(
            (raced.outcome, raced.steps, raced.time_s.to_bits()),
            (alone.outcome, alone.steps, alone.time_s.to_bits())
        );
        first.step();
        assert!(
            first
                .beside(&p, nav(NavigatorKind::Bayes), 3, true)
                .is_none()
        );
    }

    /// A trace written in chunks as the episode runs (`run --trace`) is the file of the
    /// whole trace, byte for byte, and the result is the same.
    #[test]
    fn a_trace_taken_in_chunks_writes_the_same_file() {
        let p = Preset::parse("(episode: (warmup_s: 20.0, time_limit_s: 60.0))", "t").unwrap();
        let nav = || build_navigator(NavigatorKind::Bayes, &p, None).unwrap();
        let whole = run_episode(&p, nav(), 3, true);
        let mut expected = Vec::new();
        write_trace(&mut expected, &whole.trace).unwrap();
        let mut streamed = Vec::new();
        let mut out = TraceWriter::new(&mut streamed).unwrap();
        let mut e = Episode::new(&p, nav(), 3, true);
        while e.step().is_none() {
            if e.trace().len() >= 7 {
                out.rows(&e.take_trace()).unwrap();
            }
        }
        let mut result = e.finish();
        out.rows(&std::mem::take(&mut result.trace)).unwrap();
        out.finish().unwrap();
        assert_eq!(streamed, expected);
        assert_eq!(result.time_s, whole.time_s);
        assert_eq!(result.steps, whole.steps);
    }
}
