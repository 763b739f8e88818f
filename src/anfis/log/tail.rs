//! A training log read while it grows (`anfis-osl watch`): each poll reads what was appended
//! since the last one (a bounded number of bytes), parses the whole lines and keeps a partial
//! last line until its end arrives. Malformed lines are counted and kept as located messages,
//! never fatal; a file that does not exist yet is waited for; a path that is not a regular file
//! (a FIFO, a device, a folder) is never opened; a file that shrinks or is replaced starts over
//! (a new run). While the log's in-progress sibling (`LOG.part`, `base::live`) exists, it is
//! what is read: a training writes there and renames it onto the log when it ends.

use std::io::{Read, Seek, SeekFrom};
use std::path::{Path, PathBuf};

use super::{LogRow, check_header, row_from_record};
use crate::anfis::data::{csv_error, csv_reader};

/// Longest line kept (bytes); a longer one is reported and skipped.
const MAX_LINE: usize = 4096;
/// Malformed-line messages kept (the count covers them all).
const KEEP_MALFORMED: usize = 16;

/// How the file stood at the last poll.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum TailState {
    /// The file does not exist (yet).
    Waiting,
    /// The path is not a regular file: it is not read.
    NotRegular,
    /// Read up to what the last poll saw.
    Reading,
    /// The file could not be read (the operating system's message).
    Error(String),
}

/// A training log followed as it grows.
#[derive(Debug, Clone, PartialEq)]
pub struct LogTail {
    path: PathBuf,
    /// Bytes read so far (whole lines and the partial one).
    read: u64,
    partial: Vec<u8>,
    /// Inside a line longer than [`MAX_LINE`], dropping bytes to its end.
    skipping: bool,
    /// Lines ended so far.
    line: u64,
    rows: Vec<LogRow>,
    malformed: Vec<String>,
    malformed_count: usize,
    restarts: usize,
    state: TailState,
    id: Option<(u64, u64)>,
    /// The last poll read the in-progress sibling: a training is writing it.
    live: bool,
    /// Columns the header names ([`super::COLUMNS`] or [`super::COLUMNS_V1`]); `None`
    /// before the header or after a malformed one, when either length is taken.
    columns: Option<usize>,
}

#[cfg(unix)]
fn file_id(m: &std::fs::Metadata) -> Option<(u64, u64)> {
    use std::os::unix::fs::MetadataExt;
    Some((m.dev(), m.ino()))
}

#[cfg(not(unix))]
fn file_id(_: &std::fs::Metadata) -> Option<(u64, u64)> {
    None
}

impl LogTail {
    /// A tail of `path`, nothing read yet.
    pub fn new(path: &Path) -> Self {
        Self {
            path: path.to_path_buf(),
            read: 0,
            partial: Vec::new(),
            skipping: false,
            line: 0,
            rows: Vec::new(),
            malformed: Vec::new(),
            malformed_count: 0,
            restarts: 0,
            state: TailState::Waiting,
            id: None,
            live: false,
            columns: None,
        }
    }

    /// The file followed.
    pub fn path(&self) -> &Path {
        &self.path
    }
    /// The epochs read so far, in file order (of the current run).
    pub fn rows(&self) -> &[LogRow] {
        &self.rows
    }
    /// The latest malformed lines, each as a located message (`FILE: line N, ...: what`).
    pub fn malformed(&self) -> &[String] {
        &self.malformed
    }
    /// How many lines were malformed in all.
    pub fn malformed_count(&self) -> usize {
        self.malformed_count
    }
    /// How often the file shrank, was replaced or began again at epoch 1 (a new run).
    pub fn restarts(&self) -> usize {
        self.restarts
    }
    /// How the file stood at the last poll.
    pub fn state(&self) -> &TailState {
        &self.state
    }
    /// Whether a partial last line is waiting for its end.
    pub fn has_partial_line(&self) -> bool {
        !self.partial.is_empty()
    }
    /// Whether the last poll read the log's in-progress sibling (`LOG.part`): a training is
    /// still writing it. False once the training renamed it onto the log.
    pub fn live(&self) -> bool {
        self.live
    }

    fn start_over(&mut self) {
        let (path, restarts) = (std::mem::take(&mut self.path), self.restarts + 1);
        *self = LogTail::new(&path);
        self.restarts = restarts;
    }

