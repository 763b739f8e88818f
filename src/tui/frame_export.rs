//! One key writes the current view twice: as plain text (the whole dashboard at the
//! terminal's size, drawn without colour) and as an SVG figure of the field (the plume as it
//! is now, every robot's path coloured by phase, the source), both in `figures/` of the
//! dashboard's folder, named after the preset, the navigators, the seed and the time
//! (`paper-test2-anfis-vs-moth-seed2-t61.8s.svg`), never replacing a file (a fresh number
//! instead) and never written outside (a `figures` that is a link elsewhere is refused, as
//! `save.rs` rules). The figure is drawn by the figure layer (`plot`), which the binary hands
//! the dashboard as a [`FigureWriter`]: the dashboard does not import it.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

use crate::experiment::{Preset, TraceRow};
use crate::sim::World;

use super::app::App;
use super::error::{Refusal, TuiError};
use super::field_text::buffer_text;
use super::files::fresh_path;
use super::render::Ui;
use super::save::{self, FIGURES_DIR, Place};
use super::theme::Colors;
use super::theme::{Marker, Theme};

/// What a frame's figure shows.
pub struct FrameFigure<'a> {
    /// The preset in use (its area and source).
    pub preset: &'a Preset,
    /// The world at the frame's time (the plume drawn is its concentration now).
    pub world: &'a World,
    /// Every robot's path so far, with its name (the episode's first).
    pub paths: Vec<(String, &'a [TraceRow])>,
    /// `paper-test2.ron · anfis vs moth · seed 2 · t = 61.8 s`.
    pub title: String,
}

/// Writes a frame's figure as SVG to a path (atomically); an error in words.
pub type DrawFigure = dyn Fn(&FrameFigure<'_>, &Path) -> Result<(), String> + Send + Sync;

/// What draws exported frames' figures.
#[derive(Clone)]
pub struct FigureWriter(pub Arc<DrawFigure>);

impl std::fmt::Debug for FigureWriter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("FigureWriter")
    }
}

/// A name's characters kept in a file name: letters, digits, `.`, `_`; the rest become `-`.
fn file_part(s: &str) -> String {
    s.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '.' || c == '_' {
                c
            } else {
                '-'
            }
        })
        .collect()
}

impl App {
    /// The navigators of the view, the episode's first (`anfis:fu-anfis.ron`, `moth`).
    fn view_names(&self) -> Vec<String> {
        std::iter::once(self.episode().nav_label().to_string())
            .chain((self.episode().race().rivals().iter()).map(|r| r.entry().label.clone()))
            .collect()
    }

    /// The stem both files share: preset, navigators, seed and time, free in `dir` for both.
    fn frame_stem(&self, dir: &Path) -> String {
        let preset = self.preset().name();
        let preset = preset.strip_suffix(".ron").unwrap_or(preset);
        let preset = preset.rsplit(['/', ':']).next().unwrap_or(preset);
        let navs: Vec<String> = (self.view_names().iter())
            .map(|n| file_part(n.strip_suffix(".ron").unwrap_or(n)))
            .collect();
        let stem = format!(
            "{}-{}-seed{}-t{:.1}s",
            file_part(preset),
            navs.join("-vs-"),
            self.episode().running_seed(),
            self.episode().world().time_s()
        );
        // The first name whose .txt and .svg are both free.
        let txt = fresh_path(dir, &stem, "txt");
        let mut k = 1;
        let mut name = txt
            .file_stem()
            .map_or(stem.clone(), |s| s.to_string_lossy().into());
        while dir.join(format!("{name}.svg")).exists() && k < 10_000 {
            k += 1;
            name = format!("{stem}-x{k}");
        }
        name
    }

    /// Writes the view as text (the dashboard at `size`, no colour) and, with a figure
    /// writer, as SVG; what the message line says, or why nothing was written.
    pub fn export_frame(&self, size: (u16, u16)) -> Result<String, TuiError> {
        let dir = self.root().join(FIGURES_DIR);
        if let Place::Outside { resolved, .. } =
            save::place(self.root(), Path::new(FIGURES_DIR).join("x").as_path())
        {
            return Err(Refusal::CannotRun(format!(
                "{FIGURES_DIR}/ leads outside this folder (to {}): frames are not written there",
                resolved.parent().unwrap_or(&resolved).display()
            ))
            .into());
        }
        let stem = self.frame_stem(&dir);
        let txt: PathBuf = dir.join(format!("{stem}.txt"));
        let area = Rect::new(0, 0, size.0.max(1), size.1.max(1));
        let mut buf = Buffer::empty(area);
        Ui::new(Theme::new(Colors::None), Marker::Braille).draw_buf(self, area, &mut buf);
        let text = buffer_text(&buf);
        save::write_file(&txt, |p| {
            crate::base::write_atomic_bytes(p, text.as_bytes()).map_err(|cause| TuiError::File {
                path: p.to_path_buf(),
                cause,
            })
        })?;
        let Some(writer) = self.figure_writer() else {
            return Ok(format!(
                "frame written to {} (no figure writer here: no SVG)",
                txt.display()
            ));
        };
        let svg = dir.join(format!("{stem}.svg"));
        let world = self.episode().world();
        let mut paths = vec![(self.view_names()[0].clone(), self.episode().get().trace())];
        for r in self.episode().race().rivals() {
            paths.push((r.entry().label.clone(), r.episode().trace()));
        }
        let figure = FrameFigure {
            preset: self.preset().get(),
            world,
            paths,
            title: format!(
                "{} · {} · seed {} · t = {:.1} s",
                self.preset().name(),
                self.view_names().join(" vs "),
                self.episode().running_seed(),
                world.time_s()
            ),
        };
        (writer.0)(&figure, &svg)
            .map_err(|e| Refusal::CannotRun(format!("{}: {e}", svg.display())))?;
        Ok(format!(
            "frame written to {} and {}",
            txt.display(),
            svg.display()
        ))
    }
}
