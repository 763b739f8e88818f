//! End to end: the real binary in a tmux pane (160 x 48), driven by send-keys and read with
//! capture-pane. Checks the plume, the path, the source, the help overlay, the key-to-screen
//! latency while running, and that `q` leaves the terminal restored. Skipped, with a message,
//! only when tmux is missing (CI installs it).

use std::process::Command;
use std::time::{Duration, Instant};

fn tmux(args: &[&str]) -> Option<String> {
    let out = Command::new("tmux").args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// A tmux session killed on drop, whatever the test did.
struct Session(String);

impl Session {
    fn start(name: &str, cmd: &str) -> Session {
        let s = Session(format!("{name}-{}", std::process::id()));
        let dir = env!("CARGO_MANIFEST_DIR");
        tmux(&[
            "new-session",
            "-d",
            "-s",
            &s.0,
            "-x",
            "160",
            "-y",
            "48",
            "-c",
            dir,
            cmd,
        ])
        .expect("tmux new-session");
        // Keep the pane after the command exits, so its last screen can be read.
        tmux(&["set-option", "-t", &s.0, "remain-on-exit", "on"]);
        s
    }
    fn screen(&self) -> String {
        tmux(&["capture-pane", "-p", "-t", &self.0]).unwrap_or_default()
    }
    /// The screen and the history above it (the shell's lines after the dashboard left).
    fn screen_all(&self) -> String {
        tmux(&["capture-pane", "-p", "-S", "-100", "-t", &self.0]).unwrap_or_default()
    }
    fn wait_for_all(&self, secs: f64, pred: impl Fn(&str) -> bool) -> Result<String, String> {
        let end = Instant::now() + Duration::from_secs_f64(secs);
        loop {
            let s = self.screen_all();
            if pred(&s) || Instant::now() > end {
                return if pred(&s) { Ok(s) } else { Err(s) };
            }
            std::thread::sleep(Duration::from_millis(20));
        }
    }
    fn keys(&self, keys: &str) {
        tmux(&["send-keys", "-t", &self.0, "-l", keys]).expect("send-keys");
    }
    fn key_named(&self, key: &str) {
        tmux(&["send-keys", "-t", &self.0, key]).expect("send-keys");
    }
    /// Polls the screen until `pred` holds, up to `secs`.
    fn wait_for(&self, secs: f64, pred: impl Fn(&str) -> bool) -> Result<String, String> {
        let end = Instant::now() + Duration::from_secs_f64(secs);
        loop {
            let s = self.screen();
            if pred(&s) {
                return Ok(s);
            }
            if Instant::now() > end {
                return Err(s);
            }
            std::thread::sleep(Duration::from_millis(5));
        }
    }
    fn alternate_on(&self) -> bool {
        tmux(&["display-message", "-p", "-t", &self.0, "#{alternate_on}"])
            .is_some_and(|s| s.trim() == "1")
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        let _ = tmux(&["kill-session", "-t", &self.0]);
    }
}

fn have_tmux() -> bool {
    if Command::new("tmux").arg("-V").output().is_ok() {
        return true;
    }
    eprintln!("SKIPPED: tmux is not installed (CI installs it in .ci/run)");
    false
}

/// Prints COOKED when the terminal is back in canonical (line) mode, i.e. raw mode is off.
const COOKED: &str = "stty -a | tr \" ;\" \"\\n\\n\" | grep -qx icanon && echo COOKED";

fn braille_count(s: &str) -> usize {
    s.chars()
        .filter(|c| ('\u{2801}'..='\u{28ff}').contains(c))
        .count()
}

#[test]
fn dashboard_in_tmux() {
    if !have_tmux() {
        return;
    }
    let bin = env!("CARGO_BIN_EXE_anfis-osl");
    let s = Session::start(
        "anfis-osl-e2e",
        &format!("sh -c '{bin} tui --preset presets/default.ron; echo EXITED:$?; {COOKED}'"),
    );
    let screen = s
        .wait_for(20.0, |t| {
            t.contains("sensor & status") && braille_count(t) > 50 && t.matches('•').count() > 3
        })
        .unwrap_or_else(|t| panic!("no plume and path on the screen:\n{t}"));
    if std::path::Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/models/fu-anfis.ron")).exists() {
        assert!(
            screen.contains("plume · anfis") && screen.contains("u_x = "),
            "the shipped model drives and shows:\n{screen}"
        );
    }
    assert!(screen.contains('◎'), "source symbol:\n{screen}");
    assert!(screen.contains('●'), "robot symbol:\n{screen}");
    assert!(screen.contains("100 m"), "x axis in metres:\n{screen}");
    assert!(
        s.alternate_on(),
        "the dashboard runs on the alternate screen"
    );

    // Key to screen while the simulation runs: the help overlay appears.
    let t0 = Instant::now();
    s.keys("?");
    let help = s
        .wait_for(5.0, |t| t.contains("help: keys"))
        .unwrap_or_else(|t| panic!("no help overlay:\n{t}"));
    let latency = t0.elapsed();
    assert!(help.contains("Pause or run the simulation"), "{help}");
    eprintln!("key to screen (help overlay, tmux polling included): {latency:?}");
    s.keys("?");
    s.wait_for(5.0, |t| !t.contains("help: keys"))
        .unwrap_or_else(|t| panic!("help did not close:\n{t}"));

    // The form opens and closes.
    s.keys("e");
    s.wait_for(5.0, |t| t.contains("U0 east"))
        .unwrap_or_else(|t| panic!("no form:\n{t}"));
    s.key_named("Escape");
    s.wait_for(5.0, |t| !t.contains("U0 east"))
        .unwrap_or_else(|t| panic!("form did not close:\n{t}"));

    // Background training on data generated now from the running navigator: the curve, the
    // epoch counter and the MF panel appear, and the keys keep working meanwhile.
    // It opens on the shipped FU-ANFIS model; the data comes from an instructor: switch to the
    // next navigator (zigzag) now.
    s.keys("N");
    s.wait_for(10.0, |t| t.contains("plume · zigzag"))
        .unwrap_or_else(|t| panic!("N did not switch to zigzag:\n{t}"));
    s.keys("t");
    s.wait_for(5.0, |t| t.contains("train on a CSV data set"))
        .unwrap_or_else(|t| panic!("no training prompt:\n{t}"));
    s.key_named("Enter");
    let trained = s
        .wait_for(120.0, |t| t.contains("epoch 50/50") && t.contains(" done"))
        .unwrap_or_else(|t| panic!("training did not finish:\n{t}"));
    // Both RMSE figures are shown (their values depend on the generated data).
    let shows = |label: &str| {
        trained
            .split(label)
            .skip(1)
            .any(|rest| rest.starts_with(|c: char| c.is_ascii_digit()))
    };
    assert!(shows("train ") && shows("check "), "{trained}");
    assert!(
        trained.contains("u_x = ") && trained.contains("rule "),
        "MF panel:\n{trained}"
    );
    let curve_rows = trained
        .lines()
        .skip_while(|l| !l.contains("training (rmse, log)"))
        .filter(|l| braille_count(l.split('│').nth(3).unwrap_or("")) > 3)
        .count();
    assert!(curve_rows >= 2, "no RMSE curve:\n{trained}");
    // The new model drives the anfis navigator from the next reset.
    assert!(trained.contains("anfis"), "{trained}");
    s.keys("r");
    s.wait_for(10.0, |t| {
        t.contains("plume · anfis") && t.contains("nav      anfis")
    })
    .unwrap_or_else(|t| panic!("the anfis navigator did not start:\n{t}"));

    s.keys("q");
    let end = s
        .wait_for_all(10.0, |t| t.contains("EXITED:0") && t.contains("COOKED"))
        .unwrap_or_else(|t| panic!("q did not exit cleanly:\n{t}"));
    assert!(
        !end.contains("sensor & status"),
        "dashboard left on screen:\n{end}"
    );
    assert!(!s.alternate_on(), "alternate screen still on after q");
}

