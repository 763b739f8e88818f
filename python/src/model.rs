//! `anfis_osl.anfis.Model`: a trained ANFIS model, from a file, a built-in name, RON text or
//! training (`train.rs`), that drives the ANFIS navigator, predicts on numpy rows and writes
//! itself as RON or MATLAB .fis text.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use anfis_osl::anfis::{EpochReport, Model, TrainData};
use anfis_osl::base::write_atomic_bytes;
use anfis_osl::experiment::builtin;
use numpy::{PyArray1, PyArray2};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList, PyTuple};

use crate::anfis_array::matrix;
use crate::error::{IntoPy, to_py, value_error};

/// What a training run in this process left besides the model: every epoch's figures, the
/// best-checking model, the wall time. Not saved with the model (its file keeps the RMSE
/// curves in `training`).
#[derive(Debug)]
pub struct TrainRun {
    /// Every epoch's report, in order.
    pub history: Vec<EpochReport>,
    /// The model of the lowest checking RMSE (with checking data only).
    pub best_check: Option<Arc<Model>>,
    /// Wall seconds of the whole call (data conversion, checks and training).
    pub seconds: f64,
}

/// A trained ANFIS model (a first-order Sugeno fuzzy inference system).
///
/// `Model.load("fu-anfis")` is a built-in model (`anfis_osl.builtin_models()` lists them);
/// `Model.load("my.ron")` reads a file saved by `save`, `anfis-osl train` or the dashboard.
#[pyclass(module = "anfis_osl._native", name = "Model", from_py_object)]
#[derive(Clone)]
pub struct PyModel {
    /// How errors name it: the path as given, the built-in name, or `trained`.
    pub name: String,
    /// The model.
    pub model: Arc<Model>,
    /// The stem of the file (or the built-in name) it was read from: the system name
    /// `anfis-osl export` gives its .fis text. `None` for a model trained or parsed here.
    stem: Option<String>,
    /// The run that trained it, for a model from `train` in this process.
    run: Option<Arc<TrainRun>>,
}

impl PyModel {
    /// The model a Python value names: a `Model`, a path or a built-in name.
    pub fn resolve(v: &Bound<'_, PyAny>) -> PyResult<PyModel> {
        if let Ok(m) = v.extract::<PyModel>() {
            return Ok(m);
        }
        if let Ok(s) = v.extract::<String>() {
            let path = s.ends_with(".ron") || s.contains('/');
            return Self::open(&s, path);
        }
        if let Ok(p) = v.extract::<PathBuf>() {
            return Self::open(&p.display().to_string(), true);
        }
        Err(PyTypeError::new_err(format!(
            "model: expected a Model, a path or a built-in name, not {}",
            v.get_type().name()?
        )))
    }

    fn open(name: &str, path: bool) -> PyResult<PyModel> {
        let model = if path {
            anfis_osl::anfis::load_model(name.as_ref()).py()?
        } else {
            builtin::model(name).py()?
        };
        let stem = if path {
            Path::new(name)
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
        } else {
            Some(name.to_string())
        };
        Ok(PyModel {
            name: name.to_string(),
            model: Arc::new(model),
            stem,
            run: None,
        })
    }

    /// A model `train` just trained, named `trained`.
    pub fn trained(model: Model, run: TrainRun) -> PyModel {
        PyModel {
            name: "trained".into(),
            model: Arc::new(model),
            stem: None,
            run: Some(Arc::new(run)),
        }
    }

    fn plain(name: String, model: Arc<Model>) -> PyModel {
        PyModel {
            name,
            model,
            stem: None,
            run: None,
        }
    }
}

#[pymethods]
impl PyModel {
    /// Loads a model: a path (`.ron`) or a built-in name.
    #[staticmethod]
    fn load(source: &Bound<'_, PyAny>) -> PyResult<Self> {
        Self::resolve(source)
    }

    /// Writes the model to `path` as RON, the format `load`, `anfis-osl` and the dashboard
    /// read.
    fn save(&self, path: PathBuf) -> PyResult<()> {
        anfis_osl::anfis::save_model(&self.model, &path).py()
    }

    /// How errors name this model.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// A model from the RON text of a model file (what `to_ron` gives); `name` names it in
    /// errors.
    #[staticmethod]
    #[pyo3(signature = (text, name = "<string>"))]
    fn from_ron(text: &str, name: &str) -> PyResult<Self> {
        let model = anfis_osl::anfis::file::from_ron(text, name.as_ref()).py()?;
        Ok(Self::plain(name.to_string(), Arc::new(model)))
    }

    /// The model as the RON text `save` writes.
    fn to_ron(&self) -> PyResult<String> {
        anfis_osl::anfis::file::to_ron(&self.model).py()
    }

