//! The headless commands, run as a user would: `run`, `plume-stats`, `bench sim`, `--help`.

use std::path::PathBuf;

mod cli_common;

use cli_common::{bin, ok, refused};

#[test]
fn run_json_and_trace() {
    let dir = tempfile::tempdir().expect("tempdir");
    let trace: PathBuf = dir.path().join("trace.csv");
    let out = bin()
        .args([
            "run",
            "--preset",
            "presets/paper-test2.ron",
            "--navigator",
            "zigzag",
            "--seed",
            "3",
            "--json",
            "--trace",
        ])
        .arg(&trace)
        .output()
        .expect("runs");
    let text = ok(out);
    let v: serde_json::Value = serde_json::from_str(text.trim()).expect("one JSON object");
    for key in [
        "success",
        "time_s",
        "first_detection_s",
        "path_length_m",
        "final_x",
        "final_y",
    ] {
        assert!(v.get(key).is_some(), "`{key}` in {text}");
    }
    let csv = std::fs::read_to_string(&trace).expect("trace written");
    let mut lines = csv.lines();
    assert_eq!(
        lines.next(),
        Some("t,x,y,psi,rho,u_x,u_y,phase,psi_c,est_x,est_y")
    );
    let first: Vec<&str> = lines.next().expect("a row").split(',').collect();
    assert_eq!(first.len(), 11);
    assert_eq!(first[1].parse::<f64>().expect("x"), 60.0);
    assert_eq!(first[7], "zigzag");
    let steps = v["steps"].as_u64().expect("steps") as usize;
    assert_eq!(
        csv.lines().count(),
        steps + 2,
        "header, one row per step, and the final state"
    );
}

#[test]
fn bad_preset_fails_with_location() {
    let dir = tempfile::tempdir().expect("tempdir");
    let bad = dir.path().join("bad.ron");
    std::fs::write(&bad, "(\n  plume: (q: -2.0),\n)").expect("write");
    let out = bin()
        .args(["run", "--preset"])
        .arg(&bad)
        .output()
        .expect("runs");
    let err = refused(out);
    assert!(err.contains("bad.ron:2:11: field `plume.q`"), "{err}");
    assert!(!err.contains("panicked"));
}

#[test]
fn plume_stats_prints_a_transect() {
    let out = bin()
        .args([
            "plume-stats",
            "--preset",
            "presets/paper-test2.ron",
            "--x",
            "40",
            "--from",
            "60",
            "--to",
            "90",
            "--y-min",
            "-10",
            "--y-max",
            "10",
        ])
        .output()
        .expect("runs");
    let text = ok(out);
    let mut lines = text.lines();
    assert_eq!(
        lines.next(),
        Some("y,mean_concentration,frac_above_threshold")
    );
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().expect("number")).collect())
        .collect();
    assert_eq!(rows.len(), 41);
    assert!(
        rows.iter()
            .all(|r| r[1] >= 0.0 && (0.0..=1.0).contains(&r[2]))
    );
    let peak = rows
        .iter()
        .max_by(|a, b| a[1].total_cmp(&b[1]))
        .expect("rows");
    assert!(
        peak[1] > 0.1 && peak[0].abs() < 8.0,
        "the plume is near the centreline: {peak:?}"
    );
    let out = bin()
        .args(["plume-stats", "--x", "500", "--from", "0", "--to", "1"])
        .output()
        .expect("runs");
    assert!(refused(out).contains("outside the area"));
}

#[test]
fn bench_sim_json() {
    let out = bin()
        .args(["bench", "sim", "--seconds", "2", "--warmup", "5", "--json"])
        .output()
        .expect("runs");
    let v: serde_json::Value = serde_json::from_str(ok(out).trim()).expect("JSON");
    assert!(v["realtime_factor"].as_f64().expect("number") > 0.0);
    assert!(v["mean_live_puffs"].as_f64().expect("number") > 0.0);
}

#[test]
fn help_is_complete() {
    let text = ok(bin().arg("--help").output().expect("runs"));
    for cmd in ["run", "plume-stats", "train", "predict", "bench"] {
        assert!(text.contains(cmd), "--help lists {cmd}");
    }
    let text = ok(bin().args(["run", "--help"]).output().expect("runs"));
    for flag in ["--preset", "--navigator", "--seed", "--json", "--trace"] {
        assert!(text.contains(flag), "run --help lists {flag}");
    }
}

#[test]
fn statistics_that_would_run_for_ever_are_refused_up_front() {
    for args in [
        vec!["wind-stats", "--to", "1e12"],
        vec![
            "plume-stats",
            "--x",
            "40",
            "--from",
            "0",
            "--to",
            "10",
            "--dy",
            "1e-9",
        ],
        vec!["plume-stats", "--x", "40", "--from", "0", "--to", "1e12"],
    ] {
        let out = bin().args(&args).output().expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} was accepted");
        assert!(
            err.contains("more than") && !err.contains("panicked"),
            "{args:?}: {err}"
        );
    }
}
