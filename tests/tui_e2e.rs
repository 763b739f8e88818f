//! End to end: the real binary in tmux panes, driven by send-keys and read with capture-pane,
//! mostly at 80 x 24 (the classic SSH size): a training run set up in the dialog to "done"
//! (quitting then asks about its unsaved model); a
//! training log watched as it grows; an incompatible model loaded at full speed (q still quits
//! at once); a start outside the repository. (The terminal's own cases, ctrl-z, signals,
//! panics, resizes and colours, are `tui_terminal.rs`.) Needs tmux (CI installs it): fails
//! without, never skips. Screens are polled, never slept for.

mod tui_common;

use std::io::Write;
use std::time::{Duration, Instant};

use tui_common::{BIN, COOKED, REPO, Session, braille_count, require_tmux, sinc_csv};

/// The command, then its exit status and whether the terminal is cooked again.
fn then_report(cmd: &str) -> String {
    format!("sh -c '{cmd}; echo EXITED:$?; {COOKED}'")
}

/// Waits for a clean exit: status 0, cooked terminal, normal screen, dashboard gone.
fn expect_clean_exit(s: &Session, secs: f64) {
    let end = s
        .wait_for_all(secs, |t| t.contains("EXITED:") && t.contains("COOKED"))
        .unwrap_or_else(|t| panic!("no clean exit:\n{t}"));
    assert!(end.contains("EXITED:0"), "{end}");
    assert!(!end.contains("│"), "dashboard left on screen:\n{end}");
    assert!(!s.alternate_on(), "alternate screen still on");
}

#[test]
fn dashboard_at_160x48_plume_help_and_form() {
    require_tmux();
    let s = Session::start_in(
        "e2e-big",
        REPO,
        (160, 48),
        &then_report(&format!("{BIN} tui")),
    );
    let screen = s
        .wait_for(20.0, |t| {
            t.contains("status") && braille_count(t) > 50 && t.matches('•').count() > 3
        })
        .unwrap_or_else(|t| panic!("no plume and path on the screen:\n{t}"));
    assert!(
        screen.contains("plume · default.ron · anfis")
            && screen.contains("MFs · models/fu-anfis.ron")
            && screen.contains("u_x "),
        "the shipped model drives and shows:\n{screen}"
    );
    for want in ['◎', '●'] {
        assert!(screen.contains(want), "{want}:\n{screen}");
    }
    assert!(
        screen.contains("100 m") && screen.contains("rho(t)"),
        "{screen}"
    );
    assert!(
        s.alternate_on(),
        "the dashboard runs on the alternate screen"
    );
    s.keys("?");
    s.expect(5.0, "Pause or run the simulation");
    s.keys("?");
    s.wait_for(5.0, |t| !t.contains("help: keys"))
        .unwrap_or_else(|t| panic!("help did not close:\n{t}"));
    s.keys("e");
    s.expect(5.0, "u0 (m/s)");
    s.key_named("Escape");
    s.wait_for(5.0, |t| !t.contains("u0 (m/s)"))
        .unwrap_or_else(|t| panic!("form did not close:\n{t}"));
    s.keys("q");
    expect_clean_exit(&s, 10.0);
}

#[test]
fn training_set_up_in_the_dialog_runs_to_done_at_80x24() {
    require_tmux();
    let s = Session::start(
        "e2e-train",
        &then_report(&format!("{BIN} --navigator zigzag")),
    );
    s.expect(20.0, "plume · default.ron · zigzag");
    // The training panel in view (the loaded model's stored curve), then the dialog: 3
    // searches of the moth, 15 epochs.
    s.key_named("Tab");
    s.expect(5.0, "stored: 500 epochs, hybrid");
    s.keys("t");
    s.expect(5.0, "train an ANFIS model");
    for k in ["Down", "Down", "C-u"] {
        s.key_named(k);
    }
    s.keys("3");
    // Starts, checking data, every k-th row, initial rules, MFs per input, MF type, rule
    // outputs, epochs.
    for _ in 0..8 {
        s.key_named("Down");
    }
    s.key_named("C-u");
    s.keys("15");
    s.key_named("Enter");
    s.expect(5.0, "training started: 15 epochs on 3 moth searches");
    let done = s.expect(120.0, "epoch 15/15 · done");
    assert!(
        done.contains("train 0.") && done.contains("check 0."),
        "{done}"
    );
    assert!(done.contains("rows ") && done.contains("┆best@"), "{done}");
    let curve_rows = done
        .lines()
        .skip_while(|l| !l.contains("training (rmse)"))
        .filter(|l| braille_count(l.split('│').nth(3).unwrap_or("")) > 3)
        .count();
    assert!(curve_rows >= 2, "no RMSE curve:\n{done}");
    // The new model drives at once, and the message line says so.
    let driving = s.expect(10.0, "plume · default.ron · anfis");
    assert!(driving.contains("drives now"), "{driving}");
    assert!(
        driving.contains("model trained #1 (not saved)"),
        "{driving}"
    );
    // Its model is not saved: q asks first (s autosaves, a quit key again quits unsaved).
    s.keys("q");
    let ask = s.expect(5.0, "the trained model is not saved");
    assert!(ask.contains("q / ctrl-c  quit without saving"), "{ask}");
    s.keys("q");
    expect_clean_exit(&s, 10.0);
}