#[test]
fn sigterm_restores_the_terminal() {
    if !have_tmux() {
        return;
    }
    let bin = env!("CARGO_BIN_EXE_anfis-osl");
    let s = Session::start(
        "anfis-osl-term",
        &format!(
            "sh -c '{bin} tui --paused & pid=$!; sleep 2; kill -TERM $pid; wait $pid; echo EXITED:$?'"
        ),
    );
    let end = s
        .wait_for_all(20.0, |t| t.contains("EXITED:"))
        .unwrap_or_else(|t| panic!("no exit after SIGTERM:\n{t}"));
    assert!(end.contains("EXITED:0"), "{end}");
    assert!(!end.contains("sensor & status"), "{end}");
    assert!(!s.alternate_on());
}

#[test]
fn a_worker_panic_restores_the_terminal() {
    if !have_tmux() {
        return;
    }
    let bin = env!("CARGO_BIN_EXE_anfis-osl");
    let s = Session::start(
        "anfis-osl-panic",
        &format!("sh -c 'ANFIS_OSL_TUI_TEST_PANIC=worker {bin} tui; echo EXITED:$?; {COOKED}'"),
    );
    let end = s
        .wait_for_all(20.0, |t| t.contains("EXITED:") && t.contains("COOKED"))
        .unwrap_or_else(|t| panic!("no exit (or raw mode left on) after the panic:\n{t}"));
    assert!(end.contains("EXITED:101"), "{end}");
    assert!(end.contains("test panic in a worker thread"), "{end}");
    assert!(!end.contains("sensor & status"), "{end}");
    assert!(!s.alternate_on());
}

