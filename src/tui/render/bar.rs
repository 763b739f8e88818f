//! The bottom command bar, generated from the keymap (the mode's own keys in forms and prompts).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::Widget;

use crate::tui::app::{App, Mode};
use crate::tui::keymap::Action;
use crate::tui::theme::Theme;

/// The bar's items that fit in `width` columns, whole.
pub fn spans<'a>(app: &App, theme: &Theme, width: u16) -> Vec<Span<'a>> {
    let pairs = |v: &[(&str, &str)]| -> Vec<(String, String)> {
        v.iter()
            .map(|(k, l)| (k.to_string(), l.to_string()))
            .collect()
    };
    let items: Vec<(String, String)> = match &app.mode {
        Mode::Normal | Mode::Help { .. } | Mode::Log { .. } => Action::BAR
            .iter()
            .filter_map(|&a| {
                let k = app.keymap().keys(a).first()?;
                Some((k.to_string(), a.label().to_string()))
            })
            .collect(),
        Mode::Form(_) => pairs(&[
            ("enter", "apply"),
            ("up/down", "move"),
            ("pgup/pgdn", "group"),
            ("esc", "cancel"),
        ]),
        Mode::Prompt(_) => pairs(&[
            ("enter", "ok"),
            ("tab", "complete"),
            ("ctrl-u", "clear"),
            ("esc", "cancel"),
        ]),
        Mode::TrainSetup(_) => pairs(&[
            ("enter", "start"),
            ("up/down", "move"),
            ("left/right", "choose"),
            ("esc", "cancel"),
        ]),
        Mode::CancelTrain => pairs(&[("d", "discard"), ("k", "keep best"), ("esc", "go on")]),
        Mode::QuitSave => vec![
            ("s".into(), "save and quit".into()),
            (
                app.keymap().keys_text(Action::Quit),
                "quit, not saved".into(),
            ),
            ("esc".into(), "stay".into()),
        ],
        Mode::Watch(_) | Mode::Replay(_) => pairs(&[("q/esc", "back")]),
    };
    let mut out = Vec::new();
    let mut used = 0usize;
    for (k, label) in items {
        let (key, text) = (format!(" {k} "), format!("{label} "));
        used += key.chars().count() + text.chars().count();
        if used > width as usize {
            break;
        }
        out.push(Span::styled(key, theme.key));
        out.push(Span::styled(text, theme.label));
    }
    out
}

pub fn render(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
    Line::from(spans(app, theme, area.width)).render(area, buf);
}
