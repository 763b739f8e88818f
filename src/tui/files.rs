//! What each file prompt does once a path is submitted (saves through `save.rs`: a replaced
//! file is kept as a numbered backup; reads capped through `read.rs`); default save paths are
//! fresh names in `models/` and `presets/`, never an existing (or shipped) file. Errors stay
//! in the prompt.

use std::path::{Path, PathBuf};

use super::app::{App, Mode};
use super::error::{Refusal, TuiError};
use super::messages::Level;
use super::model;
use super::prompt::{Prompt, Purpose};
use super::save;
use crate::base::read::{MAX_SMALL_FILE, read_text};
use crate::experiment::Preset;

/// `dir/stem.ext`, or `dir/stem-2.ext`, `-3`, ... : the first that does not exist.
pub fn fresh_path(dir: &Path, stem: &str, ext: &str) -> PathBuf {
    let first = dir.join(format!("{stem}.{ext}"));
    if !first.exists() {
        return first;
    }
    (2..10_000)
        .map(|k| dir.join(format!("{stem}-{k}.{ext}")))
        .find(|p| !p.exists())
        .unwrap_or(first)
}

/// Writes the preset atomically (its folder exists: `save::write_file` makes it).
pub fn save_preset(preset: &Preset, path: &Path) -> Result<(), TuiError> {
    crate::base::write_atomic_bytes(path, preset.to_ron().as_bytes()).map_err(|source| {
        TuiError::File {
            path: path.to_path_buf(),
            cause: source,
        }
    })
}

/// Reads and checks a preset file (capped, regular files only).
pub fn load_preset(path: &Path) -> Result<crate::base::Checked<Preset>, TuiError> {
    let text = read_text(path, MAX_SMALL_FILE).map_err(|source| TuiError::Read {
        path: path.to_path_buf(),
        cause: source,
    })?;
    Ok(Preset::parse(&text, &path.display().to_string())?)
}

impl App {
    /// The path a prompt offers first: the file in use for loading, a fresh name for saving.
    fn default_path(&self, purpose: Purpose) -> PathBuf {
        match purpose {
            Purpose::LoadModel => self
                .model()
                .path()
                .map_or_else(|| PathBuf::from("models/"), Path::to_path_buf),
            Purpose::SaveModel => fresh_path(Path::new("models"), &self.model().stem(), "ron"),
            Purpose::OpenPreset => PathBuf::from("presets/"),
            Purpose::SavePreset => fresh_path(Path::new("presets"), "custom", "ron"),
            Purpose::ExportStats => fresh_path(Path::new("presets"), "dashboard-episodes", "csv"),
            Purpose::Watch => PathBuf::new(),
            Purpose::Race => PathBuf::from(self.race_line()),
        }
    }

    /// Opens the file prompt for `purpose`.
    pub fn open_prompt(&mut self, purpose: Purpose) {
        let default = self.default_path(purpose);
        let mut prompt = Prompt::new(purpose, &default);
        prompt.root = self.root().to_path_buf();
        self.mode = Mode::Prompt(prompt);
    }

    /// Writes the file of a save prompt (see `save::write_file`); what the message line says.
    fn save_to(&self, purpose: Purpose, path: &Path) -> Result<String, TuiError> {
        // A relative path is in the dashboard's folder (`.` but in tests).
        let path = &self.root().join(path);
        let (what, kept) = match purpose {
            Purpose::SavePreset => (
                "preset saved".to_string(),
                save::write_file(path, |p| save_preset(self.preset().get(), p))?,
            ),
            Purpose::SaveModel => {
                let m = self.model().get().ok_or(Refusal::NoModel)?;
                (
                    "model saved".into(),
                    save::write_file(path, |p| model::save(m, p))?,
                )
            }
            _ => {
                let kept = save::write_file(path, |p| {
                    self.stats().export(p).map_err(|source| TuiError::File {
                        path: p.to_path_buf(),
                        cause: source,
                    })
                })?;
                (
                    format!("{} episodes exported", self.stats().records().len()),
                    kept,
                )
            }
        };
        Ok(save::saved_text(&what, kept.as_deref()))
    }

    /// Carries out a submitted prompt. Errors stay in the prompt; success closes it.
    pub fn finish_prompt(&mut self, purpose: Purpose, path: PathBuf) {
        let result = match purpose {
            Purpose::SavePreset | Purpose::SaveModel | Purpose::ExportStats => {
                self.save_to(purpose, &path)
            }
            Purpose::LoadModel => {
                // `builtin:NAME.ron`: the built-in copy of a shipped model, no file behind it.
                let builtin = super::builtin::name_in(&path);
                let loaded = match &builtin {
                    Some(n) => super::builtin::model_named(n),
                    None => model::load(&path),
                };
                loaded.map(|m| {
                    let (name, file) = match &builtin {
                        Some(n) => (format!("{}{n}.ron", super::builtin::PREFIX), None),
                        None => (path.display().to_string(), Some(path.clone())),
                    };
                    match self.take_model(m, name, file) {
                        None => "model loaded".to_string(),
                        Some(why) => format!("model loaded; {why}"),
                    }
                })
            }
            Purpose::OpenPreset => self.open_preset(&path),
            Purpose::Watch => {
                self.mode = Mode::Watch(Box::new(super::watch::WatchView::new(&path, None)));
                return;
            }
            Purpose::Race => match self.set_race(&path.to_string_lossy()) {
                Ok(done) => {
                    self.mode = Mode::Normal;
                    self.say(Level::Info, done);
                    return;
                }
                Err(e) => Err(Refusal::CannotRun(e).into()),
            },
        };
        match result {
            Ok(done) => {
                if purpose == Purpose::SaveModel {
                    self.model_mut().saved(Some(path.clone()));
                }
                self.mode = Mode::Normal;
                self.say(Level::Info, format!("{}: {done}", path.display()));
            }
            Err(e) => {
                if let Mode::Prompt(p) = &mut self.mode {
                    p.error = Some(e.to_string());
                    p.clear_asks();
                }
            }
        }
    }

    /// Opens another preset: read, checked, its cost checked, then applied. `builtin:NAME.ron`
    /// is the built-in copy of a shipped preset (no file behind it).
    fn open_preset(&mut self, path: &Path) -> Result<String, TuiError> {
        let builtin = super::builtin::name_in(path);
        let (preset, name) = match &builtin {
            Some(n) => (
                super::builtin::preset_named(n)?,
                format!("{}{n}.ron", super::builtin::PREFIX),
            ),
            None => (
                load_preset(path)?,
                path.file_name().map_or_else(
                    || path.display().to_string(),
                    |n| n.to_string_lossy().into_owned(),
                ),
            ),
        };
        let seed = preset.episode.seed;
        self.switch_preset(preset, name, seed)
            .map_err(Refusal::CannotRun)?;
        let file = builtin.is_none().then(|| path.to_path_buf());
        self.preset_mut().set_path(file);
        Ok("preset opened".into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fresh_paths_skip_existing_files() {
        let dir = tempfile::tempdir().unwrap();
        std::fs::write(dir.path().join("p.ron"), "12345").unwrap();
        assert_eq!(
            fresh_path(dir.path(), "p", "ron"),
            dir.path().join("p-2.ron")
        );
        assert_eq!(fresh_path(dir.path(), "q", "ron"), dir.path().join("q.ron"));
    }
}
