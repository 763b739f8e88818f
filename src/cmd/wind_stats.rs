//! `anfis-osl wind-stats`: what an anemometer at a point sees over a time window.

use std::path::PathBuf;

use anfis_osl::experiment::measure::wind_stats::wind_stats;

use super::common::{field_errors, load_preset};

#[derive(clap::Args)]
pub struct Args {
    /// Scenario preset (RON).
    #[arg(long, default_value = super::common::DEFAULT_PRESET)]
    pub preset: PathBuf,
    /// Position x (m).
    #[arg(long, allow_negative_numbers = true, default_value_t = 60.0)]
    pub x: f64,
    /// Position y (m).
    #[arg(long, allow_negative_numbers = true, default_value_t = -40.0)]
    pub y: f64,
    /// Start of the window, time since the world started (s).
    #[arg(long = "from", default_value_t = 100.0)]
    pub from_s: f64,
    /// End of the window (s).
    #[arg(long = "to", default_value_t = 600.0)]
    pub to_s: f64,
    /// Seed of the wind noise [default: the preset's episode.seed].
    #[arg(long)]
    pub seed: Option<u64>,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let preset = load_preset(&args.preset)?;
    let seed = args.seed.unwrap_or(preset.episode.seed);
    let at = anfis_osl::sim::Point2::new(args.x, args.y);
    let s = wind_stats(&preset, &at, args.from_s, args.to_s, seed)
        .map_err(|e| field_errors("wind-stats", e))?;
    if args.json {
        outln!("{}", serde_json::to_string(&s)?)?;
    } else {
        outln!(
            "wind at ({}, {}) m over {}..{} s: mean ({:.3}, {:.3}) m/s, std ({:.3}, {:.3}) m/s, mean speed {:.3} m/s, direction {:.1} deg +/- {:.1} deg",
            args.x,
            args.y,
            args.from_s,
            args.to_s,
            s.mean_u,
            s.mean_v,
            s.std_u,
            s.std_v,
            s.mean_speed,
            s.mean_dir_deg,
            s.std_dir_deg
        )?;
    }
    Ok(())
}
