//! Helpers shared by the subcommands: loading presets, reporting field errors.

use std::path::{Path, PathBuf};

use anfis_osl::base::{Checked, FieldErrors};
use anfis_osl::experiment::Preset;
use anfis_osl::sim::Point2;

/// The preset used when none is named.
pub const DEFAULT_PRESET: &str = "presets/default.ron";

/// Reads and checks a preset file.
pub fn load_preset(path: &Path) -> anyhow::Result<Checked<Preset>> {
    Ok(Preset::load(path)?)
}

/// Checks every output before any work: its folder takes a file, and it is none of the
/// inputs nor another output (`train --out d.csv --data d.csv`, `--log` over the model).
pub fn check_outputs(outputs: &[&Path], inputs: &[&Path]) -> anyhow::Result<()> {
    for (k, out) in outputs.iter().enumerate() {
        let others: Vec<&Path> = inputs.iter().chain(outputs[..k].iter()).copied().collect();
        anfis_osl::base::check_output(out, &others)?;
    }
    Ok(())
}

/// Turns field errors into one error; `context` says whose fields they are.
pub fn field_errors(context: &str, errs: FieldErrors) -> anyhow::Error {
    anyhow::anyhow!(errs.with_context(context))
}

pub fn default_preset_path() -> PathBuf {
    PathBuf::from(DEFAULT_PRESET)
}

/// Parses `X,Y` (m).
pub fn parse_point(s: &str) -> Result<Point2<f64>, String> {
    let (x, y) = s
        .split_once(',')
        .ok_or_else(|| format!("expected X,Y, got `{s}`"))?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("`{t}` is not a finite number"))
    };
    Ok(Point2::new(num(x)?, num(y)?))
}

/// The presets with `--source` applied (each preset crossed with every source) and, with
/// `--random-layout`, the default random layout on every preset that has none.
pub fn place_sources(
    presets: Vec<(String, Checked<Preset>)>,
    sources: &[Point2<f64>],
    random_layout: bool,
) -> anyhow::Result<Vec<(String, Checked<Preset>)>> {
    use anfis_osl::experiment::layout::{with_random_layouts, with_sources};
    anyhow::ensure!(
        sources.is_empty() || !random_layout,
        "--source and --random-layout exclude each other: a random layout draws the source"
    );
    let placed = if random_layout {
        with_random_layouts(presets)
    } else {
        with_sources(presets, sources)
    };
    placed.map_err(|(name, e)| field_errors(&name, e))
}

/// Loads `--model` if given, shared so every command reports a bad model the same way: a
/// model whose inputs the ANFIS navigator cannot build is refused, the file and the input
/// named.
pub fn load_model_arg(
    path: Option<&Path>,
) -> anyhow::Result<Option<std::sync::Arc<anfis_osl::anfis::Model>>> {
    let Some(p) = path else { return Ok(None) };
    let model = anfis_osl::anfis::load_model(p)?;
    anfis_osl::nav::InputRow::for_model(&model)
        .map_err(|e| anyhow::anyhow!("{}: cannot drive the robot: {e}", p.display()))?;
    Ok(Some(std::sync::Arc::new(model)))
}

/// Parses `--inputs NAME,NAME,...`: a model input row by names (docs/navigators.md).
pub fn parse_inputs(s: &str) -> Result<anfis_osl::nav::InputRow, String> {
    let names: Vec<&str> = s.split(',').map(str::trim).collect();
    anfis_osl::nav::InputRow::from_names(&names).map_err(|e| e.to_string())
}

/// Presets named by their file stems, for reports.
pub fn load_named_presets(paths: &[PathBuf]) -> anyhow::Result<Vec<(String, Checked<Preset>)>> {
    paths
        .iter()
        .map(|path| {
            let name = path.file_stem().map_or_else(
                || path.display().to_string(),
                |s| s.to_string_lossy().into_owned(),
            );
            Ok((name, load_preset(path)?))
        })
        .collect()
}

/// Runs `job` on a pool of `threads` workers (all cores when `None`) with a progress bar of
/// `total` `unit`s on stderr; `job` gets the tick to call per finished unit.
pub fn with_progress<T>(
    total: usize,
    unit: &str,
    threads: Option<usize>,
    job: impl FnOnce(&(dyn Fn() + Sync)) -> T + Send,
) -> anyhow::Result<T>
where
    T: Send,
{
    use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
    let bar = ProgressBar::with_draw_target(Some(total as u64), ProgressDrawTarget::stderr());
    bar.set_style(ProgressStyle::with_template(&format!(
        "{{bar:40}} {{pos}}/{{len}} {unit}, {{elapsed}} elapsed, eta {{eta}}"
    ))?);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()?;
    let out = pool.install(|| job(&|| bar.inc(1)));
    bar.finish_and_clear();
    Ok(out)
}
