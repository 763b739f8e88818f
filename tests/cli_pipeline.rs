//! The paper's pipeline from the command line: generate -> train -> run/eval the ANFIS navigator.

use std::path::Path;

mod cli_common;

use cli_common::{bin, ok, refused};

fn generate(out: &Path, threads: &str) -> String {
    ok(bin()
        .args([
            "generate",
            "--instructor",
            "moth",
            "--instructor",
            "bayes",
            "--preset",
            "presets/paper-test2.ron",
        ])
        .args([
            "--episodes",
            "3",
            "--every",
            "5",
            "--threads",
            threads,
            "--out",
        ])
        .arg(out)
        .output()
        .expect("runs"))
}

#[test]
fn generate_train_and_drive() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (a, b) = (dir.path().join("a.csv"), dir.path().join("b.csv"));
    let summary = generate(&a, "1");
    generate(&b, "2");
    let text = std::fs::read_to_string(&a).expect("data");
    assert_eq!(
        text,
        std::fs::read_to_string(&b).expect("data"),
        "independent of the thread count"
    );
    let mut lines = text.lines();
    assert_eq!(lines.next(), Some("u_x,u_y,rho,x,y,psi,psi_c"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|v| v.parse().expect("number")).collect())
        .collect();
    assert!(rows.len() > 50, "{} rows", rows.len());
    for r in &rows {
        assert_eq!(r.len(), 7);
        assert!(
            (0.0..std::f64::consts::TAU).contains(&r[5]),
            "psi in [0, 2 pi): {}",
            r[5]
        );
        assert!(
            r[6].abs() <= std::f64::consts::PI + 1e-12,
            "psi_c wrapped: {}",
            r[6]
        );
        assert!(
            (0.0..=10.0).contains(&r[2]),
            "rho within the sensor's range: {}",
            r[2]
        );
    }
    assert!(
        summary.contains(&format!("{} rows", rows.len())) && summary.contains("psi_c"),
        "{summary}"
    );

    let fused = dir.path().join("f.csv");
    let out = ok(bin()
        .arg("fuse")
        .arg(&a)
        .arg(&b)
        .arg("--out")
        .arg(&fused)
        .output()
        .expect("runs"));
    assert!(out.contains(&format!("{} rows", 2 * rows.len())), "{out}");
    let f = std::fs::read_to_string(&fused).expect("fused");
    assert_eq!(f.lines().count(), 1 + 2 * rows.len());
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "a,b\n1,2\n").expect("write");
    let out = bin()
        .arg("fuse")
        .arg(&a)
        .arg(&bad)
        .arg("--out")
        .arg(dir.path().join("g.csv"))
        .output()
        .expect("runs");
    assert!(!out.status.success() && String::from_utf8_lossy(&out.stderr).contains("differ"));

    let model = dir.path().join("m.ron");
    ok(bin()
        .args(["train", "--data"])
        .arg(&a)
        .args(["--epochs", "5", "--out"])
        .arg(&model)
        .output()
        .expect("runs"));
    let out = ok(bin()
        .args([
            "run",
            "--preset",
            "presets/paper-test2.ron",
            "--navigator",
            "anfis",
            "--seed",
            "2",
            "--json",
            "--model",
        ])
        .arg(&model)
        .output()
        .expect("runs"));
    let v: serde_json::Value = serde_json::from_str(out.trim()).expect("JSON");
    assert_eq!(v["navigator"], "anfis");
    let out = ok(bin()
        .args([
            "eval",
            "--preset",
            "presets/paper-test2.ron",
            "--navigator",
            "anfis",
            "--seeds",
            "2",
            "--json",
            "--model",
        ])
        .arg(&model)
        .output()
        .expect("runs"));
    assert!(out.contains("\"navigator\": \"anfis\""), "{out}");
}

#[test]
fn anfis_navigator_refuses_missing_or_wrong_models() {
    let out = bin()
        .args(["run", "--navigator", "anfis"])
        .output()
        .expect("runs");
    assert!(refused(out).contains("needs a trained model"));

    let dir = tempfile::tempdir().expect("tempdir");
    let data = dir.path().join("two.csv");
    let rows: String = (0..20)
        .map(|k| format!("{},{},{}\n", k, k * k % 7, k % 3))
        .collect();
    std::fs::write(&data, format!("a,b,out\n{rows}")).expect("write");
    let model = dir.path().join("two.ron");
    ok(bin()
        .args(["train", "--data"])
        .arg(&data)
        .args(["--epochs", "2", "--out"])
        .arg(&model)
        .output()
        .expect("runs"));
    let out = bin()
        .args(["run", "--navigator", "anfis", "--model"])
        .arg(&model)
        .output()
        .expect("runs");
    let err = refused(out);
    // Refused naming the file, the input no navigator builds and those it does.
    assert!(
        err.contains("two.ron") && err.contains("input `a`") && err.contains("u_x, u_y, rho"),
        "{err}"
    );

    let out = bin()
        .args(["run", "--navigator", "anfis", "--model", "no/such.ron"])
        .output()
        .expect("runs");
    assert!(refused(out).contains("no/such.ron"));

    // A plume finder the navigator does not have: refused by train before the work, and in a
    // model file naming the file and the finder.
    let out = bin()
        .args(["train", "--data"])
        .arg(&data)
        .args(["--epochs", "2", "--finder", "spiral", "--out"])
        .arg(dir.path().join("never.ron"))
        .output()
        .expect("runs");
    let err = refused(out);
    assert!(
        err.contains("--finder") && err.contains("`spiral`"),
        "{err}"
    );
    assert!(!dir.path().join("never.ron").exists());
    let general = std::fs::read_to_string("models/fu-anfis-general.ron").expect("shipped");
    assert!(general.contains("finder: Some(\"infotaxis\")"));
    let odd = dir.path().join("odd-finder.ron");
    std::fs::write(
        &odd,
        general.replace("finder: Some(\"infotaxis\")", "finder: Some(\"spiral\")"),
    )
    .expect("write");
    let out = bin()
        .args([
            "eval",
            "--preset",
            "presets/paper-test2.ron",
            "--navigator",
            "anfis",
        ])
        .args(["--seeds", "1", "--model"])
        .arg(&odd)
        .output()
        .expect("runs");
    let err = refused(out);
    assert!(
        err.contains("odd-finder.ron") && err.contains("finder `spiral`"),
        "{err}"
    );
}