#[test]
fn watch_follows_a_log_that_grows_at_80x24() {
    require_tmux();
    let dir = tempfile::tempdir().expect("tempdir");
    let log = dir.path().join("rmse.csv");
    // Written as `train --log` writes it: into `rmse.csv.part`, renamed onto the log at the
    // end, each row with the planned epochs (no `--epochs` given).
    let part = dir.path().join("rmse.csv.part");
    let cmd = format!("{BIN} watch {}", log.display());
    let s = Session::start("e2e-watch", &then_report(&cmd));
    s.expect(10.0, "waiting for");
    let mut f = std::fs::File::create(&part).expect("log");
    write!(
        f,
        "epoch,rmse_train,rmse_check,step,epochs\n1,0.5,0.6,0.01,6\n2,0.45"
    )
    .expect("write");
    f.flush().expect("flush");
    s.expect(5.0, "partial last line");
    s.expect(5.0, "epoch 1/6");
    write!(f, ",0.55,0.01,6\nthree,x,,0.01,6\n3,0.41,0.52,0.011,6\n").expect("write");
    f.flush().expect("flush");
    let screen = s.expect(5.0, "epoch 3/6");
    assert!(
        screen.contains("1 malformed line") && screen.contains("'three'"),
        "{screen}"
    );
    for e in 4..=6 {
        std::thread::sleep(Duration::from_millis(300));
        writeln!(f, "{e},{},{},0.012,6", 0.4 - 0.01 * e as f64, 0.5).expect("write");
        f.flush().expect("flush");
    }
    let end = s.expect(5.0, "epoch 6/6");
    assert!(
        end.contains("epochs/s") && end.contains("(best 0.3400 @6)"),
        "{end}"
    );
    assert!(braille_count(&end) > 10, "a chart:\n{end}");
    // The training ends: its log takes the place of the old one, and the view says so.
    std::fs::rename(&part, &log).expect("rename");
    let done = s.expect(5.0, "epoch 6/6 · done");
    assert!(!done.contains("epochs/s"), "{done}");
    s.keys("q");
    expect_clean_exit(&s, 10.0);
}

#[test]
fn an_incompatible_model_at_max_speed_and_q_quits_at_once() {
    require_tmux();
    let dir = tempfile::tempdir().expect("tempdir");
    let data = sinc_csv(dir.path());
    let model = dir.path().join("two-inputs.ron");
    let out = std::process::Command::new(BIN)
        .args(["train", "--epochs", "2", "--data"])
        .arg(&data)
        .arg("--out")
        .arg(&model)
        .output()
        .expect("train");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Episodes of 3 s, so at "max" they end and restart many times a second.
    let preset = dir.path().join("short.ron");
    std::fs::write(&preset, "(episode: (time_limit_s: 3.0, warmup_s: 20.0))").expect("preset");
    let cmd = format!("{BIN} --preset {}", preset.display());
    let s = Session::start("e2e-incompat", &then_report(&cmd));
    s.expect(20.0, "plume · short.ron · anfis");
    s.keys("++++++++++");
    // ("max running" until a second is measured, then what it reaches: "max at x...".)
    s.wait_for_all(5.0, |t| t.contains("max running") || t.contains("max at x"))
        .unwrap_or_else(|t| panic!("not at max:\n{t}"));
    s.keys("l");
    s.expect(5.0, "load a model from");
    s.key_named("C-u");
    s.keys(&model.display().to_string());
    s.key_named("Enter");
    // (The message line wraps at words: each word is whole on the screen.)
    let said = s.expect(10.0, "cannot");
    assert!(said.contains("input") && said.contains("moth"), "{said}");
    // The episodes go on with the moth instructor; the keys answer.
    s.expect(10.0, "plume · short.ron · moth");
    s.keys("?");
    s.expect(5.0, "help: keys");
    // q closes the help (the dashboard stays), a second q quits.
    s.keys("q");
    s.wait_for(5.0, |t| {
        !t.contains("help: keys") && t.contains("plume · short")
    })
    .unwrap_or_else(|t| panic!("q did not close the help:\n{t}"));
    let t0 = Instant::now();
    s.keys("q");
    expect_clean_exit(&s, 5.0);
    eprintln!("q to exit at max speed: {:?}", t0.elapsed());
}

