//! Shard files: what `eval --shard K/N --csv FILE` and `generate --shard K/N --out FILE` write
//! and `anfis-osl merge` joins (docs/cluster.md). Two comment lines, then CSV:
//!
//! ```text
//! # anfis-osl eval shard 2/3: join the shards with `anfis-osl merge`
//! # (shard:(2,3),of:(format:1,version:"0.1.0",kind:Eval,...),tally:None)
//! job,preset,navigator,start_x,start_y,seed,success,outcome,time_s,...
//! ```
//!
//! The second line ([`ShardHeader`], RON) says what the file is a shard of: the tool's version,
//! the presets (names, a fingerprint of their contents, swept values), navigators, starts and
//! seeds, and for `generate` its options. The rows carry each episode's job index and its values
//! at full precision, so that merged shards give the bytes of one unsharded run.

use std::io::{BufRead, Write};
use std::path::Path;

use serde::{Deserialize, Serialize};

use crate::base::fingerprint;
use crate::experiment::core::batch::{EpisodeRecord, RECORD_COLUMNS};
use crate::experiment::core::generate::{Kept, Tally};
use crate::experiment::core::outcome::{EpisodeResult, Outcome};
use crate::experiment::core::shape::Shape;
use crate::experiment::core::shard::Shard;
use crate::experiment::core::sweep::Sweep;
use crate::experiment::error::ExperimentError;
use crate::nav::InputRow;

/// The shard file format this build writes and reads.
pub const SHARD_FORMAT: u32 = 1;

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
}

/// The columns of an `eval` shard: the job index, then the episode at full precision (the
/// columns of `eval --csv`), then its control steps.
pub fn eval_shard_columns() -> Vec<&'static str> {
    std::iter::once("job")
        .chain(RECORD_COLUMNS)
        .chain(std::iter::once("steps"))
        .collect()
}

fn write_header<W: Write>(w: &mut W, what: &str, h: &ShardHeader) -> std::io::Result<()> {
    let ron = ron::to_string(h).map_err(std::io::Error::other)?;
    let (k, n) = h.shard;
    writeln!(
        w,
        "# anfis-osl {what} shard {k}/{n}: join the shards with `anfis-osl merge`"
    )?;
    writeln!(w, "# {ron}")
}

