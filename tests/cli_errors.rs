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
