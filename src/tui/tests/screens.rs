//! Every panel and mode at 80 x 24, the classic SSH size, as insta snapshots (fixed seed and
//! steps, synthetic training curves, so the screens are deterministic); and the promises the
//! issue makes of that size, checked on the text: the training panel shows its RMSE, curve and
//! "done", messages are seen whole, hidden rows are said, the help's last line is reachable.

use crate::anfis::EpochReport;
use crate::tui::app::{App, Mode, Panel, TrainStatus, Training};
use crate::tui::input::handle_key;
use crate::tui::keymap::{Key, KeyCode};
use crate::tui::messages::Level;
use crate::tui::theme::Marker;
use crate::tui::train_setup::Row;
use crate::tui::watch::WatchView;

use super::common::{preset_with, six_input_model};
use super::render::{app, screen};

fn at80(a: &App) -> String {
    screen(a, 80, 24, Marker::Braille, true)
}

fn history(n: usize, of: usize) -> Vec<EpochReport> {
    (1..=n)
        .map(|e| EpochReport {
            epoch: e,
            epochs: of,
            // A curve that flattens in the fourth digit, as real runs do near their end.
            rmse_train: 0.3518 + 0.02 * (-(e as f64) / 8.0).exp(),
            rmse_check: Some(
                0.3612 + 0.02 * (-(e as f64) / 9.0).exp() + 1e-4 * (e as f64 - 25.0).abs(),
            ),
            step: 0.01,
            seconds: 0.25,
        })
        .collect()
}

/// The app with the six-input model and a training run `n` epochs into `of`.
fn training_app(n: usize, of: usize, status: TrainStatus) -> App {
    let mut a = app(300);
    a.take_model(six_input_model(), "grid.ron".into(), None);
    a.training_mut().show(Training {
        history: history(n, of),
        status,
        elapsed_s: 0.25 * n as f64,
        rows: Some((4512, 1504)),
        ..Training::default()
    });
    a
}

#[test]
fn s80x24_model_panel_says_which_model_and_hides_nothing_unsaid() {
    let mut a = app(300);
    a.take_model(six_input_model(), "grid.ron".into(), None);
    let s = at80(&a);
    assert!(s.contains("MFs · grid.ron"), "{s}");
    assert!(s.contains("psi"), "all six inputs are listed:\n{s}");
    insta::assert_snapshot!(s);
    a.view_mut().set_zoom(true);
    insta::assert_snapshot!("s80x24_model_zoomed", at80(&a));
}

#[test]
fn s80x24_training_panel_shows_a_loaded_models_stored_curve_before_any_run() {
    let mut a = app(300);
    let shipped = crate::experiment::builtin::model("fu-anfis").unwrap();
    let meta = shipped
        .training
        .clone()
        .expect("the shipped model stores its training");
    a.take_model(shipped, "fu-anfis.ron".into(), None);
    a.view_mut().focus_on(Panel::Training);
    let s = at80(&a);
    let best = meta.rmse_train[meta.best_epoch - 1];
    for want in [
        format!("stored: {} epochs, {}", meta.epochs_run, meta.method),
        format!("best epoch {} · train {best:.4}", meta.best_epoch),
        format!("epoch {}", meta.rmse_train.len()),
    ] {
        assert!(s.contains(&want), "{want}:\n{s}");
    }
    assert!(!s.contains("no training yet"), "{s}");
}

#[test]
fn s80x24_training_running_shows_rmse_curve_rate_and_eta() {
    let mut a = training_app(30, 100, TrainStatus::Running);
    a.training_mut().set_snapshot(six_input_model());
    a.view_mut().focus_on(Panel::Training);
    let s = at80(&a);
    for want in [
        "epoch 30/100 · running",
        "ep/s",
        "ETA",
        "train 0.35",
        "check 0.36",
        "┆best@",
    ] {
        assert!(s.contains(want), "{want}:\n{s}");
    }
    insta::assert_snapshot!(s);
    a.view_mut().set_zoom(true);
    let z = at80(&a);
    assert!(z.contains("rows 4512 train, 1504 check"), "{z}");
    insta::assert_snapshot!("s80x24_training_zoomed", z);
}

