//! End to end, the terminal's side: the real binary in tmux panes at 80 x 24: ctrl-z suspends
//! to the shell and fg brings the dashboard back; SIGTERM, SIGHUP (saving the training run to
//! the next numbered autosave), a worker thread's panic and resizes leave the terminal
//! restored; each theme writes only the colour codes it should, as tmux captures them.
//! (SIGINT, SIGQUIT and the autosave on SIGTERM and ctrl-c are `tui_signals.rs`.) Needs
//! tmux (CI installs it): fails without, never skips. Screens are polled, never slept for.

mod tui_common;

use std::time::{Duration, Instant};

use tui_common::{BIN, COOKED, REPO, Session, require_tmux, tmux};

/// The command, then its exit status and whether the terminal is cooked again.
fn then_report(cmd: &str) -> String {
    format!("sh -c '{cmd}; echo EXITED:$?; {COOKED}'")
}

#[test]
fn ctrl_z_suspends_to_the_shell_and_fg_brings_it_back() {
    require_tmux();
    let s = Session::start("e2e-suspend", "bash --norc --noprofile -i");
    s.keys(&format!("{BIN} --paused; echo EXITED:$?"));
    s.key_named("Enter");
    s.expect(20.0, "status");
    assert!(s.alternate_on());
    s.key_named("C-z");
    s.wait_for_all(10.0, |t| t.contains("Stopped"))
        .unwrap_or_else(|t| panic!("not stopped:\n{t}"));
    assert!(
        !s.alternate_on(),
        "the terminal is restored while suspended"
    );
    s.keys(COOKED);
    s.key_named("Enter");
    s.wait_for_all(5.0, |t| t.lines().any(|l| l.trim() == "COOKED"))
        .unwrap_or_else(|t| panic!("raw mode left on while suspended:\n{t}"));
    s.keys("fg");
    s.key_named("Enter");
    let back = s.expect(10.0, "status");
    assert!(back.contains("plume ·") && s.alternate_on(), "{back}");
    // (The shell went on with `echo` when the job stopped; fg's own status says how it ended.)
    s.keys("q");
    s.wait_for(10.0, |_| !s.alternate_on())
        .unwrap_or_else(|t| panic!("q did not leave the dashboard:\n{t}"));
    s.keys("echo FG:$?");
    s.key_named("Enter");
    s.wait_for_all(10.0, |t| t.contains("FG:0"))
        .unwrap_or_else(|t| panic!("no clean exit after fg and q:\n{t}"));
}

#[test]
fn sigterm_and_a_worker_panic_restore_the_terminal() {
    require_tmux();
    let s = Session::start(
        "e2e-term",
        // (A background job's stdin is /dev/null: give it the terminal.)
        &format!(
            "sh -c '{BIN} --paused </dev/tty & pid=$!; sleep 2; kill -TERM $pid; wait $pid; \
             echo EXITED:$?'"
        ),
    );
    let end = s
        .wait_for_all(20.0, |t| t.contains("EXITED:"))
        .unwrap_or_else(|t| panic!("no exit after SIGTERM:\n{t}"));
    assert!(end.contains("EXITED:0") && !end.contains("│time "), "{end}");
    assert!(!s.alternate_on());
    let s = Session::start(
        "e2e-panic",
        &then_report(&format!("ANFIS_OSL_TUI_TEST_PANIC=worker {BIN}")),
    );
    let end = s
        .wait_for_all(20.0, |t| t.contains("EXITED:") && t.contains("COOKED"))
        .unwrap_or_else(|t| panic!("no exit (or raw mode left on) after the panic:\n{t}"));
    assert!(end.contains("EXITED:101"), "{end}");
    assert!(end.contains("test panic in a worker thread"), "{end}");
    assert!(!s.alternate_on());
}

