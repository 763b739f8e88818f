//! A file that others follow while it is written, and that replaces its target only once it
//! is whole (`train --log`, followed live by `anfis-osl watch`). It is written to a sibling,
//! `NAME.part` beside `NAME` ([`live_path`]), created exclusively (a file or a symbolic link
//! planted under that name is never followed or written through) and locked while it is
//! written; [`LiveFile::commit`] syncs it and renames it onto the target. Until then the target
//! is untouched: a refused or failed run removes the sibling and leaves the old target, and a
//! killed one leaves the old target and a sibling that the next writer, finding it unlocked,
//! removes. A reader follows the sibling while it exists, then the target, which is the same
//! file after the rename.

use std::io::Write;
use std::path::{Path, PathBuf};

/// The sibling a [`LiveFile`] of `target` is written to: `NAME.part` in the same folder.
pub fn live_path(target: &Path) -> PathBuf {
    let mut name = target
        .file_name()
        .map(|n| n.to_os_string())
        .unwrap_or_default();
    name.push(".part");
    target.with_file_name(name)
}

/// A file being written to [`live_path`] of its target (see the module).
#[derive(Debug)]
pub struct LiveFile {
    file: std::fs::File,
    live: PathBuf,
    target: PathBuf,
    committed: bool,
}

/// Why `path` cannot be taken (the caller's error names the path).
fn error(_path: &Path, what: &str) -> std::io::Error {
    std::io::Error::new(std::io::ErrorKind::AlreadyExists, what.to_string())
}

#[cfg(unix)]
fn same_inode(a: &std::fs::Metadata, b: &std::fs::Metadata) -> bool {
    use std::os::unix::fs::MetadataExt;
    a.dev() == b.dev() && a.ino() == b.ino()
}

#[cfg(not(unix))]
fn same_inode(_: &std::fs::Metadata, _: &std::fs::Metadata) -> bool {
    true
}

/// Removes `live` if it is a regular file that no writer holds (its writer was killed);
/// refuses a link or anything else of that name, and a sibling another writer holds.
fn remove_stale(live: &Path) -> std::io::Result<()> {
    let meta = std::fs::symlink_metadata(live)?;
    if !meta.file_type().is_file() {
        return Err(error(
            live,
            "is in the way and is not a regular file (a symbolic link?): not followed; remove it",
        ));
    }
    let file = std::fs::File::open(live)?;
    if !same_inode(&file.metadata()?, &meta) {
        return Err(error(live, "changed while it was looked at"));
    }
    match file.try_lock() {
        Ok(()) => {
            drop(file);
            std::fs::remove_file(live)
        }
        Err(std::fs::TryLockError::WouldBlock) => Err(error(
            live,
            "another run is writing it (its target is written when that run ends)",
        )),
        Err(std::fs::TryLockError::Error(e)) => Err(e),
    }
}

impl LiveFile {
    /// Creates [`live_path`] of `target` exclusively and locks it; a sibling left by a killed
    /// writer is removed first. `target` is not touched.
    pub fn create(target: &Path) -> std::io::Result<LiveFile> {
        let live = live_path(target);
        let open = || {
            std::fs::OpenOptions::new()
                .write(true)
                .create_new(true)
                .open(&live)
        };
        let file = match open() {
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                remove_stale(&live)?;
                open()?
            }
            other => other?,
        };
        let mut made = LiveFile {
            file,
            live,
            target: target.to_path_buf(),
            committed: false,
        };
        if let Err(e) = made.file.try_lock() {
            made.committed = true; // not ours to remove: another writer took it
            return Err(match e {
                std::fs::TryLockError::WouldBlock => error(&made.live, "another run took it"),
                std::fs::TryLockError::Error(e) => e,
            });
        }
        Ok(made)
    }

    /// The file being written.
    pub fn path(&self) -> &Path {
        &self.live
    }

    /// Syncs the file and renames it onto the target (replacing it, or a link of that name,
    /// never writing through one).
    pub fn commit(mut self) -> std::io::Result<()> {
        self.file.flush()?;
        self.file.sync_all()?;
        std::fs::rename(&self.live, &self.target)?;
        self.committed = true;
        Ok(())
    }
}

impl Write for LiveFile {
    fn write(&mut self, buf: &[u8]) -> std::io::Result<usize> {
        self.file.write(buf)
    }
    fn flush(&mut self) -> std::io::Result<()> {
        self.file.flush()
    }
}

impl Drop for LiveFile {
    /// Not committed: the sibling is removed (when it is still this file) and the target keeps
    /// what it had.
    fn drop(&mut self) {
        if self.committed {
            return;
        }
        if let (Ok(ours), Ok(there)) = (self.file.metadata(), std::fs::symlink_metadata(&self.live))
            && same_inode(&ours, &there)
        {
            let _ = std::fs::remove_file(&self.live);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_target_changes_only_on_commit() {
        let dir = tempfile::tempdir().expect("temp dir");
        let target = dir.path().join("rmse.csv");
        std::fs::write(&target, "old").expect("old");
        let mut f = LiveFile::create(&target).expect("create");
        assert_eq!(f.path(), dir.path().join("rmse.csv.part"));
        f.write_all(b"new, half").expect("write");
        assert_eq!(std::fs::read(&target).expect("read"), b"old");
        drop(f);
        assert_eq!(
            std::fs::read(&target).expect("read"),
            b"old",
            "a dropped run"
        );
        assert!(!live_path(&target).exists(), "its sibling removed");
        let mut f = LiveFile::create(&target).expect("create");
        f.write_all(b"new, whole").expect("write");
        f.commit().expect("commit");
        assert_eq!(std::fs::read(&target).expect("read"), b"new, whole");
        assert!(!live_path(&target).exists());
    }

    #[cfg(unix)]
    #[test]
    fn a_planted_link_is_not_followed_and_a_killed_writers_file_is_taken_over() {
        let dir = tempfile::tempdir().expect("temp dir");
        let target = dir.path().join("rmse.csv");
        let victim = dir.path().join("victim");
        std::fs::write(&victim, "keep me").expect("victim");
        std::os::unix::fs::symlink(&victim, live_path(&target)).expect("link");
        let e = LiveFile::create(&target).expect_err("a link in the way");
        assert!(e.to_string().contains("not followed"), "{e}");
        assert_eq!(std::fs::read(&victim).expect("victim"), b"keep me");
        std::fs::remove_file(live_path(&target)).expect("rm");
        // A sibling nobody holds (its writer was killed) is removed and written anew.
        std::fs::write(live_path(&target), "1,0.5,,0.01\n2,0.4").expect("stale");
        let held = LiveFile::create(&target).expect("takes over a stale sibling");
        // One held by a live writer is refused.
        let e = LiveFile::create(&target).expect_err("held");
        assert!(e.to_string().contains("another run is writing it"), "{e}");
        drop(held);
        assert!(!live_path(&target).exists());
        assert!(!target.exists(), "no target was made");
    }
}
