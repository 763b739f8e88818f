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
    for (args, kept) in [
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
}
