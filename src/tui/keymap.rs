//! The one keymap: the dashboard's actions, their default keys, and the RON override file.
//! The help overlay, the command bar and `docs/dashboard.md` are all generated from it.
//!
//! Override file (RON): a map from action name to the keys that trigger it, replacing that
//! action's defaults, e.g. `{ "quit": ["q", "ctrl-c"], "pause": ["p", "space"] }`. Key names:
//! a single character, `space`, `enter`, `esc`, `tab`, `backtab`, `backspace`, `up`, `down`,
//! `left`, `right`, `home`, `end`, `pageup`, `pagedown`, `f1`..`f12`, optionally prefixed by
//! `ctrl-` or `alt-`.

use std::collections::BTreeMap;
use std::fmt;
use std::path::Path;

pub use crossterm::event::KeyCode;
use crossterm::event::{KeyEvent, KeyModifiers};

/// Everything a key can ask the dashboard to do outside a form or prompt.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Action {
    Quit,
    Help,
    Pause,
    Step,
    SpeedDown,
    SpeedUp,
    Reset,
    NewSeed,
    NextNavigator,
    SwitchNavigator,
    ToggleMap,
    ToggleAuto,
    Train,
    CancelTrain,
    SaveModel,
    LoadModel,
    EditPreset,
    SavePreset,
}

impl Action {
    pub const ALL: [Action; 18] = [
        Action::Quit,
        Action::Help,
        Action::Pause,
        Action::Step,
        Action::SpeedDown,
        Action::SpeedUp,
        Action::Reset,
        Action::NewSeed,
        Action::NextNavigator,
        Action::SwitchNavigator,
        Action::ToggleMap,
        Action::ToggleAuto,
        Action::Train,
        Action::CancelTrain,
        Action::SaveModel,
        Action::LoadModel,
        Action::EditPreset,
        Action::SavePreset,
    ];

    /// The name used in the override file.
    pub fn name(self) -> &'static str {
        match self {
            Action::Quit => "quit",
            Action::Help => "help",
            Action::Pause => "pause",
            Action::Step => "step",
            Action::SpeedDown => "speed_down",
            Action::SpeedUp => "speed_up",
            Action::Reset => "reset",
            Action::NewSeed => "new_seed",
            Action::NextNavigator => "next_navigator",
            Action::SwitchNavigator => "switch_navigator",
            Action::ToggleMap => "toggle_map",
            Action::ToggleAuto => "toggle_auto",
            Action::Train => "train",
            Action::CancelTrain => "cancel_train",
            Action::SaveModel => "save_model",
            Action::LoadModel => "load_model",
            Action::EditPreset => "edit_preset",
            Action::SavePreset => "save_preset",
        }
    }

    /// One-word label for the command bar.
    pub fn label(self) -> &'static str {
        match self {
            Action::Quit => "quit",
            Action::Help => "help",
            Action::Pause => "run/pause",
            Action::Step => "step",
            Action::SpeedDown => "slower",
            Action::SpeedUp => "faster",
            Action::Reset => "reset",
            Action::NewSeed => "seed",
            Action::NextNavigator => "nav",
            Action::SwitchNavigator => "nav now",
            Action::ToggleMap => "map",
            Action::ToggleAuto => "auto",
            Action::Train => "train",
            Action::CancelTrain => "cancel",
            Action::SaveModel => "save model",
            Action::LoadModel => "load model",
            Action::EditPreset => "preset",
            Action::SavePreset => "save preset",
        }
    }

    /// What the action does, for the help overlay and the docs.
    pub fn describe(self) -> &'static str {
        match self {
            Action::Quit => "Quit (the terminal is restored)",
            Action::Help => "Show or hide this help",
            Action::Pause => "Pause or run the simulation",
            Action::Step => "Advance one control step (pauses)",
            Action::SpeedDown => "Slower: x100 .. x0.25 real time",
            Action::SpeedUp => "Faster: x0.25 .. x100, then as fast as possible",
            Action::Reset => "Restart the episode (same seed, chosen navigator)",
            Action::NewSeed => "Restart the episode with the next seed",
            Action::NextNavigator => "Choose the next navigator (used from the next reset)",
            Action::SwitchNavigator => "Switch to the next navigator now (restarts the episode)",
            Action::ToggleMap => "Show or hide the Bayesian probability map",
            Action::ToggleAuto => "Start the next episode by itself when one ends",
            Action::Train => "Start background ANFIS training",
            Action::CancelTrain => "Cancel the training in progress",
            Action::SaveModel => "Save the current ANFIS model (file prompt, models/)",
            Action::LoadModel => "Load an ANFIS model (file prompt, models/)",
            Action::EditPreset => "Edit the preset's main parameters and apply them",
            Action::SavePreset => "Save the preset (file prompt, presets/)",
        }
    }

    /// Whether the action is shown in the bottom command bar (all are in the help).
    pub fn in_bar(self) -> bool {
        matches!(
            self,
            Action::Quit
                | Action::Help
                | Action::Pause
                | Action::Step
                | Action::SpeedDown
                | Action::SpeedUp
                | Action::Reset
                | Action::NewSeed
                | Action::NextNavigator
                | Action::ToggleMap
                | Action::Train
                | Action::EditPreset
        )
    }

    pub fn from_name(name: &str) -> Option<Action> {
        Self::ALL.into_iter().find(|a| a.name() == name)
    }
}

