//! The dashboard's command line without a terminal: bad input is reported before the terminal
//! is touched (a clear message naming the file and what is wrong, a non-zero exit), the
//! dashboard's flags are taken at the top level, and with no terminal at all (`ssh host
//! anfis-osl` without `-t`) it says so in one line and exits with 2.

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

/// The dashboard run as `ssh host anfis-osl` runs it: no terminal on stdin or stdout.
fn without_a_terminal(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_anfis-osl"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .stdin(std::process::Stdio::null())
        .output()
        .expect("run anfis-osl")
}

#[test]
fn without_a_terminal_it_says_so_in_one_line_and_exits_2() {
    for args in [&[][..], &["tui"], &["--navigator", "moth", "--seed", "7"]] {
        let out = without_a_terminal(args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(
            err,
            "anfis-osl: the dashboard needs a terminal: use ssh -t (or a subcommand: anfis-osl --help)\n",
            "{args:?}"
        );
        assert!(
            out.stdout.is_empty(),
            "{args:?}: nothing written to the terminal"
        );
    }
}

#[test]
fn the_dashboard_flags_work_at_the_top_level_and_are_checked_first() {
    let out = without_a_terminal(&["--preset", "presets/nope.ron"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    assert!(err.contains("presets/nope.ron"), "{err}");
    let out = without_a_terminal(&["--seed", "18446744073709551615"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && err.contains("below 2^63"), "{err}");
    let out = without_a_terminal(&["--navigator", "jump"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("zigzag, moth, bayes, infotaxis, anfis"),
        "{err}"
    );
    // Top-level flags and a subcommand do not mix.
    let out = without_a_terminal(&["--preset", "presets/default.ron", "run"]);
    assert!(!out.status.success());
    // A model that cannot drive, asked to drive.
    let dir = tempfile::tempdir().unwrap();
    let m = dir.path().join("m.ron");
    let names = vec!["a".to_string()];
    let model = anfis_osl::anfis::Model::grid(
        &names,
        &[[0.0, 1.0]],
        &[2],
        anfis_osl::anfis::MfKind::Gauss,
        "z",
        [0.0, 1.0],
    )
    .unwrap();
    anfis_osl::anfis::save_model(&model, &m).unwrap();
    let out = without_a_terminal(&["--model", m.to_str().unwrap(), "--navigator", "anfis"]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        !out.status.success() && err.contains("--navigator anfis"),
        "{err}"
    );
}

#[test]
fn a_fifo_given_as_the_preset_is_refused_without_blocking() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("p.ron");
    if !Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success())
    {
        panic!("mkfifo is not available");
    }
    let (ok, err) = tui(&["--preset", fifo.to_str().unwrap()]);
    assert!(!ok);
    assert!(
        err.contains("p.ron") && err.contains("not a regular file"),
        "{err}"
    );
}

/// `watch LOG | cat`: one line per epoch as the training writes it, each with the planned
/// epochs the log records, then a `done` line, exit 0 (also with `TERM=dumb`, and on a log
/// whose training had ended before).
#[test]
fn watch_without_a_terminal_prints_a_line_per_epoch_and_done() {
    let dir = tempfile::tempdir().expect("tempdir");
    let d = dir.path();
    let rows: String = (0..200)
        .map(|i| {
            let x = f64::from(i) * 0.03 - 3.0;
            format!("{x},{}\n", x.sin())
        })
        .collect();
    std::fs::write(d.join("d.csv"), rows).expect("data");
    let bin = env!("CARGO_BIN_EXE_anfis-osl");
    // Started before the log exists: it waits, follows the run, and ends when it ends.
    let watch = Command::new(bin)
        .current_dir(d)
        .args(["watch", "log.csv"])
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("watch");
    let train = Command::new(bin)
        .current_dir(d)
        .args([
            "train", "--data", "d.csv", "--epochs", "40", "--out", "m.ron",
        ])
        .args(["--log", "log.csv"])
        .output()
        .expect("train");
    assert!(train.status.success(), "{train:?}");
    let out = watch.wait_with_output().expect("watch ends by itself");
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let epochs: Vec<&str> = text.lines().filter(|l| l.starts_with("epoch ")).collect();
    assert_eq!(epochs.len(), 40, "{text}");
    assert!(epochs[0].starts_with("epoch 1/40  train "), "{text}");
    let last = text.lines().last().unwrap_or_default();
    assert!(last.starts_with("done: 40 epochs · best train "), "{text}");
    // A finished log, the terminal dumb: the same lines at once.
    let again = Command::new(bin)
        .current_dir(d)
        .args(["watch", "log.csv"])
        .env("TERM", "dumb")
        .output()
        .expect("watch");
    let again_text = String::from_utf8_lossy(&again.stdout);
    assert!(again.status.success(), "{again_text}");
    assert_eq!(
        again_text
            .lines()
            .filter(|l| l.starts_with("epoch ") && l.contains("/40 "))
            .count(),
        40
    );
    assert_eq!(again_text.lines().last(), Some(last));
}
