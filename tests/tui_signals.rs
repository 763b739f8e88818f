//! End to end, the signals from another shell and the ways out of a training run: the real
//! binary in an interactive shell in a tmux pane at 80 x 24. `kill -INT` and `kill -QUIT`
//! restore the terminal and exit with 130 and 131; `kill -TERM` after a training run saves its
//! model to the next numbered autosave (an earlier one kept) and exits 0; `ctrl-c` after a
//! run asks, and `s` saves the same way; an autosave that cannot be written says so and exits
//! 1; `kill -TSTP` during a training run restores the terminal and `fg` brings the dashboard
//! back with the run going on. Needs tmux (CI installs it): fails without, never skips.
//! Screens and files are polled, never slept for.

mod tui_common;

use std::path::Path;
use std::time::{Duration, Instant};

use tui_common::{BIN, COOKED, REPO, Session, require_tmux, sinc_csv};

/// The dashboard started by an interactive shell in `dir`, with `args`; and its pid (the
/// `sh` that writes it execs the dashboard).
fn dashboard_in(name: &str, dir: &Path, args: &str) -> (Session, String) {
    let here = dir.to_str().expect("utf-8 path");
    let s = Session::start_in(name, here, (80, 24), "bash --norc --noprofile -i");
    let pid_file = dir.join("dashboard.pid");
    s.keys(&format!(
        "sh -c 'echo $$ > {}; exec {BIN} {args}'; echo EXITED:$?",
        pid_file.display()
    ));
    s.key_named("Enter");
    s.expect(20.0, "status");
    let pid = std::fs::read_to_string(&pid_file).expect("the dashboard's pid");
    (s, pid.trim().to_string())
}

fn kill(signal: &str, pid: &str) {
    let ok = std::process::Command::new("kill")
        .args([signal, pid])
        .status()
        .expect("kill");
    assert!(ok.success(), "kill {signal} {pid}");
}

/// Waits for the shell's `EXITED:` line, then checks the terminal is cooked again and the
/// normal screen is back; returns the shell's screen and history.
fn after_exit(s: &Session) -> String {
    let end = s
        .wait_for_all(30.0, |t| t.contains("EXITED:"))
        .unwrap_or_else(|t| panic!("the dashboard did not exit:\n{t}"));
    assert!(!s.alternate_on(), "alternate screen still on:\n{end}");
    s.keys(COOKED);
    s.key_named("Enter");
    s.wait_for_all(5.0, |t| t.lines().any(|l| l.trim() == "COOKED"))
        .unwrap_or_else(|t| panic!("raw mode left on:\n{t}"))
}

#[test]
fn external_sigint_and_sigquit_restore_the_terminal_and_exit_non_zero() {
    require_tmux();
    for (signal, name, code) in [("-INT", "SIGINT", 130), ("-QUIT", "SIGQUIT", 131)] {
        let dir = tempfile::tempdir().expect("tempdir");
        let preset = format!("--paused --preset {REPO}/presets/default.ron");
        let (s, pid) = dashboard_in(&format!("e2e-sig{}", &signal[1..]), dir.path(), &preset);
        kill(signal, &pid);
        let end = after_exit(&s);
        assert!(end.contains(&format!("EXITED:{code}")), "{signal}:\n{end}");
        assert!(
            end.contains(&format!("stopped by {name}")),
            "{signal}:\n{end}"
        );
        assert!(!end.contains("│time "), "dashboard left on screen:\n{end}");
        assert!(
            !dir.path().join("models").exists(),
            "no training ran: nothing autosaved"
        );
    }
}

/// Trains on a small CSV data set from the dialog until the model is taken (not saved).
fn train_to_done(s: &Session, csv: &Path) {
    s.start_csv_training(csv);
    // A started run brings the training panel into view (at 80 x 24 the status panel then
    // hides its model row): the run is done when the panel says so.
    s.expect(120.0, "· done");
}

/// Polls for `path` until `secs`.
fn wait_file(path: &Path, secs: f64) -> bool {
    let end = Instant::now() + Duration::from_secs_f64(secs);
    while !path.exists() && Instant::now() < end {
        std::thread::sleep(Duration::from_millis(20));
    }
    path.exists()
}

