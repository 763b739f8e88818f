//! Sweep files: base presets and the fields to sweep, in RON (docs/cluster.md). Each listed
//! preset is returned with the line that lists it and each axis knows its `FILE:LINE`, so that
//! errors about them name the sweep file and the line.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::grid::{Axis, Grid};
use crate::experiment::core::preset::PresetError;
use crate::experiment::error::ExperimentError;
use ron::Value;

/// A sweep file: base presets and the fields to sweep.
///
/// ```ron
/// (
///     // Paths relative to this file.
///     presets: ["../presets/paper-test2.ron"],
///     set: [
///         ("wind.u0.0", [0.5, 1.0, 1.5]),
///         ("noise.zeta", [1, 3, 5]),
///     ],
/// )
/// ```
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SweepFile {
    #[serde(default)]
    presets: Vec<PathBuf>,
    set: Vec<(String, Vec<Value>)>,
}

/// The 1-based line of the first `needle` in `src` at or after byte `from`, and the byte after
/// it (the line of `from` when it is not there).
fn line_of(src: &str, needle: &str, from: usize) -> (usize, usize) {
    let from = from.min(src.len());
    let at = src
        .get(from..)
        .and_then(|rest| rest.find(needle))
        .map_or(from, |i| from + i);
    let line = src.get(..at).map_or(1, |s| s.matches('\n').count() + 1);
    (line, at + needle.len().min(src.len() - at))
}

/// Reads a sweep file: its base presets (relative to the file), each with the line that lists
/// it, and its grid, each axis knowing its line; errors name the file and the line.
pub fn load_sweep_file(path: &Path) -> Result<(Vec<(PathBuf, usize)>, Grid), ExperimentError> {
    let file = crate::base::text::path(path);
    let src =
        crate::base::read_text(path, crate::base::read::MAX_SMALL_FILE).map_err(|source| {
            ExperimentError::Io {
                path: path.to_path_buf(),
                source,
            }
        })?;
    let parsed: SweepFile = ron::from_str(&src).map_err(|e| {
        ExperimentError::Preset(PresetError::Parse {
            file: file.clone(),
            line: e.span.start.line,
            col: e.span.start.col,
            what: crate::base::text::message(&e.code.to_string()),
        })
    })?;
    let dir = path.parent().unwrap_or(Path::new(""));
    let (list, _) = line_of(&src, "presets", 0);
    let mut from = 0;
    let mut presets = Vec::with_capacity(parsed.presets.len());
    for p in &parsed.presets {
        // The line that names it, when it is written without escapes; else the list's.
        let quoted = format!("{:?}", p.to_string_lossy());
        let line = match src.get(from..).and_then(|rest| rest.find(&quoted)) {
            Some(_) => {
                let (line, next) = line_of(&src, &quoted, from);
                from = next;
                line
            }
            None => list,
        };
        presets.push((dir.join(p), line));
    }
    let mut grid = Grid::default();
    let mut from = 0;
    for (field, values) in parsed.set {
        let (line, next) = line_of(&src, &format!("{field:?}"), from);
        from = next;
        let origin = format!("{file}:{line}");
        let mut axis = Axis::new(&field, values).map_err(|e| ExperimentError::BadSweep {
            what: format!("{origin}: {e}"),
        })?;
        axis.origin = Some(origin);
        grid.push(axis)?;
    }
    Ok((presets, grid))
}
