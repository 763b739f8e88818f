//! RMSE curves (the paper's Fig. 7): training (solid) and checking (dashed) RMSE per epoch from
//! `anfis-osl train --log` files or from the training record stored in a model file, several
//! series in one figure with a legend.

use crate::anfis::{AnfisError, log};
use std::path::Path;

use super::axes::{Frame, nice_ceil};
use super::input::read_text;
use super::item::{Anchor, Stroke};
use super::legend::{SERIES, Swatch, legend};
use super::svg::Svg;
use super::{PlotError, Result};

/// One training run's RMSE per epoch.
#[derive(Debug, Clone, PartialEq)]
pub struct RmseSeries {
    /// Legend label.
    pub label: String,
    /// (epoch, rmse) of the training data.
    pub train: Vec<(f64, f64)>,
    /// (epoch, rmse) of the checking data; empty without checking data.
    pub check: Vec<(f64, f64)>,
}

/// Parses a training log with the log's own reader ([`log::parse_log`]: the header
/// `epoch,rmse_train,rmse_check,step,epochs`, `rmse_check` may be empty); `file` names it in
/// errors, worded as the figures' other inputs word theirs (`file:line: what`); `label` is the
/// series' legend label.
pub fn parse_log(text: &str, file: &str, label: &str) -> Result<RmseSeries> {
    let rows = log::parse_log(text, Path::new(file)).map_err(|e| located(e, file))?;
    let mut s = RmseSeries {
        label: label.to_string(),
        train: Vec::new(),
        check: Vec::new(),
    };
    for r in rows {
        let epoch = r.epoch as f64;
        s.train.push((epoch, r.rmse_train));
        if let Some(c) = r.rmse_check {
            s.check.push((epoch, c));
        }
    }
    Ok(s)
}

/// A log reader's error as a located figure-input error.
fn located(e: AnfisError, file: &str) -> PlotError {
    let parse = |line, message| PlotError::Parse {
        file: file.to_string(),
        line,
        message,
    };
    match e {
        AnfisError::LogValue {
            line,
            column,
            value,
            ..
        } => {
            let name = column
                .checked_sub(1)
                .and_then(|c| log::COLUMNS.get(c))
                .copied()
                .unwrap_or("?");
            let what = match name {
                "epoch" | "rmse_train" | "rmse_check" | "step" => "a finite number",
                _ => crate::anfis::log_value_kind(column),
            };
            parse(line, format!("`{name}` is not {what}: `{value}`"))
        }
        AnfisError::Csv { line, message, .. } => parse(line, message),
        other => PlotError::Model(other),
    }
}

/// Reads a training log file.
pub fn read_log(path: &Path, label: &str) -> Result<RmseSeries> {
    parse_log(&read_text(path)?, &path.display().to_string(), label)
}

/// The RMSE record stored in a model file (`training.rmse_train`, `training.rmse_check`).
pub fn read_model_history(path: &Path, label: &str) -> Result<RmseSeries> {
    let model = crate::anfis::load_model(path)?;
    let file = path.display().to_string();
    let Some(meta) = model.training else {
        return Err(invalid(
            &file,
            "the model has no training record (no `training` field)",
        ));
    };
    if meta.rmse_train.is_empty() {
        return Err(invalid(&file, "the model's training record has no epochs"));
    }
    let numbered = |v: &[f64]| -> Vec<(f64, f64)> {
        v.iter()
            .enumerate()
            .map(|(k, &r)| ((k + 1) as f64, r))
            .collect()
    };
    Ok(RmseSeries {
        label: label.to_string(),
        train: numbered(&meta.rmse_train),
        check: numbered(&meta.rmse_check),
    })
}

/// Draws the curves; the RMSE axis starts at 0 unless `zoom`, which fits it to the data.
pub fn draw(series: &[RmseSeries], title: Option<&str>, y_label: &str, zoom: bool) -> Svg {
    let all = || {
        series
            .iter()
            .flat_map(|s| s.train.iter().chain(&s.check))
            .filter(|p| p.0.is_finite() && p.1.is_finite())
    };
    let e_max = all().map(|p| p.0).fold(1.0, f64::max);
    let r_max = all().map(|p| p.1).fold(0.0, f64::max);
    let r_min = all().map(|p| p.1).fold(f64::INFINITY, f64::min);
    let (y0, y1) = if zoom && r_min.is_finite() && r_max > r_min {
        let pad = 0.05 * (r_max - r_min);
        (r_min - pad, r_max + pad)
    } else {
        (0.0, nice_ceil(r_max * 1.05))
    };
    let top = if title.is_some() { 34.0 } else { 16.0 };
    let frame = Frame {
        left: 70.0,
        top,
        width: 520.0,
        height: 340.0,
        x0: 0.0,
        x1: nice_ceil(e_max),
        y0,
        y1,
    };
    let mut svg = Svg::new(70.0 + 520.0 + 220.0, top + 340.0 + 52.0);
    if let Some(t) = title {
        svg.text(
            frame.left + frame.width / 2.0,
            20.0,
            14.0,
            Anchor::Middle,
            t,
        );
    }
    frame.y_grid(&mut svg);
    let mut entries = Vec::new();
    for (k, s) in series.iter().enumerate() {
        let color = SERIES[k % SERIES.len()];
        let solid = Stroke::solid(color, 1.6);
        let dashed = Stroke {
            dash: Some("6 4"),
            ..solid
        };
        let pts = |v: &[(f64, f64)]| -> Vec<(f64, f64)> {
            v.iter()
                .map(|&(e, r)| frame.point(e, r.clamp(y0, y1)))
                .collect()
        };
        svg.group("series", &[("data-label", &s.label)], |svg| {
            svg.polyline(&pts(&s.train), solid);
            entries.push((Swatch::Line(solid), format!("{} (training)", s.label)));
            if !s.check.is_empty() {
                svg.polyline(&pts(&s.check), dashed);
                entries.push((Swatch::Line(dashed), format!("{} (checking)", s.label)));
            }
        });
    }
    frame.axes(&mut svg, "epoch", y_label);
    legend(&mut svg, frame.left + frame.width + 12.0, top, &entries);
    svg
}

fn invalid(file: &str, message: &str) -> PlotError {
    PlotError::Invalid {
        file: file.to_string(),
        message: message.to_string(),
    }
}
