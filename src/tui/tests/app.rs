//! State-transition tests of the dashboard without a terminal: keys through the keymap, the
//! clock, resets and seeds, episode statistics, panels and zoom, messages, the preset form and
//! file, the keymap override file, the mouse.

use crate::experiment::NavigatorKind;
use crate::tui::app::{App, Mode, Panel, next_kind};
use crate::tui::episodes::next_seed;
use crate::tui::form::SEED_LIMIT;
use crate::tui::input::handle_key;
use crate::tui::keymap::{Action, Key, KeyCode, Keymap};
use crate::tui::model::train_seed;

use super::common::{app, code, preset_with, press, six_input_model};

#[test]
fn advancing_moves_the_clock_and_the_robot() {
    let mut a = app();
    assert_eq!(a.episode().get().world().time_s(), 0.0);
    assert_eq!(a.advance(50), 50);
    assert!((a.episode().get().world().time_s() - 5.0).abs() < 1e-9);
    assert_eq!(a.episode().get().trace().len(), 50);
    assert!(a.episode().get().last().is_some());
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
    assert!(a.episode().paused(), "single step pauses");
    assert_eq!(a.episode().get().trace().len(), 1);
    let before = a.episode().clock().label();
    press(&mut a, '+');
    assert_ne!(a.episode().clock().label(), before);
    for _ in 0..20 {
        press(&mut a, '+');
    }
    assert_eq!(a.episode().clock().label(), "max");
    for _ in 0..20 {
        press(&mut a, '-');
    }
    assert_eq!(a.episode().clock().label(), "x0.25");
}

#[test]
fn reset_and_new_seed() {
    let mut a = app();
    a.advance(30);
    press(&mut a, 'r');
    assert_eq!(a.episode().get().world().time_s(), 0.0);
    assert_eq!(a.episode().seed(), 1);
    press(&mut a, 's');
    assert_eq!(a.episode().seed(), 2);
    assert_eq!(a.episode().get().trace().len(), 0);
}

#[test]
fn navigator_choice_cycles_over_all_kinds() {
    let mut a = app();
    let first = a.episode().nav();
    press(&mut a, 'n');
    assert_eq!(a.episode().next_nav(), next_kind(first));
    assert_eq!(
        a.episode().nav(),
        first,
        "n only chooses; the next reset switches"
    );
    assert!(a.message().unwrap_or("").contains("next navigator"));
    press(&mut a, 'r');
    assert_eq!(a.episode().nav(), a.episode().next_nav());
    let mut k = first;
    for _ in 0..NavigatorKind::ALL.len() {
        k = next_kind(k);
    }
    assert_eq!(k, first, "cycling visits every kind and comes back");
    press(&mut a, 'N');
    assert_eq!(a.episode().nav(), next_kind(next_kind(first)));
}

#[test]
fn ended_episodes_are_counted_per_preset_and_navigator() {
    let mut a = App::new(preset_with(20.0, 2.0), Keymap::default()).unwrap();
    a.preset_mut().rename("short".into());
    a.advance(25);
    assert_eq!(a.stats().records().len(), 1);
    assert_eq!(a.episode().seed(), 2);
    assert_eq!(a.episode().last_result().map(|r| r.seed), Some(1));
    a.episode_mut().choose(NavigatorKind::Moth);
    a.reset();
    a.advance(25);
    let s = a.stats().summary();
    assert_eq!(s.len(), 2, "one row per navigator");
    assert_eq!(
        (s[0].navigator.as_str(), s[1].navigator.as_str()),
        ("zigzag", "moth")
    );
    assert!(s.iter().all(|r| r.preset == "short" && r.episodes == 1));
    assert!(s[0].success_ci_high > s[0].success_ci_low);
    a.episode_mut().set_auto_next(false);
    a.advance(100);
    assert!(
        a.episode().paused(),
        "without auto, an ended episode pauses"
    );
    let n = a.stats().records().len();
    a.advance(100);
    assert_eq!(
        a.stats().records().len(),
        n,
        "an ended episode is counted once"
    );
    // Exported as `eval --csv` writes them.
    let dir = tempfile::tempdir().unwrap();
    let csv = dir.path().join("presets").join("eps.csv");
    a.set_root(dir.path().to_path_buf());
    press(&mut a, 'c');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("c opens the export prompt")
    };
    p.set_text(&csv.display().to_string());
    code(&mut a, KeyCode::Enter);
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("preset,navigator,start_x"), "{text}");
    assert_eq!(text.lines().count(), n + 1);
}

