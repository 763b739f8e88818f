//! Many searches in one world. The searches of one (preset, seed) differ only in their
//! navigator and their start, and the wind and the plume do not depend on the robots (they
//! draw from their own random streams), so every such search steps in lockstep against one
//! environment: warmed up once, advanced once per control step for all. Each robot senses for
//! itself; each search ends on its own and the environment runs until the last has ended.
//! Every search's result is bit for bit the one its own [`Episode`](crate::experiment::Episode) gives: at
//! its k-th step it reads the environment after k steps, as it would in its own world.

use super::outcome::EpisodeResult;
use super::preset::Preset;
use super::search::Search;
use crate::base::Checked;
use crate::nav::Navigator;
use crate::sim::geom::distance;
use crate::sim::{Environment, Robot};

/// One robot of a shared run: its preset (the shared one but for the robot's start) and its
/// navigator.
pub(crate) type Entrant<'a> = (&'a Checked<Preset>, Box<dyn Navigator>);

struct Runner {
    slot: usize,
    robot: Robot,
    search: Search,
    /// Distance moved in the step under way (m).
    moved_m: f64,
}

/// Runs every entrant's search on the world of `seed`; results in the entrants' order. The
/// entrants' presets must differ at most in the robot's start (the environment is built from
/// the first).
pub(crate) fn run_shared(
    entrants: Vec<Entrant<'_>>,
    seed: u64,
    keep_trace: bool,
) -> Vec<EpisodeResult> {
    let Some(&(first, _)) = entrants.first() else {
        return Vec::new();
    };
    debug_assert!(entrants.iter().all(|(p, _)| same_world(first, p)));
    let mut env = Environment::new(first.world(), seed);
    env.warm_up(first.episode.warmup_s);
    let (dt, source) = (first.episode.dt, first.source.position);
    let area = first.area.clone();
    let mut results: Vec<Option<EpisodeResult>> = Vec::new();
    let mut live: Vec<Runner> = Vec::new();
    for (slot, (preset, nav)) in entrants.into_iter().enumerate() {
        let robot = Robot::new(&preset.robot);
        let at_start = distance(&robot.position, &source);
        let search = Search::new(preset, nav, seed, keep_trace, at_start);
        results.push(None);
        live.push(Runner {
            slot,
            robot,
            search,
            moved_m: 0.0,
        });
    }
    let mut k = 0usize;
    loop {
        // Searches that ended on the last move read the environment as it is now.
        finish_ended(&mut live, &env, dt, &mut results);
        if live.is_empty() {
            break;
        }
        let t = k as f64 * dt;
        for r in &mut live {
            r.moved_m = match r.search.decide(env.sense(&r.robot, t)) {
                Some(psi_c) => r.robot.step(psi_c, dt, &area),
                None => 0.0,
            };
        }
        // A declaration ends a search before the environment moves on.
        finish_ended(&mut live, &env, dt, &mut results);
        env.advance();
        k += 1;
        let ended = env.movie().is_some_and(|m| m.ended());
        for r in &mut live {
            r.search
                .moved(r.moved_m, distance(&r.robot.position, &source));
            if ended {
                r.search.plume_ended();
            }
        }
    }
    results.into_iter().flatten().collect()
}

/// Takes the searches that have ended out of `live` (keeping the others' order) and finishes
/// them against `env`, which has advanced as many steps as they took.
fn finish_ended(
    live: &mut Vec<Runner>,
    env: &Environment,
    dt: f64,
    results: &mut [Option<EpisodeResult>],
) {
    let mut i = 0;
    while i < live.len() {
        if live[i].search.outcome().is_none() {
            i += 1;
            continue;
        }
        let Runner {
            slot,
            robot,
            search,
            ..
        } = live.remove(i);
        let time_s = search.steps() as f64 * dt;
        results[slot] = Some(search.finish(|| env.sense(&robot, time_s), robot.position, time_s));
    }
}

