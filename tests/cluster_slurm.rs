//! docs/cluster/ end to end on a real single-node Slurm: the documented job-array script runs
//! the shards of an `eval` and of a `generate`, the documented merge job (chained with
//! `--dependency=afterok`) joins them, and the results equal a local unsharded run byte for
//! byte. When no Slurm answers, the test configures and starts its own munged, slurmctld and
//! slurmd (config in a temporary folder, `ProctrackType=proctrack/linuxproc`,
//! `TaskPlugin=task/none`, running as the current user, root in CI) and stops them after.
//! It installs Debian's slurm-wlm and munge when they are missing and it can (root with
//! apt-get); it fails, saying why, when they cannot be installed (never skips).

mod cli_common;
mod slurm_common;

use std::path::Path;

use cli_common::{bin, ok};
use slurm_common::{Slurm, install_if_missing};

const PRESET: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/paper-test2.ron");
const SCRIPTS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/cluster");

#[test]
fn a_sharded_sweep_on_slurm_merges_into_the_local_run() {
    // Needs the real Slurm: fails without it, never skips.
    if let Err(why) = install_if_missing() {
        panic!("cluster_slurm: {why}");
    }
    let dir = tempfile::tempdir().expect("tempdir");
    let slurm = Slurm::start_or_use(dir.path()).unwrap_or_else(|e| panic!("{e}"));
    let eval: Vec<String> = [
        "eval",
        "--preset",
        PRESET,
        "--set",
        "noise.zeta=1,5",
        "--navigator",
        "moth",
        "--navigator",
        "bayes",
        "--seeds",
        "3",
    ]
    .map(String::from)
    .to_vec();
    let generate: Vec<String> = [
        "generate",
        "--instructor",
        "moth",
        "--preset",
        PRESET,
        "--episodes",
        "3",
        "--every",
        "5",
    ]
    .map(String::from)
    .to_vec();
    // Both sweeps are submitted at once: 3 eval shards and 2 generate shards, each merge
    // chained to its array.
    let mut merges = Vec::new();
    for (name, args, shards) in [("eval", &eval, 3), ("generate", &generate, 2)] {
        let out = dir.path().join(name);
        let array = slurm.sbatch(
            &[
                format!("--array=1-{shards}"),
                format!("--output={}/slurm-%A_%a.out", dir.path().display()),
                format!("{SCRIPTS}/shard.sbatch"),
                out.display().to_string(),
            ],
            args,
        );
        let result = dir.path().join(format!("{name}-merged.csv"));
        let merge = slurm.sbatch(
            &[
                format!("--dependency=afterok:{array}"),
                format!("--output={}/slurm-merge-%j.out", dir.path().display()),
                format!("{SCRIPTS}/merge.sbatch"),
                out.display().to_string(),
                result.display().to_string(),
            ],
            &[],
        );
        eprintln!("cluster_slurm: {name}: array job {array} ({shards} shards), merge job {merge}");
        merges.push((name, out, result, merge));
    }
    for (name, out, result, merge) in &merges {
        slurm.wait(merge, dir.path());
        let local = dir.path().join(format!("{name}-local.csv"));
        let args = if *name == "eval" { &eval } else { &generate };
        let flag = if *name == "eval" { "--csv" } else { "--out" };
        let printed = ok(bin()
            .args(args)
            .arg(flag)
            .arg(&local)
            .output()
            .expect("runs"));
        assert_eq!(
            std::fs::read(result).expect("merged"),
            std::fs::read(&local).expect("local"),
            "{name}: the merged shards are the local run"
        );
        let summary = std::fs::read_to_string(out.join("summary.txt")).expect("summary");
        // generate names its output file in the summary: the merge's is another.
        let summary = summary.replace(&result.display().to_string(), &local.display().to_string());
        assert_eq!(summary, printed, "{name}: the same summary");
        assert!(Path::new(&out.join("shard-1.csv")).exists());
        eprintln!(
            "cluster_slurm: {name}: merged {} bytes, equal to the local run",
            std::fs::metadata(result).map_or(0, |m| m.len())
        );
    }
}
