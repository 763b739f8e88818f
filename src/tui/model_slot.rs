//! The dashboard's model and what is known of it: the ANFIS model shown in the MF panel and
//! driving the anfis navigator, the name titles show, the file it came from or was saved to,
//! and whether it is a training run's model not saved yet (what quitting or a signal
//! autosaves). Changed only through its methods, so the four stay consistent.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::builtin::MODEL_NAME;
use super::model::Model;

/// The model in use, if any.
#[derive(Default)]
pub struct ModelSlot {
    model: Option<Arc<Model>>,
    /// Its name in titles (`models/fu-anfis.ron`, `builtin:fu-anfis.ron`).
    name: Option<String>,
    path: Option<PathBuf>,
    /// A training run's model (finished or cancelled, kept) that has not been saved.
    unsaved_run: bool,
}

impl ModelSlot {
    /// The model.
    pub fn get(&self) -> Option<&Arc<Model>> {
        self.model.as_ref()
    }
    /// Its name in titles.
    pub fn name(&self) -> Option<&str> {
        self.name.as_deref()
    }
    /// The file it came from or was saved to.
    pub fn path(&self) -> Option<&Path> {
        self.path.as_deref()
    }
    /// Whether it is a training run's model not saved yet.
    pub fn unsaved_run(&self) -> bool {
        self.unsaved_run
    }

    /// Takes `m`, named `name`, from `path` (`None`: built in or just trained): not a
    /// training run's until [`ModelSlot::mark_unsaved_run`].
    pub fn set(&mut self, m: Arc<Model>, name: String, path: Option<PathBuf>) {
        self.model = Some(m);
        self.name = Some(name);
        self.path = path;
        self.unsaved_run = false;
    }
    /// The model is a training run's, not saved yet.
    pub fn mark_unsaved_run(&mut self) {
        self.unsaved_run = true;
    }
    /// The model was saved to `path` (an autosave: `None`, the name and file kept).
    pub fn saved(&mut self, path: Option<PathBuf>) {
        if let Some(p) = path {
            self.name = Some(p.display().to_string());
            self.path = Some(p);
        }
        self.unsaved_run = false;
    }

    /// The stem a saved copy of the model is named after.
    pub fn stem(&self) -> String {
        match (&self.path, &self.name) {
            (Some(p), _) => p
                .file_stem()
                .map_or("model".into(), |s| s.to_string_lossy().into_owned()),
            (None, Some(n)) if n == MODEL_NAME => "fu-anfis".into(),
            _ => "trained".into(),
        }
    }
}
