//! The `train` and `predict` commands end to end: outputs, files and error exits.

use std::path::Path;
use std::process::Command;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_anfis-osl"))
}

fn write_data(path: &Path, rows: usize, header: bool) {
    let mut s = String::new();
    if header {
        s.push_str("a,b,out\n");
    }
    for i in 0..rows {
        let a = (i as f64 * 0.618).fract() * 4.0;
        let b = (i as f64 * 0.414).fract();
        s.push_str(&format!("{a},{b},{}\n", (a * b).sin()));
    }
    std::fs::write(path, s).unwrap();
}

#[test]
fn train_then_predict() {
    let dir = tempfile::tempdir().unwrap();
    let (data, chk) = (dir.path().join("d.csv"), dir.path().join("c.csv"));
    write_data(&data, 120, true);
    write_data(&chk, 30, false);
    let (model, model_chk, log) = (
        dir.path().join("m.ron"),
        dir.path().join("mc.ron"),
        dir.path().join("curve.csv"),
    );
    let out = bin()
        .args(["train", "--data"])
        .arg(&data)
        .arg("--checking")
        .arg(&chk)
        .args([
            "--mfs", "3,2", "--mf", "gbell", "--epochs", "12", "--step", "0.05", "--json",
        ])
        .arg("--out")
        .arg(&model)
        .arg("--out-check")
        .arg(&model_chk)
        .arg("--log")
        .arg(&log)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["epochs_run"], 12);
    for k in [
        "rmse_train_first",
        "rmse_train_best",
        "rmse_check_best",
        "seconds",
        "seconds_per_epoch",
    ] {
        assert!(v[k].as_f64().is_some(), "{k} missing in {v}");
    }
    assert!(v["rmse_train_best"].as_f64() <= v["rmse_train_first"].as_f64());
    let curve = std::fs::read_to_string(&log).unwrap();
    assert_eq!(curve.lines().count(), 13);
    assert!(curve.starts_with("epoch,rmse_train,rmse_check,step,epochs\n1,"));
    assert!(curve.lines().skip(1).all(|l| l.ends_with(",12")), "{curve}");
    assert!(model_chk.exists());
    // Predict with and without the output column.
    for (file, header) in [(&data, true), (&dir.path().join("in.csv"), false)] {
        if !header {
            std::fs::write(file, "1.0,0.5\n2.0,0.25\n").unwrap();
        }
        let out = bin()
            .args(["predict", "--model"])
            .arg(&model)
            .arg("--data")
            .arg(file)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        let n = if header { 120 } else { 2 };
        assert_eq!(text.lines().count(), n);
        assert!(
            text.lines()
                .all(|l| l.parse::<f64>().is_ok_and(f64::is_finite))
        );
    }
    let m = anfis_osl::anfis::load_model(&model).unwrap();
    assert_eq!(m.inputs[0].name, "a");
    assert_eq!(m.output_name, "out");
}

#[test]
fn bad_input_exits_non_zero_with_a_located_message() {
    let dir = tempfile::tempdir().unwrap();
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "1,2,3\n4,5,6\n7,nan,9\n").unwrap();
    let out = bin()
        .args(["train", "--data"])
        .arg(&bad)
        .args(["--out", "x.ron"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("bad.csv") && err.contains("line 3, column 2"),
        "{err}"
    );
    let konst = dir.path().join("k.csv");
    std::fs::write(&konst, "1,2,3\n1,5,6\n1,4,9\n").unwrap();
    let out = bin()
        .args(["train", "--data"])
        .arg(&konst)
        .args(["--out", "x.ron"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("column 1"), "{err}");
    let garbage = dir.path().join("g.ron");
    std::fs::write(&garbage, "(format: \"anfis-osl-model\", version: 1").unwrap();
    let out = bin()
        .args(["predict", "--model"])
        .arg(&garbage)
        .arg("--data")
        .arg(&konst)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("g.ron"), "{err}");
}

#[test]
fn mf_takes_every_matlab_name_and_the_aliases() {
    let dir = tempfile::tempdir().unwrap();
    let data = dir.path().join("d.csv");
    write_data(&data, 60, true);
    let model = dir.path().join("m.ron");
    for (given, stored) in [
        ("gbell", "gbellmf"),
        ("gaussmf", "gaussmf"),
        ("pimf", "pimf"),
    ] {
        let out = bin()
            .args(["train", "--data"])
            .arg(&data)
            .args(["--mf", given, "--epochs", "2", "--out"])
            .arg(&model)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = std::fs::read_to_string(&model).unwrap();
        assert!(
            text.contains(&format!("kind: \"{stored}\"")),
            "{given}: {text}"
        );
    }
    let out = bin()
        .args(["train", "--data"])
        .arg(&data)
        .args(["--mf", "triangle", "--out"])
        .arg(&model)
        .output()
        .unwrap();
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("--mf")
            && err.contains("'triangle'")
            && err.contains("gaussmf (gauss)")
            && err.contains("zmf"),
        "{err}"
    );
}
