//! `anfis-osl plume-stats`: a time-averaged cross-wind transect of a preset's plume, as CSV.

use std::path::PathBuf;

use anfis_osl::experiment::measure::transect::{
    TransectSpec, summarize, summary_line, transect, write_transect_csv,
};

use super::common::{field_errors, load_preset};

#[derive(clap::Args)]
pub struct Args {
    /// Scenario preset (RON).
    #[arg(long, default_value = super::common::DEFAULT_PRESET)]
    pub preset: PathBuf,
    /// Downwind position of the transect (m).
    #[arg(long, allow_negative_numbers = true)]
    pub x: f64,
    /// Start of the averaging window, time since the world started (s).
    #[arg(long = "from")]
    pub from_s: f64,
    /// End of the averaging window (s).
    #[arg(long = "to")]
    pub to_s: f64,
    /// Spacing of the sample points along y (m).
    #[arg(long, default_value_t = 0.5)]
    pub dy: f64,
    /// Lowest y sampled (m) [default: the area's y_min].
    #[arg(long, allow_negative_numbers = true)]
    pub y_min: Option<f64>,
    /// Highest y sampled (m) [default: the area's y_max].
    #[arg(long, allow_negative_numbers = true)]
    pub y_max: Option<f64>,
    /// Also print the profile's centre, rms width, peak and centreline fraction above the
    /// threshold to stderr.
    #[arg(long)]
    pub summary: bool,
    /// Also give, per point, the fraction of windows of this length with a detection (s); a
    /// column `frac_windows_detected` after the others.
    #[arg(long = "window", value_name = "S")]
    pub window_s: Option<f64>,
    /// Seed of the wind and plume noise [default: the preset's episode.seed].
    #[arg(long)]
    pub seed: Option<u64>,
    /// A recorded plume (a Zarr dataset or a .npy movie with its sidecar) the sensor reads
    /// instead of the simulator's (docs/recorded-plumes.md).
    #[arg(long, value_name = "MOVIE")]
    pub plume_movie: Option<PathBuf>,
    #[command(flatten)]
    pub cost: super::cost::AllowLong,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let preset =
        super::common::with_plume_movie(load_preset(&args.preset)?, args.plume_movie.as_deref())?;
    let seed = args.seed.unwrap_or(preset.episode.seed);
    let y_range = Some((
        args.y_min.unwrap_or(preset.area.y_min),
        args.y_max.unwrap_or(preset.area.y_max),
    ));
    let spec = TransectSpec {
        x: args.x,
        from_s: args.from_s,
        to_s: args.to_s,
        dy: args.dy,
        y_range,
        window_s: args.window_s,
    };
    let points = transect(&preset, &spec, seed, args.cost.allow())
        .map_err(|e| field_errors("plume-stats", e))?;
    let windows = args.window_s.is_some();
    if args.summary {
        errln!(
            "{}",
            summary_line(args.x, summarize(&points).as_ref(), windows)
        );
    }
    // The standard output's errors, named as such (a full disk, say).
    write_transect_csv(std::io::stdout().lock(), &points, windows).map_err(super::stdout_error)?;
    Ok(())
}