#[test]
fn the_anfis_navigator_is_counted_per_model() {
    let mut a = App::new(preset_with(20.0, 2.0), Keymap::default()).unwrap();
    for name in ["models/a.ron", "models/b.ron"] {
        a.take_model(six_input_model(), name.into(), None);
        a.reset();
        a.advance(21);
    }
    let navs: Vec<&str> = a
        .stats()
        .summary()
        .iter()
        .map(|s| s.navigator.as_str())
        .collect();
    assert_eq!(navs, ["anfis:a.ron", "anfis:b.ron"]);
}

#[test]
fn dashboard_seeds_and_training_seeds_never_meet() {
    assert_eq!(next_seed(SEED_LIMIT - 1), 0);
    for s in [0, 1, 7, SEED_LIMIT - 1] {
        assert!(next_seed(s) < SEED_LIMIT);
        for k in [0, 1, 499] {
            assert!(train_seed(s, k) >= SEED_LIMIT, "{s} {k}");
        }
    }
    assert_ne!(train_seed(1, 0), train_seed(1, 1));
}

#[test]
fn help_scrolls_and_closes() {
    let mut a = app();
    press(&mut a, '?');
    assert_eq!(a.mode, Mode::Help { scroll: 0 });
    a.view().set_scroll_max(5);
    code(&mut a, KeyCode::Down);
    code(&mut a, KeyCode::End);
    assert_eq!(
        a.mode,
        Mode::Help { scroll: 5 },
        "clamped to what was drawn"
    );
    press(&mut a, 'z');
    assert_eq!(a.mode, Mode::Normal);
    press(&mut a, '?');
    press(&mut a, 'q');
    assert_eq!(a.mode, Mode::Normal, "q closes the help");
    assert!(!a.quit(), "q in the help does not quit (tests/close.rs)");
}

#[test]
fn panels_take_turns_and_zoom() {
    let mut a = app();
    assert_eq!(
        (a.view().focus(), a.view().lower()),
        (Panel::Mfs, Panel::Mfs)
    );
    code(&mut a, KeyCode::Tab);
    assert_eq!(
        (a.view().focus(), a.view().lower()),
        (Panel::Training, Panel::Training)
    );
    for _ in 0..3 {
        code(&mut a, KeyCode::Tab);
    }
    assert_eq!(a.view().focus(), Panel::Field);
    assert_eq!(
        a.view().lower(),
        Panel::Series,
        "the lower panels remember the last one"
    );
    code(&mut a, KeyCode::BackTab);
    assert_eq!(a.view().focus(), Panel::Series);
    press(&mut a, 'z');
    assert!(a.view().zoomed());
    code(&mut a, KeyCode::Esc);
    assert!(!a.view().zoomed(), "esc unzooms");
}

#[test]
fn toggles_say_what_they_did_and_the_log_keeps_it() {
    let mut a = app();
    press(&mut a, 'a');
    assert!(!a.episode().auto_next());
    assert!(a.message().unwrap_or("").contains("auto: off"));
    press(&mut a, 'm');
    assert!(
        a.message()
            .unwrap_or("")
            .contains("only the bayes navigator")
    );
    press(&mut a, 'L');
    assert!(matches!(a.mode, Mode::Log { .. }));
    assert_eq!(a.messages().iter().count(), 2);
    press(&mut a, 'x');
    assert_eq!(
        a.mode,
        Mode::Normal,
        "a key other than a scroll key closes the log"
    );
    press(&mut a, 'x');
    assert!(a.message().unwrap_or("").contains("no training"));
}