/// Whether two presets give the same environment and clock (they may differ in the robot).
fn same_world(a: &Preset, b: &Preset) -> bool {
    let (mut wa, wb) = (a.world_config(), b.world_config());
    wa.robot = wb.robot.clone();
    wa == wb && a.episode.warmup_s == b.episode.warmup_s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::experiment::core::episode::run_episode;
    use crate::experiment::core::navigators::{NavigatorKind, build_navigator};
    use crate::experiment::core::outcome::Outcome;
    use crate::nav::{Decision, Phase};
    use crate::sim::Readings;
    use nalgebra::Point2;

    /// Drives in a circle, then declares the source at `at` after `after` decisions.
    struct Declarer {
        after: usize,
        at: Point2<f64>,
        seen: usize,
    }

    impl Navigator for Declarer {
        fn name(&self) -> &str {
            "declarer"
        }
        fn decide(&mut self, _: &Readings) -> Decision {
            self.seen += 1;
            let phase = if self.seen > self.after {
                Phase::Declared
            } else {
                Phase::Zigzag
            };
            Decision { psi_c: 0.05, phase }
        }
        fn estimate(&self) -> Option<Point2<f64>> {
            (self.seen > self.after).then_some(self.at)
        }
    }

    /// Every search in one world gives what its own episode gives, trace included: searches
    /// that end at the start, by a declaration, at the source and at the time limit.
    #[test]
    fn lockstep_equals_one_world_each() {
        let base = Preset::parse(
            "(wind: (u0: (1.0, 0.0)), noise: (gain: 0.6), plume: (sigma: 0.5), \
             episode: (warmup_s: 40.0, time_limit_s: 90.0))",
            "t",
        )
        .unwrap();
        let starts = [
            Point2::new(60.0, -40.0),
            Point2::new(45.0, 10.0),
            Point2::new(21.0, 0.5), // within the success radius: ends before its first step
        ];
        let presets: Vec<Checked<Preset>> = starts
            .iter()
            .map(|&s| base.with_start(s).unwrap())
            .collect();
        for seed in [2, 5] {
            let kinds = [
                NavigatorKind::Moth,
                NavigatorKind::Bayes,
                NavigatorKind::Zigzag,
            ];
            let jobs: Vec<(&Checked<Preset>, NavigatorKind)> = presets
                .iter()
                .flat_map(|p| kinds.iter().map(move |&k| (p, k)))
                .collect();
            let alone: Vec<EpisodeResult> = jobs
                .iter()
                .map(|&(p, k)| run_episode(p, build_navigator(k, p, None).unwrap(), seed, true))
                .collect();
            let declarer = |after, x| -> Box<dyn Navigator> {
                Box::new(Declarer {
                    after,
                    at: Point2::new(x, 0.0),
                    seen: 0,
                })
            };
            let mut alone = alone;
            // A right and a wrong declaration, neither at the end of the shared run.
            for (after, x) in [(120, 20.5), (333, 50.0)] {
                alone.push(run_episode(&presets[0], declarer(after, x), seed, true));
            }
            let mut entrants: Vec<Entrant<'_>> = jobs
                .iter()
                .map(|&(p, k)| (p, build_navigator(k, p, None).unwrap()))
                .collect();
            entrants.push((&presets[0], declarer(120, 20.5)));
            entrants.push((&presets[0], declarer(333, 50.0)));
            let shared = run_shared(entrants, seed, true);
            assert_eq!(shared, alone, "seed {seed}");
            let n = alone.len();
            assert_eq!(alone[n - 2].outcome, Outcome::Found);
            assert_eq!(alone[n - 1].outcome, Outcome::WrongDeclaration);
            let outcomes: Vec<_> = alone.iter().map(|r| (r.outcome, r.steps)).collect();
            assert!(outcomes.iter().any(|&(_, n)| n == 0), "{outcomes:?}");
            assert!(
                alone
                    .iter()
                    .map(|r| r.steps)
                    .collect::<std::collections::BTreeSet<_>>()
                    .len()
                    > 3,
                "the searches end at different steps: {outcomes:?}"
            );
        }
    }
}
