//! The seam to the ANFIS engine (`crate::anfis`): loading and saving models, what the
//! membership-function panel draws, and the training job (data from a CSV file or generated
//! now from the current instructor, then hybrid learning on a worker thread).

use std::path::Path;

use crate::anfis::{self, Control, Mf, MfKind, TrainData, TrainParams};
use crate::base::Checked;
use crate::experiment::generate::GenerateSpec;
use crate::experiment::{NavigatorKind, Preset, Sweep};
use crate::nav::{Input, InputRow};
use crate::sim::Readings;

use super::error::TuiError;
use super::train::{Job, Progress};

/// A trained ANFIS model.
pub type Model = anfis::Model;

/// Epochs of a dashboard training run (the paper's FU-ANFIS setting: 2 gaussmf per input).
pub const EPOCHS: usize = 50;
/// Searches generated for a training run when no data set is given.
pub const GENERATED_SEEDS: u64 = 6;

/// One input as the panel shows it.
#[derive(Debug, Clone, PartialEq)]
pub struct InputView {
    /// The input's name in the model.
    pub name: String,
    /// The input's range in the model (its training data's).
    pub range: [f64; 2],
    /// Its membership functions.
    pub mfs: Vec<Mf>,
    /// The input's current value, when the robot is sensing.
    pub value: Option<f64>,
}

/// What the membership-function panel draws.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct MfView {
    /// One per model input, in order.
    pub inputs: Vec<InputView>,
    /// The strongest rules now: label (each input's MF number) and normalised firing strength.
    pub rules: Vec<(String, f64)>,
}

/// Reads a model file.
pub fn load(path: &Path) -> Result<Model, TuiError> {
    Ok(anfis::load_model(path)?)
}

/// Writes a model file atomically, creating its folder.
pub fn save(model: &Model, path: &Path) -> Result<(), TuiError> {
    make_parent(path)?;
    Ok(anfis::save_model(model, path)?)
}

/// Creates the folder `path` is to be written in.
pub(super) fn make_parent(path: &Path) -> Result<(), TuiError> {
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|source| TuiError::File {
            path: dir.to_path_buf(),
            source,
        })?;
    }
    Ok(())
}

/// The model's input values for these readings, as the navigator builds them: a model that
/// drives (the paper's six inputs, or x1 .. x6 by position) gets the navigator's row; any
/// other model gets the inputs whose names it shares with the row's, the rest unknown.
pub fn input_values(model: &Model, r: &Readings) -> Vec<Option<f64>> {
    let row = InputRow::PAPER;
    if row.check_model(model).is_ok() {
        return row.row(r).into_iter().map(Some).collect();
    }
    model
        .inputs
        .iter()
        .map(|v| Input::from_name(&v.name).map(|i| i.value(r)))
        .collect()
}

