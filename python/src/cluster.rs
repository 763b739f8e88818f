//! `anfis_osl._native.fcm`: the engine's fuzzy c-means (MATLAB's `fcm`) on a numpy array.

use anfis_osl::anfis::cluster::{FcmOptions, fcm as engine_fcm};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;

use crate::anfis_array::matrix;
use crate::error::{IntoPy, value_error};

/// A centres, memberships and objective triple, as numpy arrays.
type FcmArrays<'py> = (
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray2<f64>>,
    Bound<'py, PyArray1<f64>>,
);

/// Fuzzy c-means of `data` (rows, columns) with MATLAB's options; returns (centres
/// (clusters, columns), memberships (clusters, rows), objective per iteration).
#[pyfunction]
#[pyo3(signature = (data, clusters, exponent = 2.0, max_iterations = 100, min_improvement = 1e-5, seed = 1))]
pub fn fcm<'py>(
    py: Python<'py>,
    data: &Bound<'py, PyAny>,
    clusters: i64,
    exponent: f64,
    max_iterations: i64,
    min_improvement: f64,
    seed: u64,
) -> PyResult<FcmArrays<'py>> {
    let (rows, cols, values) = matrix(data, "data")?;
    let opt = FcmOptions {
        clusters: usize::try_from(clusters).unwrap_or(0),
        exponent,
        max_iterations: usize::try_from(max_iterations).unwrap_or(0),
        min_improvement,
        seed,
    };
    let out = py.detach(|| engine_fcm(&values, cols, &opt)).py()?;
    let split = |v: &[f64], width: usize| -> Vec<Vec<f64>> {
        v.chunks_exact(width.max(1)).map(<[f64]>::to_vec).collect()
    };
    let centres = PyArray2::from_vec2(py, &split(&out.centres, cols))
        .map_err(|e| value_error(format!("centres: {e}")))?;
    let memberships = PyArray2::from_vec2(py, &split(&out.memberships, rows))
        .map_err(|e| value_error(format!("memberships: {e}")))?;
    Ok((centres, memberships, PyArray1::from_vec(py, out.objective)))
}
