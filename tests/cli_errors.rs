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
