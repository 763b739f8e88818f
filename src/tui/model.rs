//! The seam to the ANFIS engine (`crate::anfis`): loading and saving models, what the
//! membership-function panel draws, and the training job (data from a CSV file or generated
//! now from the current instructor, then hybrid learning on a worker thread).

use std::path::Path;
use std::time::Instant;

use crate::anfis::{self, Control, Mf, MfKind, TrainData, TrainParams};
use crate::experiment::generate::{COLUMNS, GenerateSpec};
use crate::experiment::{NavigatorKind, Preset};
use crate::sim::Readings;

use super::train::{EpochInfo, Job, Progress};

/// A trained ANFIS model.
pub type Model = anfis::Model;

/// Epochs of a dashboard training run (the paper's FU-ANFIS setting: 2 gaussmf per input).
pub const EPOCHS: usize = 50;
/// Searches generated for a training run when no data set is given.
pub const GENERATED_SEEDS: u64 = 6;

/// One membership function's shape, as the panel evaluates it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MfShape {
    /// MATLAB gaussmf [sigma c].
    Gauss { sigma: f64, c: f64 },
    /// MATLAB gbellmf [a b c].
    Bell { a: f64, b: f64, c: f64 },
}

impl MfShape {
    pub fn grade(&self, x: f64) -> f64 {
        match *self {
            MfShape::Gauss { sigma, c } => {
                let z = (x - c) / sigma;
                (-0.5 * z * z).exp()
            }
            MfShape::Bell { a, b, c } => 1.0 / (1.0 + ((x - c) / a).abs().powf(2.0 * b)),
        }
    }
}

/// One input as the panel shows it.
#[derive(Debug, Clone, PartialEq)]
pub struct InputView {
    pub name: String,
    pub range: [f64; 2],
    pub mfs: Vec<MfShape>,
    /// The input's current value, when the robot is sensing.
    pub value: Option<f64>,
}

/// What the membership-function panel draws.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MfView {
    pub inputs: Vec<InputView>,
    /// The strongest rules now: label (each input's MF number) and normalised firing strength.
    pub rules: Vec<(String, f64)>,
}

/// The engine's error with its causes (an I/O error's Display names only the file).
fn describe(e: &anfis::AnfisError) -> String {
    let mut s = e.to_string();
    let mut src = std::error::Error::source(e);
    while let Some(c) = src {
        s.push_str(&format!(": {c}"));
        src = c.source();
    }
    s
}

/// Reads a model file.
pub fn load(path: &Path) -> Result<Model, String> {
    anfis::load_model(path).map_err(|e| {
        let s = describe(&e);
        if s.contains(&path.display().to_string()) {
            s
        } else {
            format!("{}: {s}", path.display())
        }
    })
}

/// Writes a model file atomically, creating its folder.
pub fn save(model: &Model, path: &Path) -> Result<(), String> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    anfis::save_model(model, path).map_err(|e| describe(&e))
}

/// The robot's readings as the model's input row: the inputs named like the generated data's
/// columns (u_x, u_y, rho, x, y, psi) take those readings; `None` for any other name.
fn input_value(name: &str, r: &Readings) -> Option<f64> {
    match name {
        "u_x" => Some(r.u_x),
        "u_y" => Some(r.u_y),
        "rho" => Some(r.rho),
        "x" => Some(r.x),
        "y" => Some(r.y),
        "psi" => Some(r.psi),
        _ => None,
    }
}

/// The panel's view of `model` at the current readings.
pub fn mf_view(model: &Model, readings: Option<&Readings>) -> MfView {
    let values: Vec<Option<f64>> = model
        .inputs
        .iter()
        .map(|v| readings.and_then(|r| input_value(&v.name, r)))
        .collect();
    let inputs = model
        .inputs
        .iter()
        .zip(&values)
        .map(|(v, &value)| InputView {
            name: v.name.clone(),
            range: v.range,
            mfs: v
                .mfs
                .iter()
                .map(|m| match *m {
                    Mf::Gauss { sigma, c } => MfShape::Gauss { sigma, c },
                    Mf::GBell { a, b, c } => MfShape::Bell { a, b, c },
                })
                .collect(),
            value,
        })
        .collect();
    let mut rules = Vec::new();
    let row: Option<Vec<f64>> = values.iter().copied().collect();
    if let Some(w) = row.and_then(|x| model.firing_strengths(&x).ok()) {
        let mut order: Vec<usize> = (0..w.len()).collect();
        order.sort_by(|&a, &b| w[b].total_cmp(&w[a]));
        for r in order.into_iter().take(3).filter(|&r| w[r] > 0.0) {
            let mfs: Vec<String> = model.rule(r).iter().map(|k| (k + 1).to_string()).collect();
            rules.push((format!("rule {} (mf {})", r + 1, mfs.join(" ")), w[r]));
        }
    }
    MfView { inputs, rules }
}

