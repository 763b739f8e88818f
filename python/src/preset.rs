//! `anfis_osl.Preset`: a scenario loaded from a file or a built-in name, read and changed by
//! dotted path (the command line's `--set` rules: a bare value for an optional field is taken
//! as `Some`), checked whole after every change, and saved as RON.

use std::path::PathBuf;

use anfis_osl::base::{Checked, write_atomic_bytes};
use anfis_osl::experiment::cluster::grid::{Axis, Grid};
use anfis_osl::experiment::{Preset, builtin};
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString, PyTuple};
use ron::{Number, Value};

use crate::error::{IntoPy, value_error};

/// A scenario: the world (area, source, wind, noise, plume, robot, sensor), the episode and
/// the navigators' parameters.
///
/// `Preset("paper-test2")` is a built-in preset (`anfis_osl.builtin_presets()` lists them);
/// `Preset("my.ron")` or `Preset(pathlib.Path(...))` reads a file (a string ending in `.ron`
/// or naming a folder is a path).
#[pyclass(module = "anfis_osl._native", name = "Preset", from_py_object)]
#[derive(Clone)]
pub struct PyPreset {
    /// How errors and reports name it: the path as given, or the built-in name.
    pub name: String,
    /// The checked preset.
    pub preset: Checked<Preset>,
}

/// Whether a string names a file rather than a built-in preset.
fn is_path(s: &str) -> bool {
    s.ends_with(".ron") || s.contains('/') || s.contains(std::path::MAIN_SEPARATOR)
}

impl PyPreset {
    /// The preset a Python value names: a `Preset`, a path (`str` or `os.PathLike`) or a
    /// built-in name.
    pub fn resolve(v: &Bound<'_, PyAny>) -> PyResult<PyPreset> {
        if let Ok(p) = v.extract::<PyPreset>() {
            return Ok(p);
        }
        if let Ok(s) = v.extract::<String>() {
            return Self::open(&s, is_path(&s));
        }
        if let Ok(p) = v.extract::<PathBuf>() {
            return Self::open(&p.display().to_string(), true);
        }
        Err(PyTypeError::new_err(format!(
            "preset: expected a Preset, a path or a built-in name, not {}",
            v.get_type().name()?
        )))
    }

    fn open(name: &str, path: bool) -> PyResult<PyPreset> {
        let preset = if path {
            Preset::load(name.as_ref()).py()?
        } else {
            builtin::preset(name).py()?
        };
        Ok(PyPreset {
            name: name.to_string(),
            preset,
        })
    }
}

#[pymethods]
impl PyPreset {
    #[new]
    #[pyo3(signature = (source = None))]
    fn new(source: Option<&Bound<'_, PyAny>>) -> PyResult<Self> {
        match source {
            Some(s) => Self::resolve(s),
            None => Self::open("default", false),
        }
    }

    /// A preset from RON text (name only what differs from the default preset); `name`
    /// names it in errors and reports.
    #[staticmethod]
    #[pyo3(signature = (text, name = "<string>"))]
    fn from_ron(text: &str, name: &str) -> PyResult<Self> {
        Ok(PyPreset {
            name: name.to_string(),
            preset: Preset::parse(text, name).py()?,
        })
    }

    /// How errors and reports name this preset.
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// The value of the field at dotted path `field` (`"noise.zeta"`, `"wind.u0"`).
    fn get<'py>(&self, py: Python<'py>, field: &str) -> PyResult<Bound<'py, PyAny>> {
        let fields = self.preset.fields();
        let Some(f) = fields.iter().find(|f| f.path() == field) else {
            let names: Vec<String> = fields.iter().map(|f| f.path()).collect();
            return Err(value_error(format!(
                "{}: no field `{field}` (fields: {})",
                self.name,
                names.join(", ")
            )));
        };
        let v: Value = ron::from_str(&f.text).map_err(|e| value_error(e.to_string()))?;
        to_python(py, &v)
    }

    /// Sets the field at dotted path `field` to `value` (a number, bool, string, None or a
    /// tuple); the preset is checked whole, and left as it was when the change is refused.
    fn set(&mut self, field: &str, value: &Bound<'_, PyAny>) -> PyResult<()> {
        let v = from_python(value)?;
        let grid = Grid {
            axes: vec![Axis::new(field, vec![v]).py()?],
        };
        let swept = grid
            .expand(&[(self.name.clone(), self.preset.clone())])
            .py()?;
        if let Some(s) = swept.into_iter().next() {
            self.preset = s.preset;
        }
        Ok(())
    }

    /// Every field's dotted path and its value, in the file's order.
    fn fields<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for f in self.preset.fields() {
            let v: Value = ron::from_str(&f.text).map_err(|e| value_error(e.to_string()))?;
            d.set_item(f.path(), to_python(py, &v)?)?;
        }
        Ok(d)
    }

    /// The preset as RON text, every field written out.
    fn to_ron(&self) -> String {
        self.preset.to_ron()
    }

    /// Writes the preset to `path` as RON (atomically: a failed write leaves no half file).
    fn save(&self, path: PathBuf) -> PyResult<()> {
        write_atomic_bytes(&path, self.preset.to_ron().as_bytes())
            .map_err(|e| crate::error::to_py(&FileError(path.display().to_string(), e)))
    }

    /// The source position (m).
    #[getter]
    fn source(&self) -> (f64, f64) {
        let p = self.preset.source.position;
        (p.x, p.y)
    }

    /// The robot's start (m).
    #[getter]
    fn start(&self) -> (f64, f64) {
        let p = self.preset.robot.start;
        (p.x, p.y)
    }

    /// The search area (x_min, x_max, y_min, y_max) (m).
    #[getter]
    fn area(&self) -> (f64, f64, f64, f64) {
        let a = &self.preset.area;
        (a.x_min, a.x_max, a.y_min, a.y_max)
    }

    /// The control step (s).
    #[getter]
    fn dt_s(&self) -> f64 {
        self.preset.episode.dt
    }

    /// The episode's time limit (s).
    #[getter]
    fn time_limit_s(&self) -> f64 {
        self.preset.episode.time_limit_s
    }

    /// The preset's own seed (`episode.seed`), what `run` uses when given none.
    #[getter]
    fn seed(&self) -> u64 {
        self.preset.episode.seed
    }

    fn __repr__(&self) -> String {
        format!("Preset({:?})", self.name)
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .extract::<PyPreset>()
            .is_ok_and(|o| o.preset.to_ron() == self.preset.to_ron())
    }
}

