//! `anfis_osl.run` and `anfis_osl.evaluate`: one episode, and a batch summarised as in the
//! paper's Table III; their results are the JSON `anfis-osl run --json` and `eval --json`
//! print (the Python half parses it), the GIL released while they run.

use std::sync::Arc;

use anfis_osl::base::Allow;
use anfis_osl::experiment::cost::{Batch, NavCost, check_episode};
use anfis_osl::experiment::{
    NavigatorKind, RunOptions, Shard, Sweep, build_navigator, run_episode,
};
use anfis_osl::sim::Point2;
use pyo3::prelude::*;

use crate::error::{IntoPy, value_error};
use crate::model::PyModel;
use crate::preset::PyPreset;

fn model_of(model: Option<&Bound<'_, PyAny>>) -> PyResult<Option<Arc<anfis_osl::anfis::Model>>> {
    let Some(m) = model.map(PyModel::resolve).transpose()? else {
        return Ok(None);
    };
    anfis_osl::nav::check_model(&m.model)
        .map_err(|e| value_error(format!("{}: cannot drive the robot: {e}", m.name)))?;
    Ok(Some(m.model))
}

fn placed(
    p: &PyPreset,
    source: Option<(f64, f64)>,
    start: Option<(f64, f64)>,
) -> PyResult<anfis_osl::base::Checked<anfis_osl::experiment::Preset>> {
    let mut preset = p.preset.clone();
    let refused = |e: anfis_osl::base::FieldErrors| value_error(format!("{}: {e}", p.name));
    if let Some((x, y)) = source {
        preset = preset.with_source(Point2::new(x, y)).map_err(refused)?;
    }
    if let Some((x, y)) = start {
        preset = preset.with_start(Point2::new(x, y)).map_err(refused)?;
    }
    Ok(preset)
}

/// One episode of `navigator` in `preset` with `seed` (default: the preset's own): the JSON
/// object `anfis-osl run --json` prints.
#[pyfunction]
#[pyo3(signature = (preset, navigator, seed = None, model = None, source = None, start = None, allow_long = false))]
#[allow(clippy::too_many_arguments)]
pub fn run(
    py: Python<'_>,
    preset: &Bound<'_, PyAny>,
    navigator: &str,
    seed: Option<u64>,
    model: Option<&Bound<'_, PyAny>>,
    source: Option<(f64, f64)>,
    start: Option<(f64, f64)>,
    allow_long: bool,
) -> PyResult<String> {
    let p = PyPreset::resolve(preset)?;
    let kind: NavigatorKind = navigator.parse().py()?;
    let model = model_of(model)?;
    let preset = placed(&p, source, start)?;
    let seed = seed.unwrap_or(preset.episode.seed);
    let nav_cost = NavCost {
        kind,
        model: model.as_deref(),
    };
    check_episode(
        &preset,
        &p.name,
        nav_cost,
        false,
        Allow::keyword(allow_long),
    )
    .map_err(|e| value_error(e.to_string()))?;
    let nav = build_navigator(kind, &preset, model.as_ref()).py()?;
    let result = py.detach(|| run_episode(&preset, nav, seed, false));
    serde_json::to_string(&result).map_err(|e| value_error(e.to_string()))
}

/// Every (preset, navigator, start, seed) episode, on `threads` threads (default: one per
/// core; the results do not depend on it): the JSON of `eval --json`'s summary rows and of
/// the per-episode records, in the sweep's order.
#[pyfunction]
#[pyo3(signature = (presets, navigators, seeds, model = None, starts = None, threads = None, allow_long = false))]
#[allow(clippy::too_many_arguments)]
pub fn evaluate(
    py: Python<'_>,
    presets: Vec<Bound<'_, PyAny>>,
    navigators: Vec<String>,
    seeds: Vec<u64>,
    model: Option<&Bound<'_, PyAny>>,
    starts: Option<Vec<(f64, f64)>>,
    threads: Option<usize>,
    allow_long: bool,
) -> PyResult<(String, String)> {
    if presets.is_empty() || navigators.is_empty() || seeds.is_empty() {
        return Err(value_error(
            "evaluate: give at least one preset, one navigator and one seed",
        ));
    }
    let model = model_of(model)?;
    let presets = presets
        .iter()
        .map(|p| PyPreset::resolve(p).map(|p| (p.name, p.preset)))
        .collect::<PyResult<Vec<_>>>()?;
    let kinds = navigators
        .iter()
        .map(|n| n.parse::<NavigatorKind>().py())
        .collect::<PyResult<Vec<_>>>()?;
    let starts = starts.unwrap_or_default();
    let threads = anfis_osl::base::check_threads(threads)
        .map_err(|e| value_error(format!("threads: {e}")))?;
    // The cost model's estimate, before anything is built (`eval --allow-long`'s check).
    Batch {
        presets: presets.iter().map(|(_, p)| &**p).collect(),
        navigators: kinds
            .iter()
            .map(|&kind| NavCost {
                kind,
                model: model.as_deref(),
            })
            .collect(),
        starts: starts.len().max(1),
        seeds: seeds.len(),
        share: 1.0,
        share_world: true,
        threads,
        bytes_per_step: 0.0,
        keep_trace: false,
    }
    .check(
        "evaluate",
        ["presets", "navigators", "starts", "seeds"],
        Allow::keyword(allow_long),
    )
    .map_err(|e| value_error(e.to_string()))?;
    let sweep = Sweep {
        presets,
        navigators: kinds.iter().map(|k| k.factory(model.clone())).collect(),
        starts: starts.into_iter().map(|(x, y)| Point2::new(x, y)).collect(),
        seeds,
    };
    sweep.shape().shard_len(Shard::WHOLE).py()?;
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| value_error(format!("threads: {e}")))?;
    let records = py
        .detach(|| pool.install(|| sweep.run_with(&RunOptions::default(), &|| {})))
        .py()?;
    let rows = anfis_osl::summarize(&records);
    let json = |r: serde_json::Result<String>| r.map_err(|e| value_error(e.to_string()));
    Ok((
        json(serde_json::to_string(&rows))?,
        json(serde_json::to_string(&records))?,
    ))
}
