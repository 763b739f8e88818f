//! The freezes users hit, each reproduced: a model with the wrong inputs loaded with `l` while
//! the anfis navigator runs at speed, preset values that parse but explode the work, and
//! loading a FIFO or `/dev/zero`. Each runs on its own thread under a deadline: a freeze fails
//! the test instead of hanging the suite.

use std::path::{Path, PathBuf};
use std::sync::mpsc;
use std::time::Duration;

use crate::anfis::{MfKind, Model};
use crate::experiment::NavigatorKind;
use crate::tui::app::{App, Mode};
use crate::tui::input::handle_key;
use crate::tui::keymap::{Key, KeyCode, Keymap};
use crate::tui::run::{SIM_BUDGET, advance_by_clock};

use super::common::{preset_with, six_input_model};

/// Runs `f` on a thread; fails the test if it has not returned within `secs`.
fn within<T: Send + 'static>(secs: f64, what: &str, f: impl FnOnce() -> T + Send + 'static) -> T {
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let _ = tx.send(f());
    });
    match rx.recv_timeout(Duration::from_secs_f64(secs)) {
        Ok(v) => v,
        Err(_) => panic!("froze: {what} did not return within {secs} s"),
    }
}

fn two_input_model_file(dir: &Path) -> PathBuf {
    let names = vec!["a".to_string(), "b".to_string()];
    let m = Model::grid(
        &names,
        &[[0.0, 1.0], [0.0, 1.0]],
        &[2, 2],
        MfKind::Gauss,
        "z",
        [0.0, 1.0],
    )
    .expect("grid");
    let path = dir.join("two-inputs.ron");
    crate::anfis::save_model(&m, &path).expect("save");
    path
}

fn type_path(a: &mut App, path: &Path) {
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("a prompt is open, got {:?}", a.mode)
    };
    p.set_text(&path.display().to_string());
    handle_key(a, Key::plain(KeyCode::Enter));
}

#[test]
fn a_model_with_the_wrong_inputs_loaded_while_anfis_runs_at_max_does_not_freeze() {
    let dir = tempfile::tempdir().unwrap();
    let file = two_input_model_file(dir.path());
    let a = within(60.0, "the incompatible model at max speed", move || {
        // Episodes of 2 s, so they end (and the next must start) within a few frames.
        let mut a = App::new(preset_with(10.0, 2.0), Keymap::default()).unwrap();
        a.set_model(six_input_model());
        a.reset();
        assert_eq!(a.episode().nav(), NavigatorKind::Anfis);
        for _ in 0..12 {
            handle_key(&mut a, Key::ch('+'));
        }
        assert_eq!(a.episode().clock().label(), "max");
        handle_key(&mut a, Key::ch('l'));
        type_path(&mut a, &file);
        for _ in 0..100 {
            advance_by_clock(&mut a, 0.033, SIM_BUDGET);
        }
        a
    });
    // The model was taken (the MF panel shows it) but cannot drive: the dashboard says so
    // and goes on with a navigator that can run.
    assert_eq!(a.model().get().unwrap().n_inputs(), 2);
    let ended = a.stats().records().len();
    assert!(ended >= 1, "episodes go on: {ended}");
    assert_ne!(a.episode().nav(), NavigatorKind::Anfis);
    assert!(
        a.messages().any("cannot drive the anfis navigator"),
        "{:?}",
        a.message()
    );
    let mut a = a;
    handle_key(&mut a, Key::ch('q'));
    assert!(a.quit(), "q quits at once");
}

#[test]
fn an_exploding_u0_in_the_form_is_refused_before_any_work() {
    let a = within(30.0, "applying U0 east = 1e7", || {
        let mut a = App::new(preset_with(10.0, 300.0), Keymap::default()).unwrap();
        handle_key(&mut a, Key::ch('e'));
        let Mode::Form(f) = &mut a.mode else {
            panic!("e opens the form")
        };
        assert!(f.select_path("wind.u0"), "the form has wind.u0");
        f.set_selected_text("1e7, 0.0");
        handle_key(&mut a, Key::plain(KeyCode::Enter));
        a
    });
    match &a.mode {
        Mode::Form(f) => {
            assert!(
                f.errors
                    .iter()
                    .any(|e| e.contains("wind.u0") || e.contains("wind")),
                "{:?}",
                f.errors
            );
        }
        m => panic!("the form stays open with the reason, got {m:?}"),
    }
    assert_eq!(
        a.preset().get().wind.u0.x,
        preset_with(10.0, 300.0).wind.u0.x,
        "the preset is kept"
    );
}

/// `l` on a path that is not a regular file: refused at once, named, and the keys work.
fn load_refused(path: &Path) -> String {
    let path = path.to_path_buf();
    let a = within(10.0, &format!("loading {}", path.display()), move || {
        let mut a = App::new(preset_with(10.0, 300.0), Keymap::default()).unwrap();
        handle_key(&mut a, Key::ch('l'));
        type_path(&mut a, &path);
        a
    });
    match &a.mode {
        Mode::Prompt(p) => p.error.clone().unwrap_or_default(),
        m => panic!("the prompt stays open with the reason, got {m:?}"),
    }
}

#[test]
fn loading_a_fifo_is_refused_without_blocking() {
    let dir = tempfile::tempdir().unwrap();
    let fifo = dir.path().join("pipe.ron");
    let made = std::process::Command::new("mkfifo").arg(&fifo).status();
    if !made.is_ok_and(|s| s.success()) {
        eprintln!("SKIPPED: mkfifo is not available");
        return;
    }
    let e = load_refused(&fifo);
    assert!(
        e.contains("pipe.ron") && e.contains("not a regular file"),
        "{e}"
    );
}

#[test]
fn loading_dev_zero_is_refused_without_reading_it() {
    let e = load_refused(Path::new("/dev/zero"));
    assert!(
        e.contains("/dev/zero") && e.contains("not a regular file"),
        "{e}"
    );
}

#[test]
fn a_costly_warm_up_is_built_in_the_background_while_keys_work() {
    use crate::tui::cost;
    // A warm-up estimated above the background threshold (about a second of real work).
    let p = preset_with(1200.0, 300.0);
    assert!(cost::estimate(&p).warmup_s > cost::BACKGROUND_WARMUP_S);
    let mut a = within(30.0, "building the first episode", move || {
        App::new(p, Keymap::default()).unwrap()
    });
    handle_key(&mut a, Key::ch('s'));
    assert!(
        a.episode().building().is_some(),
        "the next seed warms up in the background"
    );
    assert!(!a.running(), "the simulation waits for it");
    assert_eq!(a.advance(10), 0);
    handle_key(&mut a, Key::ch('?'));
    assert_eq!(a.mode, Mode::Help { scroll: 0 }, "keys work meanwhile");
    handle_key(&mut a, Key::plain(KeyCode::Esc));
    let a = within(60.0, "the background warm-up", move || {
        while !a.poll_building() {
            std::thread::sleep(Duration::from_millis(10));
        }
        a
    });
    assert!(a.episode().building().is_none() && a.running());
    assert_eq!(
        (a.episode().seed(), a.episode().get().world().time_s()),
        (2, 0.0)
    );
}
