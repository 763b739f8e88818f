//! RON model files: versioned, validated field by field on load, written atomically
//! (`base::write_atomic`). Numbers are written in their shortest round-trip form, so a
//! save and load gives back the same bits.

use super::error::{AnfisError, Result};
use super::mf::{Mf, MfKind};
use super::model::{InputVar, Model, TrainingMeta};
use super::output::OutputKind;
use super::rule_base::RuleBase;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// The `format` tag of a model file.
pub const FORMAT: &str = "anfis-osl-model";
/// The current (and only) model file version.
pub const VERSION: u32 = 1;

#[derive(Debug, Serialize, Deserialize)]
struct ModelFile {
    format: String,
    version: u32,
    name: String,
    inputs: Vec<InputFile>,
    output: OutputFile,
    /// Per rule, the 1-based MF index of every input: MATLAB genfis grid order for a grid,
    /// any distinct rules for a rule list (genfis from clusters).
    rules: Vec<Vec<usize>>,
    /// Per rule, `[a_1 .. a_n, const]` (linear) or `[const]` (constant).
    consequents: Vec<Vec<f64>>,
    training: Option<TrainingMeta>,
    /// [`Model::navigator`], the navigation layer's tag (its field name is the file format's).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    finder: Option<String>,
}

#[derive(Debug, Serialize, Deserialize)]
struct InputFile {
    name: String,
    range: (f64, f64),
    mfs: Vec<MfFile>,
}

#[derive(Debug, Serialize, Deserialize)]
struct MfFile {
    label: String,
    /// MATLAB name: "gaussmf", "gbellmf", "trimf", ...
    kind: String,
    /// MATLAB order: gaussmf [sigma, c], gbellmf [a, b, c], trimf [a, b, c], ...
    params: Vec<f64>,
}

#[derive(Debug, Serialize, Deserialize)]
struct OutputFile {
    name: String,
    range: (f64, f64),
    /// MATLAB's output MF type: absent (linear, every file before it existed) or
    /// "constant" (then each consequent row is `[const]`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    kind: Option<String>,
}

/// The model as the RON text of a model file (what [`save_model`] writes).
pub fn to_ron(model: &Model) -> Result<String> {
    let n1 = model.n_inputs() + 1;
    let file = ModelFile {
        format: FORMAT.into(),
        version: VERSION,
        name: model.name.clone(),
        inputs: model
            .inputs
            .iter()
            .map(|v| InputFile {
                name: v.name.clone(),
                range: (v.range[0], v.range[1]),
                mfs: v
                    .mfs
                    .iter()
                    .zip(&v.labels)
                    .map(|(mf, label)| MfFile {
                        label: label.clone(),
                        kind: mf.kind().matlab_name().into(),
                        params: mf.params(),
                    })
                    .collect(),
            })
            .collect(),
        output: OutputFile {
            name: model.output_name.clone(),
            range: (model.output_range[0], model.output_range[1]),
            kind: (model.output == OutputKind::Constant).then(|| "constant".to_string()),
        },
        rules: (0..model.n_rules())
            .map(|r| model.rule(r).iter().map(|a| a + 1).collect())
            .collect(),
        consequents: model
            .consequents()
            .chunks_exact(n1)
            .map(|c| match model.output {
                OutputKind::Linear => c.to_vec(),
                OutputKind::Constant => vec![c[n1 - 1]],
            })
            .collect(),
        training: model.training.clone(),
        finder: model.navigator.clone(),
    };
    let cfg = ron::ser::PrettyConfig::new().compact_arrays(true);
    ron::ser::to_string_pretty(&file, cfg)
        .map_err(|e| AnfisError::Numerical(format!("cannot serialise the model: {e}")))
}

