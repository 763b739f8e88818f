//! The cost model of episodes and batches: what a search of a preset costs with a given
//! navigator (the world's work from `sim::WorldConfig::cost`, the navigator's own from
//! `nav::cost`), what a sweep of them costs in `eval` or `generate` (episodes x per-episode
//! cost, one world per (preset, seed) when the world is shared), what a trace adds; checked
//! against `base::cost`'s ceilings before anything is built. The unit costs of this file are
//! measured by the commands named beside them in docs/benchmarks.md ("Unit costs").
//!
//! A search is costed to its time limit: one that ends sooner costs less, so the estimate
//! is an upper bound that ordinary batches (where most searches succeed) come in under by a
//! factor of 1 to 4 (docs/benchmarks.md gives measured ratios).

use super::navigators::NavigatorKind;
use super::preset::Preset;
use crate::anfis::Model;
use crate::base::cost::{Allow, Estimate, TooCostly, check};
use crate::nav::Finder;
use crate::sim::cost::PUFF_EVAL_S;

/// One trace row written as CSV by `run --trace` (s): `time anfis-osl run --trace` on a
/// long preset, less the run without it.
pub const TRACE_ROW_S: f64 = 2e-6;
/// One trace row's CSV text (bytes): eleven numbers in full.
pub const TRACE_ROW_BYTES: f64 = 200.0;
/// One trace row kept in memory ([`super::trace::TraceRow`], bytes).
pub const TRACE_ROW_MEMORY: f64 = 112.0;
/// One episode's record kept for the summary and the CSV (bytes, its names included).
pub const RECORD_BYTES: f64 = 256.0;

/// A navigator as the cost model sees it: its kind, and for `anfis` the model it drives.
#[derive(Clone, Copy)]
pub struct NavCost<'a> {
    /// The navigator.
    pub kind: NavigatorKind,
    /// The model of an `anfis` navigator.
    pub model: Option<&'a Model>,
}

/// The world of one episode of `p`, warm-up and search to its time limit.
pub fn world(p: &Preset) -> Estimate {
    p.world_config()
        .cost(p.episode.warmup_s + p.episode.time_limit_s)
        .estimate()
}

/// One robot's own work in an episode of `p`: its navigator's, and its sensing when it
/// shares the world with others (the first robot's is in the world's).
pub fn navigator(p: &Preset, nav: NavCost<'_>) -> Estimate {
    let (t, dt, area) = (p.episode.time_limit_s, p.episode.dt, &p.area);
    match nav.kind {
        NavigatorKind::Zigzag | NavigatorKind::Moth => crate::nav::cost::plain(t, dt),
        NavigatorKind::Bayes => crate::nav::cost::bayes(&p.bayes, area, t, dt),
        NavigatorKind::Infotaxis => crate::nav::cost::infotaxis(&p.infotaxis, area, t, dt),
        NavigatorKind::Anfis => {
            let Some(m) = nav.model else {
                return crate::nav::cost::plain(t, dt);
            };
            let own = crate::nav::cost::model(m.n_rules() as f64, m.n_inputs() as f64, t, dt);
            match Finder::for_model(m) {
                Ok(Finder::Infotaxis) => {
                    own.plus(crate::nav::cost::infotaxis(&p.infotaxis, area, t, dt))
                }
                _ => own,
            }
        }
    }
}

/// One more robot's sensing in a shared world of `p` (s of CPU; no memory of its own).
fn sensing(p: &Preset) -> Estimate {
    let c = p.world_config().cost(p.episode.time_limit_s);
    Estimate::new(c.steps * c.mean_puffs * PUFF_EVAL_S, 0.0)
}

/// One episode of `p` with `nav`, its trace kept in memory when `keep_trace`.
pub fn episode(p: &Preset, nav: NavCost<'_>, keep_trace: bool) -> Estimate {
    let e = world(p).plus(navigator(p, nav));
    if keep_trace {
        let steps = (p.episode.time_limit_s / p.episode.dt).ceil() + 1.0;
        e.plus(Estimate::new(0.0, steps * TRACE_ROW_MEMORY))
    } else {
        e
    }
}