#[test]
fn started_outside_the_repository_it_opens_on_the_built_in_preset_and_model() {
    require_tmux();
    let dir = tempfile::tempdir().expect("tempdir");
    let here = dir.path().to_str().expect("utf-8 path");
    let s = Session::start_in("e2e-outside", here, (80, 24), &then_report(BIN));
    s.expect(20.0, "plume · builtin:default.ron · anfis");
    // (The first frame may still be on its way to the bottom rows: wait for the message.)
    let screen = s.expect(10.0, "not in this folder");
    assert!(screen.contains("model builtin:fu-anfis.ron"), "{screen}");
    assert!(screen.contains("MFs · builtin:fu-anfis.ron"), "{screen}");
    assert!(
        screen.contains("presets/default.ron and models/fu-anfis.ron not in this folder"),
        "{screen}"
    );
    s.keys("q");
    expect_clean_exit(&s, 10.0);
}

/// A `run --trace` of moth on paper-test2, seed 2, in `dir`; its rows' (t, x, y).
fn moth_trace(dir: &std::path::Path) -> (std::path::PathBuf, Vec<(f64, f64, f64)>) {
    let trace = dir.join("moth.csv");
    let out = std::process::Command::new(BIN)
        .args([
            "run",
            "--preset",
            &format!("{REPO}/presets/paper-test2.ron"),
        ])
        .args(["--navigator", "moth", "--seed", "2", "--trace"])
        .arg(&trace)
        .output()
        .expect("run");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&trace).expect("trace");
    let rows = text
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .take(3)
                .map(|x| x.parse().expect("number"))
                .collect();
            (v[0], v[1], v[2])
        })
        .collect();
    (trace, rows)
}

#[test]
fn replay_at_shows_the_robot_at_the_traces_position_and_refuses_another_world() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (trace, rows) = moth_trace(dir.path());
    let preset = format!("{REPO}/presets/paper-test2.ron");
    let replay = |extra: &[&str]| {
        std::process::Command::new(BIN)
            .arg("replay")
            .arg(&trace)
            .args(["--preset", &preset])
            .args(extra)
            .output()
            .expect("replay")
    };
    let end = rows.last().expect("rows").0;
    for &k in &[0, 300, rows.len() - 1] {
        let (t, x, y) = rows[k];
        let out = replay(&["--seed", "2", "--at", &t.to_string()]);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let screen = String::from_utf8_lossy(&out.stdout);
        assert_eq!(
            screen.lines().count(),
            23,
            "80x24, the empty key line cut:\n{screen}"
        );
        assert!(
            screen.contains("replay · moth.csv · paper-test2 · seed 2"),
            "{screen}"
        );
        assert!(
            screen.contains(&format!("t {t:.1} / {end:.1} s")),
            "{screen}"
        );
        assert!(
            screen.contains(&format!("pos ({x:.1}, {y:.1}) m")),
            "{screen}"
        );
        // The robot once on the field, and once in the legend.
        assert_eq!(screen.matches('●').count(), 2, "{screen}");
        // The path so far, drawn by phase letter inside the field (`z` zigzag): none at the
        // start, where the robot covers its one step.
        let field: String = screen.lines().skip(1).take(19).collect();
        assert_eq!(field.contains('z'), k > 0, "{screen}");
    }
    // Another seed's world is not the one the search met: refused, naming the first row.
    let out = replay(&["--seed", "3", "--at", "1"]);
    let e = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success());
    assert!(
        e.contains("moth.csv:2: at t 0.0 s the trace read") && e.contains("with seed 3"),
        "{e}"
    );
    // A damaged row is named by its line.
    let text = std::fs::read_to_string(&trace).expect("trace");
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut cells: Vec<&str> = lines[5].split(',').collect();
    cells[1] = "inf";
    lines[5] = cells.join(",");
    std::fs::write(&trace, lines.join("\n")).expect("write");
    let e = String::from_utf8_lossy(&replay(&["--seed", "2", "--at", "1"]).stderr).into_owned();
    assert!(
        e.contains("moth.csv:6: `x`: inf is not a finite number"),
        "{e}"
    );
}