/// Parse and validate the RON text of a model file; `path` only names the source in
/// errors ([`AnfisError::ModelFile`], naming the field).
pub fn from_ron(text: &str, path: &Path) -> Result<Model> {
    let bad = |field: &str, message: String| AnfisError::ModelFile {
        path: PathBuf::from(path),
        field: field.to_string(),
        message,
    };
    let file: ModelFile = ron::from_str(text).map_err(|e| {
        bad(
            &format!("line {}, column {}", e.span.start.line, e.span.start.col),
            crate::base::text::message(&e.code.to_string()),
        )
    })?;
    if file.format != FORMAT {
        return Err(bad(
            "format",
            format!(
                "'{}', expected '{FORMAT}'",
                crate::base::text::excerpt(&file.format)
            ),
        ));
    }
    if file.version != VERSION {
        return Err(bad(
            "version",
            format!(
                "{} is not supported (this build reads {VERSION})",
                file.version
            ),
        ));
    }
    let mut inputs = Vec::new();
    for (i, v) in file.inputs.iter().enumerate() {
        let mut mfs = Vec::new();
        for (a, mf) in v.mfs.iter().enumerate() {
            let field = format!("inputs[{i}].mfs[{a}]");
            let kind = MfKind::from_matlab_name(&mf.kind).ok_or_else(|| {
                bad(
                    &format!("{field}.kind"),
                    format!(
                        "'{}', expected one of {}",
                        crate::base::text::excerpt(&mf.kind),
                        super::fis_read::all_matlab_names()
                    ),
                )
            })?;
            let m = Mf::from_params(kind, &mf.params).ok_or_else(|| {
                bad(
                    &format!("{field}.params"),
                    format!(
                        "{} values, {} needs {}",
                        mf.params.len(),
                        mf.kind,
                        kind.n_params()
                    ),
                )
            })?;
            mfs.push(m);
        }
        inputs.push(InputVar {
            name: v.name.clone(),
            range: [v.range.0, v.range.1],
            labels: v.mfs.iter().map(|m| m.label.clone()).collect(),
            mfs,
        });
    }
    let n = inputs.len();
    let output = match file.output.kind.as_deref() {
        None => OutputKind::Linear,
        Some(k) => OutputKind::from_name(k).ok_or_else(|| {
            bad(
                "output.kind",
                format!(
                    "'{}', expected linear or constant",
                    crate::base::text::excerpt(k)
                ),
            )
        })?,
    };
    let mut model = Model {
        name: file.name,
        inputs,
        output_name: file.output.name,
        output_range: [file.output.range.0, file.output.range.1],
        output,
        rules: RuleBase::Grid,
        consequents: Vec::new(),
        training: file.training,
        navigator: file.finder,
    };
    if n == 0 {
        return Err(bad("inputs", "no inputs".into()));
    }
    // The rules: the grid in grid order is stored as a grid; anything else is a rule list
    // (1-based MF indices in the file).
    let mut list = Vec::with_capacity(file.rules.len());
    for (j, rule) in file.rules.iter().enumerate() {
        if rule.len() != n {
            return Err(bad(
                &format!("rules[{j}]"),
                format!("{} MF indices for {n} inputs", rule.len()),
            ));
        }
        let mut zero_based = Vec::with_capacity(n);
        for (i, (&a, v)) in rule.iter().zip(&model.inputs).enumerate() {
            if a == 0 || a > v.mfs.len() {
                return Err(bad(
                    &format!("rules[{j}][{i}]"),
                    format!("{a}: input {} has MFs 1..{} (1-based)", i + 1, v.mfs.len()),
                ));
            }
            zero_based.push(a - 1);
        }
        list.push(zero_based);
    }
    if list.is_empty() {
        return Err(bad("rules", "no rules".into()));
    }
    model = model.with_rules(&list).map_err(|e| match e {
        AnfisError::InvalidModel { field, message } => bad(&field, message),
        other => other,
    })?;
    model.consequents.clear();
    let r = model.n_rules();
    if file.consequents.len() != r {
        return Err(bad(
            "consequents",
            format!("{} rows, one per rule ({r}) needed", file.consequents.len()),
        ));
    }
    for (j, c) in file.consequents.iter().enumerate() {
        let (want, form) = match output {
            OutputKind::Linear => (n + 1, format!("[a_1 .. a_{n}, const]")),
            OutputKind::Constant => (1, "[const] of a constant output".to_string()),
        };
        if c.len() != want {
            return Err(bad(
                &format!("consequents[{j}]"),
                format!("{} values, {want} needed ({form})", c.len()),
            ));
        }
        if output == OutputKind::Constant {
            model.consequents.extend(std::iter::repeat_n(0.0, n));
        }
        model.consequents.extend_from_slice(c);
    }
    if let Some(t) = &model.training {
        validate_meta(t).map_err(|(f, m)| bad(&format!("training.{f}"), m))?;
    }
    model.validate().map_err(|e| match e {
        AnfisError::InvalidModel { field, message } => bad(&field, message),
        other => other,
    })?;
    Ok(model)
}

fn validate_meta(t: &TrainingMeta) -> std::result::Result<(), (&'static str, String)> {
    if t.method != "hybrid" && t.method != "backprop" {
        return Err((
            "method",
            format!("'{}', expected hybrid or backprop", t.method),
        ));
    }
    if t.rmse_train.len() != t.epochs_run {
        return Err((
            "rmse_train",
            format!("{} values for {} epochs", t.rmse_train.len(), t.epochs_run),
        ));
    }
    if !t.rmse_check.is_empty() && t.rmse_check.len() != t.epochs_run {
        return Err((
            "rmse_check",
            format!("{} values for {} epochs", t.rmse_check.len(), t.epochs_run),
        ));
    }
    if t.rmse_train
        .iter()
        .chain(&t.rmse_check)
        .any(|v| !v.is_finite() || *v < 0.0)
    {
        return Err(("rmse_train", "RMSE values must be finite and >= 0".into()));
    }
    if t.best_epoch > t.epochs_run {
        return Err(("best_epoch", format!("{} > epochs_run", t.best_epoch)));
    }
    for (f, v) in [
        ("initial_step", t.initial_step),
        ("final_step", t.final_step),
    ] {
        if !(v.is_finite() && v > 0.0) {
            return Err((f, format!("{v} must be finite and > 0")));
        }
    }
    Ok(())
}

/// Load and validate a model file (`anfis-osl train` writes them).
pub fn load_model(path: &Path) -> Result<Model> {
    let text = super::data::read_text(path, crate::base::read::MAX_MODEL_FILE)?;
    from_ron(&text, path)
}

/// Save a valid model as RON, atomically: a reader never sees half a file, and a failed
/// save leaves the old file as it was.
///
/// ```
/// use anfis_osl::anfis::{self, MfKind, Model};
///
/// let names = ["x".to_string()];
/// let mut m = Model::grid(&names, &[[-1.0, 1.0]], &[3], MfKind::GBell, "y", [0.0, 2.0])?;
/// m.set_consequents(vec![0.5, 1.0, -0.25, 0.0, 1.0, 2.0])?;
/// let dir = tempfile::tempdir()?;
/// let path = dir.path().join("m.ron");
/// anfis::save_model(&m, &path)?;
/// let back = anfis::load_model(&path)?;
/// assert_eq!(back, m, "save and load are exact");
/// assert_eq!(back.eval(&[0.3])?, m.eval(&[0.3])?);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn save_model(model: &Model, path: &Path) -> Result<()> {
    model.validate()?;
    crate::base::write_atomic_bytes(path, to_ron(model)?.as_bytes()).map_err(|source| {
        AnfisError::Io {
            path: path.to_path_buf(),
            source,
        }
    })
}
