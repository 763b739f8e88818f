//! The small file prompt: a path typed into one line, with a default folder, and a second
//! Enter to confirm before a file is overwritten. Plain state; the app decides what to do
//! with the path.

use std::path::{Path, PathBuf};

/// What the prompt is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Purpose {
    SaveModel,
    LoadModel,
    SavePreset,
    /// A CSV data set to train on; empty = generate one now from the current instructor.
    TrainData,
}

impl Purpose {
    pub fn title(self) -> &'static str {
        match self {
            Purpose::SaveModel => "save the model to",
            Purpose::LoadModel => "load a model from",
            Purpose::SavePreset => "save the preset to",
            Purpose::TrainData => {
                "train on a CSV data set (empty: generate one now from the navigator)"
            }
        }
    }
    fn writes(self) -> bool {
        matches!(self, Purpose::SaveModel | Purpose::SavePreset)
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Prompt {
    pub purpose: Purpose,
    pub text: String,
    /// Set after the first Enter on an existing file: the next Enter overwrites it.
    pub confirm: bool,
    pub error: Option<String>,
}

/// What Enter did.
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
    pub fn new(purpose: Purpose, default: &Path) -> Self {
        Self {
            purpose,
            text: default.display().to_string(),
            confirm: false,
            error: None,
        }
    }

    pub fn type_char(&mut self, c: char) {
        if !c.is_control() && self.text.len() < 400 {
            self.text.push(c);
        }
        self.confirm = false;
    }
    pub fn backspace(&mut self) {
        self.text.pop();
        self.confirm = false;
    }

    pub fn submit(&mut self) -> Submit {
        let path = PathBuf::from(self.text.trim());
        if path.as_os_str().is_empty() && self.purpose != Purpose::TrainData {
            self.error = Some("type a file name".into());
            return Submit::Invalid;
        }
        if self.purpose.writes() && path.exists() && !self.confirm {
            self.confirm = true;
            return Submit::Confirm;
        }
        Submit::Go(path)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overwrite_needs_a_second_enter() {
        let dir = tempfile::tempdir().unwrap();
        let file = dir.path().join("m.ron");
        std::fs::write(&file, "x").unwrap();
        let mut p = Prompt::new(Purpose::SaveModel, &file);
        assert_eq!(p.submit(), Submit::Confirm);
        assert_eq!(p.submit(), Submit::Go(file.clone()));
        let mut p = Prompt::new(Purpose::LoadModel, &file);
        assert_eq!(p.submit(), Submit::Go(file));
        p.text.clear();
        assert_eq!(p.submit(), Submit::Invalid);
    }
}
