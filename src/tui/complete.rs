//! Tab completion of file paths in prompts, as a shell does it: one match completes (a folder
//! gets its `/`), several extend the text to what they share and are listed. A folder is read
//! only up to [`MAX_ENTRIES`] entries, so a huge one cannot stall a frame.

use std::path::{Path, PathBuf};

/// Entries read from one folder at most.
pub const MAX_ENTRIES: usize = 2000;

/// What completing gave.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Completion {
    /// The new text.
    pub text: String,
    /// The matching names when there are several (folders end with `/`), sorted.
    pub candidates: Vec<String>,
}

/// `~/` at the start means the home folder.
fn expand_home(text: &str) -> Option<PathBuf> {
    let rest = text.strip_prefix("~/")?;
    let home = std::env::var_os("HOME")?;
    Some(Path::new(&home).join(rest))
}

/// Completes the path `text` against the file system.
pub fn complete(text: &str) -> Completion {
    let (dir_part, name) = match text.rfind('/') {
        Some(i) => (&text[..=i], &text[i + 1..]),
        None => ("", text),
    };
    let dir = if dir_part.is_empty() {
        PathBuf::from(".")
    } else {
        expand_home(dir_part).unwrap_or_else(|| PathBuf::from(dir_part))
    };
    let mut names: Vec<String> = match std::fs::read_dir(&dir) {
        Ok(rd) => rd
            .take(MAX_ENTRIES)
            .flatten()
            .filter_map(|e| {
                let n = e.file_name().into_string().ok()?;
                if !n.starts_with(name) || (n.starts_with('.') && !name.starts_with('.')) {
                    return None;
                }
                let is_dir = std::fs::metadata(e.path()).is_ok_and(|m| m.is_dir());
                Some(if is_dir { format!("{n}/") } else { n })
            })
            .collect(),
        Err(_) => Vec::new(),
    };
    names.sort();
    match names.as_slice() {
        [] => Completion {
            text: text.to_string(),
            candidates: Vec::new(),
        },
        [one] => Completion {
            text: format!("{dir_part}{one}"),
            candidates: Vec::new(),
        },
        many => {
            let mut shared: String = many[0].clone();
            for s in &many[1..] {
                let n = shared
                    .chars()
                    .zip(s.chars())
                    .take_while(|(a, b)| a == b)
                    .count();
                shared = shared.chars().take(n).collect();
            }
            Completion {
                text: format!("{dir_part}{shared}"),
                candidates: many.to_vec(),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_match_completes_several_extend_and_list() {
        let dir = tempfile::tempdir().unwrap();
        let d = dir.path().display().to_string();
        std::fs::write(dir.path().join("paper-test1.ron"), "").unwrap();
        std::fs::write(dir.path().join("paper-test2.ron"), "").unwrap();
        std::fs::create_dir(dir.path().join("models")).unwrap();
        let c = complete(&format!("{d}/pa"));
        assert_eq!(c.text, format!("{d}/paper-test"));
        assert_eq!(c.candidates, ["paper-test1.ron", "paper-test2.ron"]);
        let c = complete(&format!("{d}/paper-test2"));
        assert_eq!(c.text, format!("{d}/paper-test2.ron"));
        assert!(c.candidates.is_empty());
        let c = complete(&format!("{d}/mo"));
        assert_eq!(c.text, format!("{d}/models/"));
        let c = complete(&format!("{d}/none"));
        assert_eq!(c.text, format!("{d}/none"));
        assert!(c.candidates.is_empty());
    }
}
