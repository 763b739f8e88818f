//! Helpers for the tests that run the real binary: a command in the repository's root, the
//! stdout of a run that must succeed and the stderr of one that must fail.

use std::process::{Command, Output};

/// `anfis-osl` with the repository's root as its working directory (the presets and models
/// are found by relative path, as a user's would be).
pub fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_anfis-osl"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

/// The stdout of a run, which must have succeeded (stderr is shown when it did not).
pub fn ok(out: Output) -> String {
    assert!(
        out.status.success(),
        "failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).expect("utf-8")
}

/// The stderr of a run, which must have failed (its stdout is shown when it did not).
// Not every test crate that includes this module checks a refusal.
#[allow(dead_code)]
pub fn refused(out: Output) -> String {
    assert!(
        !out.status.success(),
        "succeeded: {}",
        String::from_utf8_lossy(&out.stdout)
    );
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// A shard file's text with its digest line (`# sha256:...`, line 3) recomputed over its
/// other lines: what a forger (or another version of the tool) writes.
#[allow(dead_code)]
pub fn redigested_shard(text: &str) -> String {
    use sha2::Digest as _;
    let mut lines = text.split_inclusive('\n');
    let head: String = lines.by_ref().take(2).collect();
    let _digest = lines.next();
    let body: String = lines.collect();
    let mut d = sha2::Sha256::new();
    d.update(head.as_bytes());
    d.update(body.as_bytes());
    let hex: String = d.finalize().iter().map(|b| format!("{b:02x}")).collect();
    format!("{head}# sha256:{hex}\n{body}")
}
