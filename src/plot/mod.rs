//! Figures as SVG or PNG, drawn by hand with no system font or display dependency: search
//! trajectories over the mean plume ([`trajectory`]), training RMSE curves ([`rmse`]), a model's
//! membership functions ([`mfs`]) and a chart of `eval` summaries ([`eval_chart`]). Inputs are
//! read here too (trace and log CSV, eval JSON), with errors that name the file and line.
//! Imports the simulator, the ANFIS engine and the experiment layer; no UI code.

pub mod eval_chart;
pub mod mfs;
pub mod rmse;
pub mod svg;
pub mod trajectory;

mod axes;
mod item;
mod legend;
mod markup;
mod png;

use std::path::Path;

/// Why a figure could not be made; the message names the file (and line) at fault.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct PlotError(pub String);

pub type Result<T> = std::result::Result<T, PlotError>;

pub(crate) fn err<T>(msg: impl Into<String>) -> Result<T> {
    Err(PlotError(msg.into()))
}

/// Output formats, chosen by the output file's extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Format {
    Svg,
    Png,
}

impl Format {
    /// The format of `path` from its extension: `.svg` or `.png`.
    pub fn from_path(path: &Path) -> Result<Format> {
        let ext = path
            .extension()
            .map(|e| e.to_string_lossy().to_ascii_lowercase());
        match ext.as_deref() {
            Some("svg") => Ok(Format::Svg),
            Some("png") => Ok(Format::Png),
            Some(other) => err(format!(
                "{}: unknown figure format `.{other}`; use .svg or .png",
                path.display()
            )),
            None => err(format!(
                "{}: no extension; name the figure FILE.svg or FILE.png",
                path.display()
            )),
        }
    }
}

/// Reads a whole text file, naming it in the error.
pub(crate) fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path)
        .map_err(|e| PlotError(format!("{}: cannot read: {e}", path.display())))
}

/// A CSV file with a header row, split into fields (no quoting: the project's CSV files
/// hold numbers and bare words only).
pub(crate) struct Csv {
    pub file: String,
    pub header: Vec<String>,
    /// (1-based line number, fields).
    pub rows: Vec<(usize, Vec<String>)>,
}

impl Csv {
    pub fn parse(text: &str, file: &str) -> Result<Csv> {
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim_end_matches('\r')))
            .filter(|(_, l)| !l.trim().is_empty());
        let Some((_, head)) = lines.next() else {
            return err(format!("{file}: empty file, expected a CSV header"));
        };
        let header: Vec<String> = head.split(',').map(|s| s.trim().to_string()).collect();
        let mut rows = Vec::new();
        for (n, line) in lines {
            let fields: Vec<String> = line.split(',').map(|s| s.trim().to_string()).collect();
            if fields.len() != header.len() {
                return err(format!(
                    "{file}:{n}: expected {} fields ({}), got {}",
                    header.len(),
                    header.join(","),
                    fields.len()
                ));
            }
            rows.push((n, fields));
        }
        Ok(Csv {
            file: file.to_string(),
            header,
            rows,
        })
    }

    /// Index of a named column, or an error naming the file and its header.
    pub fn column(&self, name: &str) -> Result<usize> {
        self.header.iter().position(|h| h == name).ok_or_else(|| {
            PlotError(format!(
                "{}:1: no `{name}` column in the header `{}`",
                self.file,
                self.header.join(",")
            ))
        })
    }

    /// Field `col` of a row as a finite number.
    pub fn number(&self, line: usize, fields: &[String], col: usize) -> Result<f64> {
        let s = &fields[col];
        s.parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| {
                PlotError(format!(
                    "{}:{line}: `{}` is not a finite number: `{s}`",
                    self.file, self.header[col]
                ))
            })
    }
}

/// The figure's bytes in `format`.
pub fn encode(svg: &svg::Svg, format: Format) -> Result<Vec<u8>> {
    match format {
        Format::Svg => Ok(svg.finish().into_bytes()),
        Format::Png => png::render(svg),
    }
}

/// Writes a finished figure to `path` atomically, in the format its extension names; returns
/// the number of bytes written.
pub fn write_figure(path: &Path, svg: &svg::Svg) -> Result<usize> {
    let bytes = encode(svg, Format::from_path(path)?)?;
    crate::base::write_atomic(path, |w| std::io::Write::write_all(w, &bytes))
        .map_err(|e| PlotError(format!("{}: cannot write the figure: {e}", path.display())))?;
    Ok(bytes.len())
}
