//! Capped file reads: every read refuses what is not a regular file (a FIFO would block,
//! `/dev/zero` never ends) and caps the size before reading. The lowest file of the dashboard:
//! the keymap, the model seam and the errors use it, and it uses none of them.

use std::io::Read;
use std::path::Path;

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
    }
}