#[test]
fn loading_a_model_reports_errors_in_the_prompt() {
    let mut a = app();
    press(&mut a, 'l');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("prompt expected")
    };
    p.set_text("models/does-not-exist.ron");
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
fn the_anfis_navigator_needs_a_model_that_drives() {
    let mut a = app();
    let mut seen = Vec::new();
    for _ in 0..NavigatorKind::ALL.len() * 2 {
        press(&mut a, 'n');
        seen.push(a.episode().next_nav());
    }
    assert!(!seen.contains(&NavigatorKind::Anfis), "{seen:?}");
    a.set_model(six_input_model());
    assert_eq!(
        a.episode().next_nav(),
        NavigatorKind::Anfis,
        "a new model is chosen"
    );
    press(&mut a, 'r');
    assert_eq!(a.episode().nav(), NavigatorKind::Anfis, "{:?}", a.message());
    assert_eq!(a.episode().get().navigator().name(), "anfis");
    a.advance(20);
    assert_eq!(a.episode().get().trace().len(), 20);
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
    let e = Keymap::load(std::path::Path::new("/dev/zero"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("not a regular file"), "{e}");
}

#[test]
fn the_clock_turns_wall_time_into_steps() {
    use crate::tui::run::{SIM_BUDGET, advance_by_clock};
    let mut a = app();
    while a.episode().clock().label() != "x1" {
        press(&mut a, '-');
    }
    // (A budget no loaded machine runs out of: this is about steps owed, not the budget.)
    assert!(advance_by_clock(
        &mut a,
        1.0,
        std::time::Duration::from_secs(10)
    ));
    assert_eq!(
        a.episode().get().trace().len(),
        10,
        "1 s at x1 with dt = 0.1 s"
    );
    press(&mut a, ' ');
    assert!(
        !advance_by_clock(&mut a, 1.0, SIM_BUDGET),
        "paused: nothing moves"
    );
    press(&mut a, ' ');
    while a.episode().clock().label() != "max" {
        press(&mut a, '+');
    }
    let before = a.episode().get().trace().len();
    advance_by_clock(&mut a, 0.0, std::time::Duration::from_millis(5));
    assert!(
        a.episode().get().trace().len() > before,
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
    let before = a.episode().clock().label();
    handle_mouse(&mut a, &ev(MouseEventKind::ScrollUp));
    assert_ne!(a.episode().clock().label(), before);
    handle_mouse(&mut a, &ev(MouseEventKind::ScrollDown));
    assert_eq!(a.episode().clock().label(), before);
    handle_mouse(&mut a, &ev(MouseEventKind::Down(MouseButton::Left)));
    assert!(a.episode().paused());
    press(&mut a, '?');
    handle_mouse(&mut a, &ev(MouseEventKind::Down(MouseButton::Left)));
    assert!(a.episode().paused(), "the mouse does nothing over the help");
}

#[test]
fn ctrl_z_asks_the_loop_to_suspend() {
    let mut a = app();
    handle_key(&mut a, Key::ctrl('z'));
    assert!(a.take_suspend());
}

#[test]
fn the_watch_view_opens_from_the_dashboard_and_q_goes_back() {
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("rmse.csv");
    std::fs::write(&log, "epoch,rmse_train,rmse_check,step\n1,0.5,,0.01\n").unwrap();
    let mut a = app();
    press(&mut a, 'v');
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("v opens the prompt")
    };
    p.set_text(&log.display().to_string());
    code(&mut a, KeyCode::Enter);
    let Mode::Watch(v) = &a.mode else {
        panic!("enter opens the view, got {:?}", a.mode)
    };
    assert_eq!(v.rows().len(), 1);
    press(&mut a, 'q');
    assert_eq!(a.mode, Mode::Normal);
    assert!(!a.quit(), "q leaves the view, not the dashboard");
}
