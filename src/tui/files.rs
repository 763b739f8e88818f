//! Files the dashboard reads and writes: every read refuses what is not a regular file (a
//! FIFO would block, `/dev/zero` never ends) and caps the size before reading; default save
//! paths are fresh names in `models/` and `presets/`, never an existing (or shipped) file;
//! and what each file prompt does once a path is submitted (saves through `save.rs`: a
//! replaced file is kept as a numbered backup). Errors stay in the prompt.

use std::io::Read;
use std::path::{Path, PathBuf};

use super::app::{App, Mode};
use super::error::TuiError;
use super::messages::Level;
use super::model;
use super::prompt::{Prompt, Purpose};
use super::save;
use crate::experiment::Preset;

/// Largest preset or keymap file read (bytes).
pub const MAX_SMALL_FILE: u64 = 1 << 20;
/// Largest model file read (bytes): a model of 65536 rules is about 10 MB.
pub const MAX_MODEL_FILE: u64 = 32 << 20;
/// Largest CSV data set read (bytes).
pub const MAX_DATA_FILE: u64 = 512 << 20;

/// Why a file was not read.
#[derive(Debug, thiserror::Error)]
pub enum ReadError {
    /// The path names a FIFO, a device, a socket or a folder.
    #[error("not a regular file ({0}): not read")]
    NotRegular(&'static str),
    /// The file is larger than the cap.
    #[error("{size} bytes, more than the {cap} bytes the dashboard reads")]
    TooLarge {
        /// Its size (bytes).
        size: u64,
        /// The cap (bytes).
        cap: u64,
    },
    /// The file is not UTF-8 text.
    #[error("not UTF-8 text")]
    NotText,
    /// The operating system's error (missing, no permission, ...).
    #[error(transparent)]
    Io(#[from] std::io::Error),
}

fn kind(t: std::fs::FileType) -> &'static str {
    use std::os::unix::fs::FileTypeExt;
    if t.is_dir() {
        "a folder"
    } else if t.is_fifo() {
        "a FIFO"
    } else if t.is_char_device() || t.is_block_device() {
        "a device"
    } else if t.is_socket() {
        "a socket"
    } else {
        "not a file"
    }
}

/// Whether `path` is a regular file of at most `cap` bytes (its size), without opening it.
pub fn check_readable(path: &Path, cap: u64) -> Result<u64, ReadError> {
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        return Err(ReadError::NotRegular(kind(meta.file_type())));
    }
    if meta.len() > cap {
        return Err(ReadError::TooLarge {
            size: meta.len(),
            cap,
        });
    }
    Ok(meta.len())
}

/// The text of `path` if it is a regular file of at most `cap` bytes.
pub fn read_text(path: &Path, cap: u64) -> Result<String, ReadError> {
    let size = check_readable(path, cap)?;
    let mut bytes = Vec::with_capacity(size as usize);
    std::fs::File::open(path)?
        .take(cap + 1)
        .read_to_end(&mut bytes)?;
    if bytes.len() as u64 > cap {
        // It grew while being read.
        return Err(ReadError::TooLarge {
            size: bytes.len() as u64,
            cap,
        });
    }
    String::from_utf8(bytes).map_err(|_| ReadError::NotText)
}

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
            source,
        }
    })
}

/// Reads and checks a preset file (capped, regular files only).
pub fn load_preset(path: &Path) -> Result<crate::base::Checked<Preset>, TuiError> {
    let text = read_text(path, MAX_SMALL_FILE).map_err(|source| TuiError::Read {
        path: path.to_path_buf(),
        source,
    })?;
    Ok(Preset::parse(&text, &path.display().to_string())?)
}

