//! The seam to the ANFIS engine (`crate::anfis`): loading and saving models (size-capped,
//! regular files only), what the membership-function panel draws, and the training job of
//! the set-up dialog (data from CSV files or generated now by an instructor, then learning on
//! a worker thread).

use std::path::Path;

use nalgebra::Point2;

use crate::anfis::{self, Checking, Control, Dataset, Mf, Recipe};
use crate::base::Checked;
use crate::base::cost::Allow;
use crate::experiment::core::generate::{GenerateSpec, Generated};
use crate::experiment::{NavigatorKind, Preset, Sweep};
use crate::nav::{Input, InputRow};
use crate::sim::Readings;

use super::error::{Refusal, TuiError};
use super::form::SEED_LIMIT;
use super::train::{Job, Progress};
use super::train_spec::{CheckSpec, DataSpec, TrainSpec};
use crate::base::read::{MAX_DATA_FILE, MAX_MODEL_FILE, read_text};

/// A trained ANFIS model.
pub type Model = anfis::Model;

/// The strongest rules the panel's view lists (the panel shows as many as fit).
pub const RULES_LISTED: usize = 12;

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

/// Reads a model file, refusing what is not a regular file or is too large to be a model.
pub fn load(path: &Path) -> Result<Model, TuiError> {
    let text = read_text(path, MAX_MODEL_FILE).map_err(|source| TuiError::Read {
        path: path.to_path_buf(),
        cause: source,
    })?;
    Ok(anfis::file::from_ron(&text, path)?)
}

/// Whether the model can drive the anfis navigator (inputs it builds, a finder it has), and
/// if not why.
pub fn can_drive(model: &Model) -> Result<(), String> {
    crate::nav::check_model(model).map_err(|e| e.to_string())
}

/// Writes a model file atomically (its folder exists: `save::write_file` makes it).
pub fn save(model: &Model, path: &Path) -> Result<(), TuiError> {
    Ok(anfis::save_model(model, path)?)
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
    mf_view_of(model, values)
}

/// The panel's view of `model` given the row the navigator built for it (the inputs that
/// remember as the navigator remembers them).
pub fn mf_view_row(model: &Model, row: &[f64]) -> MfView {
    mf_view_of(model, row.iter().copied().map(Some).collect())
}

fn mf_view_of(model: &Model, values: Vec<Option<f64>>) -> MfView {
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
        for r in order.into_iter().take(RULES_LISTED).filter(|&r| w[r] > 0.0) {
            let mfs: Vec<String> = model.rule(r).iter().map(|k| (k + 1).to_string()).collect();
            rules.push((format!("rule {} (mf {})", r + 1, mfs.join(" ")), w[r]));
        }
    }
    MfView { inputs, rules }
}

/// Seeds of the training searches start here: search k of a run started at dashboard seed s
/// uses seed `TRAIN_SEEDS + (s + k) mod 2^63`, and the dashboard's own episodes run on seeds
/// below 2^63 (the form refuses others), so no training search is an episode that follows.
pub const TRAIN_SEEDS: u64 = SEED_LIMIT;

/// The seed of training search `k` of a run started at dashboard seed `seed`.
pub fn train_seed(seed: u64, k: u64) -> u64 {
    TRAIN_SEEDS | (seed.wrapping_add(k) & (SEED_LIMIT - 1))
}

/// Reads a CSV data set, refusing what is not a regular file or is too large to hold.
fn read_data(path: &Path) -> Result<Dataset, TuiError> {
    let text = read_text(path, MAX_DATA_FILE).map_err(|source| TuiError::Read {
        path: path.to_path_buf(),
        cause: source,
    })?;
    Ok(anfis::parse_csv(&text, path)?)
}

/// Rows generated now: `instructor`'s searches on the preset at each start, seeds from
/// [`train_seed`], a few at a time so a cancel is heard between them.
fn generate(
    preset: &Checked<Preset>,
    instructor: NavigatorKind,
    searches: usize,
    starts: &[Point2<f64>],
    seed: u64,
    p: &Progress<Model>,
) -> Result<Dataset, TuiError> {
    let total = searches * starts.len().max(1);
    let chunk = rayon::current_num_threads().max(2);
    let mut all: Option<Generated> = None;
    for first in (0..searches).step_by(chunk) {
        if p.cancelled() {
            return Err(Refusal::CancelledGenerating.into());
        }
        let done = first * starts.len().max(1);
        p.status(format!("generating: {done}/{total} {instructor} searches"));
        let seeds = (first..(first + chunk).min(searches)).map(|k| train_seed(seed, k as u64));
        let spec = GenerateSpec {
            sweep: Sweep {
                presets: vec![("dashboard".into(), preset.clone())],
                navigators: vec![instructor.factory(None)],
                starts: starts.to_vec(),
                seeds: seeds.collect(),
            },
            every: 1,
            include_failures: false,
            raw_command: false,
            driver: None,
            inputs: InputRow::PAPER,
        };
        let got = spec.run(&|| {})?;
        match &mut all {
            None => all = Some(got),
            Some(a) => a.append(&got)?,
        }
    }
    let got = all.ok_or(Refusal::NoSearches)?;
    if got.data.is_empty() {
        return Err(Refusal::NoRows {
            instructor,
            searches: got.tally.episodes,
        }
        .into());
    }
    p.status(format!(
        "generated: {} of {} searches found the source",
        got.tally.successes, got.tally.episodes
    ));
    Ok(got.data)
}

