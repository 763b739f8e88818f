//! The order a sweep's work starts in: the costliest first (longest processing time first),
//! each idle worker taking the next, so that what runs last is short and every core stays
//! busy to the end. In job order, the slow-wind presets' long worlds would come first and be
//! split between the workers at rayon's halving points, one core left idle over the last of
//! them. Only the order of the work changes: results are put back in job order by the caller,
//! and each piece of work is the same whatever runs beside it.

use rayon::prelude::*;

use super::cost::{NavCost, navigator, world};
use super::navigators::NavigatorFactory;
use super::preset::Preset;
use crate::experiment::error::ExperimentError;

/// `items` ordered by descending `cost`; equal costs keep their order (a sort that is stable,
/// so the order does not depend on anything but the costs).
pub(crate) fn longest_first(mut items: Vec<usize>, cost: impl Fn(usize) -> f64) -> Vec<usize> {
    let mut keyed: Vec<(f64, usize)> = items.drain(..).map(|i| (cost(i), i)).collect();
    keyed.sort_by(|a, b| b.0.total_cmp(&a.0));
    keyed.into_iter().map(|(_, i)| i).collect()
}

/// Runs `f` on every item in parallel, each worker taking the next item of `items` in order
/// when it is free (greedy, not rayon's halving), each worker's results joined into one list
/// in no fixed order. The first error stops the run.
pub(crate) fn run_greedy<T: Send>(
    items: Vec<usize>,
    f: impl Fn(usize) -> Result<Vec<(usize, T)>, ExperimentError> + Sync + Send,
) -> Result<Vec<(usize, T)>, ExperimentError> {
    items
        .into_iter()
        .par_bridge()
        .map(f)
        .try_fold(Vec::new, |mut acc, done| {
            acc.extend(done?);
            Ok(acc)
        })
        .try_reduce(Vec::new, |mut a, b| {
            a.extend(b);
            Ok(a)
        })
}

/// The estimated CPU time (s) of a world of `preset` (warm-up and search to its time limit)
/// that `worlds` robots share or each have, with the navigators `navigators` each driving
/// `robots_per_navigator` of them: the key the schedule sorts by. A navigator that is not
/// built in adds nothing (its cost is unknown).
pub(crate) fn estimated_s(
    preset: &Preset,
    worlds: f64,
    navigators: &[&dyn NavigatorFactory],
    robots_per_navigator: f64,
) -> f64 {
    let own: f64 = navigators
        .iter()
        .filter_map(|n| n.built_in())
        .map(|b| {
            let nav = NavCost {
                kind: b.kind,
                model: b.model.as_deref(),
            };
            navigator(preset, nav).cpu_s
        })
        .sum();
    worlds * world(preset).cpu_s + robots_per_navigator * own
}

#[cfg(test)]
mod tests {
    use super::super::builtin;
    use super::super::navigators::NavigatorKind;
    use super::*;

    #[test]
    fn the_costliest_come_first_and_ties_keep_their_order() {
        let costs = [1.0, 5.0, 1.0, 3.0, 5.0];
        let order = longest_first((0..5).collect(), |i| costs[i]);
        assert_eq!(order, vec![1, 4, 3, 0, 2]);
    }

    #[test]
    fn greedy_runs_every_item_once() {
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(2)
            .build()
            .unwrap();
        let mut done = pool
            .install(|| run_greedy((0..50).rev().collect(), |i| Ok(vec![(i, i * i)])))
            .unwrap();
        done.sort_unstable();
        assert_eq!(done, (0..50).map(|i| (i, i * i)).collect::<Vec<_>>());
        let failed = pool.install(|| {
            run_greedy((0..50).collect(), |i| {
                if i == 7 {
                    Err(ExperimentError::BadSweep { what: "7".into() })
                } else {
                    Ok(vec![(i, ())])
                }
            })
        });
        assert!(matches!(failed, Err(ExperimentError::BadSweep { what }) if what == "7"));
    }

    /// Table III's slow wind is the costliest world, and Bayes costs more than moth.
    #[test]
    fn slow_wind_and_bayes_are_estimated_longest() {
        let t1 = builtin::preset("paper-test1").unwrap();
        let t2 = builtin::preset("paper-test2").unwrap();
        let (moth, bayes) = (
            NavigatorKind::Moth.factory(None),
            NavigatorKind::Bayes.factory(None),
        );
        let both = [moth.as_ref(), bayes.as_ref()];
        assert!(estimated_s(&t1, 1.0, &both, 1.0) > 2.0 * estimated_s(&t2, 1.0, &both, 1.0));
        assert!(
            estimated_s(&t2, 1.0, &[bayes.as_ref()], 1.0)
                > estimated_s(&t2, 1.0, &[moth.as_ref()], 1.0)
        );
    }
}
