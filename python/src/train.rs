//! `anfis_osl._native.train`: an ANFIS trained on numpy arrays through the engine's own
//! pipeline, the one `anfis-osl train` follows (`anfis::Recipe` -> `prepare` -> cost check
//! -> `Prepared::initial_model` -> `check_model_cost` -> `Prepared::fit_from`): the same
//! parameter checks, the same initial rules, the same epochs, the same RMSE sequence.
//! The GIL is released while training; on the main thread, or with a callback, each epoch
//! takes it back briefly to see Ctrl-C and to call the callback.

use std::sync::Arc;
use std::time::Instant;

use anfis_osl::anfis::cluster::{FcmOptions, SubclustOptions};
use anfis_osl::anfis::{
    AnfisError, Checking, Control, Dataset, EpochReport, Genfis, Method, MfKind, Model, OutputKind,
    Recipe, TrainParams,
};
use anfis_osl::nav::Finder;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};

use crate::anfis_array::{matrix, vector};
use crate::error::{IntoPy, to_py, value_error};
use crate::model::{PyModel, TrainRun};

/// Adds the training functions to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(train, m)?)?;
    Ok(())
}

/// A count given as a Python int: a negative one is 0, which the engine's check refuses
/// with its own message (`epochs: must be at least 1`).
fn count(v: i64) -> usize {
    usize::try_from(v).unwrap_or(0)
}

/// `mfs`: one count for every input, or a sequence of one per input.
fn mf_counts(mfs: &Bound<'_, PyAny>) -> PyResult<Vec<usize>> {
    if let Ok(k) = mfs.extract::<i64>() {
        return Ok(vec![count(k)]);
    }
    let items = mfs.try_iter().map_err(|_| {
        value_error("invalid training parameter mfs: expected an int or a sequence of ints")
    })?;
    items
        .map(|k| {
            k.and_then(|k| k.extract::<i64>()).map(count).map_err(|_| {
                value_error("invalid training parameter mfs: expected an int or a sequence of ints")
            })
        })
        .collect()
}

/// One of `names`, or an error naming the parameter and the choices.
fn choice<T: Copy>(
    field: &str,
    given: &str,
    all: &[T],
    name: impl Fn(T) -> &'static str,
) -> PyResult<T> {
    all.iter()
        .copied()
        .find(|&t| name(t) == given)
        .ok_or_else(|| {
            let names: Vec<&str> = all.iter().map(|&t| name(t)).collect();
            value_error(format!(
                "invalid training parameter {field}: '{given}' is not one of {}",
                names.join(", ")
            ))
        })
}

/// `radius`: one radius for every column, or a sequence of one per column.
fn radii(radius: &Bound<'_, PyAny>) -> PyResult<Vec<f64>> {
    let bad = || {
        value_error("invalid training parameter radius: expected a float or a sequence of floats")
    };
    if let Ok(r) = radius.extract::<f64>() {
        return Ok(vec![r]);
    }
    radius
        .try_iter()
        .map_err(|_| bad())?
        .map(|r| r.and_then(|r| r.extract::<f64>()).map_err(|_| bad()))
        .collect()
}

/// The initial rule base, as `anfis-osl train --genfis --radius --clusters --cluster-seed`
/// makes it: each option belongs to one choice and is refused with another.
fn genfis(
    name: &str,
    radius: Option<&Bound<'_, PyAny>>,
    clusters: Option<i64>,
    cluster_seed: &Bound<'_, PyAny>,
) -> PyResult<Genfis> {
    let names = ["grid", "subclust", "fcm"];
    let refused = |field: &str, why: &str| {
        Err(value_error(format!(
            "invalid training parameter {field}: {why}"
        )))
    };
    let seed = cluster_seed.extract::<u64>().map_err(|_| {
        value_error("invalid training parameter cluster_seed: expected an int >= 0")
    })?;
    match name {
        "grid" => match (radius, clusters) {
            (Some(_), _) => refused("radius", "needs genfis='subclust' (grid takes mfs)"),
            (_, Some(_)) => refused("clusters", "needs genfis='fcm' (grid takes mfs)"),
            _ => Ok(Genfis::Grid),
        },
        "subclust" => {
            if clusters.is_some() {
                return refused(
                    "clusters",
                    "is fcm's: subclust finds its clusters from radius",
                );
            }
            Ok(Genfis::Subclust(SubclustOptions {
                radii: match radius {
                    Some(r) => radii(r)?,
                    None => SubclustOptions::default().radii,
                },
                ..SubclustOptions::default()
            }))
        }
        "fcm" => {
            if radius.is_some() {
                return refused("radius", "is subclust's: fcm takes clusters");
            }
            let Some(c) = clusters else {
                return refused(
                    "clusters",
                    "genfis='fcm' needs clusters (the number of rules)",
                );
            };
            Ok(Genfis::Fcm(FcmOptions {
                seed,
                ..FcmOptions::new(count(c))
            }))
        }
        other => Err(value_error(format!(
            "invalid training parameter genfis: '{other}' is not one of {}",
            names.join(", ")
        ))),
    }
}