/// Writing the trace of an episode of `p` as CSV as it runs: its CPU time, and the file's
/// size (bytes) as the memory part (streamed to disk, it is never held).
pub fn trace_file(p: &Preset) -> Estimate {
    let rows = (p.episode.time_limit_s / p.episode.dt).ceil() + 1.0;
    Estimate::new(rows * TRACE_ROW_S, rows * TRACE_ROW_BYTES)
}

/// A batch of searches: every preset x navigator x start x seed, as `eval`, `generate` and
/// Python's `evaluate` run them.
pub struct Batch<'a> {
    /// The presets.
    pub presets: Vec<&'a Preset>,
    /// The navigators.
    pub navigators: Vec<NavCost<'a>>,
    /// Start positions per preset (1 for the preset's own).
    pub starts: usize,
    /// Seeds per (preset, navigator, start).
    pub seeds: usize,
    /// The share of (preset, seed) pairs run (1 for the whole, 1/N for a shard).
    pub share: f64,
    /// Whether one world serves every search of a (preset, seed).
    pub share_world: bool,
    /// Worker threads (0: one per core): each holds one (preset, seed) at a time.
    pub threads: usize,
    /// Bytes kept per control step of every search (training data rows; 0 for `eval`).
    pub bytes_per_step: f64,
    /// Each search's trace is kept while it runs (`generate` replays it).
    pub keep_trace: bool,
}

impl Batch<'_> {
    /// Searches in the batch (its share).
    pub fn episodes(&self) -> f64 {
        self.presets.len() as f64
            * self.navigators.len() as f64
            * self.starts as f64
            * self.seeds as f64
            * self.share
    }

    /// The estimate: per (preset, seed) pair the world once (or once per search without a
    /// shared world), every search's navigator, sensing and kept bytes; the records; the
    /// largest pair held by every thread at once.
    pub fn estimate(&self) -> Estimate {
        let robots = self.navigators.len() as f64 * self.starts as f64;
        let (mut cpu, mut kept, mut peak) = (0.0, 0.0, 0.0_f64);
        for p in &self.presets {
            let world = world(p);
            let mut pair = if self.share_world {
                world.plus(Estimate::new(
                    sensing(p).cpu_s * (robots - 1.0).max(0.0),
                    0.0,
                ))
            } else {
                Estimate::new(world.cpu_s * robots, world.bytes)
            };
            for nav in &self.navigators {
                let own = episode(p, *nav, self.keep_trace);
                let own = Estimate::new(own.cpu_s - world.cpu_s, own.bytes - world.bytes);
                pair = pair.plus(Estimate::new(
                    own.cpu_s * self.starts as f64,
                    own.bytes * self.starts as f64,
                ));
            }
            let steps = (p.episode.time_limit_s / p.episode.dt).ceil();
            let pairs = self.seeds as f64 * self.share;
            cpu += pair.cpu_s * pairs;
            kept += pairs * robots * (RECORD_BYTES + steps * self.bytes_per_step);
            peak = peak.max(pair.bytes);
        }
        let threads = if self.threads == 0 {
            crate::base::threads::cores()
        } else {
            self.threads
        };
        // No more pairs are held at once than there are pairs to hold.
        let pairs = (self.presets.len() as f64 * self.seeds as f64 * self.share).ceil();
        Estimate::new(cpu, kept + peak * (threads as f64).min(pairs.max(1.0)))
    }

    /// The estimate, or the refusal naming `job` and the flags that drive it (`drivers`:
    /// which flags gave the presets, navigators, starts and seeds).
    pub fn check(
        &self,
        job: &str,
        drivers: [&str; 4],
        allow: Allow,
    ) -> Result<Estimate, TooCostly> {
        let e = self.estimate();
        let episodes = self.episodes();
        check(
            format!("{job} of {episodes:.0} searches"),
            e,
            || {
                let per = e.cpu_s / episodes.max(1.0);
                let costliest = self
                .presets
                .iter()
                .map(|p| (world(p).cpu_s, p))
                .max_by(|a, b| a.0.total_cmp(&b.0))
                .map_or(String::new(), |(_, p)| {
                    format!(
                        "; the costliest world simulates {} s (episode.warmup_s + episode.time_limit_s) in steps of episode.dt = {} s",
                        p.episode.warmup_s + p.episode.time_limit_s,
                        p.episode.dt
                    )
                });
                format!(
                    "{} presets ({}) x {} navigators ({}) x {} starts ({}) x {} seeds ({}) at about {} each{costliest}",
                    self.presets.len(),
                    drivers[0],
                    self.navigators.len(),
                    drivers[1],
                    self.starts,
                    drivers[2],
                    self.seeds,
                    drivers[3],
                    crate::base::cost::seconds_text(per)
                )
            },
            allow,
        )
    }
}

