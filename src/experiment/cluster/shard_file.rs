//! Shard files: what `eval --shard K/N --csv FILE` and `generate --shard K/N --out FILE` write
//! and `anfis-osl merge` joins (docs/cluster.md). Three comment lines, then CSV:
//!
//! ```text
//! # anfis-osl eval shard 2/3: join the shards with `anfis-osl merge`
//! # (shard:(2,3),of:(format:2,version:"0.1.0",kind:Eval,...),tally:None,rows:14)
//! # sha256:9f86d08...
//! job,preset,navigator,start_x,start_y,seed,success,outcome,time_s,...
//! ```
//!
//! The second line is the [`ShardHeader`] (what the file is a shard of, and how many rows
//! follow). The third is the SHA-256 of every other byte of the file (the first two lines and
//! everything after the third), so a truncated or edited shard is refused, naming the file.
//! The rows carry each episode's job index and its values at full precision, so that merged
//! shards give the bytes of one unsharded run. The digest catches accidents and edits, not a
//! forger who recomputes it: every row is also checked against the header (its job in the
//! shard, in order, the episode the sweep has there, finite values that agree with each
//! other), and nothing is sized from a count the file gives.

use std::io::{BufRead, Read, Write};
use std::path::Path;

use sha2::{Digest, Sha256};

use super::shard_rows::{csv_problem, eval_row, generate_row};
use crate::base::csv_text;
use crate::experiment::core::batch::{EpisodeRecord, RECORD_COLUMNS};
use crate::experiment::core::generate::Kept;
use crate::experiment::error::ExperimentError;
use crate::nav::InputRow;

pub use super::shard_header::{PresetId, SHARD_FORMAT, ShardHeader, ShardKind, SweepId, shard_of};

/// The longest header line read (bytes): a sweep's header lists its presets, at most 100,000.
const MAX_HEADER_LINE: u64 = 64 << 20;

/// The columns of an `eval` shard: the job index, then the episode at full precision (the
/// columns of `eval --csv`), then its control steps.
pub fn eval_shard_columns() -> Vec<&'static str> {
    std::iter::once("job")
        .chain(RECORD_COLUMNS)
        .chain(std::iter::once("steps"))
        .collect()
}

/// Writes a shard: its first two lines, the digest of them and of `body`, then `body` (the
/// CSV, formatted twice: once into the digest, once into `w`, so nothing is held in memory).
fn write_shard<W: Write>(
    mut w: W,
    what: &str,
    header: &ShardHeader,
    body: impl Fn(&mut dyn Write) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let ron = ron::to_string(header).map_err(std::io::Error::other)?;
    let (k, n) = header.shard;
    let head = format!(
        "# anfis-osl {what} shard {k}/{n}: join the shards with `anfis-osl merge`\n# {ron}\n"
    );
    let mut digest = Sha256::new();
    digest.update(head.as_bytes());
    body(&mut digest)?;
    w.write_all(head.as_bytes())?;
    writeln!(w, "# sha256:{}", hex(&digest.finalize()))?;
    body(&mut w)
}

fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// Writes an `eval` shard: `records` are those of `jobs`, in order (the header's row count is
/// set to theirs).
pub fn write_eval_shard<W: Write>(
    w: W,
    header: &ShardHeader,
    jobs: &[usize],
    records: &[EpisodeRecord],
) -> std::io::Result<()> {
    if jobs.len() != records.len() {
        return Err(std::io::Error::other(format!(
            "{} episodes for {} jobs",
            records.len(),
            jobs.len()
        )));
    }
    let header = ShardHeader {
        rows: records.len(),
        ..header.clone()
    };
    write_shard(w, "eval", &header, |w| {
        let mut out = csv_text::writer(w);
        out.write_record(eval_shard_columns())?;
        for (job, r) in jobs.iter().zip(records) {
            let e = &r.result;
            out.write_record([
                job.to_string(),
                csv_text::guard(&r.preset).into_owned(),
                csv_text::guard(&r.navigator).into_owned(),
                r.start_x.to_string(),
                r.start_y.to_string(),
                e.seed.to_string(),
                e.success.to_string(),
                e.outcome.name().to_string(),
                e.time_s.to_string(),
                e.first_detection_s.map_or(String::new(), |t| t.to_string()),
                e.path_length_m.to_string(),
                e.final_x.to_string(),
                e.final_y.to_string(),
                e.steps.to_string(),
            ])?;
        }
        out.flush()
    })
}

