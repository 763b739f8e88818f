//! Where the dashboard may write and how it writes without destroying anything: every save
//! lands in `models/`, `presets/` or (exported frames) `figures/` of the folder it runs in (a path that leaves them through
//! `..`, an absolute path or a symbolic link, or that goes through one of the two folders
//! being itself a link, is [`Place::Outside`], written only once the user confirmed it); a
//! file being replaced is first kept as a numbered backup (`NAME.~1~`, `~2~`, ... as `cp
//! --backup=numbered` names them); autosaves take the next free number
//! (`models/autosave-1.ron`, `-2`, ...; the lowest free one when the numbers above run out)
//! and never replace an earlier one. The writes themselves go through `base::write_atomic`.

use std::path::{Component, Path, PathBuf};

use super::error::{Refusal, TuiError};

/// The folders of the dashboard's folder that saves are confined to (the prompts' saves to
/// the first two; exported frames to [`FIGURES_DIR`]).
pub const FOLDERS: [&str; 3] = ["models", "presets", FIGURES_DIR];
/// The folder exported frames go to.
pub const FIGURES_DIR: &str = "figures";
/// The folder autosaves go to.
pub const AUTOSAVE_DIR: &str = "models";
/// Autosaves are `AUTOSAVE_STEM-N.ron`.
pub const AUTOSAVE_STEM: &str = "autosave";
/// Numbers tried for a backup or an autosave before giving up (a folder of that many is
/// someone's mistake).
const MAX_NUMBER: u32 = 100_000;

/// Where a save path lands.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Place {
    /// Inside one of [`FOLDERS`].
    Inside,
    /// Outside them: where the path resolves to (links followed), and the first folder that
    /// writing there would create.
    Outside {
        /// The resolved path.
        resolved: PathBuf,
        /// The top folder that does not exist yet.
        creates: Option<PathBuf>,
    },
}

/// The canonical form of `path` as far as it exists, then the rest of it, and the first
/// missing folder; `None` when the missing rest is not plain names (`..` after a missing
/// folder: the system would refuse it anyway).
fn resolve(path: &Path) -> Option<(PathBuf, Option<PathBuf>)> {
    let mut base = path;
    let mut tail = Vec::new();
    loop {
        if let Ok(c) = base.canonicalize() {
            let mut out = c;
            let mut creates = None;
            for (k, part) in tail.iter().rev().enumerate() {
                out.push(part);
                // Every missing part but the file itself is a folder to create.
                if k + 1 < tail.len() && creates.is_none() {
                    creates = Some(out.clone());
                }
            }
            return Some((out, creates));
        }
        let name = match base.components().next_back()? {
            Component::Normal(n) => n.to_os_string(),
            _ => return None,
        };
        tail.push(name);
        base = base.parent()?;
        if base.as_os_str().is_empty() {
            base = Path::new(".");
        }
    }
}

/// Where `path` (relative to `root`, the dashboard's folder, or absolute) lands.
pub fn place(root: &Path, path: &Path) -> Place {
    let full = root.join(path);
    let Some((resolved, creates)) = resolve(&full) else {
        return Place::Outside {
            resolved: full,
            creates: None,
        };
    };
    // A folder that is itself a symbolic link leads elsewhere: what is saved through it lands
    // outside, so it is asked about like any other place outside.
    let inside = FOLDERS.iter().any(|f| {
        let folder = root.join(f);
        !std::fs::symlink_metadata(&folder).is_ok_and(|m| m.file_type().is_symlink())
            && resolve(&folder)
                .is_some_and(|(dir, _)| resolved.starts_with(&dir) && resolved != dir)
    });
    if inside {
        Place::Inside
    } else {
        Place::Outside { resolved, creates }
    }
}

/// `NAME.~N~` beside `path` for the first number above every existing backup of it.
fn backup_name(path: &Path, n: u32) -> PathBuf {
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    path.with_file_name(format!("{name}.~{n}~"))
}

