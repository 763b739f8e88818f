//! What a shard file says it is ([`ShardHeader`], its second line, RON): the shard (K, N), the
//! sweep it is a shard of ([`SweepId`]: the tool's version, the presets with a fingerprint of
//! their contents and their swept values, navigators, starts, seeds, and for `generate` its
//! options), the searches behind a generate shard's rows and how many rows follow. A header
//! is checked against itself ([`ShardHeader::check`]) before anything is sized from it.

use serde::{Deserialize, Serialize};

use crate::base::fingerprint;
use crate::experiment::core::generate::Tally;
use crate::experiment::core::shape::Shape;
use crate::experiment::core::shard::Shard;
use crate::experiment::core::sweep::Sweep;
use crate::nav::InputRow;

/// The shard file format this build writes and reads (2: the row count and the digest line).
pub const SHARD_FORMAT: u32 = 2;

/// Which command a shard is of.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub enum ShardKind {
    /// `eval`: one row per episode.
    Eval,
    /// `generate`: training rows, with the options that chose them.
    Generate {
        /// Every n-th step kept.
        every: usize,
        /// Failed searches' rows kept.
        include_failures: bool,
        /// Commands not saturated.
        raw_command: bool,
        /// Fingerprint of the driving model (DAgger), if any.
        driver: Option<String>,
        /// The inputs each row records, by name (then psi_c).
        inputs: Vec<String>,
    },
}

/// A preset of the sweep as reports name it.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PresetId {
    /// Its name in reports.
    pub name: String,
    /// The base preset's name (the name itself without a parameter sweep).
    pub base: String,
    /// The swept values (empty without a parameter sweep).
    pub values: Vec<String>,
    /// [`fingerprint`] of the preset's RON text.
    pub fingerprint: String,
}

/// What a shard is a shard of: equal for every shard of one sweep.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SweepId {
    /// [`SHARD_FORMAT`].
    pub format: u32,
    /// The anfis-osl version that ran it.
    pub version: String,
    /// eval or generate.
    pub kind: ShardKind,
    /// The sizes of the sweep's lists.
    pub shape: Shape,
    /// The swept fields (empty without a parameter sweep).
    pub swept: Vec<String>,
    /// The presets.
    pub presets: Vec<PresetId>,
    /// The navigators: name in reports, and what identifies it (its model's fingerprint).
    pub navigators: Vec<(String, String)>,
    /// The start positions (m); empty: each preset's own.
    pub starts: Vec<(f64, f64)>,
    /// The seeds as runs of consecutive ones: (first, count).
    pub seeds: Vec<(u64, u64)>,
}

impl SweepId {
    /// The identity of `sweep` run as `kind`; `labels` gives each preset's base name and swept
    /// values (`None`: no parameter sweep), `swept` the swept fields.
    pub fn new(
        sweep: &Sweep,
        kind: ShardKind,
        swept: Vec<String>,
        labels: Option<&[(String, Vec<String>)]>,
    ) -> Self {
        let presets = sweep
            .presets
            .iter()
            .enumerate()
            .map(|(i, (name, p))| {
                let (base, values) = labels
                    .and_then(|l| l.get(i).cloned())
                    .unwrap_or_else(|| (name.clone(), Vec::new()));
                PresetId {
                    name: name.clone(),
                    base,
                    values,
                    fingerprint: fingerprint(&p.to_ron()),
                }
            })
            .collect();
        let mut seeds: Vec<(u64, u64)> = Vec::new();
        for &s in &sweep.seeds {
            match seeds.last_mut() {
                Some((first, n)) if first.checked_add(*n) == Some(s) => *n += 1,
                _ => seeds.push((s, 1)),
            }
        }
        Self {
            format: SHARD_FORMAT,
            version: env!("CARGO_PKG_VERSION").to_string(),
            kind,
            shape: sweep.shape(),
            swept,
            presets,
            navigators: sweep
                .navigators
                .iter()
                .map(|n| (n.name().to_string(), n.identity()))
                .collect(),
            starts: sweep.starts.iter().map(|p| (p.x, p.y)).collect(),
            seeds,
        }
    }

    /// The seed at index `k` of the sweep's list.
    pub fn seed(&self, mut k: usize) -> Option<u64> {
        for &(first, n) in &self.seeds {
            let n = usize::try_from(n).unwrap_or(usize::MAX);
            if k < n {
                return first.checked_add(k as u64);
            }
            k -= n;
        }
        None
    }

