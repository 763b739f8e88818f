//! What the file prompts do: their default paths, and saving or loading models and presets
//! or starting training once a path is submitted. Errors stay in the prompt.

use std::path::{Path, PathBuf};

use super::app::{App, Mode};
use super::error::TuiError;
use super::model;
use super::prompt::{Prompt, Purpose};
use crate::experiment::Preset;

impl App {
    pub(super) fn open_prompt(&mut self, purpose: Purpose) {
        let default = match purpose {
            Purpose::SaveModel | Purpose::LoadModel => self
                .model_path
                .clone()
                .unwrap_or_else(|| PathBuf::from("models/fu-anfis.ron")),
            Purpose::SavePreset => PathBuf::from("presets/custom.ron"),
            Purpose::TrainData => PathBuf::new(),
        };
        self.mode = Mode::Prompt(Prompt::new(purpose, &default));
    }

    /// Carries out a submitted prompt. Errors stay in the prompt; success closes it.
    pub fn finish_prompt(&mut self, purpose: Purpose, path: PathBuf) {
        let result = match purpose {
            Purpose::SavePreset => save_preset(&self.preset, &path),
            Purpose::SaveModel => match &self.model {
                Some(m) => model::save(m, &path),
                None => Err(TuiError::Refused("no model to save".into())),
            },
            Purpose::LoadModel => model::load(&path).map(|m| {
                self.set_model(m);
            }),
            Purpose::TrainData => {
                let data = (!path.as_os_str().is_empty()).then_some(path.as_path());
                match model::start_training(data, &self.preset, self.nav, self.seed) {
                    Ok(job) => {
                        self.mode = Mode::Normal;
                        self.begin_job(job);
                        return;
                    }
                    Err(e) => Err(e),
                }
            }
        };
        match result {
            Ok(()) => {
                self.message = Some(format!("{}: {}", path.display(), done_word(purpose)));
                if matches!(purpose, Purpose::SaveModel | Purpose::LoadModel) {
                    self.model_path = Some(path);
                }
                self.mode = Mode::Normal;
            }
            Err(e) => {
                if let Mode::Prompt(p) = &mut self.mode {
                    p.error = Some(e.to_string());
                    p.confirm = false;
                }
            }
        }
    }
}

fn done_word(p: Purpose) -> &'static str {
    match p {
        Purpose::SaveModel => "model saved",
        Purpose::LoadModel => "model loaded",
        Purpose::SavePreset => "preset saved",
        Purpose::TrainData => "training started",
    }
}

/// Writes the preset atomically, creating its folder.
pub fn save_preset(preset: &Preset, path: &Path) -> Result<(), TuiError> {
    model::make_parent(path)?;
    crate::base::write_atomic_bytes(path, preset.to_ron().as_bytes()).map_err(|source| {
        TuiError::File {
            path: path.to_path_buf(),
            source,
        }
    })
}
