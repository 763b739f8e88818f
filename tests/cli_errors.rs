//! An error's cause is said once: in its message or in its chain, never both (`main` prints
//! the message and then every cause of the chain).

// `ok` is not used here.
#[allow(dead_code)]
mod cli_common;

use cli_common::{bin, refused};

/// The operating system's words for a missing file.
const MISSING: &str = "No such file or directory";

#[test]
fn a_missing_preset_names_its_cause_once() {
    for args in [
        &["--preset", "nope.ron"][..],
        &["tui", "--preset", "nope.ron"],
        &["run", "--preset", "nope.ron"],
    ] {
        let err = refused(bin().args(args).output().expect("run anfis-osl"));
        assert!(err.contains("nope.ron"), "{args:?}: {err}");
        assert_eq!(err.matches(MISSING).count(), 1, "{args:?}: {err}");
    }
}

/// Inputs that are not regular files are refused before they are opened: a FIFO would block
/// the reader forever and `/dev/zero` never ends (`base::read`).
#[test]
fn special_files_are_refused_not_read() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("p.ron");
    let made = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(made.success());
    let fifo = fifo.display().to_string();
    for (args, what) in [
        (vec!["run", "--preset", fifo.as_str()], "a FIFO"),
        (vec!["run", "--preset", "/dev/zero"], "a device"),
        (
            vec!["predict", "--model", "/dev/zero", "--data", "/dev/null"],
            "a device",
        ),
        (vec!["run", "--preset", "/tmp"], "a folder"),
    ] {
        let err = refused(bin().args(&args).output().expect("run anfis-osl"));
        assert!(
            err.contains(&format!("not a regular file ({what})")),
            "{args:?}: {err}"
        );
    }
}

