//! Joining shards: the shard files of one sweep, given in any order, into exactly what one
//! unsharded run gives (the episode records of `eval` in job order, the data of `generate` in
//! its order). Refused, naming the file: a shard of another sweep (other presets, seeds,
//! navigators, starts, options or anfis-osl version), a shard given twice, a missing shard;
//! each file is checked as it is read (`shard_file::read_shard`: its header against itself,
//! its rows against the header and its digest), and nothing is sized from a count a file gives
//! before the rows present agree with it.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::shard_file::{ShardContents, ShardKind, ShardRows, SweepId, read_shard};
use crate::base::text::path as shown;
use crate::experiment::core::batch::EpisodeRecord;
use crate::experiment::core::generate::{Generated, Kept, Tally};
use crate::experiment::core::shape::{MAX_RUN_EPISODES, checked_product};
use crate::experiment::error::ExperimentError;
use crate::nav::InputRow;

/// What merged shards give.
#[derive(Debug, Clone)]
pub enum Merged {
    /// `eval` shards: every episode, in job order.
    Eval {
        /// The sweep.
        of: SweepId,
        /// Its records.
        records: Vec<EpisodeRecord>,
    },
    /// `generate` shards: the data set.
    Generate {
        /// The sweep.
        of: SweepId,
        /// Its rows and tallies.
        data: Generated,
    },
}

fn merge_error(what: String) -> ExperimentError {
    ExperimentError::Merge { what }
}

fn shard_error(file: &Path, what: String) -> ExperimentError {
    ExperimentError::Shard {
        file: shown(file),
        line: None,
        what,
    }
}

/// Reads and joins shard files of one sweep, in any order.
pub fn merge(paths: &[PathBuf]) -> Result<Merged, ExperimentError> {
    let shards: Vec<(&Path, ShardContents)> = paths
        .iter()
        .map(|p| Ok((p.as_path(), read_shard(p)?)))
        .collect::<Result<_, ExperimentError>>()?;
    let Some((first_path, first)) = shards.first() else {
        return Err(merge_error("no shard files given".into()));
    };
    let of = &first.header.of;
    let n = first.header.shard.1;
    let mut by_index: BTreeMap<usize, &Path> = BTreeMap::new();
    for (path, s) in &shards {
        let (k, count) = s.header.shard;
        if count != n {
            return Err(shard_error(
                path,
                format!(
                    "shard {k}/{count}, but {} is shard {}/{n}",
                    shown(first_path),
                    first.header.shard.0
                ),
            ));
        }
        if let Some(what) = of.differs_in(&s.header.of) {
            return Err(shard_error(
                path,
                format!(
                    "a shard of another sweep than {}: {what} differ",
                    shown(first_path)
                ),
            ));
        }
        if let Some(other) = by_index.insert(k, path) {
            return Err(merge_error(format!(
                "{} and {} are both shard {k}/{n}",
                shown(other),
                shown(path)
            )));
        }
    }
    let missing: Vec<String> = (1..=n)
        .filter(|k| !by_index.contains_key(k))
        .take(10)
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        let mut given: Vec<String> = by_index
            .iter()
            .take(10)
            .map(|(k, p)| format!("{k}/{n} {}", shown(p)))
            .collect();
        if by_index.len() > given.len() {
            given.push("...".into());
        }
        return Err(merge_error(format!(
            "missing shard{} {}{} (given: {})",
            if missing.len() > 1 { "s" } else { "" },
            missing.join(", "),
            if n - by_index.len() > missing.len() {
                ", ..."
            } else {
                ""
            },
            given.join(", ")
        )));
    }
    let total = of.shape.checked_len()?;
    checked_product(&[(total, "episodes to merge")], MAX_RUN_EPISODES)?;
    let kind = match &first.rows {
        ShardRows::Eval(_) => Kind::Eval,
        ShardRows::Generate(_) => Kind::Generate,
    };
    let of = of.clone();
    match kind {
        Kind::Eval => merge_eval(shards, of, total),
        Kind::Generate => merge_generate(shards, of),
    }
}

enum Kind {
    Eval,
    Generate,
}

/// The episodes of every shard in job order. Each shard was checked as it was read (its rows
/// are its shard's jobs, in order, as many as the header counts and its shard has); their
/// count is checked against the sweep's before anything is sized from it.
fn merge_eval(
    shards: Vec<(&Path, ShardContents)>,
    of: SweepId,
    total: usize,
) -> Result<Merged, ExperimentError> {
    let mut present = 0usize;
    for (path, s) in &shards {
        let ShardRows::Eval(rows) = &s.rows else {
            return Err(shard_error(path, "not an eval shard".into()));
        };
        present = present.saturating_add(rows.len());
    }
    if present != total {
        return Err(merge_error(format!(
            "the shards hold {present} episodes, their sweep has {total}"
        )));
    }
    let mut records: Vec<(usize, EpisodeRecord)> = Vec::with_capacity(present);
    for (_, s) in shards {
        if let ShardRows::Eval(rows) = s.rows {
            records.extend(rows);
        }
    }
    records.sort_unstable_by_key(|(job, _)| *job);
    if let Some(w) = records.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(merge_error(format!("job {} appears twice", w[0].0)));
    }
    Ok(Merged::Eval {
        of,
        records: records.into_iter().map(|(_, r)| r).collect(),
    })
}

fn merge_generate(
    shards: Vec<(&Path, ShardContents)>,
    of: SweepId,
) -> Result<Merged, ExperimentError> {
    let mut tally = Tally::default();
    let mut by_job: BTreeMap<usize, Vec<f64>> = BTreeMap::new();
    for (path, s) in shards {
        let ShardRows::Generate(rows) = s.rows else {
            return Err(shard_error(path, "not a generate shard".into()));
        };
        let t = s
            .header
            .tally
            .ok_or_else(|| shard_error(path, "no tally of its searches".into()))?;
        tally += t;
        for (job, row) in rows {
            by_job.entry(job).or_default().extend_from_slice(&row);
        }
    }
    let inputs = match &of.kind {
        ShardKind::Generate { inputs, .. } => {
            InputRow::from_names(inputs).map_err(|e| merge_error(e.to_string()))?
        }
        ShardKind::Eval => return Err(merge_error("eval shards are not training data".into())),
    };
    let kept = Kept::new(inputs, &of.shape, by_job.into_iter().collect(), tally);
    Ok(Merged::Generate {
        of,
        data: kept.into_generated(),
    })
}
