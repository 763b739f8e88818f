//! tmux sessions for the dashboard's end-to-end tests: start a command in a pane of a given
//! size, send keys, poll the screen until it shows what is expected (never a long sleep), read
//! the colour codes tmux captures. A session is killed on drop, whatever the test did.

#![allow(dead_code)]

use std::process::Command;
use std::time::{Duration, Instant};

/// Runs tmux; its stdout when it succeeded.
pub fn tmux(args: &[&str]) -> Option<String> {
    let out = Command::new("tmux").args(args).output().ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Fails the test when tmux is missing: a test that needs it runs it, never skips (CI
/// installs it).
pub fn require_tmux() {
    assert!(
        Command::new("tmux").arg("-V").output().is_ok(),
        "tmux is not installed (`bash .ci/run` installs it)"
    );
}

/// The binary under test.
pub const BIN: &str = env!("CARGO_BIN_EXE_anfis-osl");
/// The repository.
pub const REPO: &str = env!("CARGO_MANIFEST_DIR");

/// Prints COOKED when the terminal is back in canonical (line) mode, i.e. raw mode is off.
pub const COOKED: &str = "stty -a | tr \" ;\" \"\\n\\n\" | grep -qx icanon && echo COOKED";

/// A tmux session.
pub struct Session(pub String);

impl Session {
    /// `cmd` in a `w` x `h` pane, started in `dir`; the pane stays after the command ends.
    pub fn start_in(name: &str, dir: &str, (w, h): (u16, u16), cmd: &str) -> Session {
        let s = Session(format!("{name}-{}", std::process::id()));
        let (w, h) = (w.to_string(), h.to_string());
        tmux(&[
            "new-session",
            "-d",
            "-s",
            &s.0,
            "-x",
            &w,
            "-y",
            &h,
            "-c",
            dir,
            cmd,
        ])
        .expect("tmux new-session");
        tmux(&["set-option", "-t", &s.0, "remain-on-exit", "on"]);
        s
    }
    /// `cmd` at 80 x 24 in the repository.
    pub fn start(name: &str, cmd: &str) -> Session {
        Self::start_in(name, REPO, (80, 24), cmd)
    }
    pub fn screen(&self) -> String {
        tmux(&["capture-pane", "-p", "-t", &self.0]).unwrap_or_default()
    }
    /// The screen and the history above it (the shell's lines after the dashboard left).
    pub fn screen_all(&self) -> String {
        tmux(&["capture-pane", "-p", "-S", "-100", "-t", &self.0]).unwrap_or_default()
    }
    /// The screen with its escape codes (colours).
    pub fn screen_codes(&self) -> String {
        tmux(&["capture-pane", "-e", "-p", "-t", &self.0]).unwrap_or_default()
    }
    fn poll(
        &self,
        secs: f64,
        get: impl Fn() -> String,
        pred: impl Fn(&str) -> bool,
    ) -> Result<String, String> {
        let end = Instant::now() + Duration::from_secs_f64(secs);
        loop {
            let s = get();
            if pred(&s) {
                return Ok(s);
            }
            if Instant::now() > end {
                return Err(s);
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }
    /// Polls the screen until `pred` holds, up to `secs`.
    pub fn wait_for(&self, secs: f64, pred: impl Fn(&str) -> bool) -> Result<String, String> {
        self.poll(secs, || self.screen(), pred)
    }
    /// Polls the screen and its history.
    pub fn wait_for_all(&self, secs: f64, pred: impl Fn(&str) -> bool) -> Result<String, String> {
        self.poll(secs, || self.screen_all(), pred)
    }
    /// Waits for `what` on the screen, or fails the test showing the screen.
    pub fn expect(&self, secs: f64, what: &str) -> String {
        self.wait_for(secs, |t| t.contains(what))
            .unwrap_or_else(|t| panic!("no `{what}` within {secs} s:\n{t}"))
    }
    /// Types `keys` literally.
    pub fn keys(&self, keys: &str) {
        tmux(&["send-keys", "-t", &self.0, "-l", keys]).expect("send-keys");
    }
    /// Sends tmux key names (`Enter`, `C-u`, `Down`).
    pub fn key_named(&self, key: &str) {
        tmux(&["send-keys", "-t", &self.0, key]).expect("send-keys");
    }
    pub fn alternate_on(&self) -> bool {
        tmux(&["display-message", "-p", "-t", &self.0, "#{alternate_on}"])
            .is_some_and(|s| s.trim() == "1")
    }
    /// Opens the training dialog and starts a run on the CSV data set `csv` (the dialog's
    /// other defaults).
    pub fn start_csv_training(&self, csv: &std::path::Path) {
        self.keys("t");
        self.expect(5.0, "train an ANFIS model");
        self.key_named("Right");
        self.key_named("Down");
        self.keys(csv.to_str().expect("utf-8 path"));
        self.key_named("Enter");
    }
    /// The pane's process id (the dashboard itself when started with `exec`).
    pub fn pane_pid(&self) -> String {
        tmux(&["display-message", "-p", "-t", &self.0, "#{pane_pid}"])
            .unwrap_or_default()
            .trim()
            .to_string()
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        let _ = tmux(&["kill-session", "-t", &self.0]);
    }
}

/// Braille cells on a screen.
pub fn braille_count(s: &str) -> usize {
    s.chars()
        .filter(|c| ('\u{2801}'..='\u{28ff}').contains(c))
        .count()
}

/// z = sinc(x) sinc(y) on an 11 x 11 grid, a 2-input CSV data set, in `dir`.
pub fn sinc_csv(dir: &std::path::Path) -> std::path::PathBuf {
    let mut csv = String::from("a,b,z\n");
    let sinc = |v: f64| if v == 0.0 { 1.0 } else { v.sin() / v };
    for i in 0..11 {
        for j in 0..11 {
            let (x, y) = (-10.0 + 2.0 * i as f64, -10.0 + 2.0 * j as f64);
            csv.push_str(&format!("{x},{y},{}\n", sinc(x) * sinc(y)));
        }
    }
    let data = dir.join("sinc.csv");
    std::fs::write(&data, csv).expect("write the CSV");
    data
}
