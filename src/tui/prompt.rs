//! The file prompt: a path typed into one line (cursor keys, home/end, ctrl-u, tab completion),
//! with a default path, and a second Enter to confirm a save outside `models/` and `presets/`
//! (`save.rs` tells where a path lands) and another before a file is replaced (it is kept as
//! a numbered backup). Plain state; `files.rs` decides what a submitted path does.

use std::path::{Path, PathBuf};

use super::complete::complete;
use super::keys::{Key, KeyCode};
use super::lineedit::LineEdit;
use super::save::{Place, place};

/// What the prompt is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Purpose {
    SaveModel,
    LoadModel,
    SavePreset,
    OpenPreset,
    ExportStats,
    Watch,
    /// Who races beside the episode (not a path: navigator names or model files).
    Race,
}

impl Purpose {
    /// The prompt's title.
    pub fn title(self) -> &'static str {
        match self {
            Purpose::SaveModel => "save the model to",
            Purpose::LoadModel => "load a model from",
            Purpose::SavePreset => "save the preset to",
            Purpose::OpenPreset => "open the preset",
            Purpose::ExportStats => "export the episodes (CSV) to",
            Purpose::Watch => "watch the training log (train --log)",
            Purpose::Race => "race beside the episode (1-3 of moth bayes ... or model files)",
        }
    }
    fn writes(self) -> bool {
        matches!(
            self,
            Purpose::SaveModel | Purpose::SavePreset | Purpose::ExportStats
        )
    }
}

/// What a save asks the user to confirm with a second Enter.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Ask {
    /// The path lands outside `models/` and `presets/` (where, and the folder it creates).
    Outside(Place),
    /// The file exists: it is replaced, its previous version kept as a backup.
    Overwrite,
}

/// The prompt's state.
#[derive(Debug, Clone, PartialEq)]
pub struct Prompt {
    pub purpose: Purpose,
    pub edit: LineEdit,
    /// The folder saves are confined to the `models/` and `presets/` of (`.`).
    pub root: PathBuf,
    /// The question the last Enter asked: the next Enter confirms it.
    pub asked: Option<Ask>,
    /// The questions confirmed for the text as it is (an edit clears them).
    confirmed: Vec<Ask>,
    pub error: Option<String>,
    /// Names that matched the last tab, when several did.
    pub candidates: Vec<String>,
}

/// What a key did.
#[derive(Debug, Clone, PartialEq)]
pub enum Submit {
    /// Asking for confirmation first.
    Confirm,
    /// Go ahead with this path.
    Go(PathBuf),
    /// Nothing to do (empty path, with the error set).
    Invalid,
}

impl Prompt {
    /// A prompt for `purpose` holding `default`.
    pub fn new(purpose: Purpose, default: &Path) -> Self {
        Self {
            purpose,
            edit: LineEdit::new(&default.display().to_string()),
            root: PathBuf::from("."),
            asked: None,
            confirmed: Vec::new(),
            error: None,
            candidates: Vec::new(),
        }
    }

    /// The text typed.
    #[cfg(test)]
    pub fn text(&self) -> String {
        self.edit.text()
    }
    /// Replaces the text.
    #[cfg(test)]
    pub fn set_text(&mut self, text: &str) {
        self.edit.set(text);
        self.clear_asks();
    }

    /// Forgets what was asked and confirmed (the text changed, or the write failed).
    pub fn clear_asks(&mut self) {
        self.asked = None;
        self.confirmed.clear();
    }

    /// What writing `path` needs confirmed, in the order asked.
    fn asks(&self, path: &Path) -> Vec<Ask> {
        let mut asks = Vec::new();
        if !self.purpose.writes() {
            return asks;
        }
        let at = place(&self.root, path);
        if at != Place::Inside {
            asks.push(Ask::Outside(at));
        }
        if std::fs::symlink_metadata(self.root.join(path)).is_ok() {
            asks.push(Ask::Overwrite);
        }
        asks
    }

    /// An editing key or tab; false when the key is not the prompt's.
    pub fn handle(&mut self, key: Key) -> bool {
        if key.code == KeyCode::Tab && !key.ctrl {
            let c = complete(&self.edit.text());
            self.edit.set(&c.text);
            self.candidates = c.candidates;
        } else if self.edit.handle(key) {
            self.candidates.clear();
        } else {
            return false;
        }
        self.clear_asks();
        true
    }

    /// Enter.
    pub fn submit(&mut self) -> Submit {
        let path = PathBuf::from(self.edit.text().trim());
        // An empty race line ends the race.
        if path.as_os_str().is_empty() && self.purpose == Purpose::Race {
            return Submit::Go(path);
        }
        if path.as_os_str().is_empty() {
            self.error = Some("type a file name".into());
            return Submit::Invalid;
        }
        if let Some(a) = self.asked.take() {
            self.confirmed.push(a);
        }
        let next = self
            .asks(&path)
            .into_iter()
            .find(|a| !self.confirmed.contains(a));
        match next {
            Some(a) => {
                self.asked = Some(a);
                Submit::Confirm
            }
            None => Submit::Go(path),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overwrite_needs_a_second_enter() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::create_dir(dir.path().join("models")).unwrap();
        let file = dir.path().join("models/m.ron");
        std::fs::write(&file, "x").unwrap();
        let mut p = Prompt::new(Purpose::SaveModel, &file);
        p.root = dir.path().to_path_buf();
        assert_eq!(p.submit(), Submit::Confirm);
        assert_eq!(p.asked, Some(Ask::Overwrite));
        assert_eq!(p.submit(), Submit::Go(file.clone()));
        let mut p = Prompt::new(Purpose::LoadModel, &file);
        assert_eq!(p.submit(), Submit::Go(file));
        p.set_text("");
        assert_eq!(p.submit(), Submit::Invalid);
    }

    #[test]
    fn tab_completes_the_path() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("only.ron"), "").unwrap();
        let mut p = Prompt::new(Purpose::LoadModel, &dir.path().join("on"));
        assert!(p.handle(Key::plain(KeyCode::Tab)));
        assert_eq!(p.text(), dir.path().join("only.ron").display().to_string());
    }
}