#[test]
fn sigterm_and_ctrl_c_after_a_training_run_autosave_it() {
    require_tmux();
    let preset = format!("--preset {REPO}/presets/default.ron");
    // SIGTERM: saved to the next free number, the earlier autosave kept, exit 0.
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = sinc_csv(dir.path());
    let models = dir.path().join("models");
    std::fs::create_dir(&models).expect("models/");
    std::fs::write(models.join("autosave-1.ron"), "earlier").expect("earlier");
    let (s, pid) = dashboard_in("e2e-term-save", dir.path(), &preset);
    train_to_done(&s, &csv);
    kill("-TERM", &pid);
    let end = after_exit(&s);
    assert!(end.contains("EXITED:0"), "{end}");
    assert!(
        end.contains("the training run is saved to models/autosave-2.ron"),
        "{end}"
    );
    let saved = models.join("autosave-2.ron");
    assert!(wait_file(&saved, 5.0), "no {}", saved.display());
    anfis_osl::anfis::load_model(&saved).expect("the autosave loads");
    let earlier = std::fs::read_to_string(models.join("autosave-1.ron")).expect("kept");
    assert_eq!(earlier, "earlier", "the earlier autosave is not replaced");
    drop(s);

    // ctrl-c inside: the question, the quit keys shown from the keymap; s saves and quits.
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = sinc_csv(dir.path());
    let (s, _) = dashboard_in("e2e-ctrl-c-save", dir.path(), &preset);
    train_to_done(&s, &csv);
    s.key_named("C-c");
    let ask = s.expect(5.0, "the trained model is not saved");
    assert!(
        ask.contains("q / ctrl-c  quit without saving") && ask.contains("autosave-N.ron"),
        "{ask}"
    );
    s.keys("s");
    let end = after_exit(&s);
    assert!(end.contains("EXITED:0"), "{end}");
    let saved = dir.path().join("models/autosave-1.ron");
    assert!(wait_file(&saved, 5.0), "no {}", saved.display());
    anfis_osl::anfis::load_model(&saved).expect("the autosave loads");
}

#[test]
fn an_autosave_that_cannot_be_written_says_so_and_exits_1() {
    require_tmux();
    let preset = format!("--preset {REPO}/presets/default.ron");
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = sinc_csv(dir.path());
    // `models` is a file: no autosave can be made in it.
    std::fs::write(dir.path().join("models"), "not a folder").expect("models");
    let (s, pid) = dashboard_in("e2e-autosave-fails", dir.path(), &preset);
    train_to_done(&s, &csv);
    kill("-TERM", &pid);
    let end = after_exit(&s);
    assert!(end.contains("autosave failed: models"), "{end}");
    assert!(end.contains("EXITED:1"), "{end}");
}

#[test]
fn external_sigtstp_during_training_and_fg_bring_the_run_back() {
    require_tmux();
    let preset = format!("--preset {REPO}/presets/default.ron");
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = sinc_csv(dir.path());
    let (s, pid) = dashboard_in("e2e-tstp", dir.path(), &preset);
    s.start_csv_training(&csv);
    s.expect(20.0, "training (rmse)");
    kill("-TSTP", &pid);
    s.wait_for_all(10.0, |t| t.contains("Stopped"))
        .unwrap_or_else(|t| panic!("not stopped:\n{t}"));
    assert!(!s.alternate_on(), "the terminal is restored while stopped");
    s.keys(COOKED);
    s.key_named("Enter");
    s.wait_for_all(5.0, |t| t.lines().any(|l| l.trim() == "COOKED"))
        .unwrap_or_else(|t| panic!("raw mode left on while stopped:\n{t}"));
    s.keys("fg");
    s.key_named("Enter");
    // Back, drawn, and the training run goes on to its end.
    let back = s.expect(120.0, "· done");
    assert!(s.alternate_on() && back.contains("status"), "{back}");
    s.key_named("C-c");
    s.expect(5.0, "the trained model is not saved");
    s.keys("s");
    s.wait_for(10.0, |_| !s.alternate_on())
        .unwrap_or_else(|t| panic!("s did not leave the dashboard:\n{t}"));
    s.keys("echo FG:$?");
    s.key_named("Enter");
    let end = s
        .wait_for_all(10.0, |t| t.contains("FG:0"))
        .unwrap_or_else(|t| panic!("no clean exit after fg:\n{t}"));
    assert!(!end.contains("cursor position"), "{end}");
    assert!(dir.path().join("models/autosave-1.ron").exists(), "{end}");
}