#[test]
fn replay_moves_through_a_trace_by_keys_at_80x24_from_outside_the_repository() {
    require_tmux();
    let dir = tempfile::tempdir().expect("tempdir");
    let (trace, rows) = moth_trace(dir.path());
    let end = rows.last().expect("rows").0;
    let cmd = format!(
        "{BIN} replay {} --preset {REPO}/presets/paper-test2.ron --seed 2",
        trace.display()
    );
    let s = Session::start_in(
        "e2e-replay",
        &dir.path().display().to_string(),
        (80, 24),
        &then_report(&cmd),
    );
    s.expect(10.0, &format!("t 0.0 / {end:.1} s"));
    s.expect(1.0, "space play");
    let at = |t: f64| {
        let (_, x, y) = rows[(t * 10.0).round() as usize];
        let screen = s.expect(5.0, &format!("t {t:.1} / {end:.1} s"));
        assert!(
            screen.contains(&format!("pos ({x:.1}, {y:.1}) m")),
            "{screen}"
        );
    };
    s.key_named("End");
    at(end);
    s.key_named("Home");
    at(0.0);
    s.key_named("PageDown");
    at(10.0);
    s.key_named("Right");
    at(10.1);
    s.key_named("Left");
    s.key_named("Left");
    at(9.9);
    // Play at 64x real time runs to the end and stops there.
    for _ in 0..8 {
        s.keys("+");
    }
    s.expect(5.0, "x64 ⏸");
    s.keys(" ");
    let screen = s.expect(10.0, &format!("t {end:.1} / {end:.1} s"));
    assert!(screen.contains("x64 ⏸"), "stopped at the end:\n{screen}");
    s.keys("q");
    expect_clean_exit(&s, 10.0);
}

#[test]
fn two_traces_of_one_world_replay_as_a_race() {
    let dir = tempfile::tempdir().expect("tempdir");
    let (moth, moth_rows) = moth_trace(dir.path());
    let bayes = dir.path().join("bayes.csv");
    let preset = format!("{REPO}/presets/paper-test2.ron");
    let out = std::process::Command::new(BIN)
        .args([
            "run",
            "--preset",
            &preset,
            "--navigator",
            "bayes",
            "--seed",
            "2",
            "--trace",
        ])
        .arg(&bayes)
        .output()
        .expect("run");
    assert!(out.status.success());
    let bayes_rows: Vec<(f64, f64)> = std::fs::read_to_string(&bayes)
        .expect("trace")
        .lines()
        .skip(1)
        .map(|l| {
            let v: Vec<f64> = l
                .split(',')
                .skip(1)
                .take(2)
                .map(|x| x.parse().expect("x"))
                .collect();
            (v[0], v[1])
        })
        .collect();
    let at = |t: &str| {
        let out = std::process::Command::new(BIN)
            .arg("replay")
            .args([&moth, &bayes])
            .args(["--preset", &preset, "--seed", "2", "--at", t])
            .output()
            .expect("replay");
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8_lossy(&out.stdout).into_owned()
    };
    // The longer search (bayes) leads the timeline; moth's robot is `2` on the field.
    let screen = at("50");
    let (bx, by) = bayes_rows[500];
    let (_, mx, my) = moth_rows[500];
    assert!(
        screen.contains("replay · bayes.csv vs moth.csv · paper-test2 · seed 2"),
        "{screen}"
    );
    assert!(
        screen.contains(&format!("● bayes.csv ({bx:.1}, {by:.1})")),
        "{screen}"
    );
    assert!(
        screen.contains(&format!("2 moth.csv ({mx:.1}, {my:.1})")),
        "{screen}"
    );
    let field: String = screen.lines().skip(1).take(18).collect();
    assert!(field.contains('●') && field.contains('2'), "{screen}");
    // After moth's search ended, it stays where it ended.
    let (t_end, mx, my) = *moth_rows.last().expect("rows");
    let screen = at("90");
    assert!(
        screen.contains(&format!("2 moth.csv ({mx:.1}, {my:.1})"))
            && screen.contains(&format!("ended at {t_end:.1} s")),
        "{screen}"
    );
}