/// The panel's view of `model` at the current readings.
pub fn mf_view(model: &Model, readings: Option<&Readings>) -> MfView {
    let values: Vec<Option<f64>> = match readings {
        Some(r) => input_values(model, r),
        None => vec![None; model.n_inputs()],
    };
    let inputs = model
        .inputs
        .iter()
        .zip(&values)
        .map(|(v, &value)| InputView {
            name: v.name.clone(),
            range: v.range,
            mfs: v.mfs.clone(),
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
    preset: &Checked<Preset>,
    nav: NavigatorKind,
    seed: u64,
) -> Result<TrainData, TuiError> {
    if let Some(path) = data {
        return Ok(anfis::read_csv(path)?.into_train_data()?);
    }
    // Only the instructors teach: with zigzag or ANFIS running, the moth method does.
    let nav = match nav {
        NavigatorKind::Moth | NavigatorKind::Bayes | NavigatorKind::Infotaxis => nav,
        NavigatorKind::Zigzag | NavigatorKind::Anfis => NavigatorKind::Moth,
    };
    let spec = GenerateSpec {
        sweep: Sweep {
            presets: vec![("dashboard".into(), preset.clone())],
            navigators: vec![nav.factory(None)],
            starts: Vec::new(),
            seeds: (seed..seed + GENERATED_SEEDS).collect(),
        },
        every: 1,
        include_failures: false,
        raw_command: false,
        driver: None,
    };
    let got = spec.run(&|| {})?;
    if got.is_empty() {
        return Err(TuiError::Refused(format!(
            "{nav} found the source in none of {} searches: no rows to learn from",
            got.episodes
        )));
    }
    Ok(got.train_data()?)
}

/// Every `k`-th row (k = 4) goes to the checking set, the rest to training.
fn split(d: &TrainData) -> Result<(TrainData, TrainData), TuiError> {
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
    let named = |x, y| -> Result<TrainData, TuiError> {
        let mut t = TrainData::new(x, y, n)?;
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
    preset: &Checked<Preset>,
    nav: NavigatorKind,
    seed: u64,
) -> Result<Job<Model>, TuiError> {
    if data.is_none() && nav == NavigatorKind::Anfis {
        return Err(TuiError::Refused(
            "the data is generated from an instructor: choose zigzag, moth or bayes (n, N) first"
                .into(),
        ));
    }
    let (data, preset) = (data.map(Path::to_path_buf), preset.clone());
    Job::spawn("anfis-train", move |p: &Progress<Model>| {
        let all = training_data(data.as_deref(), &preset, nav, seed)?;
        let (train, check) = split(&all)?;
        let params = TrainParams {
            mfs: vec![2; train.n_inputs()],
            mf_kind: MfKind::Gauss,
            epochs: EPOCHS,
            ..TrainParams::default()
        }
        .check()?;
        // Each epoch's model goes with its report: the snapshot the dashboard keeps (and
        // autosaves on SIGHUP).
        let outcome = params.fit(&train, Some(&check), |r, m| {
            if p.report(r.clone(), Some(m.clone())) {
                Control::Continue
            } else {
                Control::Cancel
            }
        })?;
        Ok(outcome.best_check.unwrap_or(outcome.model))
    })
    .map_err(|e| TuiError::Refused(format!("cannot start the training thread: {e}")))
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::base::Validate;
    use crate::nav::{AnfisNav, NavContext, Navigator, Phase, ZigzagParams};

    /// A model of the six inputs whose command is psi itself: the navigator's command tells
    /// which heading it fed the model.
    fn heading_model() -> Model {
        let names: Vec<String> = InputRow::PAPER
            .names()
            .iter()
            .map(|s| s.to_string())
            .collect();
        let ranges = [
            [-2.0, 2.0],
            [-2.0, 2.0],
            [0.0, 10.0],
            [0.0, 100.0],
            [-50.0, 50.0],
            [0.0, std::f64::consts::TAU],
        ];
        let mut m = Model::grid(
            &names,
            &ranges,
            &[2; 6],
            MfKind::Gauss,
            "psi_c",
            [-4.0, 4.0],
        )
        .expect("grid model");
        // Every rule outputs 0.1 psi: a command the navigator does not wrap.
        let c: Vec<f64> = (0..m.n_rules())
            .flat_map(|_| [0.0, 0.0, 0.0, 0.0, 0.0, 0.1, 0.0])
            .collect();
        m.set_consequents(c).expect("consequents");
        m
    }

    #[test]
    fn the_mf_view_and_the_navigator_build_the_same_row_for_negative_headings() {
        let model = heading_model();
        let zz = ZigzagParams::default().check().expect("valid");
        let mut nav = AnfisNav::new(Arc::new(model.clone()), zz, NavContext::default())
            .expect("the model takes the six inputs");
        for psi in [-3.0, -2.0, -0.5, -1e-9, 0.0, 1.0, 3.1] {
            let mut r = Readings::at(12.0, 40.0, -7.5, psi, 0.9, -0.2);
            r.rho = 2.5;
            r.detected = true;
            let view = mf_view(&model, Some(&r));
            let shown: Vec<f64> = view
                .inputs
                .iter()
                .map(|i| i.value.expect("known"))
                .collect();
            assert_eq!(shown, InputRow::PAPER.row(&r), "psi {psi}");
            let heading = shown[5];
            assert!((0.0..std::f64::consts::TAU).contains(&heading), "psi {psi}");
            // The navigator's command is what the model gives for the view's row.
            let d = nav.decide(&r);
            assert_eq!(d.phase, Phase::Anfis);
            let expected = model.eval(&shown).expect("evaluates");
            assert!(
                (d.psi_c - expected).abs() < 1e-12,
                "psi {psi}: {} vs {expected}",
                d.psi_c
            );
            assert!((expected - 0.1 * heading).abs() < 1e-9, "psi {psi}");
            // The rules the panel lists fire on that row.
            let w = model.firing_strengths(&shown).expect("fires");
            let best = (0..w.len())
                .max_by(|&a, &b| w[a].total_cmp(&w[b]))
                .expect("rules");
            assert!(view.rules[0].0.starts_with(&format!("rule {} ", best + 1)));
        }
    }
}
