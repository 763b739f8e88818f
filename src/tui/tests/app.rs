//! State-transition tests of the dashboard without a terminal: keys through the keymap, the
//! clock, resets and seeds, episode counting, the preset form, the file prompt, the keymap
//! override file and training messages (through a stand-in job: the seam works without the
//! ANFIS engine).

use std::path::Path;

use crate::anfis::EpochReport;
use crate::base::{Checked, Validate};
use crate::experiment::{NavigatorKind, Preset};
use crate::tui::TuiError;
use crate::tui::app::{App, Mode, TrainStatus, next_kind};
use crate::tui::input::handle_key;
use crate::tui::keymap::{Action, Key, KeyCode, Keymap};
use crate::tui::model::{self, Model};
use crate::tui::train::{Job, Progress};

/// The default preset with a short warm-up, so tests stay fast.
fn preset() -> Checked<Preset> {
    let mut p = Preset::load(Path::new("presets/default.ron"))
        .expect("default preset")
        .into_inner();
    p.episode.warmup_s = 20.0;
    p.check().expect("valid")
}

fn app() -> App {
    App::new(preset(), Keymap::default()).expect("app")
}

fn press(app: &mut App, c: char) {
    handle_key(app, Key::ch(c));
}

fn code(app: &mut App, k: KeyCode) {
    handle_key(app, Key::plain(k));
}

#[test]
fn advancing_moves_the_clock_and_the_robot() {
    let mut a = app();
    assert_eq!(a.episode.world().time_s(), 0.0);
    assert_eq!(a.advance(50), 50);
    assert!((a.episode.world().time_s() - 5.0).abs() < 1e-9);
    assert_eq!(a.episode.trace().len(), 50);
    assert!(a.episode.last().is_some());
}

#[test]
fn pause_step_and_speed_keys() {
    let mut a = app();
    assert!(a.running());
    press(&mut a, ' ');
    assert!(!a.running());
    press(&mut a, ' ');
    assert!(a.running());
    press(&mut a, '.');
    assert!(a.paused, "single step pauses");
    assert_eq!(a.episode.trace().len(), 1);
    let before = a.clock.label();
    press(&mut a, '+');
    assert_ne!(a.clock.label(), before);
    for _ in 0..20 {
        press(&mut a, '+');
    }
    assert_eq!(a.clock.label(), "max");
    for _ in 0..20 {
        press(&mut a, '-');
    }
    assert_eq!(a.clock.label(), "x0.25");
}

#[test]
fn reset_and_new_seed() {
    let mut a = app();
    a.advance(30);
    press(&mut a, 'r');
    assert_eq!(a.episode.world().time_s(), 0.0);
    assert_eq!(a.seed, 1);
    press(&mut a, 's');
    assert_eq!(a.seed, 2);
    assert_eq!(a.episode.trace().len(), 0);
}

#[test]
fn navigator_choice_cycles_over_all_kinds() {
    let mut a = app();
    let first = a.nav;
    press(&mut a, 'n');
    assert_eq!(a.next_nav, next_kind(first));
    assert_eq!(a.nav, first, "n only chooses; the next reset switches");
    press(&mut a, 'r');
    assert_eq!(a.nav, a.next_nav);
    let mut k = first;
    for _ in 0..NavigatorKind::ALL.len() {
        k = next_kind(k);
    }
    assert_eq!(k, first, "cycling visits every kind and comes back");
    press(&mut a, 'N');
    assert_eq!(a.nav, next_kind(next_kind(first)));
}

#[test]
fn episodes_are_counted_and_the_next_seed_starts() {
    let mut p = preset().into_inner();
    p.episode.time_limit_s = 2.0;
    let mut a = App::new(p.check().unwrap(), Keymap::default()).unwrap();
    a.advance(25);
    assert_eq!(a.episodes, 1);
    assert_eq!(a.successes, 0);
    assert_eq!(a.seed, 2);
    assert!(a.last_result.is_some());
    a.auto_next = false;
    a.advance(100);
    assert_eq!(a.episodes, 2);
    assert!(a.paused, "without auto, an ended episode pauses");
    a.advance(100);
    assert_eq!(a.episodes, 2, "an ended episode is counted once");
}

