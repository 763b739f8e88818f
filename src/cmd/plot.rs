//! `anfis-osl plot`: SVG figures of search traces, training logs, models and eval summaries.

use std::path::{Path, PathBuf};

use anfis_osl::plot::{Format, Svg, epoch_chart, eval_chart, mfs, rmse, trajectory, write_figure};
use anyhow::Context;
use clap::Subcommand;

use super::common::load_preset;

/// Which figure to draw. The format is taken from --out's extension: .svg or .png.
#[derive(Subcommand)]
pub enum Args {
    /// Search paths from `run --trace` files over the mean plume, coloured by phase (Figs. 4, 8, 9).
    Trajectory(TrajectoryArgs),
    /// Training and checking RMSE per epoch from `train --log` files or model files (Fig. 7).
    Rmse(RmseArgs),
    /// The membership functions of a model, one panel per input.
    Mfs(MfsArgs),
    /// Success rate and mean search time per preset and navigator from `eval --json` output.
    Eval(EvalArgs),
    /// Seconds per ANFIS epoch against rows, beside the floating-point bound, from `bench anfis --json` output.
    Epochs(EpochsArgs),
}

#[derive(clap::Args)]
pub struct TrajectoryArgs {
    /// The preset the traces were run on (RON): area, source and plume.
    #[arg(long)]
    pub preset: PathBuf,
    /// Trace CSV from `anfis-osl run --trace`; repeat for several in one figure.
    #[arg(long = "trace", required = true, value_name = "FILE.csv")]
    pub traces: Vec<PathBuf>,
    /// Legend label per trace, in --trace order [default: the file's stem].
    #[arg(long = "label")]
    pub labels: Vec<String>,
    /// Seed of the runs' wind and plume (for the background) [default: the preset's episode.seed].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Cells of the background picture along x and y.
    #[arg(long, default_value_t = 200)]
    pub grid: usize,
    /// The background averages the plume every this many seconds over the traces' time span
    /// (at most the preset's time limit).
    #[arg(long, default_value_t = 0.5)]
    pub sample_s: f64,
    /// Title above the figure.
    #[arg(long)]
    pub title: Option<String>,
    /// Output figure (.svg, or .png: a raster of the same drawing with a bitmap font).
    #[arg(long, value_name = "FIG.svg")]
    pub out: PathBuf,
    #[command(flatten)]
    pub cost: super::cost::AllowLong,
}

#[derive(clap::Args)]
pub struct RmseArgs {
    /// Training log CSV from `anfis-osl train --log` (epoch,rmse_train,rmse_check,step,epochs); repeat.
    #[arg(long = "log", value_name = "FILE.csv")]
    pub logs: Vec<PathBuf>,
    /// Model file (RON) whose stored training record to draw; repeat. Drawn after the logs.
    #[arg(long = "model", value_name = "MODEL.ron")]
    pub models: Vec<PathBuf>,
    /// Legend label per series, logs first then models [default: the file's stem].
    #[arg(long = "label")]
    pub labels: Vec<String>,
    /// Fit the RMSE axis to the data instead of starting it at 0.
    #[arg(long)]
    pub zoom: bool,
    /// Label of the RMSE axis.
    #[arg(long, default_value = "RMSE (rad)")]
    pub y_label: String,
    /// Title above the figure.
    #[arg(long)]
    pub title: Option<String>,
    /// Output figure (.svg, or .png: a raster of the same drawing with a bitmap font).
    #[arg(long, value_name = "FIG.svg")]
    pub out: PathBuf,
}

#[derive(clap::Args)]
pub struct MfsArgs {
    /// Trained model (RON).
    #[arg(long, value_name = "MODEL.ron")]
    pub model: PathBuf,
    /// Title above the figure [default: the model's name and file].
    #[arg(long)]
    pub title: Option<String>,
    /// Output figure (.svg, or .png: a raster of the same drawing with a bitmap font).
    #[arg(long, value_name = "FIG.svg")]
    pub out: PathBuf,
}

#[derive(clap::Args)]
pub struct EvalArgs {
    /// The JSON array printed by `anfis-osl eval --json`.
    #[arg(long, value_name = "EVAL.json")]
    pub json: PathBuf,
    /// Title above the figure.
    #[arg(long)]
    pub title: Option<String>,
    /// Output figure (.svg, or .png: a raster of the same drawing with a bitmap font).
    #[arg(long, value_name = "FIG.svg")]
    pub out: PathBuf,
}

#[derive(clap::Args)]
pub struct EpochsArgs {
    /// Output of `anfis-osl bench anfis --json` (one measurement, or an array); repeat.
    #[arg(long = "json", value_name = "BENCH.json", required = true)]
    pub jsons: Vec<PathBuf>,
    /// Title above the figure.
    #[arg(long)]
    pub title: Option<String>,
    /// Output figure (.svg, or .png: a raster of the same drawing with a bitmap font).
    #[arg(long, value_name = "FIG.svg")]
    pub out: PathBuf,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    match args {
        Args::Trajectory(a) => trajectory_fig(a),
        Args::Rmse(a) => rmse_fig(a),
        Args::Mfs(a) => mfs_fig(a),
        Args::Eval(a) => eval_fig(a),
        Args::Epochs(a) => epochs_fig(a),
    }
}

