//! Shards: a share of a sweep for one machine or one job of a Slurm array. The assignment is
//! fixed and documented (docs/cluster.md): the sweep's (preset, seed) pairs are numbered
//! preset-major, g = preset_index x seeds + seed_index, and shard K of N runs every episode
//! (every navigator and start) of the pairs with g mod N = K - 1. Round robin spreads a slow
//! preset over every shard; keeping a pair's episodes together lets them share one world.

use std::fmt;
use std::str::FromStr;

use crate::experiment::error::ExperimentError;

/// Shard `index` of `count`, both 1-based as in `--shard K/N` and Slurm's array task ids.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Shard {
    index: usize,
    count: usize,
}

impl Shard {
    /// The whole sweep: shard 1 of 1.
    pub const WHOLE: Shard = Shard { index: 1, count: 1 };

    /// Shard `index` of `count` (1 <= index <= count).
    pub fn new(index: usize, count: usize) -> Result<Self, ExperimentError> {
        if count == 0 || index == 0 || index > count {
            return Err(ExperimentError::BadShard {
                given: format!("{index}/{count}"),
                why: "K and N must satisfy 1 <= K <= N",
            });
        }
        Ok(Self { index, count })
    }

    /// K, 1-based.
    pub fn index(&self) -> usize {
        self.index
    }

    /// N, the number of shards.
    pub fn count(&self) -> usize {
        self.count
    }

    /// Whether this is the whole sweep (1/1).
    pub fn is_whole(&self) -> bool {
        self.count == 1
    }

    /// Whether (preset, seed) pair `g` (preset-major) belongs to this shard.
    pub fn holds(&self, g: usize) -> bool {
        g % self.count == self.index - 1
    }

    /// How many of `pairs` pairs (numbered 0 ..) belong to this shard.
    pub fn pairs_of(&self, pairs: usize) -> usize {
        let first = self.index - 1;
        if pairs <= first {
            0
        } else {
            (pairs - first).div_ceil(self.count)
        }
    }
}

impl fmt::Display for Shard {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.index, self.count)
    }
}

impl FromStr for Shard {
    type Err = ExperimentError;
    /// `K/N`, 1-based: `2/8` is the second of eight shards.
    fn from_str(s: &str) -> Result<Self, ExperimentError> {
        let bad = |why| ExperimentError::BadShard {
            given: s.to_string(),
            why,
        };
        let (k, n) = s.split_once('/').ok_or(bad("expected K/N, like 2/8"))?;
        let num = |t: &str| {
            t.trim()
                .parse::<usize>()
                .map_err(|_| bad("K and N must be whole numbers"))
        };
        Shard::new(num(k)?, num(n)?).map_err(|_| bad("K and N must satisfy 1 <= K <= N"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_pair_is_in_exactly_one_shard() {
        for n in 1..7 {
            for pairs in 0..20 {
                let shards: Vec<Shard> = (1..=n).map(|k| Shard::new(k, n).unwrap()).collect();
                for g in 0..pairs {
                    assert_eq!(shards.iter().filter(|s| s.holds(g)).count(), 1);
                }
                for s in &shards {
                    assert_eq!(
                        s.pairs_of(pairs),
                        (0..pairs).filter(|&g| s.holds(g)).count()
                    );
                }
            }
        }
    }

    #[test]
    fn parses_k_of_n() {
        assert_eq!("2/8".parse::<Shard>().unwrap(), Shard::new(2, 8).unwrap());
        assert_eq!(Shard::new(3, 4).unwrap().to_string(), "3/4");
        for bad in ["0/3", "4/3", "1/0", "2", "a/3", "-1/3", "1/3/4"] {
            let e = bad.parse::<Shard>().unwrap_err().to_string();
            assert!(e.contains(bad), "{e}");
        }
    }
}