#[test]
fn help_opens_and_any_key_closes_it() {
    let mut a = app();
    press(&mut a, '?');
    assert_eq!(a.mode, Mode::Help);
    press(&mut a, 'z');
    assert_eq!(a.mode, Mode::Normal);
    press(&mut a, '?');
    press(&mut a, 'q');
    assert!(a.quit, "quit works from the help");
}

#[test]
fn the_form_applies_a_valid_preset_and_rejects_a_bad_one() {
    let mut a = app();
    a.advance(10);
    press(&mut a, 'e');
    assert!(matches!(a.mode, Mode::Form(_)));
    // U0 east: clear it, type 1.5.
    for _ in 0..10 {
        code(&mut a, KeyCode::Backspace);
    }
    for c in "1.5".chars() {
        press(&mut a, c);
    }
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal);
    assert_eq!(a.preset.wind.u0.x, 1.5);
    assert_eq!(a.episode.world().time_s(), 0.0, "applying resets");

    press(&mut a, 'e');
    code(&mut a, KeyCode::Tab);
    code(&mut a, KeyCode::Tab); // zeta
    for _ in 0..10 {
        code(&mut a, KeyCode::Backspace);
    }
    press(&mut a, '-');
    press(&mut a, '1');
    code(&mut a, KeyCode::Enter);
    match &a.mode {
        Mode::Form(f) => assert!(
            f.errors.iter().any(|e| e.contains("zeta")),
            "{:?}",
            f.errors
        ),
        m => panic!("form should stay open, got {m:?}"),
    }
    code(&mut a, KeyCode::Esc);
    assert_eq!(a.mode, Mode::Normal);
    assert_eq!(a.preset.noise.zeta, preset().noise.zeta);
}

#[test]
fn saving_the_preset_asks_before_overwriting() {
    let dir = tempfile::tempdir().unwrap();
    let file = dir.path().join("sub").join("p.ron");
    let mut a = app();
    press(&mut a, 'W');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("prompt expected")
    };
    p.text = file.display().to_string();
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal);
    let saved = Preset::load(&file).expect("saved preset loads");
    assert_eq!(saved, a.preset);

    press(&mut a, 'W');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("prompt expected")
    };
    p.text = file.display().to_string();
    code(&mut a, KeyCode::Enter);
    match &a.mode {
        Mode::Prompt(p) => assert!(p.confirm, "asks first"),
        m => panic!("prompt should ask, got {m:?}"),
    }
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal);
}

#[test]
fn loading_a_model_reports_errors_in_the_prompt() {
    let mut a = app();
    press(&mut a, 'l');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("prompt expected")
    };
    p.text = "models/does-not-exist.ron".into();
    code(&mut a, KeyCode::Enter);
    match &a.mode {
        Mode::Prompt(p) => assert!(
            p.error
                .as_deref()
                .is_some_and(|e| e.contains("does-not-exist")),
            "{:?}",
            p.error
        ),
        m => panic!("prompt should stay with the error, got {m:?}"),
    }
    press(&mut a, 'w'); // typed into the prompt, not an action
    assert!(matches!(a.mode, Mode::Prompt(_)));
}

