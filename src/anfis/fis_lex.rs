//! The text structure of MATLAB .fis files: `[Section]` headers, `key=value` lines and
//! raw lines (for `[Rules]`), and typed values (quoted strings, counts, `[numbers]`,
//! ranges, MF lines), each error naming the section and line. What the values must say
//! for an ANFIS is `fis_read.rs`'s concern.

use std::path::{Path, PathBuf};

use super::error::{AnfisError, Result};

/// One `key=value` line of a section.
pub(super) struct Line<'a> {
    pub(super) no: usize,
    pub(super) key: &'a str,
    pub(super) value: &'a str,
}

/// A `[Section]` with its lines, from its header to the next one.
pub(super) struct Section<'a> {
    pub(super) name: &'a str,
    pub(super) line: usize,
    pub(super) entries: Vec<Line<'a>>,
    /// Raw lines (for [Rules]).
    pub(super) raw: Vec<(usize, &'a str)>,
}

/// The sections of one file, with typed accessors whose errors name the file.
pub(super) struct Parser<'a> {
    pub(super) path: PathBuf,
    pub(super) sections: Vec<Section<'a>>,
}

impl<'a> Parser<'a> {
    pub(super) fn err(&self, section: &str, line: usize, message: impl Into<String>) -> AnfisError {
        AnfisError::Fis {
            path: self.path.clone(),
            section: section.to_string(),
            line,
            message: message.into(),
        }
    }

    pub(super) fn section(&self, name: &str) -> Result<&Section<'a>> {
        self.sections
            .iter()
            .find(|s| s.name == name)
            .ok_or_else(|| {
                let last = self.sections.last().map_or(1, |s| s.line);
                self.err(name, last, format!("section {name} is missing"))
            })
    }

    pub(super) fn get<'s>(&self, sec: &'s Section<'a>, key: &str) -> Result<&'s Line<'a>> {
        sec.entries
            .iter()
            .find(|l| l.key == key)
            .ok_or_else(|| self.err(sec.name, sec.line, format!("{key}= is missing")))
    }

    pub(super) fn string(&self, sec: &Section<'a>, key: &str) -> Result<(String, usize)> {
        let l = self.get(sec, key)?;
        let v = l.value.trim();
        let inner = v.strip_prefix('\'').and_then(|v| v.strip_suffix('\''));
        inner.map(|s| (s.to_string(), l.no)).ok_or_else(|| {
            self.err(
                sec.name,
                l.no,
                format!("{key}: expected a quoted string, got {v}"),
            )
        })
    }

    pub(super) fn count(&self, sec: &Section<'a>, key: &str) -> Result<(usize, usize)> {
        let l = self.get(sec, key)?;
        l.value
            .trim()
            .parse::<usize>()
            .map(|v| (v, l.no))
            .map_err(|_| {
                self.err(
                    sec.name,
                    l.no,
                    format!("{key}: expected a whole number, got {}", l.value.trim()),
                )
            })
    }

    pub(super) fn numbers(&self, sec: &str, line: usize, text: &str) -> Result<Vec<f64>> {
        let t = text.trim();
        let inner = t
            .strip_prefix('[')
            .and_then(|t| t.strip_suffix(']'))
            .ok_or_else(|| self.err(sec, line, format!("expected [numbers], got {t}")))?;
        inner
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|s| !s.is_empty())
            .map(|s| {
                s.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| self.err(sec, line, format!("`{s}` is not a finite number")))
            })
            .collect()
    }

    pub(super) fn range(&self, sec: &Section<'a>) -> Result<[f64; 2]> {
        let l = self.get(sec, "Range")?;
        let v = self.numbers(sec.name, l.no, l.value)?;
        match v[..] {
            [lo, hi] if lo <= hi => Ok([lo, hi]),
            _ => Err(self.err(
                sec.name,
                l.no,
                format!(
                    "Range needs [min max] with min <= max, got {}",
                    l.value.trim()
                ),
            )),
        }
    }

    /// `MFk='label':'type',[params]` -> (label, type, params).
    pub(super) fn mf(
        &self,
        sec: &Section<'a>,
        k: usize,
    ) -> Result<(String, String, Vec<f64>, usize)> {
        let key = format!("MF{k}");
        let l = self.get(sec, &key)?;
        let bad = || {
            self.err(
                sec.name,
                l.no,
                format!(
                    "{key}: expected 'label':'type',[params], got {}",
                    l.value.trim()
                ),
            )
        };
        let (head, params) = l.value.split_once(',').ok_or_else(bad)?;
        let (label, kind) = head.split_once(':').ok_or_else(bad)?;
        let unq = |s: &str| {
            s.trim()
                .strip_prefix('\'')
                .and_then(|s| s.strip_suffix('\''))
                .map(str::to_string)
        };
        let (label, kind) = (unq(label).ok_or_else(bad)?, unq(kind).ok_or_else(bad)?);
        Ok((label, kind, self.numbers(sec.name, l.no, params)?, l.no))
    }
}

/// Splits the text into sections (comments `%`, `#` and blank lines skipped).
pub(super) fn split_sections<'a>(text: &'a str, path: &Path) -> Result<Vec<Section<'a>>> {
    let mut sections: Vec<Section<'a>> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let no = i + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('%') || line.starts_with('#') {
            continue;
        }
        if line.starts_with('[')
            && line.ends_with(']')
            && !line.contains('=')
            && !line.contains(',')
        {
            sections.push(Section {
                name: line,
                line: no,
                entries: Vec::new(),
                raw: Vec::new(),
            });
            continue;
        }
        let Some(sec) = sections.last_mut() else {
            return Err(AnfisError::Fis {
                path: path.to_path_buf(),
                section: "(none)".into(),
                line: no,
                message: "text before the first [section]".into(),
            });
        };
        sec.raw.push((no, line));
        if let Some((k, v)) = line.split_once('=') {
            sec.entries.push(Line {
                no,
                key: k.trim(),
                value: v,
            });
        }
    }
    Ok(sections)
}
