//! `anfis-osl replay TRACE.csv [MORE.csv ...]`: recorded searches (`run --trace`) reopened in
//! their world, simulated again from the preset and seed they ran with (a trace does not
//! store them: give the same `--preset`, `--seed` and `--plume-movie` as the runs), with a
//! timeline to move through them; several traces of one preset and seed replay as a race.
//! `--at T` prints the frame at T s as text instead.

use std::path::PathBuf;

use anfis_osl::experiment::{Replay, read_trace};
use anfis_osl::tui::{self, Colors, ReplayView};

use super::common::{DEFAULT_PRESET, load_preset, with_plume_movie};

/// Arguments of `replay`.
#[derive(clap::Args)]
pub struct Args {
    /// The traces (CSV, as `run --trace` writes them), one to four of the same preset and
    /// seed.
    #[arg(required = true, num_args = 1..)]
    pub traces: Vec<PathBuf>,
    /// The preset the search ran with (RON).
    #[arg(long, default_value = DEFAULT_PRESET)]
    pub preset: PathBuf,
    /// The seed it ran with [default: the preset's episode.seed].
    #[arg(long)]
    pub seed: Option<u64>,
    /// The source position X,Y (m) it ran with (`run --source`).
    #[arg(long, value_parser = super::common::parse_point, allow_hyphen_values = true)]
    pub source: Option<anfis_osl::sim::Point2<f64>>,
    /// It ran with `run --random-layout`.
    #[arg(long)]
    pub random_layout: bool,
    /// The recorded plume it ran in, if any (docs/recorded-plumes.md).
    #[arg(long, value_name = "MOVIE")]
    pub plume_movie: Option<PathBuf>,
    /// Print the frame at this time (s since the search started) as text and exit.
    #[arg(long, value_name = "T")]
    pub at: Option<f64>,
    /// The text frame's size, WIDTHxHEIGHT characters (with --at).
    #[arg(long, default_value = "80x24", value_parser = parse_size)]
    pub size: (u16, u16),
    /// No colours (also when the NO_COLOR environment variable is set).
    #[arg(long)]
    pub no_color: bool,
}

fn parse_size(s: &str) -> Result<(u16, u16), String> {
    let bad = || format!("`{s}`: give WIDTHxHEIGHT, 40x12 to 1000x1000 characters");
    let (w, h) = s.split_once('x').ok_or_else(bad)?;
    let (w, h): (u16, u16) = (w.parse().map_err(|_| bad())?, h.parse().map_err(|_| bad())?);
    if !(40..=1000).contains(&w) || !(12..=1000).contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

pub fn run(args: Args) -> anyhow::Result<()> {
    let preset = with_plume_movie(load_preset(&args.preset)?, args.plume_movie.as_deref())?;
    let sources: Vec<_> = args.source.into_iter().collect();
    let placed =
        super::common::place_sources(vec![(String::new(), preset)], &sources, args.random_layout)?;
    let Some((_, preset)) = placed.into_iter().next() else {
        anyhow::bail!("no preset");
    };
    let seed = args.seed.unwrap_or(preset.episode.seed);
    let name = args.preset.file_stem().map_or_else(
        || args.preset.display().to_string(),
        |s| s.to_string_lossy().into_owned(),
    );
    anyhow::ensure!(
        args.traces.len() <= tui::MAX_REPLAY_TRACES,
        "{} traces: replay takes at most {} at once",
        args.traces.len(),
        tui::MAX_REPLAY_TRACES
    );
    let mut shown = Vec::new();
    for path in &args.traces {
        let file = anfis_osl::base::text::path(path).to_string();
        let rows = read_trace(path)?;
        let short = path
            .file_name()
            .map_or_else(|| file.clone(), |s| s.to_string_lossy().into_owned());
        shown.push((short, Replay::new(&preset, &name, seed, rows, &file)?));
    }
    // The longest first: its world is the one drawn, to the end of the timeline.
    shown.sort_by_key(|(_, r)| std::cmp::Reverse(r.rows().len()));
    let (files, mut replays): (Vec<String>, Vec<Replay>) = shown.into_iter().unzip();
    let view = ReplayView {
        files,
        preset: name,
        seed,
        playing: false,
        speed: 1.0,
    };
    if let Some(t) = args.at {
        anyhow::ensure!(
            t.is_finite() && t >= 0.0,
            "--at {t}: give a time >= 0 s since the search started"
        );
        let k = replays[0].row_at(t);
        for r in &mut replays {
            r.seek(k);
        }
        let (w, h) = args.size;
        outln!(
            "{}",
            tui::replay_text(&replays, &view, w, h).trim_end_matches('\n')
        )?;
        return Ok(());
    }
    super::tui::no_terminal_exits(tui::replay(
        replays,
        view,
        Colors::detect(args.no_color, None),
    ))
}
