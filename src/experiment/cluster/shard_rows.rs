//! One row of a shard file read back and checked against its header: the job is one of its
//! shard's and comes after the row before it, every number is a finite number, an eval row is
//! the episode its sweep has at that job (preset, navigator, seed, start) and its values agree
//! with each other (success with the outcome, the first detection within the search time).
//! Errors are what is wrong, without the file and line, which the reader adds.

use crate::base::csv_text;
use crate::base::text::excerpt;
use crate::experiment::core::batch::EpisodeRecord;
use crate::experiment::core::generate::data_rank;
use crate::experiment::core::outcome::{EpisodeResult, Outcome};
use crate::experiment::core::shard::Shard;

use super::shard_header::SweepId;

/// A CSV error as a shard error says it (the reader adds the file and the line).
pub fn csv_problem(e: &csv::Error) -> (Option<u64>, String) {
    let line = e.position().map(|p| p.line());
    let what = match e.kind() {
        csv::ErrorKind::UnequalLengths {
            expected_len, len, ..
        } => format!("{len} fields, expected {expected_len}"),
        csv::ErrorKind::Utf8 { .. } => "not UTF-8 text".to_string(),
        csv::ErrorKind::Io(io) => io.to_string(),
        _ => excerpt(&e.to_string()),
    };
    (line, what)
}

fn number<T: std::str::FromStr>(text: &str, column: &str) -> Result<T, String> {
    text.parse()
        .map_err(|_| format!("`{column}`: `{}` is not a number", excerpt(text)))
}

fn finite(text: &str, column: &str) -> Result<f64, String> {
    let v: f64 = number(text, column)?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(format!("`{column}`: {v} is not a finite number"))
    }
}

/// The job of a row: one of `shard`'s jobs of the sweep `of`.
fn job_of(text: &str, of: &SweepId, shard: Shard) -> Result<usize, String> {
    let job: usize = number(text, "job")?;
    if job >= of.shape.len() || !shard.holds(of.shape.pair(job)) {
        return Err(format!("job {job} is not one of shard {shard}'s"));
    }
    Ok(job)
}

/// One row of an eval shard ([`super::shard_file::eval_shard_columns`]); `previous` is the job
/// of the row before it (rows come in job order, each job once).
pub fn eval_row(
    rec: &csv::StringRecord,
    of: &SweepId,
    shard: Shard,
    previous: Option<usize>,
) -> Result<(usize, EpisodeRecord), String> {
    let field = |i: usize| rec.get(i).unwrap_or("");
    let job = job_of(field(0), of, shard)?;
    if let Some(p) = previous.filter(|&p| job <= p) {
        return Err(format!(
            "job {job} after job {p}: the rows are out of order or repeated"
        ));
    }
    let outcome = Outcome::from_name(field(7))
        .ok_or_else(|| format!("`outcome`: `{}` is not an outcome", excerpt(field(7))))?;
    let success = match field(6) {
        "true" => true,
        "false" => false,
        other => {
            return Err(format!(
                "`success`: `{}` is neither true nor false",
                excerpt(other)
            ));
        }
    };
    if success != (outcome == Outcome::Found) {
        return Err(format!(
            "`success` {success} with outcome `{}`",
            outcome.name()
        ));
    }
    let time_s = finite(field(8), "time_s")?;
    let first_detection_s = match field(9) {
        "" => None,
        t => Some(finite(t, "first_detection_s")?),
    };
    if time_s < 0.0 || first_detection_s.is_some_and(|t| !(0.0..=time_s).contains(&t)) {
        return Err(format!(
            "`time_s` {time_s} with a first detection at {first_detection_s:?} s"
        ));
    }
    let path_length_m = finite(field(10), "path_length_m")?;
    if path_length_m < 0.0 {
        return Err(format!("`path_length_m`: {path_length_m} is negative"));
    }
    let preset = csv_text::unguard(field(1)).to_string();
    let navigator = csv_text::unguard(field(2)).to_string();
    let record = EpisodeRecord {
        preset,
        navigator: navigator.clone(),
        start_x: finite(field(3), "start_x")?,
        start_y: finite(field(4), "start_y")?,
        result: EpisodeResult {
            navigator,
            seed: number(field(5), "seed")?,
            success,
            outcome,
            time_s,
            first_detection_s,
            path_length_m,
            final_x: finite(field(11), "final_x")?,
            final_y: finite(field(12), "final_y")?,
            steps: number(field(13), "steps")?,
            trace: Vec::new(),
        },
    };
    let at = of.shape.place(job);
    let start = of.starts.get(at.start);
    let fits = of.presets.get(at.preset).map(|p| &p.name) == Some(&record.preset)
        && of.navigators.get(at.navigator).map(|n| &n.0) == Some(&record.navigator)
        && Some(record.result.seed) == of.seed(at.seed)
        && start.is_none_or(|&(x, y)| x == record.start_x && y == record.start_y);
    if !fits {
        return Err(format!("job {job} is not the episode its sweep has there"));
    }
    Ok((job, record))
}

/// One row of a generate shard (`job`, then `columns`); `previous` is the job of the row before
/// it (a search's rows come together, the searches in the data's order).
pub fn generate_row(
    rec: &csv::StringRecord,
    columns: &[&str],
    of: &SweepId,
    shard: Shard,
    previous: Option<usize>,
) -> Result<(usize, Vec<f64>), String> {
    let job = job_of(rec.get(0).unwrap_or(""), of, shard)?;
    if let Some(p) =
        previous.filter(|&p| p != job && data_rank(&of.shape, job) <= data_rank(&of.shape, p))
    {
        return Err(format!(
            "job {job} after job {p}: the searches' rows are out of order or split"
        ));
    }
    let values = rec
        .iter()
        .skip(1)
        .zip(columns)
        .map(|(v, c)| finite(v, c))
        .collect::<Result<Vec<f64>, String>>()?;
    if values.len() != columns.len() {
        return Err(format!(
            "{} values, expected {}",
            values.len(),
            columns.len()
        ));
    }
    Ok((job, values))
}