/// The rows of `x` and `y` as a data set: the input columns, named by `names` (given the
/// number of columns), then the output `output`.
fn dataset(
    x: &Bound<'_, PyAny>,
    y: &Bound<'_, PyAny>,
    (xname, yname): (&str, &str),
    names: impl FnOnce(usize) -> PyResult<Vec<String>>,
    output: &str,
) -> PyResult<Dataset> {
    let (rows, cols, xv) = matrix(x, xname)?;
    let yv = vector(y, yname)?;
    if yv.len() != rows {
        return Err(value_error(format!(
            "{yname}: {} values for the {rows} rows of {xname}",
            yv.len()
        )));
    }
    let mut names = names(cols)?;
    names.push(output.to_string());
    let mut values = Vec::with_capacity(rows * (cols + 1));
    for (row, &out) in xv.chunks_exact(cols.max(1)).zip(&yv) {
        values.extend_from_slice(row);
        values.push(out);
    }
    Dataset::new(names, values).py()
}

/// `x1 .. xn`, the names of a data file without a header.
fn default_names(cols: usize) -> Vec<String> {
    (1..=cols).map(|i| format!("x{i}")).collect()
}

/// An engine error about one of the data sets, said with the set it is about.
#[derive(Debug)]
struct InSet(&'static str, AnfisError);

impl std::fmt::Display for InSet {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.0)
    }
}

impl std::error::Error for InSet {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        Some(&self.1)
    }
}

/// The epoch's figures as a dict (the keys of `anfis-osl train --log`, and `seconds`).
pub fn report_dict<'py>(py: Python<'py>, r: &EpochReport) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("epoch", r.epoch)?;
    d.set_item("rmse_train", r.rmse_train)?;
    d.set_item("rmse_check", r.rmse_check)?;
    d.set_item("step", r.step)?;
    d.set_item("epochs", r.epochs)?;
    d.set_item("seconds", r.seconds)?;
    Ok(d)
}