/// A search counted twice would narrow the interval of a summary row: the same preset file,
/// navigator or seed given twice is refused, and two presets of the same file name in two
/// folders are two rows, named by their paths.
#[test]
fn repeats_are_refused_and_same_named_presets_stay_apart() {
    let p2 = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/paper-test2.ron");
    let p3 = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/paper-test3.ron");
    let eval = |args: &[&str]| bin().arg("eval").args(args).output().expect("run");
    let err = refused(eval(&[
        "--preset",
        p2,
        "--preset",
        p2,
        "--navigator",
        "moth",
        "--seeds",
        "1",
    ]));
    assert!(err.contains("the same preset given twice"), "{err}");
    let err = refused(eval(&[
        "--preset",
        p2,
        "--navigator",
        "moth",
        "--navigator",
        "moth",
        "--seeds",
        "1",
    ]));
    assert!(err.contains("navigator `moth` is given twice"), "{err}");
    let dir = tempfile::tempdir().unwrap();
    let (a, b) = (dir.path().join("a"), dir.path().join("b"));
    std::fs::create_dir_all(&a).unwrap();
    std::fs::create_dir_all(&b).unwrap();
    std::fs::copy(p2, a.join("x.ron")).unwrap();
    std::fs::copy(p3, b.join("x.ron")).unwrap();
    let (ax, bx) = (a.join("x.ron"), b.join("x.ron"));
    let out = eval(&[
        "--preset",
        ax.to_str().unwrap(),
        "--preset",
        bx.to_str().unwrap(),
        "--navigator",
        "moth",
        "--seeds",
        "1",
        "--json",
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        text.contains(&format!("\"preset\": \"{}\"", ax.display())),
        "{text}"
    );
    assert!(
        text.contains(&format!("\"preset\": \"{}\"", bx.display())),
        "{text}"
    );
}

/// Outputs onto a device node or a FIFO are refused (the atomic writer would replace them),
/// and a thread count far beyond the cores is refused before any work.
#[test]
fn outputs_onto_special_files_and_absurd_thread_counts_are_refused() {
    let p2 = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/paper-test2.ron");
    let err = refused(
        bin()
            .args(["run", "--preset", p2, "--trace", "/dev/null"])
            .output()
            .expect("run"),
    );
    assert!(
        err.contains("/dev/null: is a device, not a regular file"),
        "{err}"
    );
    let err = refused(
        bin()
            .args([
                "eval",
                "--preset",
                p2,
                "--navigator",
                "moth",
                "--seeds",
                "1",
                "--threads",
                "100000",
            ])
            .output()
            .expect("run"),
    );
    assert!(err.contains("--threads 100000: at most"), "{err}");
}

/// What the binary prints of its input is escaped (no terminal escapes, no forged lines),
/// quoted values are capped, sweep-file errors name the file and line, and a standard output
/// that is closed, or a pipe whose reader is gone, is an error (exit 1), not a silent exit 0.
#[test]
fn messages_are_escaped_capped_and_located() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // A file name holding an escape sequence (clear screen) and a newline.
    let err = refused(
        bin()
            .args(["run", "--preset"])
            .arg(d.join("p\x1b[2J\nerror: forged.ron"))
            .output()
            .unwrap(),
    );
    assert!(!err.contains('\x1b'), "a raw escape: {err:?}");
    assert!(err.contains("p\\u{1b}[2J\\nerror: forged.ron"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    // A value that the command line's parser refuses, and a swept field, quoted escaped.
    let err = refused(
        bin()
            .args(["eval", "--navigator", "mo\x1b[2J\nth", "--seeds", "1"])
            .output()
            .unwrap(),
    );
    assert!(!err.contains('\x1b'), "a raw escape: {err:?}");
    assert!(err.contains("invalid value 'mo\\u{1b}[2J\\nth'"), "{err}");
    assert!(
        err.contains("unknown navigator `mo\\u{1b}[2J\\nth`"),
        "{err}"
    );
    let preset = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/paper-test2.ron");
    let err = refused(
        bin()
            .args([
                "eval",
                "--preset",
                preset,
                "--navigator",
                "moth",
                "--seeds",
                "1",
            ])
            .args(["--set", "noise.ze\nta=1"])
            .output()
            .unwrap(),
    );
    assert!(err.contains("has no field `ze\\nta`"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    // A megabyte field in a data set, and a long sweep value.
    let big = "x".repeat(1 << 20);
    std::fs::write(d.join("d.csv"), format!("a,b\n1,{big}\n")).unwrap();
    let err = refused(
        bin()
            .current_dir(d)
            .args(["train", "--data", "d.csv", "--out", "m.ron"])
            .output()
            .unwrap(),
    );
    assert!(err.len() < 500, "{} bytes of error", err.len());
    assert!(
        err.contains("d.csv") && err.contains("line 2") && err.contains("1048576 bytes in all"),
        "{err}"
    );
    let preset = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/paper-test2.ron");
    let set = format!("noise.zeta=1,{}", "y".repeat(100_000));
    let err = refused(
        bin()
            .args([
                "eval",
                "--navigator",
                "moth",
                "--preset",
                preset,
                "--set",
                &set,
            ])
            .output()
            .unwrap(),
    );
    assert!(err.len() < 1000, "{} bytes of error", err.len());
    // A sweep file's errors name its line.
    let sweep = d.join("sweep.ron");
    let sweep_text = |set: &str| {
        format!(
            "(\n    presets: [{preset:?}],\n    set: [\n        (\"noise.zeta\", [1, 3]),\n{set}    ],\n)\n"
        )
    };
    std::fs::write(&sweep, sweep_text("        (\"wind.speed\", [1, 2]),\n")).unwrap();
    let eval = |file: &std::path::Path| {
        bin()
            .args(["eval", "--navigator", "moth", "--seeds", "1", "--sweep"])
            .arg(file)
            .output()
            .unwrap()
    };
    let err = refused(eval(&sweep));
    assert!(
        err.contains("sweep.ron:5: ") && err.contains("speed"),
        "{err}"
    );
    std::fs::write(&sweep, sweep_text("        (\"wind.k_x\", [1, 1.0]),\n")).unwrap();
    let err = refused(eval(&sweep));
    assert!(
        err.contains("sweep.ron:5: ") && err.contains("given twice"),
        "{err}"
    );
    std::fs::write(
        &sweep,
        "(presets: [\"a.ron\",\n  \"missing.ron\"], set: [(\"noise.zeta\", [1])])",
    )
    .unwrap();
    std::fs::write(d.join("a.ron"), std::fs::read(preset).unwrap()).unwrap();
    let err = refused(eval(&sweep));
    assert!(
        err.contains("sweep.ron:2: preset ") && err.contains("missing.ron"),
        "{err}"
    );
    // A closed standard output.
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" run --preset \"$1\" --json >&-")
        .arg(env!("CARGO_BIN_EXE_anfis-osl"))
        .arg(preset)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("the standard output is closed"), "{err}");
    // A /dev/null opened read-write on purpose (as Python's subprocess.DEVNULL does) is an
    // ordinary output.
    let out = std::process::Command::new("sh")
        .arg("-c")
        .arg("exec \"$0\" run --preset \"$1\" --json 1<>/dev/null")
        .arg(env!("CARGO_BIN_EXE_anfis-osl"))
        .arg(preset)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    // A pipe whose reader has gone.
    let mut child = bin()
        .args(["run", "--preset", preset, "--json"])
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(
        err.contains("cannot write to the standard output") && err.contains("Broken pipe"),
        "{err}"
    );
}
