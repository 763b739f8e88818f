//! Array-likes from Python as the engine's row-major `f64` values: a float64 numpy array is
//! read as it is; anything else numpy can turn into one (lists, int arrays, DataFrames) goes
//! through `numpy.asarray(v, dtype="float64")` first. Errors name the argument and its shape.

use numpy::PyReadonlyArrayDyn;
use pyo3::prelude::*;

use crate::error::value_error;

/// `v` as a read-only float64 array of any number of dimensions.
fn as_f64<'py>(v: &Bound<'py, PyAny>, what: &str) -> PyResult<PyReadonlyArrayDyn<'py, f64>> {
    if let Ok(a) = v.extract::<PyReadonlyArrayDyn<'py, f64>>() {
        return Ok(a);
    }
    let np = v.py().import("numpy")?;
    let a = np
        .call_method1("asarray", (v, "float64"))
        .map_err(|e| value_error(format!("{what}: not an array of numbers: {e}")))?;
    a.extract::<PyReadonlyArrayDyn<'py, f64>>()
        .map_err(|e| value_error(format!("{what}: not an array of numbers: {e}")))
}

fn shape_text(shape: &[usize]) -> String {
    match shape {
        [n] => format!("({n},)"),
        _ => {
            let parts: Vec<String> = shape.iter().map(usize::to_string).collect();
            format!("({})", parts.join(", "))
        }
    }
}

/// A 2-D array-like as (rows, columns, values row-major), whatever its memory layout.
pub fn matrix(v: &Bound<'_, PyAny>, what: &str) -> PyResult<(usize, usize, Vec<f64>)> {
    let a = as_f64(v, what)?;
    let view = a.as_array();
    let &[rows, cols] = view.shape() else {
        return Err(value_error(format!(
            "{what}: expected a 2-D array (rows, inputs), got shape {}",
            shape_text(view.shape())
        )));
    };
    // `iter` walks in logical (row-major) order for any strides.
    let values = match view.as_slice() {
        Some(s) => s.to_vec(),
        None => view.iter().copied().collect(),
    };
    Ok((rows, cols, values))
}

/// A 1-D array-like as its values.
pub fn vector(v: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<f64>> {
    let a = as_f64(v, what)?;
    let view = a.as_array();
    if view.ndim() != 1 {
        return Err(value_error(format!(
            "{what}: expected a 1-D array, got shape {}",
            shape_text(view.shape())
        )));
    }
    Ok(view.iter().copied().collect())
}
