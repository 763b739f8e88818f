//! Key presses to state changes: in normal mode through the keymap; the help and the message
//! log scroll; forms, prompts and dialogs edit text through `LineEdit`. Plain functions on
//! [`App`].

use crossterm::event::{KeyCode, MouseEvent, MouseEventKind};

use super::app::{App, Mode};
use super::keymap::{Action, Key};
use super::prompt::Submit;
use super::replay_screen::KeyDid;

/// New scroll position after a scrolling key (`None`: not one).
fn scrolled(scroll: usize, key: Key) -> Option<usize> {
    Some(match key.code {
        KeyCode::Up | KeyCode::Char('k') => scroll.saturating_sub(1),
        KeyCode::Down | KeyCode::Char('j') => scroll + 1,
        KeyCode::PageUp => scroll.saturating_sub(10),
        KeyCode::PageDown | KeyCode::Char(' ') => scroll + 10,
        KeyCode::Home => 0,
        KeyCode::End => usize::MAX,
        _ => return None,
    })
}

fn cancelled(key: Key) -> bool {
    key.code == KeyCode::Esc || (key.ctrl && key.code == KeyCode::Char('c'))
}

/// Whether a key closes the view it is pressed in (help, the log, a zoom) rather than quit:
/// a quit key without ctrl (`q`). A ctrl quit key (`ctrl-c`) quits from anywhere.
fn closes_view(key: Key, action: Option<Action>) -> bool {
    action == Some(Action::Quit) && !key.ctrl
}

/// Handles one key press.
pub fn handle_key(app: &mut App, key: Key) {
    let action = app.keymap().action(key);
    let max = app.view().scroll_max();
    match &mut app.mode {
        Mode::Normal => match action {
            _ if app.view().zoomed() && closes_view(key, action) => app.view_mut().set_zoom(false),
            Some(a) => app.apply(a),
            None if key.code == KeyCode::Esc && app.view().zoomed() => {
                app.view_mut().set_zoom(false)
            }
            None => {}
        },
        Mode::Help { scroll } | Mode::Log { scroll } => {
            if let Some(s) = scrolled((*scroll).min(max), key) {
                *scroll = s.min(max);
            } else if action == Some(Action::Quit) && !closes_view(key, action) {
                app.apply(Action::Quit);
            } else if action == Some(Action::MessageLog) && matches!(app.mode, Mode::Help { .. }) {
                app.apply(Action::MessageLog);
            } else {
                app.mode = Mode::Normal;
            }
        }
        Mode::Form(form) => match key.code {
            _ if cancelled(key) => app.mode = Mode::Normal,
            KeyCode::Enter => app.finish_form(),
            KeyCode::Tab | KeyCode::Down => form.next(),
            KeyCode::BackTab | KeyCode::Up => form.prev(),
            KeyCode::PageDown => form.jump_group(true),
            KeyCode::PageUp => form.jump_group(false),
            _ => {
                if let Some(e) = form.selected_edit() {
                    e.handle(key);
                }
            }
        },
        Mode::Prompt(prompt) => match key.code {
            _ if cancelled(key) => app.mode = Mode::Normal,
            KeyCode::Enter => {
                let purpose = prompt.purpose;
                if let Submit::Go(path) = prompt.submit() {
                    app.finish_prompt(purpose, path);
                }
            }
            _ => {
                prompt.handle(key);
            }
        },
        Mode::TrainSetup(setup) => match key.code {
            _ if cancelled(key) => {
                let setup = setup.clone();
                app.training_mut().remember(setup);
                app.mode = Mode::Normal;
            }
            KeyCode::Enter => app.finish_train_setup(),
            _ => {
                setup.handle(key);
                app.refresh_train_preview();
            }
        },
        Mode::QuitSave => match key.code {
            KeyCode::Char('s') => {
                app.request_quit(true);
            }
            _ if action == Some(Action::Quit) => app.apply(Action::Quit),
            _ => app.mode = Mode::Normal,
        },
        Mode::CancelTrain => match key.code {
            KeyCode::Char('d') => app.cancel_training(false),
            KeyCode::Char('k') => app.cancel_training(true),
            _ => app.mode = Mode::Normal,
        },
        Mode::Watch(_) => match key.code {
            KeyCode::Char('q') | KeyCode::Esc => app.mode = Mode::Normal,
            _ if action == Some(Action::Quit) => app.apply(Action::Quit),
            _ if action == Some(Action::Suspend) => app.apply(Action::Suspend),
            _ => {}
        },
        // ctrl-c quits the dashboard from here too; q and esc go back to it.
        Mode::Replay(p) => match key.code {
            KeyCode::Char('c') if key.ctrl => app.apply(Action::Quit),
            _ => match p.key(key) {
                KeyDid::Close => app.mode = Mode::Normal,
                KeyDid::Suspend => app.apply(Action::Suspend),
                KeyDid::Handled => {}
            },
        },
    }
}

/// Handles one mouse report (only with `--mouse`): the wheel changes the speed, a click runs
/// or pauses; outside normal mode the mouse does nothing.
pub fn handle_mouse(app: &mut App, ev: &MouseEvent) {
    if app.mode != Mode::Normal {
        return;
    }
    match ev.kind {
        MouseEventKind::ScrollUp => app.apply(Action::SpeedUp),
        MouseEventKind::ScrollDown => app.apply(Action::SpeedDown),
        MouseEventKind::Down(_) => app.apply(Action::Pause),
        _ => {}
    }
}