#[test]
fn keymap_overrides_and_their_errors() {
    let km = Keymap::with_overrides(
        r#"{ "quit": ["ctrl-q"], "pause": ["p", "space"] }"#,
        "k.ron",
    )
    .unwrap();
    assert_eq!(km.action(Key::ctrl('q')), Some(Action::Quit));
    assert_eq!(km.action(Key::ch('q')), None);
    let e = Keymap::with_overrides(r#"{ "jump": ["j"] }"#, "k.ron")
        .unwrap_err()
        .to_string();
    assert!(e.contains("k.ron") && e.contains("jump"), "{e}");
    let e = Keymap::with_overrides(r#"{ "quit": ["r"] }"#, "k.ron")
        .unwrap_err()
        .to_string();
    assert!(e.contains("both"), "{e}");
    let e = Keymap::with_overrides(r#"{ "quit": ["hyper-x"] }"#, "k.ron")
        .unwrap_err()
        .to_string();
    assert!(e.contains("hyper-x"), "{e}");
    let e = Keymap::with_overrides("{ quit: ", "k.ron")
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("k.ron"), "{e}");
    for (a, keys) in Keymap::default().bindings() {
        for k in keys {
            assert_eq!(Key::parse(&k.to_string()), Ok(*k), "{a:?}");
        }
    }
}

fn epoch(e: usize) -> EpochReport {
    EpochReport {
        epoch: e,
        epochs: 10,
        rmse_train: 1.0 / e as f64,
        rmse_check: Some(1.2 / e as f64),
        step: 0.01,
        seconds: 0.1,
    }
}

/// Drains a job into the app the way the loop does.
fn drain(a: &mut App) {
    while let Some(job) = a.job.as_mut() {
        match job.try_recv() {
            Some(m) => a.on_job_msg(m),
            None => std::thread::sleep(std::time::Duration::from_millis(1)),
        }
    }
}

#[test]
fn training_messages_fill_the_panel_state() {
    let mut a = app();
    let job = Job::spawn("test-train", |p: &Progress<Model>| {
        for e in 1..=3 {
            p.report(epoch(e), None);
        }
        Err(TuiError::Refused("stand-in job: no engine".to_string()))
    })
    .unwrap();
    a.begin_job(job);
    press(&mut a, 't');
    assert!(a.message.as_deref().unwrap_or("").contains("already"));
    drain(&mut a);
    let t = a.training.as_ref().unwrap();
    assert_eq!(t.history.len(), 3);
    assert!(matches!(&t.status, TrainStatus::Failed(e) if e.contains("stand-in")));
    assert!(a.job.is_none());
}

#[test]
fn cancel_reaches_the_job() {
    let mut a = app();
    let job = Job::spawn("test-train", |p: &Progress<Model>| {
        let mut e = 1;
        while p.report(epoch(e), None) {
            e += 1;
            std::thread::sleep(std::time::Duration::from_millis(2));
        }
        Err(TuiError::Refused(format!("cancelled after {e}")))
    })
    .unwrap();
    a.begin_job(job);
    press(&mut a, 'x');
    drain(&mut a);
    assert!(a.job.is_none());
    press(&mut a, 'x');
    assert_eq!(a.message.as_deref(), Some("no training is running"));
}

#[test]
fn training_on_a_data_set_then_save_and_load_the_model() {
    let dir = tempfile::tempdir().unwrap();
    // z = sin(x)/x * sin(y)/y on an 11 x 11 grid (Jang's sinc).
    let mut csv = String::from("a,b,z\n");
    let sinc = |v: f64| if v == 0.0 { 1.0 } else { v.sin() / v };
    for i in 0..11 {
        for j in 0..11 {
            let (x, y) = (-10.0 + 2.0 * i as f64, -10.0 + 2.0 * j as f64);
            csv.push_str(&format!("{x},{y},{}\n", sinc(x) * sinc(y)));
        }
    }
    let data = dir.path().join("sinc.csv");
    std::fs::write(&data, csv).unwrap();
    let mut a = app();
    press(&mut a, 't');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("t opens the data-set prompt")
    };
    p.text = data.display().to_string();
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal);
    assert!(a.job.is_some(), "{:?}", a.message);
    drain(&mut a);
    let t = a.training.as_ref().unwrap();
    assert_eq!(t.status, TrainStatus::Done, "{:?}", a.message);
    assert_eq!(t.history.len(), model::EPOCHS);
    assert!(t.history.iter().all(|e| e.rmse_check.is_some()));
    assert_ne!(
        a.next_nav,
        NavigatorKind::Anfis,
        "a 2-input model cannot drive"
    );
    let view = model::mf_view(a.model.as_ref().unwrap(), None);
    assert_eq!(view.inputs.len(), 2);
    assert_eq!(view.inputs[0].name, "a");

    let saved = dir.path().join("models").join("m.ron");
    press(&mut a, 'w');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("w opens the save prompt")
    };
    p.text = saved.display().to_string();
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal, "{:?}", a.message);
    assert!(saved.exists());
    a.model = None;
    press(&mut a, 'l');
    code(&mut a, KeyCode::Enter); // the prompt offers the path just saved
    assert_eq!(a.mode, Mode::Normal);
    assert!(a.model.is_some());
}

