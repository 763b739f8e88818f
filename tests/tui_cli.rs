//! Bad input to `anfis-osl tui` is reported before the terminal is touched: a clear message
//! naming the file and what is wrong, and a non-zero exit.

use std::process::Command;

fn tui(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_anfis-osl"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .arg("tui")
        .args(args)
        .output()
        .expect("run anfis-osl");
    (
        out.status.success(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_missing_preset_is_named() {
    let (ok, err) = tui(&["--preset", "presets/nope.ron"]);
    assert!(!ok);
    assert!(err.contains("presets/nope.ron"), "{err}");
    assert!(
        !err.contains("\x1b[?1049h"),
        "the alternate screen was entered: {err:?}"
    );
}

#[test]
fn a_malformed_preset_says_where() {
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("bad.ron");
    std::fs::write(&p, "(wind: (u0: (1.0, oops)))").unwrap();
    let (ok, err) = tui(&["--preset", p.to_str().unwrap()]);
    assert!(!ok);
    assert!(err.contains("bad.ron:1:"), "{err}");
}

#[test]
fn a_bad_keymap_is_named() {
    let dir = tempfile::tempdir().unwrap();
    let k = dir.path().join("keys.ron");
    std::fs::write(&k, r#"{ "quit": ["hyper-q"] }"#).unwrap();
    let (ok, err) = tui(&["--keys", k.to_str().unwrap()]);
    assert!(!ok);
    assert!(err.contains("keys.ron") && err.contains("hyper-q"), "{err}");
    let (ok, err) = tui(&["--keys", "no/such/keys.ron"]);
    assert!(!ok);
    assert!(err.contains("no/such/keys.ron"), "{err}");
}

#[test]
fn a_bad_marker_lists_the_choices() {
    let (ok, err) = tui(&["--marker", "dots"]);
    assert!(!ok);
    assert!(err.contains("braille, halfblock, block"), "{err}");
}

#[test]
fn a_model_that_cannot_be_loaded_is_named() {
    let (ok, err) = tui(&["--model", "models/none.ron"]);
    assert!(!ok);
    assert!(err.contains("models/none.ron"), "{err}");
}
