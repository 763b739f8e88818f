//! `anfis-osl run`: one episode, headless.

use std::path::PathBuf;

use anfis_osl::base::write_atomic;
use anfis_osl::experiment::{NavigatorKind, build_navigator, run_episode, write_trace};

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
}

pub fn run(args: Args) -> anyhow::Result<()> {
    if let Some(trace) = &args.trace {
        let mut inputs = vec![args.preset.as_path()];
        inputs.extend(args.model.as_deref());
        super::common::check_outputs(&[trace], &inputs)?;
    }
    let named = vec![(
        args.preset.display().to_string(),
        load_preset(&args.preset)?,
    )];
    let sources: Vec<_> = args.source.into_iter().collect();
    let placed = super::common::place_sources(named, &sources, args.random_layout)?;
    let Some((_, preset)) = placed.into_iter().next() else {
        anyhow::bail!("no preset");
    };
    let seed = args.seed.unwrap_or(preset.episode.seed);
    let model = super::common::load_model_arg(args.model.as_deref())?;
    let nav = build_navigator(args.navigator, &preset, model.as_ref())?;
    let result = run_episode(&preset, nav, seed, args.trace.is_some());
    if let Some(path) = &args.trace {
        write_atomic(path, |w| write_trace(w, &result.trace))
            .map_err(|e| anyhow::anyhow!("{}: cannot write the trace: {e}", path.display()))?;
    }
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
