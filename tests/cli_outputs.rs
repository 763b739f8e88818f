//! Outputs never destroy inputs, and an output that cannot be written is refused before the
//! work starts: each command run as a user would, the input checked unchanged afterwards.

mod cli_common;

use std::path::Path;

use cli_common::{bin, ok};

fn refused(args: &[&str], dir: &Path, kept: &[&Path]) -> String {
    let before: Vec<Vec<u8>> = kept
        .iter()
        .map(|p| std::fs::read(p).expect("input"))
        .collect();
    let out = bin().current_dir(dir).args(args).output().expect("runs");
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    assert!(!out.status.success(), "{args:?} was accepted");
    assert!(!err.contains("panicked"), "{err}");
    for (p, b) in kept.iter().zip(before) {
        assert_eq!(
            std::fs::read(p).expect("input"),
            b,
            "{} changed",
            p.display()
        );
    }
    err
}

#[test]
fn an_output_that_is_an_input_is_refused_and_the_input_kept() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    std::fs::copy(root.join("presets/paper-test2.ron"), d.join("p.ron")).expect("preset");
    std::fs::copy(root.join("models/mo-anfis.ron"), d.join("m.ron")).expect("model");
    std::fs::write(d.join("d.csv"), "a,b\n1,2\n3,4\n5,7\n").expect("data");
    let (p, m, data) = (d.join("p.ron"), d.join("m.ron"), d.join("d.csv"));
    // A sweep file's presets are inputs too (named relative to the sweep file).
    std::fs::create_dir(d.join("sw")).expect("sw/");
    std::fs::write(
        d.join("sw/s.ron"),
        "(presets: [\"../p.ron\"], set: [(\"noise.zeta\", [1, 3])])",
    )
    .expect("sweep");
    for (args, kept) in [
        (
            vec![
                "eval",
                "--sweep",
                "sw/s.ron",
                "--navigator",
                "moth",
                "--seeds",
                "1",
                "--csv",
                "p.ron",
            ],
            &p,
        ),
        (
            vec![
                "generate",
                "--sweep",
                "sw/s.ron",
                "--instructor",
                "moth",
                "--episodes",
                "1",
                "--out",
                "./p.ron",
            ],
            &p,
        ),
        (vec!["train", "--data", "d.csv", "--out", "d.csv"], &data),
        (
            vec![
                "train", "--data", "d.csv", "--out", "n.ron", "--log", "./d.csv",
            ],
            &data,
        ),
        (vec!["export", "--model", "m.ron", "--fis", "m.ron"], &m),
        (
            vec![
                "run", "--preset", "p.ron", "--seed", "1", "--trace", "p.ron",
            ],
            &p,
        ),
        (vec!["fuse", "d.csv", "d.csv", "--out", "d.csv"], &data),
        (
            vec![
                "eval",
                "--navigator",
                "moth",
                "--preset",
                "p.ron",
                "--seeds",
                "1",
                "--csv",
                "p.ron",
            ],
            &p,
        ),
        (
            vec![
                "eval",
                "--navigator",
                "moth",
                "--preset",
                "p.ron",
                "--navigator",
                "anfis",
                "--model",
                "m.ron",
                "--seeds",
                "1",
                "--csv",
                "m.ron",
            ],
            &m,
        ),
        (
            vec![
                "generate",
                "--instructor",
                "moth",
                "--preset",
                "p.ron",
                "--episodes",
                "1",
                "--out",
                "./p.ron",
            ],
            &p,
        ),
        (
            vec![
                "generate",
                "--instructor",
                "moth",
                "--preset",
                "p.ron",
                "--episodes",
                "1",
                "--driver",
                "m.ron",
                "--out",
                "m.ron",
            ],
            &m,
        ),
        (vec!["merge", "d.csv", "--out", "d.csv"], &data),
    ] {
        let err = refused(&args, d, &[kept.as_path()]);
        assert!(err.contains("same file as"), "{args:?}: {err}");
    }
    // Two outputs of one command may not be one file either.
    let err = refused(
        &[
            "train", "--data", "d.csv", "--out", "n.ron", "--log", "n.ron",
        ],
        d,
        &[&data],
    );
    assert!(err.contains("same file as"), "{err}");
    assert!(!d.join("n.ron").exists(), "nothing half-made is left");
    // A distinct output is written as before.
    ok(bin()
        .current_dir(d)
        .args([
            "train", "--data", "d.csv", "--out", "n.ron", "--log", "n.csv",
        ])
        .output()
        .expect("runs"));
    assert!(d.join("n.ron").exists() && d.join("n.csv").exists());
}

#[test]
fn an_output_folder_that_cannot_take_the_file_is_refused_first() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    std::fs::write(d.join("d.csv"), "a,b\n1,2\n3,4\n5,7\n").expect("data");
    let err = refused(
        &["train", "--data", "d.csv", "--out", "no/such/folder/m.ron"],
        d,
        &[&d.join("d.csv")],
    );
    assert!(
        err.contains("no/such/folder/m.ron: cannot write there"),
        "{err}"
    );
    // No training ran: the message is the folder's, not a training report.
    assert!(!err.contains("training on"), "{err}");
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let preset = root.join("presets/paper-test2.ron");
    let preset = preset.to_str().expect("utf-8 path");
    for args in [
        vec![
            "eval",
            "--navigator",
            "moth",
            "--preset",
            preset,
            "--seeds",
            "1",
            "--csv",
            "no/e.csv",
        ],
        vec![
            "generate",
            "--instructor",
            "moth",
            "--preset",
            preset,
            "--episodes",
            "1",
            "--out",
            "no/g.csv",
        ],
    ] {
        let out = bin().current_dir(d).args(&args).output().expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} was accepted");
        // Refused before the searches: no summary was printed.
        assert!(err.contains(": cannot write there"), "{args:?}: {err}");
        assert!(out.stdout.is_empty(), "{args:?} ran the searches first");
    }
}