#[test]
fn s80x24_training_done() {
    let mut a = training_app(100, 100, TrainStatus::Done);
    a.view_mut().focus_on(Panel::Training);
    let s = at80(&a);
    assert!(s.contains("epoch 100/100 · done"), "{s}");
    insta::assert_snapshot!(s);
}

#[test]
fn s80x24_statistics_and_concentration() {
    let mut a = App::new(preset_with(60.0, 3.0), Default::default()).unwrap();
    a.preset_mut().rename("default.ron".into());
    a.advance(95);
    a.episode_mut().set_paused(true);
    assert!(a.stats().records().len() >= 3);
    a.view_mut().focus_on(Panel::Stats);
    let s = at80(&a);
    assert!(
        s.contains("│default.ron ") && s.contains("│zigzag   0/3 0 0-56    -   0"),
        "{s}"
    );
    insta::assert_snapshot!(s);
    a.view_mut().focus_on(Panel::Series);
    let s = at80(&a);
    assert!(s.contains("rho(t) · last") && s.contains("thr 0.1"), "{s}");
    insta::assert_snapshot!("s80x24_concentration", s);
}

#[test]
fn s80x24_zoomed_field_and_status() {
    let mut a = app(300);
    a.view_mut().set_zoom(true);
    a.view_mut().focus_on(Panel::Field);
    insta::assert_snapshot!("s80x24_field_zoomed", at80(&a));
    a.view_mut().focus_on(Panel::Status);
    insta::assert_snapshot!("s80x24_status_zoomed", at80(&a));
}

#[test]
fn s80x24_a_long_message_is_seen_whole_and_the_log_keeps_all() {
    let mut a = app(100);
    let long = "models/x.ron: shown in the MF panel, but it cannot drive the anfis navigator, \
                which needs the six OSL inputs (the model has 2 inputs (a, b); the ANFIS navigator \
                needs 6: u_x, u_y, rho, x, y, psi)";
    a.say(Level::Warn, long);
    let s = at80(&a);
    // The message rows, wrapped at words, hold the whole message.
    let flat = s.split_whitespace().collect::<Vec<_>>().join(" ");
    assert!(flat.contains("needs 6: u_x, u_y, rho, x, y, psi)"), "{s}");
    insta::assert_snapshot!(s);
    for k in 0..30 {
        a.say(Level::Info, format!("message {k}"));
    }
    handle_key(&mut a, Key::ch('L'));
    let s = at80(&a);
    assert!(s.contains("message 29"), "opens at the newest:\n{s}");
    insta::assert_snapshot!("s80x24_message_log", s);
}

#[test]
fn s80x24_help_scrolls_to_its_last_line() {
    let mut a = app(100);
    handle_key(&mut a, Key::ch('?'));
    let top = at80(&a);
    assert!(
        top.contains("↓") && top.contains("more"),
        "says it hides rows:\n{top}"
    );
    handle_key(&mut a, Key::plain(KeyCode::End));
    let s = at80(&a);
    assert!(
        s.contains("Watch view (v): q or esc goes back"),
        "the last line:\n{s}"
    );
    insta::assert_snapshot!(s);
}

#[test]
fn s80x24_preset_form_with_an_error() {
    let mut a = app(100);
    handle_key(&mut a, Key::ch('e'));
    let Mode::Form(f) = &mut a.mode else {
        panic!("e opens the form")
    };
    assert!(f.select_path("noise.zeta"));
    f.set_selected_text("-1");
    handle_key(&mut a, Key::plain(KeyCode::Enter));
    let s = at80(&a);
    assert!(s.contains("!") && s.contains("noise.zeta"), "{s}");
    insta::assert_snapshot!(s);
}

