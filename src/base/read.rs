//! Reading an input file as every reader of the crate does: only a regular file (a FIFO would
//! block, `/dev/zero` never ends, a folder is no file), its size capped before it is read, its
//! text UTF-8. A refusal is an `io::Error` of its own kind, so each reader's error type names
//! the file as it names any I/O error: `IsADirectory` for a folder, `InvalidInput` for a FIFO,
//! a device or a socket, `FileTooLarge` over the cap, `InvalidData` for text that is not UTF-8.

use std::fs::File;
use std::io::{self, ErrorKind, Read};
use std::path::Path;

/// Largest preset, sweep, keymap or .fis file read (bytes).
pub const MAX_SMALL_FILE: u64 = 1 << 20;
/// Largest model file read (bytes): a model of 65536 rules is about 10 MB.
pub const MAX_MODEL_FILE: u64 = 32 << 20;
/// Largest CSV file read whole (bytes): data sets, traces, training logs, eval results.
pub const MAX_DATA_FILE: u64 = 512 << 20;

/// What a file that is not a regular file is, in words (`a FIFO`).
pub(crate) fn kind(t: std::fs::FileType) -> &'static str {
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

/// The size of `path` (bytes) if it is a regular file (links followed), without opening it;
/// with `cap`, only if it is at most `cap` bytes.
pub fn check_readable(path: &Path, cap: Option<u64>) -> io::Result<u64> {
    let meta = std::fs::metadata(path)?;
    if !meta.is_file() {
        let what = kind(meta.file_type());
        let k = if meta.is_dir() {
            ErrorKind::IsADirectory
        } else {
            ErrorKind::InvalidInput
        };
        return Err(io::Error::new(
            k,
            format!("not a regular file ({what}): not read"),
        ));
    }
    match cap {
        Some(cap) if meta.len() > cap => Err(too_large(meta.len(), cap)),
        _ => Ok(meta.len()),
    }
}

fn too_large(size: u64, cap: u64) -> io::Error {
    io::Error::new(
        ErrorKind::FileTooLarge,
        format!("{size} bytes, more than the {cap} bytes anfis-osl reads of such a file"),
    )
}

/// `path` opened for reading if it is a regular file: for readers that stream a file of any
/// size (shard files).
pub fn open_regular(path: &Path) -> io::Result<File> {
    check_readable(path, None)?;
    File::open(path)
}

/// The text of `path` if it is a regular file of at most `cap` bytes, in UTF-8.
pub fn read_text(path: &Path, cap: u64) -> io::Result<String> {
    let size = check_readable(path, Some(cap))?;
    let mut bytes = Vec::with_capacity(usize::try_from(size).unwrap_or(0));
    File::open(path)?.take(cap + 1).read_to_end(&mut bytes)?;
    if bytes.len() as u64 > cap {
        // It grew while being read.
        return Err(too_large(bytes.len() as u64, cap));
    }
    String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let line = 1 + e.as_bytes()[..at].iter().filter(|&&b| b == b'\n').count();
        io::Error::new(
            ErrorKind::InvalidData,
            format!("not UTF-8 text (line {line}, byte {at})"),
        )
    })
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
        let e = read_text(&f, 4).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::FileTooLarge);
        assert!(e.to_string().contains("5 bytes"), "{e}");
        let e = read_text(dir.path(), 100).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::IsADirectory);
        assert!(e.to_string().contains("a folder"), "{e}");
        let e = read_text(Path::new("/dev/zero"), 100).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::InvalidInput);
        assert!(e.to_string().contains("a device"), "{e}");
        assert!(open_regular(Path::new("/dev/zero")).is_err());
        let e = read_text(&dir.path().join("none"), 100).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::NotFound);
        std::fs::write(&f, b"ok\nline two \xff\n").unwrap();
        let e = read_text(&f, 100).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::InvalidData);
        assert!(e.to_string().contains("line 2, byte 12"), "{e}");
    }

    #[test]
    fn a_fifo_is_refused_without_blocking() {
        let dir = tempfile::tempdir().unwrap();
        let fifo = dir.path().join("f.ron");
        let made = std::process::Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap();
        assert!(made.success());
        let e = read_text(&fifo, 100).unwrap_err();
        assert!(e.to_string().contains("a FIFO"), "{e}");
        assert!(open_regular(&fifo).is_err());
    }
}
