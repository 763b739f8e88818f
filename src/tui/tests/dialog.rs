//! The training dialog before `enter`: its estimate (rules, parameters, rows, time per epoch
//! and in all), a grid over the engine's limits refused inside the dialog, a confirmation
//! above `train_cost::CONFIRM_S`, its first row and no old errors on reopening, pgup/pgdn
//! by group, and the training panel in view once a run starts.

use crate::tui::app::{Mode, Panel};
use crate::tui::keymap::KeyCode;
use crate::tui::theme::Marker;
use crate::tui::train_setup::{Row, TrainSetup};

use super::common::{app, code, press};
use super::render::screen;

fn setup(a: &crate::tui::app::App) -> &TrainSetup {
    match &a.mode {
        Mode::TrainSetup(s) => s,
        m => panic!("not in the dialog: {m:?}"),
    }
}

fn set(a: &mut crate::tui::app::App, r: Row, text: &str) {
    if let Mode::TrainSetup(s) = &mut a.mode {
        s.set_text(r, text);
    }
    a.refresh_train_preview();
}

#[test]
fn the_estimate_is_shown_before_enter() {
    let mut a = app();
    press(&mut a, 't');
    let s = screen(&a, 80, 24, Marker::Braille, true);
    assert!(
        s.contains("64 rules, 448 + 24 parameters, ~6000 rows"),
        "{s}"
    );
    assert!(
        s.contains("an epoch,") && s.contains("in all (estimated)"),
        "{s}"
    );
}

#[test]
fn ten_mfs_are_refused_inside_the_dialog_which_stays_open() {
    let mut a = app();
    press(&mut a, 't');
    set(&mut a, Row::Mfs, "10");
    let s = screen(&a, 80, 24, Marker::Braille, true);
    assert!(
        s.contains("more than 65536 rules"),
        "shown before enter:\n{s}"
    );
    code(&mut a, KeyCode::Enter);
    assert!(
        matches!(a.mode, Mode::TrainSetup(_)),
        "the dialog stays open"
    );
    assert!(
        setup(&a).errors[0].contains("65536"),
        "{:?}",
        setup(&a).errors
    );
    assert!(!a.training().running());
    set(&mut a, Row::Mfs, "4");
    code(&mut a, KeyCode::Enter);
    assert!(setup(&a).errors[0].contains("28672 consequents"));
}

#[test]
fn a_costly_run_asks_for_a_second_enter() {
    let mut a = app();
    press(&mut a, 't');
    set(&mut a, Row::Mfs, "3");
    set(&mut a, Row::Epochs, "2000");
    code(&mut a, KeyCode::Enter);
    assert!(matches!(a.mode, Mode::TrainSetup(_)));
    assert!(setup(&a).confirm, "asked");
    assert!(
        setup(&a).errors[0].contains("enter again"),
        "{:?}",
        setup(&a).errors
    );
    let s = screen(&a, 80, 24, Marker::Braille, true);
    assert!(
        s.contains("enter again to start it"),
        "the question is whole:\n{s}"
    );
    // An edit withdraws the question.
    code(&mut a, KeyCode::Down);
    assert!(!setup(&a).confirm);
}

#[test]
fn it_reopens_on_its_first_row_without_old_errors_and_pages_by_group() {
    let mut a = app();
    press(&mut a, 't');
    for _ in 0..30 {
        code(&mut a, KeyCode::Down);
    }
    let last = setup(&a).rows().len() - 1;
    assert_eq!(setup(&a).selected, last, "down stops at the last row");
    set(&mut a, Row::Mfs, "10");
    code(&mut a, KeyCode::Enter);
    assert!(!setup(&a).errors.is_empty());
    code(&mut a, KeyCode::Esc);
    press(&mut a, 't');
    assert_eq!(setup(&a).selected, 0, "the first row");
    assert!(setup(&a).errors.is_empty(), "no old errors");
    assert_eq!(setup(&a).text(Row::Mfs), "10", "the set-up itself is kept");
    code(&mut a, KeyCode::PageDown);
    assert_eq!(setup(&a).current(), Row::Checking);
    code(&mut a, KeyCode::PageDown);
    assert_eq!(setup(&a).current(), Row::Genfis, "the rules' group");
    code(&mut a, KeyCode::Down);
    assert_eq!(setup(&a).current(), Row::Mfs, "a grid's MF counts");
    code(&mut a, KeyCode::PageUp);
    assert_eq!(
        setup(&a).current(),
        Row::Genfis,
        "pgup: this group's first row"
    );
    code(&mut a, KeyCode::PageUp);
    assert_eq!(setup(&a).current(), Row::Checking, "then the group before");
}

#[test]
fn starting_brings_the_training_panel_into_view() {
    let mut a = app();
    press(&mut a, 't');
    set(&mut a, Row::Searches, "1");
    set(&mut a, Row::Epochs, "2");
    code(&mut a, KeyCode::Enter);
    assert_eq!(a.mode, Mode::Normal, "{:?}", a.mode);
    assert_eq!(a.view().focus(), Panel::Training);
    a.training_mut().stop();
    super::common::drain(&mut a);
}