    /// Reads at most `max_bytes` of what was appended since the last poll and returns how
    /// many epochs it added. Never fails: problems are in [`state`](Self::state) and
    /// [`malformed`](Self::malformed).
    pub fn poll(&mut self, max_bytes: usize) -> usize {
        // A training writing the log writes its in-progress sibling, renamed onto the log when
        // it ends (the same file, so reading goes on): follow the sibling while it exists.
        let live = crate::base::live::live_path(&self.path);
        let (reading, meta, is_live) = match std::fs::symlink_metadata(&live) {
            Ok(m) if m.is_file() => (live, Ok(m), true),
            _ => (self.path.clone(), std::fs::metadata(&self.path), false),
        };
        self.live = is_live;
        let meta = match meta {
            Ok(m) => m,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                self.state = TailState::Waiting;
                return 0;
            }
            Err(e) => {
                self.state = TailState::Error(e.to_string());
                return 0;
            }
        };
        if !meta.is_file() {
            self.state = TailState::NotRegular;
            return 0;
        }
        let id = file_id(&meta);
        if meta.len() < self.read || (self.id.is_some() && id != self.id) {
            self.start_over();
        }
        self.id = id;
        self.live = is_live;
        self.state = TailState::Reading;
        if meta.len() == self.read {
            return 0;
        }
        let mut buf = Vec::new();
        let got = std::fs::File::open(&reading).and_then(|mut f| {
            f.seek(SeekFrom::Start(self.read))?;
            f.take(max_bytes as u64).read_to_end(&mut buf)
        });
        if let Err(e) = got {
            self.state = TailState::Error(e.to_string());
            return 0;
        }
        self.read += buf.len() as u64;
        let before = self.rows.len();
        for chunk in buf.split_inclusive(|&b| b == b'\n') {
            let ended = chunk.last() == Some(&b'\n');
            let body = if ended {
                &chunk[..chunk.len() - 1]
            } else {
                chunk
            };
            if !self.skipping {
                self.partial.extend_from_slice(body);
                if self.partial.len() > MAX_LINE {
                    self.partial.clear();
                    self.skipping = true;
                    let msg = format!("longer than {MAX_LINE} bytes");
                    self.bad(self.line + 1, msg);
                }
            }
            if ended {
                self.line += 1;
                if !std::mem::take(&mut self.skipping) {
                    let text = std::mem::take(&mut self.partial);
                    self.take_line(&text);
                }
            }
        }
        self.rows.len().saturating_sub(before)
    }

    fn bad(&mut self, line: u64, message: String) {
        let e = csv_error(&self.path, line, None, message);
        self.keep_malformed(e.to_string());
    }

    fn keep_malformed(&mut self, message: String) {
        self.malformed_count += 1;
        if self.malformed.len() == KEEP_MALFORMED {
            self.malformed.remove(0);
        }
        self.malformed.push(message);
    }

    fn take_line(&mut self, bytes: &[u8]) {
        let line = self.line;
        let Ok(text) = std::str::from_utf8(bytes) else {
            return self.bad(line, "not UTF-8 text".into());
        };
        let text = text.trim_end_matches('\r');
        if text.trim().is_empty() {
            return;
        }
        let rec = match csv_reader(text).records().next() {
            Some(Ok(rec)) => rec,
            Some(Err(e)) => return self.bad(line, e.to_string()),
            None => return,
        };
        if line == 1 {
            match check_header(&rec, line, &self.path) {
                Ok(n) => self.columns = Some(n),
                Err(e) => self.keep_malformed(e.to_string()),
            }
            return;
        }
        let columns = self.columns.unwrap_or(match rec.len() {
            n if n == super::COLUMNS_V1.len() => n,
            _ => super::COLUMNS.len(),
        });
        match row_from_record(&rec, columns, line, &self.path) {
            Ok(row) => {
                // Epochs going back mean the file now holds another run.
                if self.rows.last().is_some_and(|last| row.epoch <= last.epoch) {
                    self.rows.clear();
                    self.restarts += 1;
                }
                self.rows.push(row);
            }
            Err(e) => self.keep_malformed(e.to_string()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    #[test]
    fn a_growing_log_with_a_partial_line_and_a_bad_one() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("rmse.csv");
        let mut t = LogTail::new(&path);
        assert_eq!(t.poll(1 << 20), 0);
        assert_eq!(t.state(), &TailState::Waiting);
        let mut f = std::fs::File::create(&path).unwrap();
        write!(f, "epoch,rmse_train,rmse_check,step\n1,0.5,,0.01\n2,0.4").unwrap();
        assert_eq!(t.poll(1 << 20), 1);
        assert!(t.has_partial_line());
        write!(f, "5,0.6,0.01\n3,x,,0.01\n4,0.3,0.35,0.011\n").unwrap();
        // A small read budget: the rest comes over several polls.
        let mut added = 0;
        for _ in 0..100 {
            added += t.poll(7);
        }
        assert_eq!(added, 2);
        let epochs: Vec<usize> = t.rows().iter().map(|r| r.epoch).collect();
        assert_eq!(epochs, [1, 2, 4]);
        assert_eq!(t.rows()[1].rmse_check, Some(0.6));
        assert_eq!(t.malformed_count(), 1);
        assert!(
            t.malformed()[0].contains("line 4, column 2") && t.malformed()[0].contains("'x'"),
            "{:?}",
            t.malformed()
        );
        // A new run over the same path starts over.
        std::fs::write(&path, "epoch,rmse_train,rmse_check,step\n1,0.9,,0.01\n").unwrap();
        t.poll(1 << 20);
        assert_eq!(t.rows().len(), 1);
        assert_eq!(t.rows()[0].rmse_train, 0.9);
        assert!(t.restarts() >= 1);
    }

    #[test]
    fn not_a_regular_file_is_never_opened() {
        let mut t = LogTail::new(Path::new("/dev/zero"));
        assert_eq!(t.poll(1 << 20), 0);
        assert_eq!(t.state(), &TailState::NotRegular);
        let dir = tempfile::tempdir().unwrap();
        let mut t = LogTail::new(dir.path());
        t.poll(1 << 20);
        assert_eq!(t.state(), &TailState::NotRegular);
    }

    #[test]
    fn the_writer_writes_what_write_log_writes() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("live.csv");
        let h: Vec<_> = (1..=3)
            .map(|e| crate::anfis::EpochReport {
                epoch: e,
                epochs: 3,
                rmse_train: 0.1 + 0.2 / e as f64,
                rmse_check: (e != 2).then_some(1e-7 * e as f64),
                step: 0.011000000000000001,
                seconds: 0.5,
            })
            .collect();
        let mut w = super::super::LogWriter::create(&path).unwrap();
        let mut t = LogTail::new(&path);
        for r in &h {
            w.append(r).unwrap();
            assert_eq!(t.poll(1 << 20), 1, "each row is readable once appended");
        }
        assert!(
            !path.exists(),
            "the log itself waits for the end of training"
        );
        w.finish().unwrap();
        assert_eq!(
            t.poll(1 << 20),
            0,
            "the renamed file is the one read: nothing new"
        );
        assert_eq!(t.rows().len(), 3);
        assert!(
            t.rows().iter().all(|r| r.epochs == Some(3)),
            "the planned epochs"
        );
        assert_eq!(t.restarts(), 0);
        let mut whole = Vec::new();
        super::super::write_log(&mut whole, &h).unwrap();
        assert_eq!(std::fs::read(&path).unwrap(), whole);
    }

    #[test]
    fn an_old_log_is_kept_until_a_new_run_ends_and_is_followed_meanwhile() {
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("rmse.csv");
        let old = "epoch,rmse_train,rmse_check,step\n1,0.9,,0.01\n2,0.8,,0.01\n";
        std::fs::write(&path, old).unwrap();
        let mut t = LogTail::new(&path);
        assert_eq!(t.poll(1 << 20), 2);
        let report = crate::anfis::EpochReport {
            epoch: 1,
            epochs: 3,
            rmse_train: 0.5,
            rmse_check: None,
            step: 0.01,
            seconds: 0.1,
        };
        let mut w = super::super::LogWriter::create(&path).unwrap();
        w.append(&report).unwrap();
        t.poll(1 << 20);
        assert_eq!(t.rows().len(), 1, "the new run, from its sibling");
        assert_eq!(t.rows()[0].rmse_train, 0.5);
        drop(w); // training refused or failed
        assert_eq!(std::fs::read_to_string(&path).unwrap(), old);
        t.poll(1 << 20);
        assert_eq!(t.rows().len(), 2, "back to the old log");
    }
}
