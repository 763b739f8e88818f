//! What a quit key does outside the main view: `q` closes the help, the message log and a
//! zoomed panel (as it leaves the watch view); only the main view quits, and a ctrl quit key
//! (`ctrl-c`) quits from every view.

use crate::tui::app::{App, Mode};
use crate::tui::input::handle_key;
use crate::tui::keymap::{Key, KeyCode, Keymap};

use super::common::{app, code, preset, press};

#[test]
fn q_closes_the_help_and_a_second_q_quits() {
    let mut a = app();
    press(&mut a, '?');
    assert!(matches!(a.mode, Mode::Help { .. }));
    press(&mut a, 'q');
    assert_eq!(a.mode, Mode::Normal, "q closes the help");
    assert!(!a.quit(), "q in the help does not quit");
    press(&mut a, 'q');
    assert!(a.quit(), "q in the main view quits");
}

#[test]
fn q_closes_the_message_log() {
    let mut a = app();
    press(&mut a, 'L');
    assert!(matches!(a.mode, Mode::Log { .. }));
    press(&mut a, 'q');
    assert_eq!(a.mode, Mode::Normal, "q closes the log");
    assert!(!a.quit(), "q in the log does not quit");
}

#[test]
fn q_unzooms_a_zoomed_panel_then_quits() {
    let mut a = app();
    press(&mut a, 'z');
    assert!(a.view().zoomed());
    press(&mut a, 'q');
    assert!(!a.view().zoomed(), "q goes back from the zoom");
    assert!(!a.quit(), "q in a zoom does not quit");
    press(&mut a, 'q');
    assert!(a.quit());
}

#[test]
fn esc_and_z_still_unzoom() {
    let mut a = app();
    press(&mut a, 'z');
    code(&mut a, KeyCode::Esc);
    assert!(!a.view().zoomed(), "esc goes back");
    press(&mut a, 'z');
    press(&mut a, 'z');
    assert!(!a.view().zoomed(), "z goes back");
    assert!(!a.quit());
}

#[test]
fn ctrl_c_quits_from_the_help_the_log_and_a_zoom() {
    for open in ['?', 'L', 'z'] {
        let mut a = app();
        press(&mut a, open);
        handle_key(&mut a, Key::ctrl('c'));
        assert!(a.quit(), "ctrl-c quits from the view of {open}");
    }
}

#[test]
fn a_quit_key_of_ones_own_closes_the_help() {
    let km = Keymap::with_overrides(r#"{ "quit": ["Q", "ctrl-q"] }"#, "k.ron").expect("keymap");
    let mut a = App::new(preset(), km).expect("app");
    press(&mut a, '?');
    press(&mut a, 'q');
    assert_eq!(
        a.mode,
        Mode::Normal,
        "q is no quit key now: it closes as any key"
    );
    press(&mut a, '?');
    press(&mut a, 'Q');
    assert_eq!(a.mode, Mode::Normal, "Q closes the help");
    assert!(!a.quit());
    press(&mut a, 'z');
    press(&mut a, 'Q');
    assert!(!a.view().zoomed() && !a.quit(), "Q goes back from the zoom");
    handle_key(&mut a, Key::ctrl('q'));
    assert!(a.quit(), "the ctrl quit key quits");
}