/// Starts training in the background as `spec` says, on `preset` (generated searches from
/// dashboard seed `seed`, see [`train_seed`]).
pub fn start_training(
    spec: TrainSpec,
    preset: &Checked<Preset>,
    seed: u64,
) -> Result<Job<Model>, TuiError> {
    let preset = preset.clone();
    Job::spawn("anfis-train", move |p: &Progress<Model>| {
        let data = match &spec.data {
            DataSpec::Generate {
                instructor,
                searches,
                starts,
            } => generate(&preset, *instructor, *searches, starts, seed, p)?,
            DataSpec::Csv(path) => {
                p.status(format!("reading {}", path.display()));
                read_data(path)?
            }
        };
        let checking = match &spec.checking {
            CheckSpec::Split(k) => Checking::EveryKth(*k),
            CheckSpec::File(path) => Checking::Set {
                name: path.display().to_string(),
                data: read_data(path)?,
            },
            CheckSpec::None => Checking::None,
        };
        let prepared = Recipe {
            data,
            checking,
            params: spec.params.clone(),
        }
        .prepare()?;
        p.rows(prepared.train.rows(), prepared.check_rows());
        // `anfis-osl train`'s flow: the cost (a clustered start's clustering first), the
        // initial rules, then, a clustered start's rules known, its epochs' cost. What the
        // dialog previewed (a grid's or fcm's epochs, any clustering) the user started,
        // confirming it when long: its ceilings are lifted, as `--allow-long` lifts them.
        // Subclust's epochs were not known to the dialog: they meet the ceilings.
        let genfis = prepared.params.params().genfis.clone();
        let names = ["epochs", "MFs per input", "the data"];
        let allow = |long: bool| Allow {
            long,
            lift: "anfis-osl train --allow-long",
        };
        let refused = |e: crate::base::cost::TooCostly| Refusal::CannotRun(e.to_string());
        prepared.check_cost(names, allow(true)).map_err(refused)?;
        if genfis != anfis::Genfis::Grid {
            p.status(format!("clustering ({})", genfis.name()));
        }
        let init = prepared.initial_model()?;
        let previewed = !matches!(genfis, anfis::Genfis::Subclust(_));
        prepared
            .check_model_cost(&init, names, allow(previewed))
            .map_err(refused)?;
        // Each epoch's model goes with its report: the MF panel draws it, and it is kept for
        // the autosave on SIGHUP.
        let outcome = prepared.fit_from(init, |r, m| {
            if p.report(r.clone(), Some(m.clone())) {
                Control::Continue
            } else {
                Control::Cancel
            }
        })?;
        Ok(outcome.best_check.unwrap_or(outcome.model))
    })
    .map_err(|e| Refusal::NoThread(e).into())
}

#[cfg(test)]
mod tests {
    use std::sync::Arc;

    use super::*;
    use crate::anfis::MfKind;
    use crate::base::Validate;
    use crate::nav::{AnfisNav, InfotaxisParams, NavContext, Navigator, Phase, ZigzagParams};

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

    /// The ANFIS navigator on `model`, with the default zigzag and infotaxis parameters.
    fn navigator(model: &Model) -> AnfisNav {
        AnfisNav::new(
            Arc::new(model.clone()),
            ZigzagParams::default().check().expect("valid"),
            InfotaxisParams::default().check().expect("valid"),
            NavContext::default(),
        )
        .expect("the model drives")
    }

    #[test]
    fn the_mf_view_and_the_navigator_build_the_same_row_for_negative_headings() {
        let model = heading_model();
        let mut nav = navigator(&model);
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

    #[test]
    fn the_general_model_drives_and_its_panel_shows_the_navigators_row() {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/fu-anfis-general.ron");
        let model = load(&path).expect("the shipped general model");
        assert_eq!(can_drive(&model), Ok(()));
        let mut nav = navigator(&model);
        let mut r = Readings::at(1.0, 50.0, 0.0, 3.0, 1.0, 0.0);
        r.detected = true;
        nav.decide(&r);
        let r = Readings::at(4.0, 53.0, 1.0, 3.0, 1.0, 0.0);
        nav.decide(&r);
        let (driving, row) = nav.model_row().expect("the anfis navigator has a row");
        assert_eq!(driving, &model);
        let shown: Vec<f64> = mf_view_row(&model, row)
            .inputs
            .iter()
            .map(|i| i.value.expect("known"))
            .collect();
        // t_last (3 s since the detection) as the navigator remembers it, not the 60 s a
        // search without memory would show.
        assert_eq!(shown, row);
        assert_eq!(shown[1], 3.0);
        let mut bad = model.clone();
        bad.navigator = Some("spiral".into());
        assert!(can_drive(&bad).unwrap_err().contains("spiral"));
    }
}
