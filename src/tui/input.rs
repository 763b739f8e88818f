//! Key presses to state changes: in normal and help mode through the keymap, in the form and
//! the file prompt as text editing. Plain functions on [`App`].

use crossterm::event::{KeyCode, MouseEvent, MouseEventKind};

use super::app::{App, Mode};
use super::keymap::{Action, Key};
use super::prompt::Submit;

/// Handles one key press.
pub fn handle_key(app: &mut App, key: Key) {
    match &mut app.mode {
        Mode::Normal => {
            if let Some(action) = app.keymap.action(key) {
                app.message = None;
                app.apply(action);
            }
        }
        Mode::Help => match app.keymap.action(key) {
            Some(Action::Quit) => app.apply(Action::Quit),
            _ => app.mode = Mode::Normal,
        },
        Mode::Form(form) => match key.code {
            KeyCode::Esc => app.mode = Mode::Normal,
            KeyCode::Enter => app.finish_form(),
            KeyCode::Tab | KeyCode::Down => form.next(),
            KeyCode::BackTab | KeyCode::Up => form.prev(),
            KeyCode::Backspace => form.backspace(),
            KeyCode::Char(c) if !key.ctrl && !key.alt => form.type_char(c),
            KeyCode::Char('c') if key.ctrl => app.mode = Mode::Normal,
            _ => {}
        },
        Mode::Prompt(prompt) => match key.code {
            KeyCode::Esc => app.mode = Mode::Normal,
            KeyCode::Enter => {
                let purpose = prompt.purpose;
                if let Submit::Go(path) = prompt.submit() {
                    app.finish_prompt(purpose, path);
                }
            }
            KeyCode::Backspace => prompt.backspace(),
            KeyCode::Char(c) if !key.ctrl && !key.alt => prompt.type_char(c),
            KeyCode::Char('c') if key.ctrl => app.mode = Mode::Normal,
            _ => {}
        },
    }
}

/// Handles one mouse report (only with `--mouse`): the wheel changes the speed, a click runs
/// or pauses; in a form, a prompt or the help, the mouse does nothing.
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