/// A key with its modifiers (only ctrl and alt matter; shift is in the character).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Key {
    pub code: KeyCode,
    pub ctrl: bool,
    pub alt: bool,
}

impl Key {
    pub const fn plain(code: KeyCode) -> Self {
        Self {
            code,
            ctrl: false,
            alt: false,
        }
    }
    pub const fn ch(c: char) -> Self {
        Self::plain(KeyCode::Char(c))
    }
    pub const fn ctrl(c: char) -> Self {
        Self {
            code: KeyCode::Char(c),
            ctrl: true,
            alt: false,
        }
    }

    pub fn from_event(ev: &KeyEvent) -> Self {
        let code = match ev.code {
            KeyCode::Char(c) if ev.modifiers.contains(KeyModifiers::CONTROL) => {
                KeyCode::Char(c.to_ascii_lowercase())
            }
            c => c,
        };
        Self {
            code,
            ctrl: ev.modifiers.contains(KeyModifiers::CONTROL),
            alt: ev.modifiers.contains(KeyModifiers::ALT),
        }
    }

    /// Parses a key name (see the module doc).
    pub fn parse(s: &str) -> Result<Key, UnknownKey> {
        let mut rest = s;
        let (mut ctrl, mut alt) = (false, false);
        loop {
            let lower = rest.to_ascii_lowercase();
            if lower.starts_with("ctrl-") && rest.len() > 5 {
                ctrl = true;
                rest = &rest[5..];
            } else if lower.starts_with("alt-") && rest.len() > 4 {
                alt = true;
                rest = &rest[4..];
            } else {
                break;
            }
        }
        let mut chars = rest.chars();
        let code = match (chars.next(), chars.next()) {
            (Some(c), None) => KeyCode::Char(if ctrl { c.to_ascii_lowercase() } else { c }),
            _ => match rest.to_ascii_lowercase().as_str() {
                "space" => KeyCode::Char(' '),
                "enter" => KeyCode::Enter,
                "esc" => KeyCode::Esc,
                "tab" => KeyCode::Tab,
                "backtab" => KeyCode::BackTab,
                "backspace" => KeyCode::Backspace,
                "up" => KeyCode::Up,
                "down" => KeyCode::Down,
                "left" => KeyCode::Left,
                "right" => KeyCode::Right,
                "home" => KeyCode::Home,
                "end" => KeyCode::End,
                "pageup" => KeyCode::PageUp,
                "pagedown" => KeyCode::PageDown,
                f if f.starts_with('f') => match f[1..].parse::<u8>() {
                    Ok(n @ 1..=12) => KeyCode::F(n),
                    _ => return Err(UnknownKey(s.to_string())),
                },
                _ => return Err(UnknownKey(s.to_string())),
            },
        };
        Ok(Key { code, ctrl, alt })
    }
}

impl fmt::Display for Key {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.ctrl {
            f.write_str("ctrl-")?;
        }
        if self.alt {
            f.write_str("alt-")?;
        }
        match self.code {
            KeyCode::Char(' ') => f.write_str("space"),
            KeyCode::Char(c) => write!(f, "{c}"),
            KeyCode::Enter => f.write_str("enter"),
            KeyCode::Esc => f.write_str("esc"),
            KeyCode::Tab => f.write_str("tab"),
            KeyCode::BackTab => f.write_str("backtab"),
            KeyCode::Backspace => f.write_str("backspace"),
            KeyCode::Up => f.write_str("up"),
            KeyCode::Down => f.write_str("down"),
            KeyCode::Left => f.write_str("left"),
            KeyCode::Right => f.write_str("right"),
            KeyCode::Home => f.write_str("home"),
            KeyCode::End => f.write_str("end"),
            KeyCode::PageUp => f.write_str("pageup"),
            KeyCode::PageDown => f.write_str("pagedown"),
            KeyCode::F(n) => write!(f, "f{n}"),
            other => write!(f, "{other:?}"),
        }
    }
}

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
        Action::ToggleMap => vec![Key::ch('m')],
        Action::ToggleAuto => vec![Key::ch('a')],
        Action::Train => vec![Key::ch('t')],
        Action::CancelTrain => vec![Key::ch('x')],
        Action::SaveModel => vec![Key::ch('w')],
        Action::LoadModel => vec![Key::ch('l')],
        Action::EditPreset => vec![Key::ch('e')],
        Action::SavePreset => vec![Key::ch('W')],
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
        let src = std::fs::read_to_string(path).map_err(|e| KeymapError {
            file: file.clone(),
            message: format!("cannot read the keymap: {e}"),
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

/// A key name that is not a key.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown key `{0}`")]
pub struct UnknownKey(pub String);