    /// The first field in which `other` differs, if any.
    pub fn differs_in(&self, other: &SweepId) -> Option<&'static str> {
        [
            (self.format != other.format, "the shard format"),
            (self.version != other.version, "the anfis-osl version"),
            (self.kind != other.kind, "the command or its options"),
            (self.presets != other.presets, "the presets"),
            (self.swept != other.swept, "the swept fields"),
            (self.navigators != other.navigators, "the navigators"),
            (self.starts != other.starts, "the start positions"),
            (self.seeds != other.seeds, "the seeds"),
            (self.shape != other.shape, "the sweep's size"),
        ]
        .into_iter()
        .find_map(|(differs, what)| differs.then_some(what))
    }
}

/// A shard file's second line.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ShardHeader {
    /// (K, N).
    pub shard: (usize, usize),
    /// What it is a shard of.
    pub of: SweepId,
    /// For `generate`: the searches behind its rows.
    pub tally: Option<Tally>,
    /// The CSV rows that follow (set by the writer; absent in format 1, read as 0 so that the
    /// format check can name the format).
    #[serde(default)]
    pub rows: usize,
}

impl ShardHeader {
    /// The header of shard `shard` of `of`; the writer sets [`rows`](Self::rows).
    pub fn new(shard: Shard, of: SweepId, tally: Option<Tally>) -> Self {
        Self {
            shard: (shard.index(), shard.count()),
            of,
            tally,
            rows: 0,
        }
    }

    /// Checks that the header agrees with itself before anything is sized from it: (K, N) is a
    /// shard, the shape's counts are the lengths of its lists (the seeds' runs added with
    /// overflow checks), the shard's share fits in a run, an eval shard counts one row per
    /// episode, a generate shard's tally counts the shard's searches and its options are
    /// readable. Returns the shard and its episodes; the error says what disagrees.
    pub fn check(&self) -> Result<(Shard, usize), String> {
        let (k, n) = self.shard;
        let shard = Shard::new(k, n).map_err(|_| format!("shard {k}/{n} is no shard"))?;
        let of = &self.of;
        let s = of.shape;
        let listed = [
            (s.presets, of.presets.len(), "presets"),
            (s.navigators, of.navigators.len(), "navigators"),
            (s.starts, of.starts.len().max(1), "starts"),
        ];
        for (counted, listed, what) in listed {
            if counted != listed {
                return Err(format!(
                    "the header counts {counted} {what} but lists {listed}"
                ));
            }
        }
        let mut seeds = 0u64;
        for &(first, count) in &of.seeds {
            let last = count.checked_sub(1).and_then(|c| first.checked_add(c));
            seeds = match (last, seeds.checked_add(count)) {
                (Some(_), Some(total)) => total,
                _ => {
                    return Err(format!(
                        "the seed run ({first}, {count}) is no run of seeds"
                    ));
                }
            };
        }
        if u64::try_from(s.seeds).ok() != Some(seeds) {
            return Err(format!(
                "the header counts {} seeds but lists {seeds}",
                s.seeds
            ));
        }
        if let Some(p) = of.presets.iter().find(|p| p.values.len() != of.swept.len()) {
            return Err(format!(
                "preset `{}` has {} swept values for {} swept fields",
                crate::base::text::excerpt(&p.name),
                p.values.len(),
                of.swept.len()
            ));
        }
        let jobs = s.shard_len(shard).map_err(|e| e.to_string())?;
        match (&of.kind, &self.tally) {
            (ShardKind::Eval, None) if self.rows != jobs => Err(format!(
                "the header counts {} rows, but shard {shard} of its sweep has {jobs} episodes",
                self.rows
            )),
            (ShardKind::Eval, None) => Ok((shard, jobs)),
            (ShardKind::Eval, Some(_)) => Err("an eval shard with a tally of searches".into()),
            (ShardKind::Generate { .. }, None) => Err("no tally of its searches".into()),
            (
                ShardKind::Generate {
                    every,
                    include_failures,
                    inputs,
                    ..
                },
                Some(t),
            ) => {
                if *every == 0 {
                    return Err("`every` is 0".into());
                }
                InputRow::from_names(inputs).map_err(|e| e.to_string())?;
                let used = if *include_failures {
                    t.episodes
                } else {
                    t.successes
                };
                if t.episodes != jobs || t.successes > t.episodes || t.used != used {
                    return Err(format!(
                        "a tally of {} searches ({} successful, {} kept), but shard {shard} of \
                         its sweep has {jobs} searches{}",
                        t.episodes,
                        t.successes,
                        t.used,
                        if *include_failures {
                            ", all kept"
                        } else {
                            ", the successful ones kept"
                        }
                    ));
                }
                Ok((shard, jobs))
            }
        }
    }
}

/// The shard a header names.
pub fn shard_of(header: &ShardHeader) -> Option<Shard> {
    Shard::new(header.shard.0, header.shard.1).ok()
}