#[test]
fn the_anfis_navigator_needs_a_model_and_runs_with_one() {
    let mut a = app();
    // Without a model the cycle skips anfis.
    let mut seen = Vec::new();
    for _ in 0..NavigatorKind::ALL.len() * 2 {
        press(&mut a, 'n');
        seen.push(a.next_nav);
    }
    assert!(!seen.contains(&NavigatorKind::Anfis), "{seen:?}");
    // A grid model over the six OSL inputs (untrained: consequents 0) drives the robot.
    let names: Vec<String> = ["u_x", "u_y", "rho", "x", "y", "psi"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    let ranges = [
        [-1.0, 1.0],
        [-1.0, 1.0],
        [0.0, 10.0],
        [0.0, 100.0],
        [-50.0, 50.0],
        [-3.2, 3.2],
    ];
    let m = crate::anfis::Model::grid(
        &names,
        &ranges,
        &[2; 6],
        crate::anfis::MfKind::Gauss,
        "psi_c",
        [-3.2, 3.2],
    )
    .unwrap();
    a.set_model(m);
    assert_eq!(
        a.next_nav,
        NavigatorKind::Anfis,
        "a new model is chosen to drive"
    );
    press(&mut a, 'r');
    assert_eq!(a.nav, NavigatorKind::Anfis, "{:?}", a.message);
    assert_eq!(a.episode.navigator().name(), "anfis");
    a.advance(20);
    assert_eq!(a.episode.trace().len(), 20);
    // Training data cannot come from the anfis navigator itself.
    press(&mut a, 't');
    code(&mut a, KeyCode::Enter);
    assert!(
        matches!(&a.mode, Mode::Prompt(p) if p.error.as_deref().is_some_and(|e| e.contains("instructor")))
    );
}

#[test]
fn a_bad_data_set_fails_the_training_with_its_name() {
    let mut a = app();
    press(&mut a, 't');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("prompt expected")
    };
    p.text = "no/such/data.csv".into();
    code(&mut a, KeyCode::Enter);
    drain(&mut a);
    match &a.training.as_ref().unwrap().status {
        TrainStatus::Failed(e) => assert!(e.contains("no/such/data.csv"), "{e}"),
        s => panic!("expected a failure, got {s:?}"),
    }
    press(&mut a, 'w');
    assert_eq!(a.message.as_deref(), Some("no model to save"));
}

#[test]
fn the_clock_turns_wall_time_into_steps() {
    use crate::tui::run::{SIM_BUDGET, advance_by_clock};
    let mut a = app();
    while a.clock.label() != "x1" {
        press(&mut a, '-');
    }
    assert!(advance_by_clock(&mut a, 1.0, SIM_BUDGET));
    assert_eq!(a.episode.trace().len(), 10, "1 s at x1 with dt = 0.1 s");
    press(&mut a, ' ');
    assert!(
        !advance_by_clock(&mut a, 1.0, SIM_BUDGET),
        "paused: nothing moves"
    );
    press(&mut a, ' ');
    while a.clock.label() != "max" {
        press(&mut a, '+');
    }
    let before = a.episode.trace().len();
    advance_by_clock(&mut a, 0.0, std::time::Duration::from_millis(5));
    assert!(
        a.episode.trace().len() > before,
        "max steps as far as the budget allows"
    );
}

#[test]
fn the_mouse_wheel_sets_the_speed_and_a_click_pauses() {
    use crate::tui::input::handle_mouse;
    use crossterm::event::{KeyModifiers, MouseButton, MouseEvent, MouseEventKind};
    let ev = |kind| MouseEvent {
        kind,
        column: 10,
        row: 5,
        modifiers: KeyModifiers::NONE,
    };
    let mut a = app();
    let before = a.clock.label();
    handle_mouse(&mut a, &ev(MouseEventKind::ScrollUp));
    assert_ne!(a.clock.label(), before);
    handle_mouse(&mut a, &ev(MouseEventKind::ScrollDown));
    assert_eq!(a.clock.label(), before);
    handle_mouse(&mut a, &ev(MouseEventKind::Down(MouseButton::Left)));
    assert!(a.paused);
    press(&mut a, '?');
    handle_mouse(&mut a, &ev(MouseEventKind::Down(MouseButton::Left)));
    assert!(a.paused, "the mouse does nothing over the help");
}