/// The largest `N` of the files `PREFIX N SUFFIX` in `dir` (0: none).
fn highest(dir: &Path, prefix: &str, suffix: &str) -> u32 {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return 0;
    };
    entries
        .flatten()
        .filter_map(|e| {
            let name = e.file_name().to_string_lossy().into_owned();
            name.strip_prefix(prefix)?
                .strip_suffix(suffix)?
                .parse()
                .ok()
        })
        .max()
        .unwrap_or(0)
}

fn io_error(path: &Path) -> impl FnOnce(std::io::Error) -> TuiError + '_ {
    move |source| TuiError::File {
        path: path.to_path_buf(),
        cause: source,
    }
}

/// Keeps the file at `path` as its next numbered backup (a hard link: the old contents stay
/// whatever happens to `path` next; a copy where links are not possible) and returns the
/// backup's path.
pub fn backup(path: &Path) -> Result<PathBuf, TuiError> {
    let dir = path
        .parent()
        .filter(|d| !d.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    let name = path.file_name().unwrap_or_default().to_string_lossy();
    let first = highest(dir, &format!("{name}.~"), "~").saturating_add(1);
    for n in first..first.saturating_add(MAX_NUMBER) {
        let to = backup_name(path, n);
        match std::fs::hard_link(path, &to) {
            Ok(()) => return Ok(to),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(_) => {
                let bytes = std::fs::read(path).map_err(io_error(path))?;
                reserve(&to).map_err(io_error(&to))?;
                crate::base::write_atomic_bytes(&to, &bytes).map_err(io_error(&to))?;
                return Ok(to);
            }
        }
    }
    Err(Refusal::NoBackupNumber(path.to_path_buf()).into())
}

/// Creates `path` empty, failing if it exists (`O_EXCL`): the name is taken before the file
/// is written over it.
fn reserve(path: &Path) -> std::io::Result<()> {
    std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)
        .map(drop)
}

/// Writes `path` with `write` (which must write atomically): its folder created (the caller
/// has checked [`place`], and the user confirmed a place outside), and an existing file kept
/// as a numbered backup first. Returns the backup's path, if one was made.
pub fn write_file(
    path: &Path,
    write: impl FnOnce(&Path) -> Result<(), TuiError>,
) -> Result<Option<PathBuf>, TuiError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(io_error(dir))?;
    }
    let existing = std::fs::symlink_metadata(path).is_ok_and(|m| !m.is_dir());
    let kept = if existing { Some(backup(path)?) } else { None };
    write(path)?;
    Ok(kept)
}

/// Reserves the next free autosave in `dir` (`autosave-N.ron`, N above every existing one),
/// creating `dir`; the caller writes the file over the reserved empty one.
pub fn reserve_autosave(dir: &Path) -> Result<PathBuf, TuiError> {
    std::fs::create_dir_all(dir).map_err(io_error(dir))?;
    let prefix = format!("{AUTOSAVE_STEM}-");
    let first = highest(dir, &prefix, ".ron").saturating_add(1);
    // Above every existing number first; when that runs out (a stray `autosave-4294967295.ron`
    // takes the last number), the lowest free number from 1.
    let above = first..first.saturating_add(MAX_NUMBER);
    for n in above.chain(1..first.min(MAX_NUMBER)) {
        let path = dir.join(format!("{prefix}{n}.ron"));
        match reserve(&path) {
            Ok(()) => return Ok(path),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => continue,
            Err(e) => return Err(io_error(&path)(e)),
        }
    }
    Err(Refusal::NoAutosaveNumber(dir.to_path_buf()).into())
}

/// What the message line says after a save: `model saved` and, when a file was replaced,
/// the name its previous version is kept under (beside it).
pub fn saved_text(what: &str, kept: Option<&Path>) -> String {
    match kept.and_then(Path::file_name) {
        Some(b) => format!(
            "{what}; the previous version is kept as {}",
            b.to_string_lossy()
        ),
        None => what.to_string(),
    }
}