/// `generate --driver`: the model drives (rows follow the ANFIS navigator's own path, step for
/// step), the instructor only labels (its commands, saturated, not the model's).
#[test]
fn dagger_rows_follow_the_driver_and_carry_the_instructors_commands() {
    let dir = tempfile::tempdir().expect("tempdir");
    let data = dir.path().join("d.csv");
    let trace = dir.path().join("t.csv");
    let model = "models/fu-anfis-bc.ron";
    let p = "presets/paper-test2.ron";
    ok(bin()
        .args(["generate", "--instructor", "moth", "--preset", p])
        .args(["--episodes", "1", "--seed", "3", "--include-failures"])
        .args(["--driver", model, "--out"])
        .arg(&data)
        .output()
        .expect("runs"));
    ok(bin()
        .args([
            "run",
            "--preset",
            p,
            "--navigator",
            "anfis",
            "--model",
            model,
        ])
        .args(["--seed", "3", "--trace"])
        .arg(&trace)
        .output()
        .expect("runs"));
    let parse = |path: &Path| -> Vec<Vec<String>> {
        std::fs::read_to_string(path)
            .expect("file")
            .lines()
            .skip(1)
            .map(|l| l.split(',').map(str::to_string).collect())
            .collect()
    };
    let num = |s: &str| -> f64 { s.parse().expect("number") };
    let rows = parse(&data);
    // Trace columns: t, x, y, psi, rho, u_x, u_y, phase, psi_c, est_x, est_y; the last row is
    // the end state, with no decision.
    let mut steps = parse(&trace);
    steps.pop();
    let steps: Vec<&Vec<String>> = steps.iter().filter(|r| r[7] == "anfis").collect();
    assert!(rows.len() > 50, "{} rows", rows.len());
    // Every row is one of the driven steps, in order (a step is missing only where the
    // instructor had declared and had nothing to teach).
    let mut k = 0;
    let mut differ = 0;
    for r in &rows {
        let (x, y, psi, c) = (num(&r[3]), num(&r[4]), num(&r[5]), num(&r[6]));
        while k < steps.len()
            && ((num(&steps[k][1]) - x).abs() > 1e-9 || (num(&steps[k][2]) - y).abs() > 1e-9)
        {
            k += 1;
        }
        assert!(
            k < steps.len(),
            "row at ({x}, {y}) is not on the driven path"
        );
        let s = steps[k];
        let h = num(&s[3]).rem_euclid(std::f64::consts::TAU);
        assert!((h - psi).abs() < 1e-9, "heading {h} vs {psi}");
        assert!(c.abs() <= 1.0 + 1e-12, "label saturated at 1 rad: {c}");
        if (num(&s[8]) - c).abs() > 1e-6 {
            differ += 1;
        }
        k += 1;
    }
    assert!(
        rows.len() * 9 >= steps.len() * 8,
        "{} of {} steps labelled",
        rows.len(),
        steps.len()
    );
    assert!(
        differ * 2 > rows.len(),
        "labels are the instructor's, not the driver's ({differ} differ)"
    );

    let out = bin()
        .args(["generate", "--instructor", "moth", "--preset", p])
        .args(["--episodes", "1", "--driver", "no-such-model.ron", "--out"])
        .arg(dir.path().join("e.csv"))
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("no-such-model.ron"),
        "{err}"
    );
    // Driven data do not depend on the thread count either.
    let driven = |threads: &str| {
        let out = dir.path().join(format!("t{threads}.csv"));
        ok(bin()
            .args(["generate", "--instructor", "bayes", "--preset", p])
            .args(["--episodes", "3", "--include-failures", "--driver", model])
            .args(["--threads", threads, "--out"])
            .arg(&out)
            .output()
            .expect("runs"));
        std::fs::read_to_string(out).expect("data")
    };
    assert_eq!(driven("1"), driven("2"));

    // A model with an input the navigator cannot build cannot drive; the error names the file
    // and the input.
    let csv = dir.path().join("two.csv");
    let rows: String = (0..40)
        .map(|i| format!("{},{},{}\n", i, i % 7, i % 3))
        .collect();
    std::fs::write(&csv, format!("a,b,y\n{rows}")).expect("write");
    let two = dir.path().join("two.ron");
    ok(bin()
        .args(["train", "--epochs", "2", "--data"])
        .arg(&csv)
        .arg("--out")
        .arg(&two)
        .output()
        .expect("runs"));
    let out = bin()
        .args(["generate", "--instructor", "moth", "--preset", p])
        .args(["--episodes", "1", "--driver"])
        .arg(&two)
        .arg("--out")
        .arg(dir.path().join("e.csv"))
        .output()
        .expect("runs");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("two.ron") && err.contains("input `a`"),
        "{err}"
    );
}
