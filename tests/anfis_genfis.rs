//! `train --genfis subclust|fcm` end to end, as a user runs it from a folder of their own:
//! instructor data over many inputs, a clustered model of few rules that the ANFIS
//! navigator drives, and the refusals of options that cannot work.

use std::path::Path;
use std::process::{Command, Output};

fn bin(dir: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_anfis-osl"));
    c.current_dir(dir);
    c
}

fn run(cmd: &mut Command) -> Output {
    cmd.output().expect("the binary runs")
}

fn ok(cmd: &mut Command) -> String {
    let out = run(cmd);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn err(cmd: &mut Command) -> String {
    let out = run(cmd);
    assert!(!out.status.success(), "expected a refusal");
    String::from_utf8_lossy(&out.stderr).into_owned()
}

#[test]
fn a_clustered_model_over_many_inputs_trains_and_drives_the_navigator() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let preset = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/paper-test2.ron");
    // Moth searches recorded with nine inputs (a grid of 2 MFs would have 512 rules).
    let inputs = "wind_rel,t_last,rho_mem,last_bearing,last_along,last_cross,u_x,u_y,rho";
    ok(bin(d)
        .args([
            "generate",
            "--instructor",
            "moth",
            "--episodes",
            "6",
            "--seed",
            "11",
        ])
        .arg("--preset")
        .arg(&preset)
        .args(["--every", "3", "--inputs", inputs, "--out", "moth.csv"]));
    let json = ok(bin(d).args([
        "train",
        "--data",
        "moth.csv",
        "--genfis",
        "subclust",
        "--radius",
        "0.6",
        "--epochs",
        "5",
        "--finder",
        "infotaxis",
        "--out",
        "sub.ron",
        "--json",
    ]));
    let v: serde_json::Value = serde_json::from_str(&json).expect("json");
    assert_eq!(v["epochs_run"], 5, "{json}");
    let model = anfis_osl::anfis::load_model(&d.join("sub.ron")).expect("model");
    let rules = model.n_rules();
    assert!((2..=40).contains(&rules), "{rules} rules");
    assert_eq!(model.n_inputs(), 9);
    assert!(
        model.inputs.iter().all(|v| v.mfs.len() == rules),
        "one MF per rule"
    );
    // FCM with 4 clusters: 4 rules.
    ok(bin(d).args([
        "train",
        "--data",
        "moth.csv",
        "--genfis",
        "fcm",
        "--clusters",
        "4",
        "--epochs",
        "3",
        "--output",
        "constant",
        "--out",
        "fcm.ron",
    ]));
    let fcm = anfis_osl::anfis::load_model(&d.join("fcm.ron")).expect("model");
    assert_eq!(fcm.n_rules(), 4);
    // The ANFIS navigator runs on both (its outcome printed like any other's).
    for m in ["sub.ron", "fcm.ron"] {
        let out = ok(bin(d)
            .args(["run", "--navigator", "anfis", "--model", m, "--seed", "3"])
            .arg("--preset")
            .arg(&preset));
        assert!(out.starts_with("anfis on "), "{m}: {out}");
        assert!(
            out.contains("found the source after") || out.contains("did not find"),
            "{m}: {out}"
        );
    }
}

#[test]
fn options_that_cannot_work_are_refused_naming_them() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let mut s = String::from("a,b,y\n");
    for i in 0..40 {
        let (a, b) = ((i as f64 * 0.618).fract(), (i as f64 * 0.414).fract());
        s += &format!("{a},{b},{}\n", a + b);
    }
    std::fs::write(d.join("d.csv"), s).expect("write");
    let train = |extra: &[&str]| {
        let mut c = bin(d);
        c.args(["train", "--data", "d.csv", "--out", "m.ron"])
            .args(extra);
        c
    };
    let e = err(&mut train(&["--genfis", "subclust", "--radius", "1.5"]));
    assert!(
        e.contains("radius[0]") && e.contains("outside (0, 1]"),
        "{e}"
    );
    let e = err(&mut train(&["--genfis", "fcm", "--clusters", "41"]));
    assert!(e.contains("41 clusters for 40 rows"), "{e}");
    let e = err(&mut train(&["--genfis", "fcm"]));
    assert!(e.contains("--clusters"), "{e}");
    let e = err(&mut train(&["--clusters", "3"]));
    assert!(e.contains("--genfis"), "{e}");
    let e = err(&mut train(&["--genfis", "subclust", "--mf", "trimf"]));
    assert!(e.contains("mf") && e.contains("gaussmf"), "{e}");
    // Options another start uses are refused, not silently unused.
    let e = err(&mut train(&["--genfis", "subclust", "--mfs", "3"]));
    assert!(e.contains("--mfs is the grid's"), "{e}");
    let e = err(&mut train(&[
        "--genfis",
        "fcm",
        "--clusters",
        "3",
        "--mfs",
        "2",
    ]));
    assert!(e.contains("--mfs is the grid's"), "{e}");
    let e = err(&mut train(&["--cluster-seed", "7"]));
    assert!(e.contains("--cluster-seed is fcm's"), "{e}");
    let e = err(&mut train(&["--genfis", "subclust", "--cluster-seed", "7"]));
    assert!(e.contains("--cluster-seed are fcm's"), "{e}");
    assert!(!d.join("m.ron").exists(), "nothing written");
}