/// Writes a `generate` shard: the rows of the searches `kept`, each row led by its job (the
/// header's row count is set to theirs).
pub fn write_generate_shard<W: Write>(
    w: W,
    header: &ShardHeader,
    kept: &Kept,
) -> std::io::Result<()> {
    let header = ShardHeader {
        rows: kept.row_count(),
        ..header.clone()
    };
    write_shard(w, "generate", &header, |w| {
        let mut out = csv_text::writer(w);
        let columns = kept.inputs.columns();
        out.write_record(std::iter::once("job").chain(columns.iter().copied()))?;
        for (job, values) in &kept.rows {
            for row in values.chunks_exact(columns.len()) {
                let job = job.to_string();
                out.write_record(std::iter::once(job).chain(row.iter().map(|v| v.to_string())))?;
            }
        }
        out.flush()
    })
}

/// What a shard file holds.
#[derive(Debug, Clone)]
pub enum ShardRows {
    /// An eval shard's episodes with their jobs, in job order.
    Eval(Vec<(usize, EpisodeRecord)>),
    /// A generate shard's rows with their jobs, in file order.
    Generate(Vec<(usize, Vec<f64>)>),
}

/// A shard file read back.
#[derive(Debug, Clone)]
pub struct ShardContents {
    /// Its second line.
    pub header: ShardHeader,
    /// Its rows.
    pub rows: ShardRows,
}

/// An error in shard `file`, at `line` (1-based) if known.
fn bad(file: &Path, line: Option<usize>, what: impl Into<String>) -> ExperimentError {
    ExperimentError::Shard {
        file: crate::base::text::path(file),
        line,
        what: what.into(),
    }
}

/// A reader that adds every byte read to a digest.
struct Digesting<R> {
    inner: R,
    digest: Sha256,
}

impl<R: Read> Read for Digesting<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let n = self.inner.read(buf)?;
        self.digest.update(&buf[..n]);
        Ok(n)
    }
}

/// Line `number` of `r` (at most [`MAX_HEADER_LINE`] bytes), as text.
fn header_line<R: BufRead>(
    r: &mut R,
    path: &Path,
    number: usize,
) -> Result<String, ExperimentError> {
    let mut bytes = Vec::new();
    r.by_ref()
        .take(MAX_HEADER_LINE)
        .read_until(b'\n', &mut bytes)
        .map_err(|source| ExperimentError::Io {
            path: path.to_path_buf(),
            source,
        })?;
    if !bytes.ends_with(b"\n") {
        let why = if bytes.len() as u64 >= MAX_HEADER_LINE {
            format!("longer than {MAX_HEADER_LINE} bytes")
        } else {
            "the file ends here: not a whole shard file (truncated?)".to_string()
        };
        return Err(bad(path, Some(number), why));
    }
    String::from_utf8(bytes).map_err(|_| bad(path, Some(number), "not UTF-8 text"))
}