/// Training data: a CSV data set (`data`), or rows generated now on the preset by `nav` if it
/// is an instructor (moth or bayes), else by the moth method.
fn training_data(
    data: Option<&Path>,
    preset: &Preset,
    nav: NavigatorKind,
    seed: u64,
) -> Result<TrainData, String> {
    if let Some(path) = data {
        return anfis::read_csv(path)
            .and_then(|d| d.into_train_data())
            .map_err(|e| describe(&e));
    }
    // Only the instructors teach: with zigzag or ANFIS running, the moth method does.
    let nav = match nav {
        NavigatorKind::Moth | NavigatorKind::Bayes => nav,
        NavigatorKind::Zigzag | NavigatorKind::Anfis => NavigatorKind::Moth,
    };
    let spec = GenerateSpec {
        instructors: vec![nav],
        presets: vec![("dashboard".into(), preset.clone())],
        starts: Vec::new(),
        seeds: (seed..seed + GENERATED_SEEDS).collect(),
        every: 1,
        include_failures: false,
        raw_command: false,
        driver: None,
    };
    let got = spec.run(&|| {}).map_err(|(name, errs)| {
        let lines: Vec<String> = errs
            .iter()
            .map(|e| format!("{}: {}", e.path, e.message))
            .collect();
        format!("{name}: {}", lines.join("; "))
    })?;
    if got.rows.is_empty() {
        return Err(format!(
            "{nav} found the source in none of {} searches: no rows to learn from",
            got.episodes
        ));
    }
    let n = COLUMNS.len() - 1;
    let mut x = Vec::with_capacity(got.rows.len() * n);
    let mut y = Vec::with_capacity(got.rows.len());
    for r in &got.rows {
        x.extend_from_slice(&r[..n]);
        y.push(r[n]);
    }
    let mut d = TrainData::new(x, y, n).map_err(|e| describe(&e))?;
    d.input_names = COLUMNS[..n].iter().map(|s| s.to_string()).collect();
    d.output_name = COLUMNS[n].to_string();
    Ok(d)
}

/// Every `k`-th row (k = 4) goes to the checking set, the rest to training.
fn split(d: &TrainData) -> Result<(TrainData, TrainData), String> {
    let n = d.n_inputs();
    let (mut tx, mut ty, mut cx, mut cy) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for (i, (row, &y)) in d.x.chunks_exact(n).zip(&d.y).enumerate() {
        if i % 4 == 3 {
            cx.extend_from_slice(row);
            cy.push(y);
        } else {
            tx.extend_from_slice(row);
            ty.push(y);
        }
    }
    let named = |x, y| -> Result<TrainData, String> {
        let mut t = TrainData::new(x, y, n).map_err(|e| describe(&e))?;
        t.input_names = d.input_names.clone();
        t.output_name = d.output_name.clone();
        Ok(t)
    };
    Ok((named(tx, ty)?, named(cx, cy)?))
}

/// Starts training in the background: on the CSV file `data`, or on data generated now from
/// `nav`'s searches on the preset (seeds `seed` ..). A quarter of the rows check.
pub fn start_training(
    data: Option<&Path>,
    preset: &Preset,
    nav: NavigatorKind,
    seed: u64,
) -> Result<Job<Model>, String> {
    if data.is_none() && nav == NavigatorKind::Anfis {
        return Err(
            "the data is generated from an instructor: choose zigzag, moth or bayes (n, N) first"
                .into(),
        );
    }
    let (data, preset) = (data.map(Path::to_path_buf), preset.clone());
    Job::spawn("anfis-train", move |p: &Progress<Model>| {
        let started = Instant::now();
        let all = training_data(data.as_deref(), &preset, nav, seed)?;
        let (train, check) = split(&all)?;
        let params = TrainParams {
            mfs: vec![2; train.n_inputs()],
            mf_kind: MfKind::Gauss,
            epochs: EPOCHS,
            ..TrainParams::default()
        }
        .check()
        .map_err(|e| describe(&e))?;
        let outcome = params
            .fit(&train, Some(&check), |r, _| {
                let info = EpochInfo {
                    epoch: r.epoch,
                    epochs: r.epochs,
                    rmse_train: r.rmse_train,
                    rmse_check: r.rmse_check,
                    step: r.step,
                    seconds: started.elapsed().as_secs_f64(),
                };
                if p.report(info, None) {
                    Control::Continue
                } else {
                    Control::Cancel
                }
            })
            .map_err(|e| describe(&e))?;
        Ok(outcome.best_check.unwrap_or(outcome.model))
    })
    .map_err(|e| format!("cannot start the training thread: {e}"))
}
