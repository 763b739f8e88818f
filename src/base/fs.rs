//! Files written whole or not at all, and outputs that never destroy inputs.
//!
//! [`write_atomic`] writes to a temporary file beside the target, flushes and syncs it, then
//! renames it over the target, so a reader (or a crash) never sees half a file and a failed
//! write leaves the old file as it was. The temporary file is created exclusively (`O_EXCL`:
//! a planted file or symbolic link of that name is never followed or overwritten) under a name
//! no other process can predict; it is removed on every error path, and temporary files left
//! by a killed writer are swept the next time the target is written.
//!
//! [`check_output`] is what a command calls before its work starts: the output's folder
//! exists and takes a file, and the output is none of the command's inputs.

use std::hash::BuildHasher;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, SystemTime};

/// A temporary file older than this whose writer is gone is swept (s).
const STALE_AFTER: Duration = Duration::from_secs(60);

/// Writes `path` atomically: `write` fills a temporary file beside it, which is then renamed
/// over `path`. On any error the temporary file is removed and `path` is untouched.
pub fn write_atomic(
    path: &Path,
    write: impl FnOnce(&mut std::io::BufWriter<std::fs::File>) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let (dir, name) = split(path)?;
    sweep_stale(&dir, &name);
    let (tmp, file) = create_temp(&dir, &name)?;
    let result = (|| {
        let mut w = std::io::BufWriter::new(file);
        write(&mut w)?;
        w.flush()?;
        w.get_ref().sync_all()?;
        drop(w);
        std::fs::rename(&tmp, path)
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result
}

/// Writes `bytes` to `path` atomically (see [`write_atomic`]).
pub fn write_atomic_bytes(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    write_atomic(path, |w| w.write_all(bytes))
}

/// Why an output cannot be written.
#[derive(Debug, thiserror::Error)]
pub enum OutputError {
    /// The output is one of the inputs (the same path, or another name of the same file).
    #[error("{}: the output is the same file as {}: refusing to overwrite it", super::text::path(.output), super::text::path(.input))]
    SameAsInput {
        /// The output asked for.
        output: PathBuf,
        /// The input it would destroy.
        input: PathBuf,
    },
    /// The output's folder does not exist, is not a folder, or takes no new file.
    #[error("{}: cannot write there", super::text::path(.output))]
    Folder {
        /// The output asked for.
        output: PathBuf,
        /// Why.
        source: std::io::Error,
    },
    /// The output names a folder, not a file.
    #[error("{}: is a folder, not a file", super::text::path(.output))]
    IsFolder {
        /// The output asked for.
        output: PathBuf,
    },
    /// The output names a device, a FIFO or a socket: writing would replace it.
    #[error("{}: is {what}, not a regular file: not written over", super::text::path(.output))]
    Special {
        /// The output asked for.
        output: PathBuf,
        /// What it is (`a device`).
        what: &'static str,
    },
}

/// Checks, before any work, that `output` can be written: its folder exists and takes a new
/// file (a temporary file is created and removed there), it is not a folder, and it is none of
/// `inputs` (compared by canonical path and by file identity, so a hard link or another
/// spelling of the same file is caught).
pub fn check_output(output: &Path, inputs: &[&Path]) -> Result<(), OutputError> {
    if output.is_dir() {
        return Err(OutputError::IsFolder {
            output: output.to_path_buf(),
        });
    }
    // The atomic writer renames a new file over the target: a device node or a FIFO there
    // would be replaced (as root, /dev/null itself).
    if let Ok(m) = std::fs::metadata(output)
        && !m.is_file()
    {
        return Err(OutputError::Special {
            output: output.to_path_buf(),
            what: super::read::kind(m.file_type()),
        });
    }
    for input in inputs {
        if same_file(output, input) {
            return Err(OutputError::SameAsInput {
                output: output.to_path_buf(),
                input: input.to_path_buf(),
            });
        }
    }
    let folder = |source| OutputError::Folder {
        output: output.to_path_buf(),
        source,
    };
    let (dir, name) = split(output).map_err(folder)?;
    let (tmp, file) = create_temp(&dir, &name).map_err(folder)?;
    drop(file);
    let _ = std::fs::remove_file(tmp);
    Ok(())
}

/// Whether `a` and `b` name the same file: the same canonical path, or (both existing) the
/// same device and inode. A file that does not exist yet is the same as another only by path.
pub fn same_file(a: &Path, b: &Path) -> bool {
    if let (Ok(ma), Ok(mb)) = (std::fs::metadata(a), std::fs::metadata(b)) {
        #[cfg(unix)]
        {
            use std::os::unix::fs::MetadataExt;
            if ma.dev() == mb.dev() && ma.ino() == mb.ino() {
                return true;
            }
        }
        #[cfg(not(unix))]
        let _ = (ma, mb);
    }
    match (canonical(a), canonical(b)) {
        (Some(ca), Some(cb)) => ca == cb,
        _ => false,
    }
}

/// The canonical form of a path that may not exist yet: its folder canonicalised, then its
/// name.
fn canonical(p: &Path) -> Option<PathBuf> {
    if let Ok(c) = p.canonicalize() {
        return Some(c);
    }
    let (dir, name) = split(p).ok()?;
    Some(dir.canonicalize().ok()?.join(name))
}

/// The folder (`.` for a bare name) and the file name of `path`.
fn split(path: &Path) -> std::io::Result<(PathBuf, String)> {
    let dir = path
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."))
        .to_path_buf();
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .ok_or_else(|| {
            std::io::Error::new(
                std::io::ErrorKind::InvalidInput,
                format!("{}: not a file name", path.display()),
            )
        })?;
    Ok((dir, name))
}

/// The prefix of every temporary file of `name`: `.NAME.`, then `PID-RANDOM.tmp`.
fn temp_prefix(name: &str) -> String {
    format!(".{name}.")
}

/// Creates a new temporary file beside `name` in `dir`, exclusively, under an unpredictable
/// name (a few tries, in case a name is taken).
fn create_temp(dir: &Path, name: &str) -> std::io::Result<(PathBuf, std::fs::File)> {
    let hasher = std::collections::hash_map::RandomState::new();
    let mut last = None;
    for attempt in 0u32..16 {
        let nanos = SystemTime::now()
            .duration_since(SystemTime::UNIX_EPOCH)
            .map_or(0, |d| d.as_nanos());
        // RandomState is seeded by the OS per process: the hash is not guessable from outside.
        let token = hasher.hash_one((std::process::id(), nanos, attempt));
        let tmp = dir.join(format!(
            "{}{}-{token:016x}.tmp",
            temp_prefix(name),
            std::process::id()
        ));
        match std::fs::OpenOptions::new()
            .write(true)
            .create_new(true)
            .open(&tmp)
        {
            Ok(f) => return Ok((tmp, f)),
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => last = Some(e),
            Err(e) => return Err(e),
        }
    }
    Err(last.unwrap_or_else(|| std::io::Error::other("no free temporary name")))
}

/// Removes temporary files of `name` in `dir` left by writers that are gone (their process
/// has ended, or, where that cannot be told, they are a day old) and older than a minute.
/// Best effort: a file that cannot be read or removed is left.
fn sweep_stale(dir: &Path, name: &str) {
    let prefix = temp_prefix(name);
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries.flatten() {
        let file_name = entry.file_name().to_string_lossy().into_owned();
        let Some(rest) = file_name
            .strip_prefix(&prefix)
            .and_then(|r| r.strip_suffix(".tmp"))
        else {
            continue;
        };
        let Some(pid) = rest.split('-').next().and_then(|p| p.parse::<u32>().ok()) else {
            continue;
        };
        let Ok(meta) = entry.metadata() else { continue };
        // Only plain files: a link or folder of that name is not ours to remove.
        if !meta.file_type().is_file() {
            continue;
        }
        let age = meta
            .modified()
            .ok()
            .and_then(|m| SystemTime::now().duration_since(m).ok())
            .unwrap_or_default();
        let gone = if Path::new("/proc/self").exists() {
            !Path::new("/proc").join(pid.to_string()).exists()
        } else {
            age > Duration::from_secs(24 * 3600)
        };
        if gone && age > STALE_AFTER {
            let _ = std::fs::remove_file(entry.path());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn listing(dir: &Path) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(dir)
            .expect("list")
            .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }

    #[test]
    fn replaces_whole_or_not_at_all() {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join("a.txt");
        write_atomic_bytes(&path, b"first").expect("write");
        let failed = write_atomic(&path, |w| {
            w.write_all(b"half")?;
            Err(std::io::Error::other("disk full"))
        });
        assert!(failed.is_err());
        assert_eq!(std::fs::read(&path).expect("read"), b"first");
        assert_eq!(listing(dir.path()), ["a.txt"], "no temporary file is left");
    }

    #[cfg(unix)]
    #[test]
    fn a_planted_link_is_never_followed() {
        let dir = tempfile::tempdir().expect("temp dir");
        let victim = dir.path().join("victim");
        std::fs::write(&victim, b"keep me").expect("victim");
        // Plant links under the names the old scheme used and under every pid-prefixed name a
        // guess could take: the writer must not write through any of them.
        let pid = std::process::id();
        for planted in [
            format!(".out.csv.tmp{pid}"),
            format!(".out.csv.{pid}-0000000000000000.tmp"),
        ] {
            std::os::unix::fs::symlink(&victim, dir.path().join(planted)).expect("link");
        }
        let out = dir.path().join("out.csv");
        write_atomic_bytes(&out, b"new").expect("write");
        assert_eq!(std::fs::read(&victim).expect("victim"), b"keep me");
        assert_eq!(std::fs::read(&out).expect("out"), b"new");
    }

    #[test]
    fn stale_temporary_files_are_swept_and_live_ones_kept() {
        let dir = tempfile::tempdir().expect("temp dir");
        let out = dir.path().join("m.ron");
        // A writer that died (no such process: pids are below 2^22 on Linux) an hour ago...
        let dead = dir.path().join(".m.ron.4294967295-00000000deadbeef.tmp");
        std::fs::write(&dead, b"half").expect("dead");
        let old = SystemTime::now() - Duration::from_secs(3600);
        std::fs::File::options()
            .write(true)
            .open(&dead)
            .and_then(|f| f.set_modified(old))
            .expect("age it");
        // ... and one of this (live) process.
        let live = dir.path().join(format!(
            ".m.ron.{}-00000000cafef00d.tmp",
            std::process::id()
        ));
        std::fs::write(&live, b"in progress").expect("live");
        write_atomic_bytes(&out, b"model").expect("write");
        let names = listing(dir.path());
        assert!(!names.contains(&dead.file_name().unwrap().to_string_lossy().into_owned()));
        assert!(names.contains(&live.file_name().unwrap().to_string_lossy().into_owned()));
    }

    #[test]
    fn outputs_that_are_inputs_are_refused() {
        let dir = tempfile::tempdir().expect("temp dir");
        let data = dir.path().join("d.csv");
        std::fs::write(&data, b"1,2\n").expect("data");
        let again = dir.path().join(".").join("d.csv");
        let e = check_output(&again, &[&data]).expect_err("same file");
        assert!(e.to_string().contains("same file as"), "{e}");
        #[cfg(unix)]
        {
            let link = dir.path().join("hard.csv");
            std::fs::hard_link(&data, &link).expect("hard link");
            assert!(check_output(&link, &[&data]).is_err(), "another name of it");
        }
        assert!(check_output(&dir.path().join("new.csv"), &[&data]).is_ok());
        let e = check_output(&dir.path().join("no/such/folder/x.csv"), &[]).expect_err("folder");
        assert!(e.to_string().contains("cannot write there"), "{e}");
        assert!(
            check_output(dir.path(), &[]).is_err(),
            "a folder is not a file"
        );
        assert_eq!(
            listing(dir.path()).len(),
            2,
            "the probe leaves nothing behind"
        );
    }

    #[test]
    fn outputs_onto_devices_and_fifos_are_refused() {
        let e = check_output(Path::new("/dev/null"), &[]).expect_err("a device");
        assert!(
            e.to_string().contains("is a device, not a regular file"),
            "{e}"
        );
        let dir = tempfile::tempdir().expect("temp dir");
        let fifo = dir.path().join("out.csv");
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.expect("mkfifo").success());
        let e = check_output(&fifo, &[]).expect_err("a FIFO");
        assert!(e.to_string().contains("is a FIFO"), "{e}");
        use std::os::unix::fs::FileTypeExt;
        assert!(
            std::fs::metadata(&fifo)
                .expect("still there")
                .file_type()
                .is_fifo()
        );
    }
}