impl App {
    /// The path a prompt offers first: the file in use for loading, a fresh name for saving.
    fn default_path(&self, purpose: Purpose) -> PathBuf {
        match purpose {
            Purpose::LoadModel => self
                .model_path
                .clone()
                .unwrap_or_else(|| PathBuf::from("models/")),
            Purpose::SaveModel => fresh_path(Path::new("models"), &self.model_stem(), "ron"),
            Purpose::OpenPreset => PathBuf::from("presets/"),
            Purpose::SavePreset => fresh_path(Path::new("presets"), "custom", "ron"),
            Purpose::ExportStats => fresh_path(Path::new("presets"), "dashboard-episodes", "csv"),
            Purpose::Watch => PathBuf::new(),
        }
    }

    /// Opens the file prompt for `purpose`.
    pub fn open_prompt(&mut self, purpose: Purpose) {
        let default = self.default_path(purpose);
        let mut prompt = Prompt::new(purpose, &default);
        prompt.root = self.root.clone();
        self.mode = Mode::Prompt(prompt);
    }

    /// Writes the file of a save prompt (see `save::write_file`); what the message line says.
    fn save_to(&self, purpose: Purpose, path: &Path) -> Result<String, TuiError> {
        // A relative path is in the dashboard's folder (`.` but in tests).
        let path = &self.root.join(path);
        let (what, kept) = match purpose {
            Purpose::SavePreset => (
                "preset saved".to_string(),
                save::write_file(path, |p| save_preset(&self.preset, p))?,
            ),
            Purpose::SaveModel => {
                let m = self
                    .model
                    .as_ref()
                    .ok_or_else(|| TuiError::Refused("no model to save".into()))?;
                (
                    "model saved".into(),
                    save::write_file(path, |p| model::save(m, p))?,
                )
            }
            _ => {
                let kept = save::write_file(path, |p| {
                    self.stats.export(p).map_err(|source| TuiError::File {
                        path: p.to_path_buf(),
                        source,
                    })
                })?;
                (
                    format!("{} episodes exported", self.stats.records().len()),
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
            Purpose::LoadModel => model::load(&path).map(|m| {
                let name = path.display().to_string();
                match self.take_model(m, name, Some(path.clone())) {
                    None => "model loaded".to_string(),
                    Some(why) => format!("model loaded; {why}"),
                }
            }),
            Purpose::OpenPreset => self.open_preset(&path),
            Purpose::Watch => {
                self.mode = Mode::Watch(Box::new(super::watch::WatchView::new(&path, None)));
                return;
            }
        };
        match result {
            Ok(done) => {
                if purpose == Purpose::SaveModel {
                    self.model_path = Some(path.clone());
                    self.model_name = Some(path.display().to_string());
                    self.unsaved_run = false;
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

    /// Opens another preset: read, checked, its cost checked, then applied.
    fn open_preset(&mut self, path: &Path) -> Result<String, TuiError> {
        let preset = load_preset(path)?;
        let name = path.file_name().map_or_else(
            || path.display().to_string(),
            |n| n.to_string_lossy().into_owned(),
        );
        let seed = preset.episode.seed;
        self.switch_preset(preset, name, seed)
            .map_err(TuiError::Refused)?;
        self.preset_path = Some(path.to_path_buf());
        Ok("preset opened".into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_regular_files_under_the_cap_are_read() {
        let dir = tempfile::tempdir().unwrap();
        let f = dir.path().join("p.ron");
        std::fs::write(&f, "12345").unwrap();
        assert_eq!(read_text(&f, 5).unwrap(), "12345");
        let e = read_text(&f, 4).unwrap_err().to_string();
        assert!(e.contains("5 bytes"), "{e}");
        let e = read_text(dir.path(), 100).unwrap_err().to_string();
        assert!(e.contains("a folder"), "{e}");
        let e = read_text(Path::new("/dev/zero"), 100)
            .unwrap_err()
            .to_string();
        assert!(e.contains("a device"), "{e}");
        assert!(read_text(&dir.path().join("none"), 100).is_err());
        assert_eq!(
            fresh_path(dir.path(), "p", "ron"),
            dir.path().join("p-2.ron")
        );
        assert_eq!(fresh_path(dir.path(), "q", "ron"), dir.path().join("q.ron"));
    }
}
