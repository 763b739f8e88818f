//! A sweep's shape: the sizes of its four lists, which fix every job's index in the order
//! (preset, navigator, start, seed), seeds fastest, the (preset, seed) pairs whose jobs share a
//! world, each shard's jobs, and what a sweep costs: sizes are products of counts users give, so
//! they are multiplied with overflow checks and refused beyond what a run can hold.

use serde::{Deserialize, Serialize};

use super::shard::Shard;
use crate::experiment::error::ExperimentError;

/// The most episodes one run holds the results of (about 2 GB of them); a larger sweep runs
/// in shards.
pub const MAX_RUN_EPISODES: usize = 10_000_000;

/// The product of `factors` (each a count and what it counts, as the user gave it: `3
/// --preset`), or an error naming them when it overflows or exceeds `limit`.
pub fn checked_product(factors: &[(usize, &str)], limit: usize) -> Result<usize, ExperimentError> {
    let named = || {
        factors
            .iter()
            .map(|(n, what)| format!("{n} {what}"))
            .collect::<Vec<_>>()
            .join(" x ")
    };
    let product = factors
        .iter()
        .try_fold(1usize, |acc, &(n, _)| acc.checked_mul(n))
        .ok_or_else(|| ExperimentError::TooLarge {
            what: format!("{} does not fit in a count", named()),
        })?;
    if product > limit {
        return Err(ExperimentError::TooLarge {
            what: format!("{} = {product}, more than {limit}", named()),
        });
    }
    Ok(product)
}

/// The sizes of a sweep's lists.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub struct Shape {
    /// Presets.
    pub presets: usize,
    /// Navigators.
    pub navigators: usize,
    /// Start positions, at least 1 (a sweep without starts runs each preset's own).
    pub starts: usize,
    /// Seeds.
    pub seeds: usize,
}

/// A job's place in each of the sweep's lists.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Place {
    /// Index of the preset.
    pub preset: usize,
    /// Index of the navigator.
    pub navigator: usize,
    /// Index of the start (0 without starts).
    pub start: usize,
    /// Index of the seed.
    pub seed: usize,
}

impl Shape {
    /// Jobs in the sweep, or an error when their count does not fit in a `usize`.
    pub fn checked_len(&self) -> Result<usize, ExperimentError> {
        checked_product(
            &[
                (self.presets, "presets"),
                (self.navigators, "navigators"),
                (self.starts, "starts"),
                (self.seeds, "seeds"),
            ],
            usize::MAX,
        )
    }

    /// Jobs in the sweep (saturating: a count beyond `usize` is `usize::MAX`).
    pub fn len(&self) -> usize {
        [self.presets, self.navigators, self.starts, self.seeds]
            .into_iter()
            .fold(1usize, usize::saturating_mul)
    }

    /// Whether the sweep has no job.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The place of job `index` (< `len()`).
    pub fn place(&self, index: usize) -> Place {
        let (seed, rest) = (index % self.seeds, index / self.seeds);
        let (start, rest) = (rest % self.starts, rest / self.starts);
        let (navigator, preset) = (rest % self.navigators, rest / self.navigators);
        Place {
            preset,
            navigator,
            start,
            seed,
        }
    }

    /// The index of the job at `place`.
    pub fn index(&self, place: Place) -> usize {
        ((place.preset * self.navigators + place.navigator) * self.starts + place.start)
            * self.seeds
            + place.seed
    }

    /// (preset, seed) pairs, numbered preset-major: g = preset x seeds + seed.
    pub fn pairs(&self) -> usize {
        self.presets.saturating_mul(self.seeds)
    }

    /// The pair of job `index`.
    pub fn pair(&self, index: usize) -> usize {
        let p = self.place(index);
        p.preset * self.seeds + p.seed
    }

    /// The jobs of pair `g` (every navigator and start), in job order.
    pub fn pair_jobs(&self, g: usize) -> impl Iterator<Item = usize> + '_ {
        let (preset, seed) = (g / self.seeds, g % self.seeds);
        (0..self.navigators).flat_map(move |navigator| {
            (0..self.starts).map(move |start| {
                self.index(Place {
                    preset,
                    navigator,
                    start,
                    seed,
                })
            })
        })
    }

    /// Jobs in `shard`, refused beyond [`MAX_RUN_EPISODES`].
    pub fn shard_len(&self, shard: Shard) -> Result<usize, ExperimentError> {
        let pairs = if shard.is_whole() {
            "(preset, seed) pairs".to_string()
        } else {
            format!("(preset, seed) pairs in shard {shard}")
        };
        checked_product(
            &[
                (shard.pairs_of(self.pairs()), &pairs),
                (self.navigators, "navigators"),
                (self.starts, "starts"),
            ],
            MAX_RUN_EPISODES,
        )
        .map_err(|e| ExperimentError::TooLarge {
            what: format!("{e}: run it in more shards (--shard K/N)"),
        })
    }

    /// The jobs of `shard`, in job order.
    pub fn shard_jobs(&self, shard: Shard) -> Vec<usize> {
        let mut jobs: Vec<usize> = (0..self.pairs())
            .filter(|&g| shard.holds(g))
            .flat_map(|g| self.pair_jobs(g))
            .collect();
        jobs.sort_unstable();
        jobs
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn places_and_pairs() {
        let s = Shape {
            presets: 2,
            navigators: 3,
            starts: 2,
            seeds: 5,
        };
        assert_eq!(s.checked_len().unwrap(), 60);
        for i in 0..s.len() {
            assert_eq!(s.index(s.place(i)), i);
            assert!(s.pair_jobs(s.pair(i)).any(|j| j == i));
        }
        let shards: Vec<Shard> = (1..=4).map(|k| Shard::new(k, 4).unwrap()).collect();
        let mut all: Vec<usize> = shards.iter().flat_map(|&k| s.shard_jobs(k)).collect();
        all.sort_unstable();
        assert_eq!(
            all,
            (0..60).collect::<Vec<_>>(),
            "each job in exactly one shard"
        );
        for &k in &shards {
            assert_eq!(s.shard_len(k).unwrap(), s.shard_jobs(k).len());
        }
    }

    #[test]
    fn sizes_beyond_a_count_or_a_run_are_refused_by_name() {
        let e = checked_product(&[(1 << 40, "--seeds"), (1 << 30, "--preset")], usize::MAX);
        let e = e.unwrap_err().to_string();
        assert!(
            e.contains("--seeds") && e.contains("--preset") && e.contains("does not fit"),
            "{e}"
        );
        let s = Shape {
            presets: 1000,
            navigators: 4,
            starts: 5,
            seeds: 1000,
        };
        let e = s.shard_len(Shard::WHOLE).unwrap_err().to_string();
        assert!(e.contains("20000000") && e.contains("--shard"), "{e}");
        assert_eq!(s.shard_len(Shard::new(2, 4).unwrap()).unwrap(), 5_000_000);
    }
}