    /// The outputs for the rows of `x`, shape (n, n_inputs) (input units), one per row
    /// (output units), as `anfis-osl predict` computes them.
    fn predict<'py>(
        &self,
        py: Python<'py>,
        x: &Bound<'py, PyAny>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (rows, cols, values) = matrix(x, "X")?;
        let n = self.model.n_inputs();
        if cols != n {
            return Err(value_error(format!(
                "X: {cols} columns; the model takes {n} inputs"
            )));
        }
        // The engine's own check of the rows (shape, finite values) names the bad value.
        let rows_ok = TrainData::new(values, vec![0.0; rows], n)
            .map_err(|e| value_error(format!("X: {}", crate::error::message(&e))))?;
        let model = &self.model;
        let y = py.detach(|| model.eval_batch(&rows_ok.x)).py()?;
        Ok(PyArray1::from_vec(py, y))
    }

    /// The model as MATLAB .fis text, what `anfis-osl export` writes for its file: the
    /// system named after the stem of the file (or built-in name) it was loaded from, else
    /// the model's own name; a model of the paper's six inputs with 2 MFs and MATLAB's default
    /// labels gets Table I's fuzzy-set names. With `path`, also written there (atomically).
    #[pyo3(signature = (path = None))]
    fn to_fis(&self, path: Option<PathBuf>) -> PyResult<String> {
        let text = crate::anfis_fis::export_text(&self.model, self.stem.as_deref());
        if let Some(p) = path {
            write_atomic_bytes(&p, text.as_bytes()).map_err(|source| {
                to_py(&anfis_osl::anfis::AnfisError::Io {
                    path: p.clone(),
                    source,
                })
            })?;
        }
        Ok(text)
    }

    /// Number of inputs.
    #[getter]
    fn n_inputs(&self) -> usize {
        self.model.n_inputs()
    }

    /// Number of rules: the product of the MF counts for a grid, one per cluster for a
    /// clustered start.
    #[getter]
    fn n_rules(&self) -> usize {
        self.model.n_rules()
    }

    /// The rule outputs' type (MATLAB's `OutputMembershipFunctionType`): `"linear"` or
    /// `"constant"`.
    #[getter]
    fn output(&self) -> &'static str {
        self.model.output.name()
    }

    /// The rules' consequents, shape (n_rules, n_inputs + 1): each row the slopes
    /// `a_1 .. a_n` (output units per input unit) then the constant (output units); a
    /// constant model's slopes are 0.
    #[getter]
    fn consequents<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let cols = self.model.n_inputs() + 1;
        let rows: Vec<Vec<f64>> = self
            .model
            .consequents()
            .chunks_exact(cols)
            .map(<[f64]>::to_vec)
            .collect();
        if rows.is_empty() {
            return Ok(PyArray2::zeros(py, [0, cols], false));
        }
        PyArray2::from_vec2(py, &rows).map_err(|e| value_error(e.to_string()))
    }

    /// MFs per input.
    #[getter]
    fn mf_counts(&self) -> Vec<usize> {
        self.model.mf_counts()
    }

    /// The inputs' names, in order.
    #[getter]
    fn input_names(&self) -> Vec<String> {
        self.model.inputs.iter().map(|v| v.name.clone()).collect()
    }

    /// The output's name.
    #[getter]
    fn output_name(&self) -> &str {
        &self.model.output_name
    }

    /// How the model was trained, as its file records it (`method`, `epochs_run`,
    /// `best_epoch`, `initial_step`, `final_step`, `rmse_train` and `rmse_check` per epoch,
    /// `stop_reason`); `None` for a model never trained.
    #[getter]
    fn training<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        let Some(t) = &self.model.training else {
            return Ok(None);
        };
        let d = PyDict::new(py);
        d.set_item("method", &t.method)?;
        d.set_item("epochs_run", t.epochs_run)?;
        d.set_item("best_epoch", t.best_epoch)?;
        d.set_item("initial_step", t.initial_step)?;
        d.set_item("final_step", t.final_step)?;
        d.set_item("rmse_train", &t.rmse_train)?;
        d.set_item("rmse_check", &t.rmse_check)?;
        d.set_item("stop_reason", &t.stop_reason)?;
        Ok(Some(d))
    }

    /// Training RMSE per epoch (output units); empty for a model never trained.
    #[getter]
    fn rmse_train<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v = self.model.training.as_ref().map(|t| t.rmse_train.clone());
        PyArray1::from_vec(py, v.unwrap_or_default())
    }

    /// Checking RMSE per epoch (output units); empty without checking data.
    #[getter]
    fn rmse_check<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        let v = self.model.training.as_ref().map(|t| t.rmse_check.clone());
        PyArray1::from_vec(py, v.unwrap_or_default())
    }

    /// Every epoch of the run that trained this model in this process: dicts of `epoch`,
    /// `rmse_train`, `rmse_check` (None without checking data), `step`, `epochs` (planned)
    /// and `seconds` (the columns of `anfis-osl train --log`, and the epoch's wall time);
    /// `None` for a model
    /// loaded or unpickled.
    #[getter]
    fn history<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyList>>> {
        let Some(run) = &self.run else {
            return Ok(None);
        };
        let items = run
            .history
            .iter()
            .map(|r| crate::train::report_dict(py, r))
            .collect::<PyResult<Vec<_>>>()?;
        Ok(Some(PyList::new(py, items)?))
    }

    /// Wall seconds of the `train` call that made this model (None otherwise).
    #[getter]
    fn train_seconds(&self) -> Option<f64> {
        self.run.as_ref().map(|r| r.seconds)
    }

    /// The model of the lowest checking RMSE, for a model trained here with checking data
    /// (what `anfis-osl train --out-check` saves); None otherwise.
    #[getter]
    fn best_check(&self) -> Option<PyModel> {
        let m = self.run.as_ref()?.best_check.clone()?;
        Some(Self::plain("best_check".into(), m))
    }

    /// Pickling goes through the RON text (exact: numbers round-trip).
    fn __reduce__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyTuple>> {
        let from_ron = py.get_type::<PyModel>().getattr("from_ron")?;
        let args = PyTuple::new(py, [self.to_ron()?, self.name.clone()])?;
        PyTuple::new(py, [from_ron, args.into_any()])
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .extract::<PyModel>()
            .is_ok_and(|o| o.model == self.model)
    }

    fn __repr__(&self) -> String {
        format!(
            "Model({:?}, inputs={}, rules={})",
            self.name,
            self.model.n_inputs(),
            self.model.n_rules()
        )
    }
}

/// The built-in models' names.
#[pyfunction]
pub fn builtin_models() -> Vec<&'static str> {
    builtin::MODELS.iter().map(|(n, _)| *n).collect()
}