/// One episode of `p` with `nav` checked against the ceilings: the refusal names the preset
/// fields that drive it.
pub fn check_episode(
    p: &Preset,
    name: &str,
    nav: NavCost<'_>,
    keep_trace: bool,
    allow: Allow,
) -> Result<Estimate, TooCostly> {
    let e = episode(p, nav, keep_trace);
    check(
        format!("{} on {name}", nav.kind),
        e,
        || {
            let w = world(p);
            let why = match nav.kind {
                NavigatorKind::Bayes if e.cpu_s > 2.0 * w.cpu_s => {
                    "the Bayesian map's updates (bayes.cell_m, bayes.history_m, bayes.release_every_m, bayes.update_every_s, the area)"
                }
                NavigatorKind::Infotaxis | NavigatorKind::Anfis if e.cpu_s > 2.0 * w.cpu_s => {
                    "the infotaxis belief (infotaxis.cell_m, infotaxis.headings, infotaxis.decide_every_s, the area)"
                }
                _ => {
                    "the simulation (episode.warmup_s + episode.time_limit_s over episode.dt, wind sub-steps x wind.nodes, the puffs: source.release_rate, plume.max_puffs)"
                }
            };
            format!("driven by {why}")
        },
        allow,
    )
}

#[cfg(test)]
mod tests {
    use super::super::builtin;
    use super::*;

    fn batch<'a>(presets: Vec<&'a Preset>, kinds: &[NavigatorKind], seeds: usize) -> Batch<'a> {
        Batch {
            presets,
            navigators: kinds
                .iter()
                .map(|&kind| NavCost { kind, model: None })
                .collect(),
            starts: 1,
            seeds,
            share: 1.0,
            share_world: true,
            threads: 2,
            bytes_per_step: 0.0,
            keep_trace: false,
        }
    }

    #[test]
    fn the_papers_tests_and_a_hundred_seed_sweep_pass() {
        let tests: Vec<_> = (1..=5)
            .map(|k| builtin::preset(&format!("paper-test{k}")).unwrap())
            .collect();
        let presets: Vec<&Preset> = tests.iter().map(|p| &**p).collect();
        let kinds = [NavigatorKind::Moth, NavigatorKind::Bayes];
        // Table III: 1000 searches, 55 s of CPU measured.
        let e = batch(presets.clone(), &kinds, 100).estimate();
        assert!(e.cpu_s > 20.0 && e.cpu_s < 600.0, "{e:?}");
        let allow = Allow::flag(false);
        assert!(
            batch(presets, &kinds, 100)
                .check("eval", ["", "", "", ""], allow)
                .is_ok()
        );
        let infotaxis = batch(vec![&*tests[1]], &[NavigatorKind::Infotaxis], 100);
        assert!(infotaxis.check("eval", ["", "", "", ""], allow).is_ok());
    }

    #[test]
    fn a_fine_bayesian_map_is_costed_by_its_cells() {
        let coarse = Preset::default();
        let mut fine = Preset::default();
        fine.bayes.cell_m = 0.1;
        let nav = NavCost {
            kind: NavigatorKind::Bayes,
            model: None,
        };
        let (c, f) = (episode(&coarse, nav, false), episode(&fine, nav, false));
        // 3.8 s of CPU measured for a search of 214 s with 0.1 m cells.
        assert!(f.cpu_s > 3.0 && f.cpu_s < 60.0, "{f:?}");
        assert!(f.cpu_s > 10.0 * c.cpu_s, "{c:?} {f:?}");
        let e = check_episode(&fine, "fine", nav, false, Allow::flag(false));
        assert!(e.is_ok());
        let refused = batch(vec![&fine], &[NavigatorKind::Bayes], 1000)
            .check(
                "eval",
                ["--preset", "--navigator", "--start", "--seeds"],
                Allow::flag(false),
            )
            .unwrap_err()
            .to_string();
        assert!(refused.contains("1000 seeds (--seeds)"), "{refused}");
    }
}