#[cfg(target_os = "linux")]
#[test]
fn a_full_standard_output_is_a_one_line_error_not_a_panic() {
    let dir = tempfile::tempdir().expect("tempdir");
    let rows = dir.path().join("rows.csv");
    std::fs::write(&rows, "1,0,0.5,40,-5,3\n0.9,0.1,0,41,-5,3.1\n").expect("rows");
    let fis = dir.path().join("m.fis");
    for args in [
        vec!["run", "--preset", "presets/paper-test2.ron", "--seed", "2"],
        vec![
            "wind-stats",
            "--preset",
            "presets/paper-test2.ron",
            "--to",
            "150",
        ],
        vec![
            "export",
            "--model",
            "models/fu-anfis.ron",
            "--fis",
            fis.to_str().unwrap(),
        ],
        vec![
            "predict",
            "--model",
            "models/fu-anfis.ron",
            "--data",
            rows.to_str().unwrap(),
        ],
        vec![
            "eval",
            "--navigator",
            "moth",
            "--preset",
            "presets/paper-test2.ron",
            "--seeds",
            "2",
        ],
        vec![
            "eval",
            "--navigator",
            "moth",
            "--preset",
            "presets/paper-test2.ron",
            "--seeds",
            "2",
            "--json",
        ],
        vec![
            "generate",
            "--instructor",
            "moth",
            "--preset",
            "presets/paper-test2.ron",
            "--episodes",
            "1",
            "--out",
            dir.path().join("g.csv").to_str().unwrap(),
        ],
    ] {
        let full = std::fs::File::create("/dev/full").expect("/dev/full");
        let out = bin().args(&args).stdout(full).output().expect("runs");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(!out.status.success(), "{args:?} succeeded on a full disk");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
        assert_eq!(
            err.trim(),
            "error: cannot write to the standard output: No space left on device (os error 28)",
            "{args:?}"
        );
    }
}

#[cfg(unix)]
#[test]
fn train_log_is_the_old_one_or_a_complete_new_one() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    // y = x1 x2 on a grid: trains in milliseconds per epoch.
    let mut data = String::from("x1,x2,y\n");
    for i in 0..20 {
        for j in 0..20 {
            let (a, b) = (f64::from(i) / 10.0, f64::from(j) / 10.0);
            data.push_str(&format!("{a},{b},{}\n", a * b));
        }
    }
    std::fs::write(d.join("d.csv"), &data).expect("data");
    let train = |epochs: &str, mfs: &str| {
        bin()
            .current_dir(d)
            .args([
                "train", "--data", "d.csv", "--out", "m.ron", "--log", "rmse.csv",
            ])
            .args(["--epochs", epochs, "--mfs", mfs])
            .output()
            .expect("runs")
    };
    // A planted link at the log is replaced, not written through.
    std::fs::write(d.join("victim"), "keep me").expect("victim");
    std::os::unix::fs::symlink(d.join("victim"), d.join("rmse.csv")).expect("link");
    ok(train("3", "2,2"));
    assert_eq!(std::fs::read(d.join("victim")).expect("victim"), b"keep me");
    let meta = std::fs::symlink_metadata(d.join("rmse.csv")).expect("log");
    assert!(
        meta.file_type().is_file(),
        "the log is a file of its own now"
    );
    let old = std::fs::read_to_string(d.join("rmse.csv")).expect("log");
    assert_eq!(old.lines().count(), 4, "{old}");
    assert!(!d.join("rmse.csv.part").exists());
    // A training refused once it started (too many consequents) keeps the old log.
    let out = train("3", "60,60");
    assert!(!out.status.success());
    assert_eq!(
        std::fs::read_to_string(d.join("rmse.csv")).expect("log"),
        old
    );
    assert!(
        !d.join("rmse.csv.part").exists(),
        "its in-progress log removed"
    );
    // kill -9 in the middle of a long training: the old log, and the rows so far in `.part`.
    let mut child = bin()
        .current_dir(d)
        .args([
            "train", "--data", "d.csv", "--out", "m.ron", "--log", "rmse.csv",
        ])
        .args(["--epochs", "1000000", "--mfs", "5,5", "--error-goal", "0"])
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("spawns");
    let part = d.join("rmse.csv.part");
    let started = std::time::Instant::now();
    while std::fs::read_to_string(&part).map_or(0, |t| t.lines().count()) < 3 {
        assert!(started.elapsed().as_secs() < 60, "no epochs in a minute");
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    child.kill().expect("kill -9");
    child.wait().expect("wait");
    assert_eq!(
        std::fs::read_to_string(d.join("rmse.csv")).expect("log"),
        old
    );
    // The next training takes over the killed one's `.part` and ends with a whole log.
    ok(train("5", "2,2"));
    let new = std::fs::read_to_string(d.join("rmse.csv")).expect("log");
    assert_eq!(new.lines().count(), 6, "{new}");
    assert!(!part.exists());
}
