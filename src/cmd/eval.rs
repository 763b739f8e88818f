//! `anfis-osl eval`: many episodes in parallel, summarised as in the paper's Table III.

use std::path::PathBuf;

use anfis_osl::base::write_atomic;
use anfis_osl::experiment::batch::{Summary, summarize, write_records_csv};
use anfis_osl::experiment::{NavigatorKind, Sweep};
use anfis_osl::sim::Point2;

use super::common::{
    load_model_arg, load_named_presets, parse_point, place_sources, with_progress,
};

#[derive(clap::Args)]
pub struct Args {
    /// Scenario preset (RON); repeat for several.
    #[arg(long = "preset", required = true)]
    pub presets: Vec<PathBuf>,
    /// Navigator (zigzag, moth, bayes, infotaxis, anfis); repeat for several.
    #[arg(long = "navigator", required = true)]
    pub navigators: Vec<NavigatorKind>,
    /// Trained ANFIS model (RON) for --navigator anfis.
    #[arg(long, value_name = "MODEL.ron")]
    pub model: Option<PathBuf>,
    /// Episodes per (preset, navigator, start): seeds first-seed .. first-seed + N - 1.
    #[arg(long, default_value_t = 50)]
    pub seeds: u64,
    /// The first seed.
    #[arg(long, default_value_t = 1)]
    pub first_seed: u64,
    /// Start position X,Y (m) instead of the preset's; repeat for several (the paper's Fig. 9).
    #[arg(long = "start", value_parser = parse_point, allow_hyphen_values = true)]
    pub starts: Vec<Point2<f64>>,
    /// Source position X,Y (m) instead of the preset's; repeat for several (each preset is
    /// run with each source, named `PRESET source (X, Y)`).
    #[arg(long = "source", value_parser = parse_point, allow_hyphen_values = true)]
    pub sources: Vec<Point2<f64>>,
    /// Draw source and start per seed from the default random layout region
    /// (docs/navigators.md, "Source placement") on presets without a `layout` section.
    #[arg(long)]
    pub random_layout: bool,
    /// Worker threads [default: one per core]. Results do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// Print the summary as a JSON array instead of a table.
    #[arg(long)]
    pub json: bool,
    /// Also write one row per episode to this CSV file.
    #[arg(long, value_name = "FILE.csv")]
    pub csv: Option<PathBuf>,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.seeds >= 1, "--seeds must be at least 1");
    let presets = place_sources(
        load_named_presets(&args.presets)?,
        &args.sources,
        args.random_layout,
    )?;
    let model = load_model_arg(args.model.as_deref())?;
    let sweep = Sweep {
        presets,
        navigators: args
            .navigators
            .iter()
            .map(|k| k.factory(model.clone()))
            .collect(),
        starts: args.starts.clone(),
        seeds: (args.first_seed..args.first_seed + args.seeds).collect(),
    };
    let records = with_progress(sweep.len(), "episodes", args.threads, |tick| {
        sweep.run(tick)
    })??;
    if let Some(path) = &args.csv {
        write_atomic(path, |w| write_records_csv(w, &records))
            .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", path.display()))?;
    }
    let summary = summarize(&records);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
    } else {
        print_table(&summary, !args.starts.is_empty());
    }
    Ok(())
}

fn opt(v: Option<f64>) -> String {
    v.map_or("-".to_string(), |t| format!("{t:.1}"))
}

fn print_table(rows: &[Summary], with_start: bool) {
    let start_col = if with_start {
        format!("{:>14}", "start (m)")
    } else {
        String::new()
    };
    // The preset column fits the longest name (at least 14 wide, as before).
    let w = rows
        .iter()
        .map(|r| r.preset.len())
        .max()
        .unwrap_or(0)
        .max(14);
    println!(
        "{:<w$} {:<9}{} {:>9} {:>8} {:>15} {:>8} {:>8} {:>8} {:>6}",
        "preset",
        "navigator",
        start_col,
        "episodes",
        "success",
        "95% interval",
        "mean s",
        "median s",
        "std s",
        "wrong"
    );
    for r in rows {
        let start = if with_start {
            format!("{:>14}", format!("({}, {})", r.start_x, r.start_y))
        } else {
            String::new()
        };
        println!(
            "{:<w$} {:<9}{} {:>9} {:>7.0}% {:>15} {:>8} {:>8} {:>8} {:>6}",
            r.preset,
            r.navigator,
            start,
            r.episodes,
            100.0 * r.success_rate,
            format!(
                "{:.0}-{:.0}%",
                100.0 * r.success_ci_low,
                100.0 * r.success_ci_high
            ),
            opt(r.mean_time_s),
            opt(r.median_time_s),
            opt(r.std_time_s),
            r.wrong_declarations
        );
    }
}