fn stem(p: &Path) -> String {
    p.file_stem().map_or_else(
        || p.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    )
}

/// Labels for `paths`: the given ones in order, then the files' stems.
fn labels(given: &[String], paths: &[&Path]) -> anyhow::Result<Vec<String>> {
    anyhow::ensure!(
        given.len() <= paths.len(),
        "{} --label given for {} input files",
        given.len(),
        paths.len()
    );
    Ok(paths
        .iter()
        .enumerate()
        .map(|(k, p)| given.get(k).cloned().unwrap_or_else(|| stem(p)))
        .collect())
}

fn done(out: &Path, fig: &Svg) -> anyhow::Result<()> {
    let n = write_figure(out, fig)?;
    outln!("wrote {} ({n} bytes)", out.display())?;
    Ok(())
}

fn trajectory_fig(a: TrajectoryArgs) -> anyhow::Result<()> {
    Format::from_path(&a.out)?;
    super::common::check_outputs(
        &[&a.out],
        &std::iter::once(a.preset.as_path())
            .chain(a.traces.iter().map(PathBuf::as_path))
            .collect::<Vec<_>>(),
    )?;
    anyhow::ensure!(
        (1..=2000).contains(&a.grid),
        "--grid must be 1..2000, got {}",
        a.grid
    );
    anyhow::ensure!(
        a.sample_s.is_finite() && a.sample_s > 0.0,
        "--sample-s must be > 0, got {}",
        a.sample_s
    );
    let preset = load_preset(&a.preset)?;
    let seed = a.seed.unwrap_or(preset.episode.seed);
    // A preset with a `layout` section: the source (and plume) of this seed's layout.
    let preset = preset.for_seed(seed).into_owned();
    let paths: Vec<&Path> = a.traces.iter().map(PathBuf::as_path).collect();
    let names = labels(&a.labels, &paths)?;
    let mut traces = Vec::new();
    for (path, label) in paths.iter().zip(names) {
        traces.push(trajectory::Trace {
            label,
            points: trajectory::read_trace(path)?,
        });
    }
    let span = traces
        .iter()
        .flat_map(|t| t.points.iter().map(|p| p.t))
        .fold(0.0, f64::max)
        // A search never outlasts the time limit; a stray time in a trace must not make the
        // background take hours.
        .min(preset.episode.time_limit_s);
    trajectory::check_mean_picture(&preset, span, a.sample_s, a.grid, a.cost.allow())?;
    let picture = trajectory::mean_picture(&preset, seed, span, a.sample_s, a.grid, a.grid)
        .with_context(|| a.preset.display().to_string())?;
    let doc = trajectory::draw(&preset, &picture, &traces, a.title.as_deref());
    done(&a.out, &doc)
}

fn rmse_fig(a: RmseArgs) -> anyhow::Result<()> {
    Format::from_path(&a.out)?;
    super::common::check_outputs(
        &[&a.out],
        &a.logs
            .iter()
            .chain(&a.models)
            .map(PathBuf::as_path)
            .collect::<Vec<_>>(),
    )?;
    anyhow::ensure!(
        !a.logs.is_empty() || !a.models.is_empty(),
        "give at least one --log or --model"
    );
    let paths: Vec<&Path> = a
        .logs
        .iter()
        .chain(&a.models)
        .map(PathBuf::as_path)
        .collect();
    let names = labels(&a.labels, &paths)?;
    let mut series = Vec::new();
    for (k, (path, label)) in paths.iter().zip(&names).enumerate() {
        series.push(if k < a.logs.len() {
            rmse::read_log(path, label)?
        } else {
            rmse::read_model_history(path, label)?
        });
    }
    let doc = rmse::draw(&series, a.title.as_deref(), &a.y_label, a.zoom);
    done(&a.out, &doc)
}

fn mfs_fig(a: MfsArgs) -> anyhow::Result<()> {
    Format::from_path(&a.out)?;
    super::common::check_outputs(&[&a.out], &[a.model.as_path()])?;
    let model = anfis_osl::anfis::load_model(&a.model)?;
    let title = a
        .title
        .unwrap_or_else(|| format!("{} ({})", model.name, a.model.display()));
    let doc = mfs::draw(&model, Some(&title));
    done(&a.out, &doc)
}

fn eval_fig(a: EvalArgs) -> anyhow::Result<()> {
    Format::from_path(&a.out)?;
    super::common::check_outputs(&[&a.out], &[a.json.as_path()])?;
    let rows = eval_chart::read_eval(&a.json)?;
    let doc = eval_chart::draw(&rows, a.title.as_deref());
    done(&a.out, &doc)
}

fn epochs_fig(a: EpochsArgs) -> anyhow::Result<()> {
    Format::from_path(&a.out)?;
    let inputs: Vec<&Path> = a.jsons.iter().map(PathBuf::as_path).collect();
    super::common::check_outputs(&[&a.out], &inputs)?;
    let mut rows = Vec::new();
    for path in &inputs {
        rows.extend(epoch_chart::read_epochs(path)?);
    }
    let doc = epoch_chart::draw(&rows, a.title.as_deref());
    done(&a.out, &doc)
}
