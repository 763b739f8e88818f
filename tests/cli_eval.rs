//! `anfis-osl eval` and `run` with the instructors, as a user runs them.

mod cli_common;

use cli_common::{bin, ok, refused};

#[test]
fn eval_json_is_the_same_whatever_the_thread_count() {
    let dir = tempfile::tempdir().expect("tempdir");
    let run = |threads: &str, csv: &str| {
        ok(bin()
            .args([
                "eval",
                "--preset",
                "presets/paper-test2.ron",
                "--navigator",
                "moth",
                "--navigator",
                "bayes",
            ])
            .args(["--seeds", "4", "--json", "--threads", threads, "--csv"])
            .arg(dir.path().join(csv))
            .output()
            .expect("runs"))
    };
    let one = run("1", "one.csv");
    let two = run("2", "two.csv");
    assert_eq!(one, two, "summary independent of the thread count");
    let a = std::fs::read_to_string(dir.path().join("one.csv")).expect("csv");
    let b = std::fs::read_to_string(dir.path().join("two.csv")).expect("csv");
    assert_eq!(a, b, "per-episode rows independent of the thread count");
    assert_eq!(a.lines().count(), 1 + 2 * 4);
    let v: serde_json::Value = serde_json::from_str(&one).expect("JSON");
    let rows = v.as_array().expect("array");
    assert_eq!(rows.len(), 2);
    for row in rows {
        for key in [
            "preset",
            "navigator",
            "episodes",
            "success_rate",
            "mean_time_s",
            "median_time_s",
            "std_time_s",
        ] {
            assert!(row.get(key).is_some(), "{key} in {row}");
        }
        assert_eq!(row["episodes"], 4);
        assert_eq!(row["preset"], "paper-test2");
    }
}

#[test]
fn eval_table_with_start_positions() {
    let text = ok(bin()
        .args([
            "eval",
            "--preset",
            "presets/paper-fig8.ron",
            "--navigator",
            "moth",
            "--seeds",
            "2",
        ])
        .args(["--start", "60,-40", "--start", "80,30"])
        .output()
        .expect("runs"));
    let lines: Vec<&str> = text.lines().collect();
    assert_eq!(lines.len(), 3, "header and one row per start: {text}");
    assert!(
        lines[0].contains("success")
            && lines[0].contains("95% interval")
            && lines[0].contains("median s")
    );
    assert!(
        lines[1].contains("(60, -40)") && lines[2].contains("(80, 30)"),
        "{text}"
    );
}

#[test]
fn eval_rejects_bad_input() {
    let out = bin()
        .args([
            "eval",
            "--preset",
            "presets/default.ron",
            "--navigator",
            "ant",
            "--seeds",
            "2",
        ])
        .output()
        .expect("runs");
    assert!(refused(out).contains("unknown navigator `ant`"));
    let out = bin()
        .args([
            "eval",
            "--preset",
            "presets/default.ron",
            "--navigator",
            "moth",
            "--start",
            "500,0",
        ])
        .output()
        .expect("runs");
    assert!(refused(out).contains("robot.start"));
    let out = bin()
        .args([
            "eval",
            "--preset",
            "presets/default.ron",
            "--navigator",
            "moth",
            "--start",
            "5;0",
        ])
        .output()
        .expect("runs");
    assert!(refused(out).contains("expected X,Y"));
}

#[test]
fn run_instructors_report_their_phases() {
    let dir = tempfile::tempdir().expect("tempdir");
    for (nav, phase) in [("moth", "surge"), ("bayes", "bayes")] {
        let trace = dir.path().join(format!("{nav}.csv"));
        ok(bin()
            .args([
                "run",
                "--preset",
                "presets/paper-test2.ron",
                "--navigator",
                nav,
                "--seed",
                "2",
                "--trace",
            ])
            .arg(&trace)
            .output()
            .expect("runs"));
        let csv = std::fs::read_to_string(&trace).expect("trace");
        assert!(
            csv.lines().nth(1).is_some_and(|l| l.contains(",zigzag,")),
            "starts in zigzag"
        );
        assert!(
            csv.lines().any(|l| l.contains(&format!(",{phase},"))),
            "{nav} reaches its {phase} phase"
        );
    }
}

#[test]
fn a_preset_name_with_a_comma_keeps_the_episode_csv_rectangular() {
    let dir = tempfile::tempdir().expect("tempdir");
    let preset = dir.path().join("wind 1,0 m_s.ron");
    std::fs::copy(
        concat!(env!("CARGO_MANIFEST_DIR"), "/presets/paper-test2.ron"),
        &preset,
    )
    .expect("copy the preset");
    let csv = dir.path().join("episodes.csv");
    ok(bin()
        .args(["eval", "--navigator", "moth", "--seeds", "3", "--preset"])
        .arg(&preset)
        .arg("--csv")
        .arg(&csv)
        .output()
        .expect("runs"));
    let mut reader = csv::Reader::from_path(&csv).expect("readable CSV");
    let header = reader.headers().expect("header").clone();
    assert_eq!(header.len(), 12, "{header:?}");
    let rows: Vec<csv::StringRecord> = reader
        .records()
        .map(|r| r.expect("a well-formed row"))
        .collect();
    assert_eq!(rows.len(), 3);
    for row in &rows {
        assert_eq!(row.len(), header.len(), "rectangular: {row:?}");
        assert_eq!(&row[0], "wind 1,0 m_s", "the name is one field");
        assert_eq!(&row[1], "moth");
    }
}
