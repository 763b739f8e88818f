//! `o` on a trace: the search replayed full screen in the dashboard's preset and seed, moved
//! by the replay's keys, `q` back to the dashboard; a trace of another world refused in the
//! prompt, which stays open.

use std::path::{Path, PathBuf};

use crate::experiment::{NavigatorKind, build_navigator, run_episode, write_trace};
use crate::tui::app::{App, Mode};
use crate::tui::keymap::{KeyCode, Keymap};
use crate::tui::theme::Marker;

use super::common::{code, preset_with, press};
use super::render::screen;

/// A moth search of the test preset with `seed`, traced to `dir/moth-SEED.csv`.
fn trace(dir: &Path, seed: u64) -> (PathBuf, f64) {
    let p = preset_with(20.0, 100.0);
    let nav = build_navigator(NavigatorKind::Moth, &p, None).unwrap();
    let r = run_episode(&p, nav, seed, true);
    let path = dir.join(format!("moth-{seed}.csv"));
    let mut bytes = Vec::new();
    write_trace(&mut bytes, &r.trace).unwrap();
    std::fs::write(&path, bytes).unwrap();
    (path, r.trace.last().map_or(0.0, |row| row.readings.t))
}

fn open(a: &mut App, path: &Path) {
    press(a, 'o');
    if let Mode::Prompt(p) = &mut a.mode {
        p.set_text(&path.display().to_string());
    }
    code(a, KeyCode::Enter);
}

#[test]
fn o_on_a_trace_replays_it_and_q_goes_back() {
    let dir = tempfile::tempdir().unwrap();
    let (path, end) = trace(dir.path(), 5);
    let mut a = App::new(preset_with(20.0, 100.0), Keymap::default()).unwrap();
    a.episode_mut().set_seed(5);
    open(&mut a, &path);
    assert!(matches!(a.mode, Mode::Replay(_)), "{:?}", a.message());
    let s = screen(&a, 80, 24, Marker::Braille, false);
    assert!(s.contains("moth-5.csv") && s.contains("seed 5"), "{s}");
    assert!(s.contains(&format!("t 0.0 / {end:.1} s")), "{s}");
    code(&mut a, KeyCode::End);
    let s = screen(&a, 80, 24, Marker::Braille, false);
    assert!(s.contains(&format!("t {end:.1} / {end:.1} s")), "{s}");
    press(&mut a, 'q');
    assert_eq!(a.mode, Mode::Normal);
    assert!(!a.quit(), "q closes the replay, not the dashboard");
}

#[test]
fn a_trace_of_another_seed_is_refused_in_the_prompt() {
    let dir = tempfile::tempdir().unwrap();
    let (path, _) = trace(dir.path(), 6);
    let mut a = App::new(preset_with(20.0, 100.0), Keymap::default()).unwrap();
    a.episode_mut().set_seed(5);
    open(&mut a, &path);
    let Mode::Prompt(p) = &a.mode else {
        panic!("the prompt stays open: {:?}", a.mode);
    };
    let e = p.error.clone().unwrap_or_default();
    assert!(
        e.contains("moth-6.csv:") && e.contains("set its seed (e)"),
        "{e}"
    );
}