#[test]
fn resize_redraws_and_sighup_saves_the_training_run() {
    require_tmux();
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = dir.path().join("big.csv");
    let out = std::process::Command::new(BIN)
        .args([
            "bench",
            "anfis",
            "--rows",
            "60000",
            "--epochs",
            "1",
            "--write-csv",
        ])
        .arg(&csv)
        .output()
        .expect("bench anfis");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let preset = format!("{REPO}/presets/default.ron");
    // Run in the temporary folder (the autosave goes to its models/); exec: the pane's
    // process is the dashboard itself, to signal it by the pane's pid.
    let here = dir.path().to_str().expect("utf-8 path");
    std::fs::create_dir(dir.path().join("models")).expect("models/");
    for earlier in ["autosave.ron", "autosave-1.ron"] {
        std::fs::write(dir.path().join("models").join(earlier), "earlier").expect("earlier");
    }
    let s = Session::start_in(
        "e2e-hup",
        here,
        (80, 24),
        &format!("exec {BIN} --preset {preset}"),
    );
    s.expect(20.0, "status");
    tmux(&["resize-window", "-t", &s.0, "-x", "100", "-y", "30"]);
    s.wait_for(5.0, |t| {
        let lines: Vec<&str> = t.lines().collect();
        lines.len() >= 30 && lines[29].contains("quit") && lines[0].chars().count() <= 100
    })
    .unwrap_or_else(|t| panic!("no redraw at 100 x 30:\n{t}"));
    tmux(&["resize-window", "-t", &s.0, "-x", "40", "-y", "10"]);
    s.expect(5.0, "too small");
    tmux(&["resize-window", "-t", &s.0, "-x", "80", "-y", "24"]);
    s.expect(5.0, "status");
    // A started run brings the training panel into view by itself.
    s.start_csv_training(&csv);
    s.expect(60.0, "epoch 2/100");
    let pid = s.pane_pid();
    std::process::Command::new("kill")
        .args(["-HUP", &pid])
        .status()
        .expect("kill");
    let dead = || {
        tmux(&[
            "display-message",
            "-p",
            "-t",
            &s.0,
            "#{pane_dead} #{pane_dead_status}",
        ])
        .unwrap_or_default()
    };
    let end = Instant::now() + Duration::from_secs(30);
    while !dead().starts_with('1') && Instant::now() < end {
        std::thread::sleep(Duration::from_millis(20));
    }
    // Numbered: an earlier autosave (of the old name or a number) is never replaced.
    let saved = dir.path().join("models/autosave-2.ron");
    // (tmux does not always report the exit status of a pane whose server it started in the
    // same instant; a death by signal it does report.)
    let status = dead();
    assert!(
        matches!(status.trim(), "1 0" | "1"),
        "the dashboard should exit with 0 after SIGHUP, got `{status}` (autosave there: {})",
        saved.exists()
    );
    assert!(saved.exists(), "no autosave at {}", saved.display());
    anfis_osl::anfis::load_model(&saved).expect("the autosave loads");
    for earlier in ["autosave.ron", "autosave-1.ron"] {
        let text = std::fs::read_to_string(dir.path().join("models").join(earlier));
        assert_eq!(text.expect("still there"), "earlier", "{earlier} kept");
    }
    assert!(!s.alternate_on());
}

/// The SGR colour parameters on the pane's screen: `38;5;n` / `48;5;n` as `256:n`, and the
/// 16-colour codes as `sgrN`.
fn colour_codes(s: &Session) -> Vec<String> {
    let mut out = Vec::new();
    for part in s.screen_codes().split("\x1b[").skip(1) {
        let Some(end) = part.find('m') else { continue };
        let params: Vec<&str> = part[..end].split(';').collect();
        let mut k = 0;
        while k < params.len() {
            match params[k] {
                "38" | "48" if params.get(k + 1) == Some(&"5") => {
                    out.push(format!("256:{}", params.get(k + 2).unwrap_or(&"?")));
                    k += 3;
                }
                p => {
                    if let Ok(n) = p.parse::<u32>()
                        && ((30..=37).contains(&n)
                            || (40..=47).contains(&n)
                            || (90..=107).contains(&n))
                    {
                        out.push(format!("sgr{n}"));
                    }
                    k += 1;
                }
            }
        }
    }
    out
}

#[test]
fn sixteen_colours_256_colours_and_no_colour() {
    require_tmux();
    let run = |name: &str, env: &str| {
        let s = Session::start(
            name,
            &format!("env -u COLORTERM {env} {BIN} --marker block"),
        );
        s.wait_for(20.0, |t| t.contains("status") && t.contains('▒'))
            .unwrap_or_else(|t| panic!("no block plume ({env}):\n{t}"));
        colour_codes(&s)
    };
    let codes = run("e2e-c16", "TERM=xterm");
    assert!(codes.iter().any(|c| c.starts_with("sgr")), "{codes:?}");
    assert!(
        codes.iter().all(|c| c.starts_with("sgr")),
        "a terminal without 256 colours gets only the 16 ANSI codes: {codes:?}"
    );
    let codes = run("e2e-c256", "TERM=xterm-256color");
    assert!(
        codes
            .iter()
            .any(|c| c.starts_with("256:") && c[4..].parse::<u32>().is_ok_and(|n| n >= 16)),
        "the 256-colour theme uses the palette: {codes:?}"
    );
    let codes = run("e2e-c0", "TERM=xterm-256color NO_COLOR=1");
    assert!(codes.is_empty(), "NO_COLOR still shows colours: {codes:?}");
}

#[test]
fn term_dumb_is_told_it_cannot_draw_the_dashboard() {
    require_tmux();
    let s = Session::start("e2e-dumb", "bash --norc --noprofile -i");
    s.keys(&format!("TERM=dumb {BIN}; echo EXITED:$?"));
    s.key_named("Enter");
    // (The typed line holds `EXITED:$?`: the status is the one followed by a digit.)
    let exited = |t: &str| {
        t.split("EXITED:")
            .skip(1)
            .any(|rest| rest.starts_with(|c: char| c.is_ascii_digit()))
    };
    let end = s
        .wait_for_all(20.0, exited)
        .unwrap_or_else(|t| panic!("no exit:\n{t}"));
    assert!(!s.alternate_on(), "{end}");
    assert!(
        end.contains("TERM=dumb: this terminal cannot draw"),
        "{end}"
    );
    assert!(end.contains("EXITED:2"), "{end}");
}
