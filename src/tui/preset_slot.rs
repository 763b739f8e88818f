//! The dashboard's preset and what is known of it: the checked preset every episode is built
//! on, the name titles and statistics give it (`default.ron`, `default.ron*2` once edited),
//! the file it came from, and how many form edits were applied. Changed only through its
//! methods.

use std::path::{Path, PathBuf};

use crate::base::Checked;
use crate::experiment::Preset;

/// The preset in use.
pub struct PresetSlot {
    preset: Checked<Preset>,
    name: String,
    /// `None`: built in.
    path: Option<PathBuf>,
    /// Form applies so far (each edited preset is a new group in the statistics).
    edits: usize,
}

impl PresetSlot {
    /// `preset`, named `preset`, from no file, not edited.
    pub fn new(preset: Checked<Preset>) -> Self {
        Self {
            preset,
            name: "preset".into(),
            path: None,
            edits: 0,
        }
    }
    /// The preset.
    pub fn get(&self) -> &Checked<Preset> {
        &self.preset
    }
    /// Its name in titles and statistics.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The file it came from (`None`: built in).
    pub fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }

    /// Puts `preset` in place, returning the one it replaces (name and file unchanged).
    pub fn swap(&mut self, preset: Checked<Preset>) -> Checked<Preset> {
        std::mem::replace(&mut self.preset, preset)
    }
    /// Names it.
    pub fn rename(&mut self, name: String) {
        self.name = name;
    }
    /// The file it came from.
    pub fn set_path(&mut self, path: Option<PathBuf>) {
        self.path = path;
    }
    /// The name the next form edit gets: the name without earlier edits' `*N`, then `*N+1`.
    pub fn next_edit_name(&self) -> String {
        let base = self.name.split('*').next().unwrap_or("preset");
        format!("{base}*{}", self.edits + 1)
    }
    /// A form edit was applied.
    pub fn count_edit(&mut self) {
        self.edits += 1;
    }
}
