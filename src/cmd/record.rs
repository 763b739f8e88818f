//! `anfis-osl record`: the simulator's plume written as a movie in plume_nav_sim's Zarr
//! contract (docs/recorded-plumes.md).

use std::path::PathBuf;

use anfis_osl::experiment::measure::record::{RecordSpec, record};

use super::common::load_preset;

#[derive(clap::Args)]
pub struct Args {
    /// Scenario preset (RON).
    #[arg(long, default_value = super::common::DEFAULT_PRESET)]
    pub preset: PathBuf,
    /// Length of the movie (s), from the end of the preset's warm-up.
    #[arg(long)]
    pub seconds: f64,
    /// Frames per second (Hz); 1 / fps must be a whole number of control steps.
    #[arg(long, default_value_t = 10.0)]
    pub fps: f64,
    /// Pixel size (m).
    #[arg(long, default_value_t = 0.5)]
    pub cell: f64,
    /// Seed of the wind and plume noise [default: the preset's episode.seed].
    #[arg(long)]
    pub seed: Option<u64>,
    /// The dataset to write (a folder, MOVIE.zarr); it must not exist.
    #[arg(long, value_name = "MOVIE.zarr")]
    pub out: PathBuf,
    #[command(flatten)]
    pub cost: super::cost::AllowLong,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let preset = load_preset(&args.preset)?;
    let spec = RecordSpec {
        seconds: args.seconds,
        fps: args.fps,
        cell_m: args.cell,
        seed: args.seed.unwrap_or(preset.episode.seed),
    };
    let cli: Vec<String> = std::env::args().skip(1).collect();
    let done = record(&preset, &spec, &args.out, &cli, args.cost.allow())?;
    let g = &done.grid;
    errln!(
        "{}: {} frames of {} x {} pixels ({} m each) at {} fps",
        anfis_osl::base::text::path(&done.path),
        g.frames,
        g.nx,
        g.ny,
        args.cell,
        g.fps
    );
    Ok(())
}