/// Reads a shard file; an error names the file, the line and what is wrong: not a shard, a
/// header that disagrees with itself, a row that is not the sweep's, more or fewer rows than
/// the header counts, or bytes that are not those the digest was made of.
pub fn read_shard(path: &Path) -> Result<ShardContents, ExperimentError> {
    let f = crate::base::read::open_regular(path).map_err(|source| ExperimentError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let mut r = std::io::BufReader::new(f);
    let first = header_line(&mut r, path, 1)?;
    if !first.starts_with("# anfis-osl ") {
        return Err(bad(
            path,
            Some(1),
            "not a shard file (written by `eval --shard K/N --csv` or `generate --shard K/N`)",
        ));
    }
    let second = header_line(&mut r, path, 2)?;
    let ron_text = second.trim_end().strip_prefix("# ").unwrap_or("");
    let header: ShardHeader = ron::from_str(ron_text).map_err(|e| {
        bad(
            path,
            Some(2),
            format!(
                "unreadable shard header: {}",
                crate::base::text::message(&e.code.to_string())
            ),
        )
    })?;
    if header.of.format != SHARD_FORMAT {
        return Err(bad(
            path,
            Some(2),
            format!(
                "shard format {} (this anfis-osl reads {SHARD_FORMAT})",
                header.of.format
            ),
        ));
    }
    let (shard, _) = header.check().map_err(|what| bad(path, Some(2), what))?;
    let third = header_line(&mut r, path, 3)?;
    let Some(want) = third.trim_end().strip_prefix("# sha256:") else {
        return Err(bad(path, Some(3), "no digest line (`# sha256:...`)"));
    };
    let want = want.to_string();
    let mut digest = Sha256::new();
    digest.update(first.as_bytes());
    digest.update(second.as_bytes());
    let mut csv = csv::ReaderBuilder::new().from_reader(Digesting { inner: r, digest });
    // The CSV starts at line 4: its lines are numbered from the file's first.
    let csv_bad = |e: csv::Error| {
        let (line, what) = csv_problem(&e);
        let line = line.map(|l| usize::try_from(l).unwrap_or(usize::MAX).saturating_add(3));
        bad(path, line, what)
    };
    let heading: Vec<String> = csv
        .headers()
        .map_err(csv_bad)?
        .iter()
        .map(str::to_string)
        .collect();
    let line_of = |rec: &csv::StringRecord, i: usize| {
        rec.position().map_or(i + 5, |p| {
            usize::try_from(p.line())
                .unwrap_or(usize::MAX)
                .saturating_add(3)
        })
    };
    let mut count = 0usize;
    let mut more = |i: usize, line: usize| {
        count = i + 1;
        if count > header.rows {
            return Err(bad(
                path,
                Some(line),
                format!("more rows than the {} its header counts", header.rows),
            ));
        }
        Ok(())
    };
    let rows = match &header.of.kind {
        ShardKind::Eval => {
            let columns = eval_shard_columns();
            if heading != columns {
                return Err(bad(path, Some(4), "not the columns of an eval shard"));
            }
            let mut rows: Vec<(usize, EpisodeRecord)> = Vec::new();
            for (i, rec) in csv.records().enumerate() {
                let rec = rec.map_err(csv_bad)?;
                let line = line_of(&rec, i);
                more(i, line)?;
                let previous = rows.last().map(|(job, _)| *job);
                let row = eval_row(&rec, &header.of, shard, previous)
                    .map_err(|what| bad(path, Some(line), what))?;
                rows.push(row);
            }
            ShardRows::Eval(rows)
        }
        ShardKind::Generate { inputs, .. } => {
            let columns = InputRow::from_names(inputs)
                .map_err(|e| bad(path, Some(2), e.to_string()))?
                .columns();
            if heading.first().map(String::as_str) != Some("job") || heading[1..] != columns[..] {
                return Err(bad(path, Some(4), "not the columns of a generate shard"));
            }
            let mut rows: Vec<(usize, Vec<f64>)> = Vec::new();
            for (i, rec) in csv.records().enumerate() {
                let rec = rec.map_err(csv_bad)?;
                let line = line_of(&rec, i);
                more(i, line)?;
                let previous = rows.last().map(|(job, _)| *job);
                let row = generate_row(&rec, &columns, &header.of, shard, previous)
                    .map_err(|what| bad(path, Some(line), what))?;
                rows.push(row);
            }
            ShardRows::Generate(rows)
        }
    };
    if count != header.rows {
        return Err(bad(
            path,
            None,
            format!(
                "the file ends after {count} of the {} rows its header counts: truncated",
                header.rows
            ),
        ));
    }
    let mut rest = csv.into_inner();
    // Nothing is left after the last record; read to the end all the same, into the digest.
    std::io::copy(&mut rest, &mut std::io::sink()).map_err(|source| ExperimentError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    if hex(&rest.digest.finalize()) != want {
        return Err(bad(
            path,
            Some(3),
            "the file is not what was written: its digest does not match its lines (a row or \
             the header was changed after the shard was written)",
        ));
    }
    Ok(ShardContents { header, rows })
}
