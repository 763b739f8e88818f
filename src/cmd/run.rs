//! `anfis-osl run`: one episode, headless.

use std::path::PathBuf;

use anfis_osl::base::write_atomic;
use anfis_osl::experiment::cost::{NavCost, check_episode, trace_file};
use anfis_osl::experiment::{Episode, EpisodeResult, NavigatorKind, TraceWriter, build_navigator};

use super::common::load_preset;

#[derive(clap::Args)]
pub struct Args {
    /// Scenario preset (RON).
    #[arg(long, default_value = super::common::DEFAULT_PRESET)]
    pub preset: PathBuf,
    /// Navigator: zigzag, moth, bayes, infotaxis or anfis (anfis needs --model).
    #[arg(long, default_value = "zigzag")]
    pub navigator: NavigatorKind,
    /// Trained ANFIS model (RON) for --navigator anfis.
    #[arg(long, value_name = "MODEL.ron")]
    pub model: Option<PathBuf>,
    /// Seed of the wind and plume noise [default: the preset's episode.seed].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Source position X,Y (m) instead of the preset's.
    #[arg(long, value_parser = super::common::parse_point, allow_hyphen_values = true)]
    pub source: Option<anfis_osl::sim::Point2<f64>>,
    /// Draw source and start from the seed, in the default random layout region, if the
    /// preset has no `layout` section.
    #[arg(long)]
    pub random_layout: bool,
    /// Print the outcome as one JSON object.
    #[arg(long)]
    pub json: bool,
    /// Write every control step to this CSV file (t, x, y, psi, rho, u_x, u_y, phase, psi_c, est_x, est_y).
    #[arg(long, value_name = "FILE.csv")]
    pub trace: Option<PathBuf>,
    /// A recorded plume (a Zarr dataset or a .npy movie with its sidecar) the sensor reads
    /// instead of the simulator's (docs/recorded-plumes.md).
    #[arg(long, value_name = "MOVIE")]
    pub plume_movie: Option<PathBuf>,
    #[command(flatten)]
    pub cost: super::cost::AllowLong,
}

/// Trace rows buffered between writes: the trace streams to its file as the episode runs.
const TRACE_CHUNK_ROWS: usize = 4096;

pub fn run(args: Args) -> anyhow::Result<()> {
    if let Some(trace) = &args.trace {
        let mut inputs = vec![args.preset.as_path()];
        inputs.extend(args.model.as_deref());
        super::common::check_outputs(&[trace], &inputs)?;
    }
    let named = vec![(
        args.preset.display().to_string(),
        super::common::with_plume_movie(load_preset(&args.preset)?, args.plume_movie.as_deref())?,
    )];
    let sources: Vec<_> = args.source.into_iter().collect();
    let placed = super::common::place_sources(named, &sources, args.random_layout)?;
    let Some((_, preset)) = placed.into_iter().next() else {
        anyhow::bail!("no preset");
    };
    let seed = args.seed.unwrap_or(preset.episode.seed);
    let model = super::common::load_model_arg(args.model.as_deref())?;
    let nav_cost = NavCost {
        kind: args.navigator,
        model: model.as_deref(),
    };
    let mut estimate = check_episode(
        &preset,
        &args.preset.display().to_string(),
        nav_cost,
        false,
        args.cost.allow(),
    )?;
    if args.trace.is_some() {
        // Streamed to its file: CPU time to format it, and the file's bytes.
        estimate = estimate.plus(trace_file(&preset));
        anfis_osl::base::cost::check(
            format!(
                "{} on {} with --trace",
                args.navigator,
                args.preset.display()
            ),
            estimate,
            || {
                format!(
                    "the trace's rows (episode.time_limit_s / episode.dt = {} s / {} s, {:.0} bytes each)",
                    preset.episode.time_limit_s,
                    preset.episode.dt,
                    anfis_osl::experiment::cost::TRACE_ROW_BYTES
                )
            },
            args.cost.allow(),
        )?;
    }
    let nav = build_navigator(args.navigator, &preset, model.as_ref())?;
    let result = match &args.trace {
        None => Episode::new(&preset, nav, seed, false).finish(),
        Some(path) => {
            let mut result = None;
            write_atomic(path, |w| {
                result = Some(run_streaming(Episode::new(&preset, nav, seed, true), w)?);
                Ok(())
            })
            .map_err(|e| anyhow::anyhow!("{}: cannot write the trace: {e}", path.display()))?;
            result.ok_or_else(|| anyhow::anyhow!("the episode did not run"))?
        }
    };
    if args.json {
        outln!("{}", serde_json::to_string(&result)?)?;
    } else {
        let first = result
            .first_detection_s
            .map_or("never".to_string(), |t| format!("{t:.1} s"));
        // A drawn layout is the seed's: say which.
        let layout = preset.layout_for_seed(seed).map_or(String::new(), |(l, _)| {
            format!(
                "; layout: source ({:.1}, {:.1}) m, start ({:.1}, {:.1}) m, wind ({:.2}, {:.2}) m/s",
                l.source.x, l.source.y, l.start.x, l.start.y, l.u0.x, l.u0.y
            )
        });
        outln!(
            "{} on {} (seed {}): {} after {:.1} s; first detection {}; path {:.1} m; final position ({:.1}, {:.1}) m{layout}",
            result.navigator,
            args.preset.display(),
            seed,
            if result.success {
                "found the source"
            } else {
                "did not find the source"
            },
            result.time_s,
            first,
            result.path_length_m,
            result.final_x,
            result.final_y
        )?;
    }
    Ok(())
}

/// Runs `episode` (keeping its trace) to the end, writing its trace rows to `w` every
/// [`TRACE_CHUNK_ROWS`] steps: the file is the one `write_trace` writes of the whole trace,
/// and the memory held stays one chunk whatever the episode's length.
fn run_streaming(mut episode: Episode, w: impl std::io::Write) -> std::io::Result<EpisodeResult> {
    let mut out = TraceWriter::new(w)?;
    while episode.step().is_none() {
        if episode.trace().len() >= TRACE_CHUNK_ROWS {
            out.rows(&episode.take_trace())?;
        }
    }
    let mut result = episode.finish();
    out.rows(&std::mem::take(&mut result.trace))?;
    out.finish()?;
    Ok(result)
}