#[test]
fn s80x24_training_dialog() {
    let mut a = app(100);
    handle_key(&mut a, Key::ch('t'));
    let s = at80(&a);
    assert!(
        s.contains("train an ANFIS model") && s.contains("searches per start"),
        "{s}"
    );
    insta::assert_snapshot!(s);
    let Mode::TrainSetup(t) = &mut a.mode else {
        panic!("t opens the dialog")
    };
    t.set_choice(Row::Data, "CSV file");
    t.set_choice(Row::Checking, "CSV file");
    t.set_text(Row::CsvFile, "data/fused.csv");
    handle_key(&mut a, Key::plain(KeyCode::Enter));
    insta::assert_snapshot!("s80x24_training_dialog_csv_errors", at80(&a));
    // The clustered starts: fcm shows its clusters row and counts them as rules; subclust
    // its radius row, its rules found by clustering.
    let Mode::TrainSetup(t) = &mut a.mode else {
        panic!("the dialog stays open")
    };
    t.set_choice(Row::Data, "generate now");
    t.set_choice(Row::Checking, "split");
    t.set_choice(Row::Genfis, "fcm");
    t.set_text(Row::Clusters, "3");
    t.errors.clear();
    a.refresh_train_preview();
    let s = at80(&a);
    assert!(
        s.contains("clusters (rules)") && !s.contains("MFs per input"),
        "{s}"
    );
    insta::assert_snapshot!("s80x24_training_dialog_fcm", s);
    let Mode::TrainSetup(t) = &mut a.mode else {
        panic!("the dialog stays open")
    };
    t.set_choice(Row::Genfis, "subclust");
    a.refresh_train_preview();
    let s = at80(&a);
    assert!(
        s.contains("cluster radius") && s.contains("found by clustering"),
        "{s}"
    );
    insta::assert_snapshot!("s80x24_training_dialog_subclust", s);
}

#[test]
fn s80x24_cancel_dialog_and_prompt() {
    let mut a = training_app(12, 100, TrainStatus::Running);
    a.mode = Mode::CancelTrain;
    let s = at80(&a);
    assert!(s.contains("keep the best model so far (epoch 12"), "{s}");
    insta::assert_snapshot!(s);
    a.mode = Mode::Normal;
    handle_key(&mut a, Key::ch('o'));
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("o opens the prompt")
    };
    p.set_text("presets/paper-te");
    p.handle(Key::plain(KeyCode::Tab));
    let s = at80(&a);
    assert!(
        s.contains("paper-test1.ron") && s.contains("paper-test5.ron"),
        "{s}"
    );
    insta::assert_snapshot!("s80x24_prompt_completion", s);
}

#[test]
fn s80x24_quit_question_and_a_save_outside_asked_first() {
    let mut a = training_app(12, 100, TrainStatus::Done);
    a.model_mut().mark_unsaved_run();
    handle_key(&mut a, Key::ch('q'));
    let s = at80(&a);
    assert!(
        s.contains("q / ctrl-c  quit without saving") && s.contains("models/autosave-N.ron"),
        "{s}"
    );
    insta::assert_snapshot!(s);
    handle_key(&mut a, Key::plain(KeyCode::Esc));
    handle_key(&mut a, Key::ch('W'));
    let Mode::Prompt(p) = &mut a.mode else {
        panic!("W opens the prompt")
    };
    p.set_text("/no-such-folder/p.ron");
    handle_key(&mut a, Key::plain(KeyCode::Enter));
    let s = at80(&a);
    assert!(
        s.contains("/no-such-folder/p.ron is outside models/"),
        "{s}"
    );
    assert!(s.contains("creating /no-such-folder"), "{s}");
    insta::assert_snapshot!("s80x24_prompt_outside", s);
}

#[test]
fn s80x24_watch_view_with_a_partial_and_a_malformed_line() {
    let dir = tempfile::tempdir().unwrap();
    let log = dir.path().join("rmse.csv");
    let mut text = String::from("epoch,rmse_train,rmse_check,step\n");
    for r in history(40, 500) {
        text.push_str(&format!(
            "{},{},{},{}\n",
            r.epoch,
            r.rmse_train,
            r.rmse_check.unwrap_or_default(),
            r.step
        ));
    }
    text.push_str("41,oops,,0.01\n42,0.35");
    std::fs::write(&log, text).unwrap();
    let mut a = app(10);
    a.mode = Mode::Watch(Box::new(WatchView::new(&log, Some(500))));
    let s = at80(&a).replace(&dir.path().display().to_string(), "/tmp/.tmpXXXXXX");
    for want in [
        "40 epochs",
        "partial last line",
        "1 malformed line",
        "'oops'",
        "epoch 40/500",
    ] {
        assert!(s.contains(want), "{want}:\n{s}");
    }
    insta::assert_snapshot!(s);
}

#[test]
fn s80x24_no_colour_block_marker() {
    let mut a = training_app(30, 100, TrainStatus::Running);
    a.view_mut().focus_on(Panel::Training);
    insta::assert_snapshot!(screen(&a, 80, 24, Marker::Block, false));
}