/// A file that could not be written, and why.
#[derive(Debug)]
struct FileError(String, std::io::Error);

impl std::fmt::Display for FileError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: cannot write: {}", self.0, self.1)
    }
}

impl std::error::Error for FileError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.1)
    }
}

/// A Python value as RON: numbers, bools, strings, None, tuples and lists.
fn from_python(v: &Bound<'_, PyAny>) -> PyResult<Value> {
    if v.is_none() {
        return Ok(Value::Option(None));
    }
    if v.is_instance_of::<PyBool>() {
        return Ok(Value::Bool(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return Ok(Value::Number(Number::I64(v.extract()?)));
    }
    if v.is_instance_of::<PyFloat>() {
        let x: f64 = v.extract()?;
        if !x.is_finite() {
            return Err(value_error(format!("{x} is not a finite number")));
        }
        return Ok(Value::Number(Number::F64(x.into())));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(Value::String(v.extract()?));
    }
    if v.is_instance_of::<PyTuple>() || v.is_instance_of::<PyList>() {
        let items: Vec<Bound<'_, PyAny>> = v.try_iter()?.collect::<PyResult<_>>()?;
        return Ok(Value::Seq(
            items.iter().map(from_python).collect::<PyResult<_>>()?,
        ));
    }
    // numpy scalars and other numbers.
    if let Ok(x) = v.extract::<f64>() {
        return from_python(&PyFloat::new(v.py(), x).into_any());
    }
    Err(PyTypeError::new_err(format!(
        "cannot set a preset field to a {}",
        v.get_type().name()?
    )))
}

/// A RON value as Python: numbers, bools, strings, None, tuples, dicts.
fn to_python<'py>(py: Python<'py>, v: &Value) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Value::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Value::Number(n) => match n {
            Number::F32(x) => PyFloat::new(py, f64::from(x.get())).into_any(),
            Number::F64(x) => PyFloat::new(py, x.get()).into_any(),
            other => match (*other).into_f64() {
                x if x.fract() == 0.0 && x.abs() < 9e15 => (x as i64).into_pyobject(py)?.into_any(),
                x => PyFloat::new(py, x).into_any(),
            },
        },
        Value::String(s) => PyString::new(py, s).into_any(),
        Value::Char(c) => PyString::new(py, &c.to_string()).into_any(),
        Value::Option(None) | Value::Unit => py.None().into_bound(py),
        Value::Option(Some(inner)) => to_python(py, inner)?,
        Value::Seq(items) => {
            let items: Vec<Bound<'py, PyAny>> = items
                .iter()
                .map(|i| to_python(py, i))
                .collect::<PyResult<_>>()?;
            PyTuple::new(py, items)?.into_any()
        }
        Value::Map(m) => {
            let d = PyDict::new(py);
            for (k, v) in m.iter() {
                d.set_item(to_python(py, k)?, to_python(py, v)?)?;
            }
            d.into_any()
        }
        Value::Bytes(b) => pyo3::types::PyBytes::new(py, b).into_any(),
    })
}

/// The built-in presets' names.
#[pyfunction]
pub fn builtin_presets() -> Vec<&'static str> {
    builtin::PRESETS.iter().map(|(n, _)| *n).collect()
}
