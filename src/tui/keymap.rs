//! The one keymap: each action's keys (defaults below), and the RON override file. The help
//! overlay, the command bar and `docs/dashboard.md` are all generated from it.
//!
//! Override file (RON): a map from action name to the keys that trigger it, replacing that
//! action's defaults, e.g. `{ "quit": ["q", "ctrl-c"], "pause": ["p", "space"] }`. Key names:
//! a single character, `space`, `enter`, `esc`, `tab`, `backtab`, `backspace`, `up`, `down`,
//! `left`, `right`, `home`, `end`, `pageup`, `pagedown`, `f1`..`f12`, optionally prefixed by
//! `ctrl-` or `alt-`.

use std::collections::BTreeMap;
use std::path::Path;

pub use super::action::Action;
pub use super::keys::{Key, KeyCode};

/// Actions and their keys, in [`Action::ALL`] order.
#[derive(Debug, Clone, PartialEq)]
pub struct Keymap {
    bindings: Vec<(Action, Vec<Key>)>,
}

fn default_keys(a: Action) -> Vec<Key> {
    match a {
        Action::Quit => vec![Key::ch('q'), Key::ctrl('c')],
        Action::Help => vec![Key::ch('?'), Key::plain(KeyCode::F(1))],
        Action::Pause => vec![Key::ch(' '), Key::ch('p')],
        Action::Step => vec![Key::ch('.')],
        Action::SpeedDown => vec![Key::ch('-'), Key::ch(',')],
        Action::SpeedUp => vec![Key::ch('+'), Key::ch('=')],
        Action::Reset => vec![Key::ch('r')],
        Action::NewSeed => vec![Key::ch('s')],
        Action::NextNavigator => vec![Key::ch('n')],
        Action::SwitchNavigator => vec![Key::ch('N')],
        Action::Race => vec![Key::ch('R')],
        Action::ToggleMap => vec![Key::ch('m')],
        Action::ToggleAuto => vec![Key::ch('a')],
        Action::FocusNext => vec![Key::plain(KeyCode::Tab)],
        Action::FocusPrev => vec![Key::plain(KeyCode::BackTab)],
        Action::Zoom => vec![Key::ch('z')],
        Action::ScrollUp => vec![Key::plain(KeyCode::Up)],
        Action::ScrollDown => vec![Key::plain(KeyCode::Down)],
        Action::PageUp => vec![Key::plain(KeyCode::PageUp)],
        Action::PageDown => vec![Key::plain(KeyCode::PageDown)],
        Action::MessageLog => vec![Key::ch('L')],
        Action::Train => vec![Key::ch('t')],
        Action::CancelTrain => vec![Key::ch('x')],
        Action::Watch => vec![Key::ch('v')],
        Action::SaveModel => vec![Key::ch('w')],
        Action::LoadModel => vec![Key::ch('l')],
        Action::EditPreset => vec![Key::ch('e')],
        Action::OpenPreset => vec![Key::ch('o')],
        Action::SavePreset => vec![Key::ch('W')],
        Action::ExportStats => vec![Key::ch('c')],
        Action::ExportFrame => vec![Key::ch('f')],
        Action::Suspend => vec![Key::ctrl('z')],
    }
}

impl Default for Keymap {
    fn default() -> Self {
        Self {
            bindings: Action::ALL.iter().map(|&a| (a, default_keys(a))).collect(),
        }
    }
}

impl Keymap {
    /// The action bound to a key press, if any.
    pub fn action(&self, key: Key) -> Option<Action> {
        self.bindings
            .iter()
            .find(|(_, keys)| keys.contains(&key))
            .map(|(a, _)| *a)
    }

    /// The keys bound to `action`.
    pub fn keys(&self, action: Action) -> &[Key] {
        self.bindings
            .iter()
            .find(|(a, _)| *a == action)
            .map_or(&[], |(_, k)| k.as_slice())
    }

    /// The keys of an action as shown to the user: `q / ctrl-c`.
    pub fn keys_text(&self, action: Action) -> String {
        let keys: Vec<String> = self.keys(action).iter().map(|k| k.to_string()).collect();
        keys.join(" / ")
    }

    /// Every action with its keys, in [`Action::ALL`] order.
    pub fn bindings(&self) -> &[(Action, Vec<Key>)] {
        &self.bindings
    }

    /// The defaults with an override text applied; `file` names it in errors.
    pub fn with_overrides(src: &str, file: &str) -> Result<Keymap, KeymapError> {
        let bad = |message: String| KeymapError {
            file: file.to_string(),
            message,
        };
        let map: BTreeMap<String, Vec<String>> =
            ron::from_str(src).map_err(|e| bad(e.to_string()))?;
        let mut km = Keymap::default();
        for (name, keys) in map {
            let action = Action::from_name(&name).ok_or_else(|| {
                let names: Vec<_> = Action::ALL.iter().map(|a| a.name()).collect();
                bad(format!(
                    "unknown action `{name}` (actions: {})",
                    names.join(", ")
                ))
            })?;
            let keys = keys
                .iter()
                .map(|k| Key::parse(k).map_err(|e| bad(format!("action `{name}`: {e}"))))
                .collect::<Result<Vec<_>, _>>()?;
            if let Some(slot) = km.bindings.iter_mut().find(|(a, _)| *a == action) {
                slot.1 = keys;
            }
        }
        if let Some(conflict) = km.conflict() {
            return Err(bad(conflict));
        }
        Ok(km)
    }

    /// Reads an override file.
    pub fn load(path: &Path) -> Result<Keymap, KeymapError> {
        let file = path.display().to_string();
        let src =
            crate::base::read::read_text(path, crate::base::read::MAX_SMALL_FILE).map_err(|e| {
                KeymapError {
                    file: file.clone(),
                    message: format!("cannot read the keymap: {e}"),
                }
            })?;
        Self::with_overrides(&src, &file)
    }

    /// A key bound to two actions, said in words.
    fn conflict(&self) -> Option<String> {
        for (i, (a, keys)) in self.bindings.iter().enumerate() {
            for (b, other) in &self.bindings[i + 1..] {
                if let Some(k) = keys.iter().find(|k| other.contains(k)) {
                    return Some(format!(
                        "key `{k}` is bound to both `{}` and `{}`",
                        a.name(),
                        b.name()
                    ));
                }
            }
        }
        None
    }

    /// The keymap as a Markdown table (docs/dashboard.md is checked against it).
    #[cfg(test)]
    pub fn markdown_table(&self) -> String {
        let mut s = String::from("| keys | action | name in the keymap file |\n|---|---|---|\n");
        for (a, _) in &self.bindings {
            let keys: Vec<String> = self.keys(*a).iter().map(|k| format!("`{k}`")).collect();
            s.push_str(&format!(
                "| {} | {} | `{}` |\n",
                keys.join(" "),
                a.describe(),
                a.name()
            ));
        }
        s
    }
}

/// A keymap file that cannot be used: which file, and what is wrong.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("{file}: {message}")]
pub struct KeymapError {
    /// The file.
    pub file: String,
    /// What is wrong.
    pub message: String,
}