/// Writes an `eval` shard: `records` are those of `jobs`, in order.
pub fn write_eval_shard<W: Write>(
    mut w: W,
    header: &ShardHeader,
    jobs: &[usize],
    records: &[EpisodeRecord],
) -> std::io::Result<()> {
    write_header(&mut w, "eval", header)?;
    let mut out = csv::Writer::from_writer(w);
    out.write_record(eval_shard_columns())?;
    for (job, r) in jobs.iter().zip(records) {
        let e = &r.result;
        out.write_record([
            job.to_string(),
            r.preset.clone(),
            r.navigator.clone(),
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
}

/// Writes a `generate` shard: the rows of the searches `kept`, each row led by its job.
pub fn write_generate_shard<W: Write>(
    mut w: W,
    header: &ShardHeader,
    kept: &Kept,
) -> std::io::Result<()> {
    write_header(&mut w, "generate", header)?;
    let mut out = csv::Writer::from_writer(w);
    let columns = kept.inputs.columns();
    out.write_record(std::iter::once("job").chain(columns.iter().copied()))?;
    for (job, values) in &kept.rows {
        for row in values.chunks_exact(columns.len()) {
            let job = job.to_string();
            out.write_record(std::iter::once(job).chain(row.iter().map(|v| v.to_string())))?;
        }
    }
    out.flush()
}

/// What a shard file holds.
#[derive(Debug, Clone)]
pub enum ShardRows {
    /// An eval shard's episodes with their jobs.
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
        file: file.display().to_string(),
        line,
        what: what.into(),
    }
}

/// Reads a shard file; an error names the file, the line and what is wrong.
pub fn read_shard(path: &Path) -> Result<ShardContents, ExperimentError> {
    let f = crate::base::read::open_regular(path).map_err(|source| ExperimentError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    let mut r = std::io::BufReader::new(f);
    let mut first = String::new();
    let mut second = String::new();
    let io = |source| ExperimentError::Io {
        path: path.to_path_buf(),
        source,
    };
    r.read_line(&mut first).map_err(io)?;
    r.read_line(&mut second).map_err(io)?;
    if !first.starts_with("# anfis-osl ") {
        return Err(bad(
            path,
            Some(1),
            "not a shard file (written by `eval --shard K/N --csv` or `generate --shard K/N`)",
        ));
    }
    let ron_text = second.trim_end().strip_prefix("# ").unwrap_or("");
    let header: ShardHeader = ron::from_str(ron_text).map_err(|e| {
        bad(
            path,
            Some(2),
            format!("unreadable shard header: {}", e.code),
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
    let mut csv = csv::ReaderBuilder::new().from_reader(r);
    let heading: Vec<String> = csv
        .headers()
        .map_err(|e| bad(path, Some(3), e.to_string()))?
        .iter()
        .map(str::to_string)
        .collect();
    let rows = match &header.of.kind {
        ShardKind::Eval => {
            let columns = eval_shard_columns();
            if heading != columns {
                return Err(bad(path, Some(3), "not the columns of an eval shard"));
            }
            let mut rows = Vec::new();
            for (i, rec) in csv.records().enumerate() {
                let line = i + 4;
                let rec = rec.map_err(|e| bad(path, Some(line), e.to_string()))?;
                rows.push(eval_row(&rec, &columns).map_err(|what| bad(path, Some(line), what))?);
            }
            ShardRows::Eval(rows)
        }
        ShardKind::Generate { inputs, .. } => {
            let columns = InputRow::from_names(inputs)
                .map_err(|e| bad(path, Some(2), e.to_string()))?
                .columns();
            if heading.first().map(String::as_str) != Some("job") || heading[1..] != columns[..] {
                return Err(bad(path, Some(3), "not the columns of a generate shard"));
            }
            let mut rows = Vec::new();
            for (i, rec) in csv.records().enumerate() {
                let line = i + 4;
                let rec = rec.map_err(|e| bad(path, Some(line), e.to_string()))?;
                let job = number::<usize>(&rec[0], "job").map_err(|w| bad(path, Some(line), w))?;
                let values = rec
                    .iter()
                    .skip(1)
                    .zip(&columns)
                    .map(|(v, c)| number::<f64>(v, c))
                    .collect::<Result<Vec<f64>, String>>()
                    .map_err(|w| bad(path, Some(line), w))?;
                rows.push((job, values));
            }
            ShardRows::Generate(rows)
        }
    };
    Ok(ShardContents { header, rows })
}

fn number<T: std::str::FromStr>(text: &str, column: &str) -> Result<T, String> {
    text.parse()
        .map_err(|_| format!("`{column}`: `{text}` is not a number"))
}

/// One row of an eval shard; `columns` names its fields ([`eval_shard_columns`]).
fn eval_row(rec: &csv::StringRecord, columns: &[&str]) -> Result<(usize, EpisodeRecord), String> {
    let f = |i: usize| number::<f64>(&rec[i], columns[i]);
    let outcome = Outcome::from_name(&rec[7])
        .ok_or_else(|| format!("`outcome`: `{}` is not an outcome", &rec[7]))?;
    let success = match &rec[6] {
        "true" => true,
        "false" => false,
        other => return Err(format!("`success`: `{other}` is neither true nor false")),
    };
    let first_detection_s = if rec[9].is_empty() { None } else { Some(f(9)?) };
    let record = EpisodeRecord {
        preset: rec[1].to_string(),
        navigator: rec[2].to_string(),
        start_x: f(3)?,
        start_y: f(4)?,
        result: EpisodeResult {
            navigator: rec[2].to_string(),
            seed: number(&rec[5], "seed")?,
            success,
            outcome,
            time_s: f(8)?,
            first_detection_s,
            path_length_m: f(10)?,
            final_x: f(11)?,
            final_y: f(12)?,
            steps: number(&rec[13], "steps")?,
            trace: Vec::new(),
        },
    };
    Ok((number(&rec[0], "job")?, record))
}

/// The shard a header names.
pub fn shard_of(header: &ShardHeader) -> Option<Shard> {
    Shard::new(header.shard.0, header.shard.1).ok()
}
