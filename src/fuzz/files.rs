//! The parsers that read a file by its path, fuzzed through a file: sweep files (whose
//! presets are then expanded over the grid, as `eval --sweep` does) and shard files (read
//! and merged, as `merge` does). A mutated shard is written with its digest line recomputed,
//! as a forger would, so that the rows' parser is reached and not only the digest check.

use std::cell::RefCell;
use std::path::PathBuf;

use sha2::Digest as _;

use super::mutate::Tally;
use super::targets::{files, root, run};
use crate::experiment::cluster::{merge::merge, shard_file::read_shard, sweep_file};

thread_local! {
    /// One folder per fuzzing thread, kept for the thread's life (the watchdog's threads).
    static DIR: RefCell<Option<tempfile::TempDir>> = const { RefCell::new(None) };
}

/// Writes `bytes` to `name` in this thread's folder; its path.
fn write(name: &str, bytes: &[u8]) -> Result<PathBuf, String> {
    DIR.with(|d| {
        let mut d = d.borrow_mut();
        if d.is_none() {
            *d = Some(tempfile::tempdir().map_err(|e| e.to_string())?);
        }
        let path = d.as_ref().map(|t| t.path().join(name)).ok_or("no folder")?;
        std::fs::write(&path, bytes).map_err(|e| e.to_string())?;
        Ok(path)
    })
}

fn sweep(b: &[u8]) -> Result<(), String> {
    let path = write("sweep.ron", b)?;
    let (listed, grid) = sweep_file::load_sweep_file(&path).map_err(|e| e.to_string())?;
    let mut bases = Vec::with_capacity(listed.len());
    for (p, _) in &listed {
        let preset = crate::experiment::Preset::load(p).map_err(|e| e.to_string())?;
        bases.push((p.display().to_string(), preset));
    }
    grid.expand(&bases).map(|_| ()).map_err(|e| e.to_string())
}

/// `text` with its third line (the digest) made again over the other lines.
fn redigested(b: &[u8]) -> Vec<u8> {
    let mut lines = b.split_inclusive(|&c| c == b'\n');
    let head: Vec<u8> = lines.by_ref().take(2).flatten().copied().collect();
    let rest: Vec<&[u8]> = lines.collect();
    let body: Vec<u8> = match rest.first() {
        Some(l) if l.starts_with(b"# sha256:") => rest[1..].concat(),
        _ => rest.concat(),
    };
    let mut digest = sha2::Sha256::new();
    digest.update(&head);
    digest.update(&body);
    let hex: String = digest
        .finalize()
        .iter()
        .map(|x| format!("{x:02x}"))
        .collect();
    [head, format!("# sha256:{hex}\n").into_bytes(), body].concat()
}

fn shard(b: &[u8]) -> Result<(), String> {
    let path = write("shard.csv", &redigested(b))?;
    read_shard(&path).map_err(|e| e.to_string())?;
    merge(&[path]).map(|_| ()).map_err(|e| e.to_string())
}

/// Small sweep files over the shipped presets (named by absolute path: the file is fuzzed
/// from a temporary folder).
fn sweep_corpus() -> Vec<Vec<u8>> {
    let p = |name: &str| root().join("presets").join(name);
    let (a, b) = (p("paper-test2.ron"), p("default.ron"));
    vec![
        format!(
            "(\n    presets: [{a:?}],\n    set: [\n        (\"wind.u0.0\", [0.5, 1.0]),\n        (\"noise.zeta\", [1, 3]),\n    ],\n)\n"
        )
        .into_bytes(),
        format!("(presets: [{a:?}, {b:?}], set: [(\"robot.speed\", [0.5])])").into_bytes(),
    ]
}

/// The shard files under tests/data/shards (written by `eval --shard` and `generate --shard`).
fn shard_corpus() -> Vec<Vec<u8>> {
    files("tests/data/shards", "csv")
}

#[test]
fn sweep_files() {
    let corpus = sweep_corpus();
    let t: Tally = run("sweep file", sweep, corpus.clone(), 8);
    assert!(t.accepted >= corpus.len(), "the corpus' sweep files load");
}

#[test]
fn shard_files() {
    let corpus = shard_corpus();
    assert_eq!(corpus.len(), 2, "an eval and a generate shard");
    let t = run("shard", shard, corpus.clone(), 9);
    assert!(
        t.accepted >= corpus.len(),
        "the shipped shards read and merge"
    );
}
