//! The native half of the `anfis_osl` Python package: the simulator's worlds stepped in
//! batches with the GIL released, the navigators as policies, presets, runs, batches and the
//! ANFIS engine. The Python half (`python/anfis_osl/`) adds Gymnasium's classes, the
//! scikit-learn estimator and the type stubs; docs/python.md is the user's guide.

mod anfis_array;
mod anfis_fis;
mod cluster;
mod error;
mod model;
mod policy;
mod preset;
mod render;
mod run;
mod train;
mod world;
mod worlds;

use pyo3::prelude::*;

/// The native module, `anfis_osl._native`.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<preset::PyPreset>()?;
    m.add_class::<model::PyModel>()?;
    m.add_class::<policy::Policy>()?;
    m.add_class::<worlds::Worlds>()?;
    m.add_function(wrap_pyfunction!(run::run, m)?)?;
    m.add_function(wrap_pyfunction!(run::evaluate, m)?)?;
    m.add_function(wrap_pyfunction!(preset::builtin_presets, m)?)?;
    m.add_function(wrap_pyfunction!(model::builtin_models, m)?)?;
    m.add_function(wrap_pyfunction!(policy::navigator_names, m)?)?;
    m.add_function(wrap_pyfunction!(cluster::fcm, m)?)?;
    train::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
