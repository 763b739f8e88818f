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
