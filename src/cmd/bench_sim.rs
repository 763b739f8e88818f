//! `anfis-osl bench sim`: simulator speed on a preset.

use std::path::PathBuf;

use anfis_osl::experiment::measure::speed::measure;

use super::common::load_preset;

#[derive(clap::Args)]
pub struct Args {
    /// Scenario preset (RON).
    #[arg(long, default_value = "presets/paper-test2.ron")]
    pub preset: PathBuf,
    /// Simulated seconds to time, after the warm-up.
    #[arg(long, default_value_t = 300.0)]
    pub seconds: f64,
    /// Simulated seconds before timing starts, so the plume is developed (s).
    #[arg(long, default_value_t = 100.0)]
    pub warmup: f64,
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Print one JSON object.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub cost: super::cost::AllowLong,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let preset = load_preset(&args.preset)?;
    anyhow::ensure!(
        args.seconds > 0.0 && args.seconds.is_finite(),
        "--seconds must be > 0"
    );
    anyhow::ensure!(
        args.warmup >= 0.0 && args.warmup.is_finite(),
        "--warmup must be >= 0"
    );
    let world = preset.world_config().cost(args.warmup + args.seconds);
    if let Some(why) = world.excess() {
        anyhow::bail!(
            "--warmup {} + --seconds {}: {why}",
            num(args.warmup),
            num(args.seconds)
        );
    }
    anfis_osl::base::cost::check(
        format!("bench sim of {} s", num(args.warmup + args.seconds)),
        world.estimate(),
        || {
            format!(
                "--warmup {} s + --seconds {} s in steps of episode.dt = {} s of {}",
                num(args.warmup),
                num(args.seconds),
                preset.episode.dt,
                args.preset.display()
            )
        },
        args.cost.allow(),
    )?;
    let s = measure(&preset, args.seed, args.warmup, args.seconds);
    if args.json {
        outln!("{}", serde_json::to_string(&s)?)?;
    } else {
        outln!("preset           {}", args.preset.display())?;
        outln!(
            "simulated        {:.0} s at dt = {} s (after {:.0} s warm-up)",
            s.sim_seconds,
            s.dt,
            args.warmup
        )?;
        outln!(
            "wall per sim s   {:.6} s  ({:.0}x real time, {:.1} us per step)",
            s.wall_per_sim_s,
            s.realtime_factor,
            s.step_us
        )?;
        outln!(
            "live puffs       mean {:.0}, max {}",
            s.mean_live_puffs,
            s.max_live_puffs
        )?;
        outln!(
            "picture 200x120  {:.3} ms with {} puffs",
            s.picture_ms,
            s.picture_puffs
        )?;
    }
    Ok(())
}

/// A number as typed: e-notation from a million on.
fn num(v: f64) -> String {
    if v.abs() >= 1e6 {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}