#[test]
fn resize_redraws_and_sighup_saves_the_training_run() {
    if !have_tmux() {
        return;
    }
    let bin = env!("CARGO_BIN_EXE_anfis-osl");
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = dir.path().join("big.csv");
    let out = Command::new(bin)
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
    let preset = concat!(env!("CARGO_MANIFEST_DIR"), "/presets/default.ron");
    // Run in the temporary folder: the autosave goes to its models/.
    let s = Session(format!("anfis-osl-hup-{}", std::process::id()));
    tmux(&[
        "new-session",
        "-d",
        "-s",
        &s.0,
        "-x",
        "160",
        "-y",
        "48",
        "-c",
        dir.path().to_str().unwrap(),
        // exec: the pane's process is the dashboard itself, to signal it by the pane's pid.
        &format!("exec {bin} tui --preset {preset}"),
    ])
    .expect("tmux new-session");
    tmux(&["set-option", "-t", &s.0, "remain-on-exit", "on"]);
    s.wait_for(20.0, |t| t.contains("sensor & status"))
        .unwrap_or_else(|t| panic!("no dashboard:\n{t}"));

    tmux(&["resize-window", "-t", &s.0, "-x", "100", "-y", "30"]);
    let small = s
        .wait_for(5.0, |t| {
            let lines: Vec<&str> = t.lines().collect();
            lines.len() >= 30
                && lines[29].contains("quit")
                && lines[0].chars().count() <= 100
                && lines[0].contains("sensor & status")
        })
        .unwrap_or_else(|t| panic!("no redraw at 100 x 30:\n{t}"));
    assert!(small.contains("plume"), "{small}");
    tmux(&["resize-window", "-t", &s.0, "-x", "40", "-y", "10"]);
    s.wait_for(5.0, |t| t.contains("too small"))
        .unwrap_or_else(|t| panic!("no too-small message:\n{t}"));
    tmux(&["resize-window", "-t", &s.0, "-x", "160", "-y", "48"]);
    s.wait_for(5.0, |t| t.contains("sensor & status"))
        .unwrap_or_else(|t| panic!("no redraw at 160 x 48:\n{t}"));

    s.keys("t");
    s.wait_for(5.0, |t| t.contains("train on a CSV data set"))
        .unwrap_or_else(|t| panic!("no training prompt:\n{t}"));
    s.keys(csv.to_str().unwrap());
    s.key_named("Enter");
    s.wait_for(60.0, |t| t.contains("epoch 2/50"))
        .unwrap_or_else(|t| panic!("training did not start:\n{t}"));
    let pid = tmux(&["display-message", "-p", "-t", &s.0, "#{pane_pid}"]).unwrap_or_default();
    Command::new("kill")
        .args(["-HUP", pid.trim()])
        .status()
        .expect("kill");
    let dead = || {
        tmux(&[
            "display-message",
            "-p",
            "-t",
            &s.0,
            "#{pane_dead} #{pane_dead_status}#{?pane_dead_signal, signal #{pane_dead_signal},}",
        ])
        .unwrap_or_default()
    };
    let end = Instant::now() + Duration::from_secs(30);
    while !dead().starts_with('1') && Instant::now() < end {
        std::thread::sleep(Duration::from_millis(20));
    }
    let saved = dir.path().join("models/autosave.ron");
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
    assert!(!s.alternate_on());
}

/// The SGR colour codes on the pane's screen (capture-pane -e).
fn colour_codes(s: &Session) -> Vec<String> {
    let screen = tmux(&["capture-pane", "-e", "-p", "-t", &s.0]).unwrap_or_default();
    let mut out = Vec::new();
    for part in screen.split("\x1b[").skip(1) {
        let Some(end) = part.find('m') else { continue };
        for code in part[..end].split(';').collect::<Vec<_>>().windows(3) {
            if (code[0] == "38" || code[0] == "48") && code[1] == "5" {
                out.push(code[2].to_string());
            }
        }
        let p = &part[..end];
        if let Ok(n) = p.parse::<u32>()
            && ((30..=37).contains(&n) || (40..=47).contains(&n) || (90..=107).contains(&n))
        {
            out.push(format!("sgr{n}"));
        }
    }
    out
}

#[test]
fn sixteen_colours_and_no_color() {
    if !have_tmux() {
        return;
    }
    let bin = env!("CARGO_BIN_EXE_anfis-osl");
    let s = Session::start("anfis-osl-colour", &format!("{bin} tui --marker block"));
    let screen = s
        .wait_for(20.0, |t| t.contains("sensor & status") && t.contains('▒'))
        .unwrap_or_else(|t| panic!("no block plume:\n{t}"));
    assert!(screen.contains('→') || screen.contains('↗') || screen.contains('↘'));
    let codes = colour_codes(&s);
    assert!(!codes.is_empty(), "the default theme has colours");
    for c in &codes {
        if let Ok(n) = c.parse::<u32>() {
            assert!(n < 16, "colour {n} is outside the 16-colour palette");
        }
    }
    drop(s);
    let s = Session::start(
        "anfis-osl-nocolour",
        &format!("env NO_COLOR=1 {bin} tui --marker block"),
    );
    s.wait_for(20.0, |t| t.contains("sensor & status") && t.contains('▒'))
        .unwrap_or_else(|t| panic!("no block plume:\n{t}"));
    let codes = colour_codes(&s);
    assert!(codes.is_empty(), "NO_COLOR still shows colours: {codes:?}");
}
