//! `anfis-osl plume-stats`: a time-averaged cross-wind transect of a preset's plume, as CSV.

use std::path::PathBuf;

use anfis_osl::experiment::measure::transect::{TransectSpec, summarize, transect};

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
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let preset = load_preset(&args.preset)?;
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
    let points = transect(&preset, &spec, seed).map_err(|e| field_errors("plume-stats", e))?;
    if args.summary {
        match summarize(&points) {
            Some(s) if args.window_s.is_some() => errln!(
                "x = {} m: centre y {:.2} m, rms width {:.2} m, peak mean {:.3}, fraction above threshold at centre {:.2}, of windows with a detection {:.2}",
                args.x,
                s.centre_y,
                s.rms_width,
                s.peak_mean,
                s.frac_above_at_centre,
                s.frac_windows_at_centre
            ),
            Some(s) => errln!(
                "x = {} m: centre y {:.2} m, rms width {:.2} m, peak mean {:.3}, fraction above threshold at centre {:.2}",
                args.x,
                s.centre_y,
                s.rms_width,
                s.peak_mean,
                s.frac_above_at_centre
            ),
            None => errln!("x = {} m: no odor reached the transect", args.x),
        }
    }
    // The standard output's errors, named as such (a full disk, say).
    (|| -> std::io::Result<()> {
        let mut out = csv::Writer::from_writer(std::io::stdout().lock());
        let mut header = vec!["y", "mean_concentration", "frac_above_threshold"];
        if args.window_s.is_some() {
            header.push("frac_windows_detected");
        }
        out.write_record(&header)?;
        for p in &points {
            let mut row = vec![
                p.y.to_string(),
                p.mean.to_string(),
                p.frac_above.to_string(),
            ];
            if args.window_s.is_some() {
                row.push(p.frac_windows.to_string());
            }
            out.write_record(&row)?;
        }
        out.flush()?;
        Ok(())
    })()
    .map_err(super::stdout_error)?;
    Ok(())
}
