//! Joining shards: the shard files of one sweep, given in any order, into exactly what one
//! unsharded run gives (the episode records of `eval` in job order, the data of `generate` in
//! its order). Refused, naming the file: a shard of another sweep (other presets, seeds,
//! navigators, starts, options or anfis-osl version), a shard given twice, a missing shard, a
//! row that does not belong to its shard.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::shard_file::{ShardContents, ShardKind, ShardRows, SweepId, read_shard};
use crate::experiment::core::batch::EpisodeRecord;
use crate::experiment::core::generate::{Generated, Kept, Tally};
use crate::experiment::core::shape::{MAX_RUN_EPISODES, checked_product};
use crate::experiment::core::shard::Shard;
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
        file: file.display().to_string(),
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
                    first_path.display(),
                    first.header.shard.0
                ),
            ));
        }
        if Shard::new(k, count).is_err() {
            return Err(shard_error(path, format!("shard {k}/{count} is no shard")));
        }
        if let Some(what) = of.differs_in(&s.header.of) {
            return Err(shard_error(
                path,
                format!(
                    "a shard of another sweep than {}: {what} differ",
                    first_path.display()
                ),
            ));
        }
        if let Some(other) = by_index.insert(k, path) {
            return Err(merge_error(format!(
                "{} and {} are both shard {k}/{n}",
                other.display(),
                path.display()
            )));
        }
    }
    let missing: Vec<String> = (1..=n)
        .filter(|k| !by_index.contains_key(k))
        .take(10)
        .map(|k| format!("{k}/{n}"))
        .collect();
    if !missing.is_empty() {
        let given: Vec<String> = by_index
            .iter()
            .map(|(k, p)| format!("{k}/{n} {}", p.display()))
            .collect();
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
    let shape = of.shape;
    let total = shape.checked_len()?;
    checked_product(&[(total, "episodes to merge")], MAX_RUN_EPISODES)?;
    match &first.rows {
        ShardRows::Eval(_) => merge_eval(&shards, of, total),
        ShardRows::Generate(_) => merge_generate(&shards, of),
    }
}

/// Checks that `job` of `path` belongs to its shard and to the sweep.
fn check_job(path: &Path, shard: Shard, of: &SweepId, job: usize) -> Result<(), ExperimentError> {
    if job >= of.shape.len() || !shard.holds(of.shape.pair(job)) {
        return Err(shard_error(
            path,
            format!("job {job} is not one of shard {shard}'s"),
        ));
    }
    Ok(())
}

fn merge_eval(
    shards: &[(&Path, ShardContents)],
    of: &SweepId,
    total: usize,
) -> Result<Merged, ExperimentError> {
    let mut records: Vec<Option<EpisodeRecord>> = vec![None; total];
    for (path, s) in shards {
        let ShardRows::Eval(rows) = &s.rows else {
            return Err(shard_error(path, "not an eval shard".into()));
        };
        let shard = Shard::new(s.header.shard.0, s.header.shard.1)?;
        let expected = of.shape.shard_len(shard)?;
        if rows.len() != expected {
            return Err(shard_error(
                path,
                format!("{} episodes, shard {shard} has {expected}", rows.len()),
            ));
        }
        for (job, r) in rows {
            check_job(path, shard, of, *job)?;
            let at = of.shape.place(*job);
            let start = of.starts.get(at.start);
            let fits = r.preset == of.presets[at.preset].name
                && r.navigator == of.navigators[at.navigator].0
                && Some(r.result.seed) == of.seed(at.seed)
                && start.is_none_or(|&(x, y)| x == r.start_x && y == r.start_y);
            if !fits {
                return Err(shard_error(
                    path,
                    format!("job {job} is not the episode its sweep has there"),
                ));
            }
            if records[*job].replace(r.clone()).is_some() {
                return Err(shard_error(path, format!("job {job} appears twice")));
            }
        }
    }
    Ok(Merged::Eval {
        of: of.clone(),
        records: records.into_iter().flatten().collect(),
    })
}

fn merge_generate(
    shards: &[(&Path, ShardContents)],
    of: &SweepId,
) -> Result<Merged, ExperimentError> {
    let mut tally = Tally::default();
    let mut by_job: BTreeMap<usize, Vec<f64>> = BTreeMap::new();
    for (path, s) in shards {
        let ShardRows::Generate(rows) = &s.rows else {
            return Err(shard_error(path, "not a generate shard".into()));
        };
        let shard = Shard::new(s.header.shard.0, s.header.shard.1)?;
        let t = s
            .header
            .tally
            .ok_or_else(|| shard_error(path, "no tally of its searches".into()))?;
        let expected = of.shape.shard_len(shard)?;
        if t.episodes != expected || t.used > t.episodes || t.successes > t.episodes {
            return Err(shard_error(
                path,
                format!(
                    "tally of {} searches, shard {shard} has {expected}",
                    t.episodes
                ),
            ));
        }
        tally += t;
        for (job, row) in rows {
            check_job(path, shard, of, *job)?;
            by_job.entry(*job).or_default().extend_from_slice(row);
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
        of: of.clone(),
        data: kept.into_generated(),
    })
}