/// Trains an ANFIS on rows `x` (n, inputs) and outputs `y` (n,); see `anfis_osl.anfis.train`.
#[pyfunction]
#[pyo3(signature = (
    x, y, *, genfis = "grid", radius = None, clusters = None, cluster_seed = None,
    mfs = None, mf = "gauss", output = "linear", epochs = 10, step = 0.01, step_dec = 0.9,
    step_inc = 1.1, error_goal = 0.0, method = "hybrid", check = None, input_names = None,
    output_name = None, finder = None, callback = None, allow_long = false,
))]
#[allow(clippy::too_many_arguments)]
fn train(
    py: Python<'_>,
    x: &Bound<'_, PyAny>,
    y: &Bound<'_, PyAny>,
    genfis: &str,
    radius: Option<&Bound<'_, PyAny>>,
    clusters: Option<i64>,
    cluster_seed: Option<&Bound<'_, PyAny>>,
    mfs: Option<&Bound<'_, PyAny>>,
    mf: &str,
    output: &str,
    epochs: i64,
    step: f64,
    step_dec: f64,
    step_inc: f64,
    error_goal: f64,
    method: &str,
    check: Option<&Bound<'_, PyAny>>,
    input_names: Option<Vec<String>>,
    output_name: Option<String>,
    finder: Option<&str>,
    callback: Option<Py<PyAny>>,
    allow_long: bool,
) -> PyResult<PyModel> {
    let one = 1u64.into_pyobject(py)?.into_any();
    let params = TrainParams {
        genfis: self::genfis(genfis, radius, clusters, cluster_seed.unwrap_or(&one))?,
        mfs: match mfs {
            Some(m) => mf_counts(m)?,
            None => TrainParams::default().mfs,
        },
        // A MATLAB name or an alias, as `--mf` takes.
        mf_kind: MfKind::from_name(mf).ok_or_else(|| {
            value_error(format!(
                "invalid training parameter mf: '{mf}' is not one of {}",
                MfKind::names_list()
            ))
        })?,
        output: choice("output", output, &OutputKind::ALL, OutputKind::name)?,
        epochs: count(epochs),
        error_goal,
        initial_step: step,
        step_decrease: step_dec,
        step_increase: step_inc,
        method: choice("method", method, &Method::ALL, Method::name)?,
    };
    let finder = finder
        .map(|f| Finder::from_name(f).map_err(|e| value_error(format!("finder: {e}"))))
        .transpose()?;
    let output_name = output_name.unwrap_or_else(|| "y".into());
    let data = dataset(
        x,
        y,
        ("X", "y"),
        |cols| match input_names {
            None => Ok(default_names(cols)),
            Some(n) if n.len() == cols => Ok(n),
            Some(n) => Err(value_error(format!(
                "input_names: {} names for the {cols} columns of X",
                n.len()
            ))),
        },
        &output_name,
    )?;
    let inputs = &data.names[..data.cols - 1];
    let checking = match check {
        None => Checking::None,
        Some(c) if c.is_instance_of::<PyTuple>() => {
            let (cx, cy): (Bound<'_, PyAny>, Bound<'_, PyAny>) = c.extract().map_err(|_| {
                value_error(
                    "check: expected a tuple (X_check, y_check) or an int k (every k-th row)",
                )
            })?;
            // Named like the training inputs; another number of columns is refused by
            // `prepare`, naming both counts.
            let names = |cols: usize| {
                Ok(if cols == inputs.len() {
                    inputs.to_vec()
                } else {
                    default_names(cols)
                })
            };
            let set = dataset(&cx, &cy, ("check[0]", "check[1]"), names, &output_name)?;
            // Checked by itself here so that an error names the set it is about.
            set.clone()
                .into_train_data()
                .map_err(|e| to_py(&InSet("checking data", e)))?;
            Checking::Set {
                name: "checking data".into(),
                data: set,
            }
        }
        Some(c) => match c.extract::<i64>() {
            Ok(k) => Checking::EveryKth(count(k)),
            Err(_) => {
                return Err(value_error(
                    "check: expected a tuple (X_check, y_check) or an int k (every k-th row)",
                ));
            }
        },
    };
    let prepared = Recipe {
        data,
        checking,
        params,
    }
    .prepare()
    .map_err(|e| match e {
        AnfisError::InvalidData(_) => to_py(&InSet("training data", e)),
        e => to_py(&e),
    })?;
    // The cost model's estimate, before any work (`train --allow-long`'s check): a grid's
    // epochs, or a clustered start's clustering and then, its rules known, its epochs.
    let names = ["epochs", "mfs", "X"];
    let allow = anfis_osl::base::Allow::keyword(allow_long);
    prepared
        .check_cost(names, allow)
        .map_err(|e| value_error(e.to_string()))?;
    let init = py
        .detach(|| prepared.initial_model())
        .map_err(|e| to_py(&e))?;
    prepared
        .check_model_cost(&init, names, allow)
        .map_err(|e| value_error(e.to_string()))?;

    // Signals are handled on the main thread only: elsewhere, without a callback, an epoch
    // need not wait for the GIL at all.
    let threading = py.import("threading")?;
    let main = threading
        .call_method0("current_thread")?
        .is(&threading.call_method0("main_thread")?);
    let needs_gil = main || callback.is_some();
    let started = Instant::now();
    let mut stopped: Option<PyErr> = None;
    let outcome = py.detach(|| {
        prepared.fit_from(init, |r: &EpochReport, _: &Model| {
            if !needs_gil {
                return Control::Continue;
            }
            Python::attach(|py| {
                let go_on = py.check_signals().and_then(|()| match &callback {
                    None => Ok(true),
                    Some(cb) => {
                        let answer = cb.call1(py, (report_dict(py, r)?,))?;
                        // Only an explicit False stops; None (no return) goes on.
                        Ok(!matches!(answer.extract::<bool>(py), Ok(false)))
                    }
                });
                match go_on {
                    Ok(true) => Control::Continue,
                    Ok(false) => Control::Cancel,
                    Err(e) => {
                        stopped = Some(e);
                        Control::Cancel
                    }
                }
            })
        })
    });
    let seconds = started.elapsed().as_secs_f64();
    if let Some(e) = stopped {
        return Err(e);
    }
    let mut outcome = outcome.py()?;
    if let Some(f) = finder {
        f.record(&mut outcome.model);
        if let Some(m) = outcome.best_check.as_mut() {
            f.record(m);
        }
    }
    Ok(PyModel::trained(
        outcome.model,
        TrainRun {
            history: outcome.history,
            best_check: outcome.best_check.map(Arc::new),
            seconds,
        },
    ))
}
