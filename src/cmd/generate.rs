//! `anfis-osl generate`: ANFIS training data from the instructors' searches.

use std::path::PathBuf;

use anfis_osl::base::write_atomic;
use anfis_osl::experiment::generate::GenerateSpec;
use anfis_osl::experiment::{NavigatorKind, Sweep};
use anfis_osl::nav::InputRow;
use anfis_osl::sim::Point2;

use super::common::{
    load_model_arg, load_named_presets, parse_point, place_sources, with_progress,
};

#[derive(clap::Args)]
pub struct Args {
    /// Instructor (moth, bayes or infotaxis); repeat several to generate a fused set in one file.
    #[arg(long = "instructor", required = true)]
    pub instructors: Vec<NavigatorKind>,
    /// Scenario preset (RON); repeat for several.
    #[arg(long = "preset", required = true)]
    pub presets: Vec<PathBuf>,
    /// Searches per (instructor, preset, start), seeds seed .. seed + N - 1.
    #[arg(long, default_value_t = 50)]
    pub episodes: u64,
    /// The first seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Start position X,Y (m) instead of the preset's; repeat for several.
    #[arg(long = "start", value_parser = parse_point, allow_hyphen_values = true)]
    pub starts: Vec<Point2<f64>>,
    /// Source position X,Y (m) instead of the preset's; repeat for several.
    #[arg(long = "source", value_parser = parse_point, allow_hyphen_values = true)]
    pub sources: Vec<Point2<f64>>,
    /// Draw source and start per seed from the default random layout region on presets
    /// without a `layout` section.
    #[arg(long)]
    pub random_layout: bool,
    /// Keep every N-th control step after the first detection.
    #[arg(long, default_value_t = 1)]
    pub every: usize,
    /// Keep the rows of failed searches too (default: successful searches only).
    #[arg(long)]
    pub include_failures: bool,
    /// Record psi_c as the instructor issued it (in [-pi, pi]) instead of saturated at the
    /// command that already turns the robot at its full rate (+/-1 rad with the shipped
    /// presets); see docs/navigators.md.
    #[arg(long)]
    pub raw_command: bool,
    /// Drive every search with this trained ANFIS model (the ANFIS navigator) while the
    /// instructor only labels the states it visits with its own commands (DAgger's data
    /// step; docs/navigators.md). Searches are kept by the model's success, so pass
    /// --include-failures to learn from the searches it lost.
    #[arg(long, value_name = "MODEL.ron")]
    pub driver: Option<PathBuf>,
    /// Worker threads [default: one per core]. The data do not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// The model inputs recorded, by name, comma-separated (docs/navigators.md, "Model
    /// inputs"); the command psi_c follows them.
    #[arg(long, value_parser = super::common::parse_inputs, default_value = "u_x,u_y,rho,x,y,psi")]
    pub inputs: InputRow,
    /// Output CSV: header of the inputs (u_x,u_y,rho,x,y,psi by default) then psi_c, one row
    /// per recorded step.
    #[arg(long, value_name = "FILE.csv")]
    pub out: PathBuf,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(args.episodes >= 1, "--episodes must be at least 1");
    anyhow::ensure!(args.every >= 1, "--every must be at least 1");
    let presets = place_sources(
        load_named_presets(&args.presets)?,
        &args.sources,
        args.random_layout,
    )?;
    let driver = load_model_arg(args.driver.as_deref())?;
    let spec = GenerateSpec {
        sweep: Sweep {
            presets,
            navigators: args.instructors.iter().map(|k| k.factory(None)).collect(),
            starts: args.starts.clone(),
            seeds: (args.seed..args.seed + args.episodes).collect(),
        },
        every: args.every,
        include_failures: args.include_failures,
        raw_command: args.raw_command,
        driver,
    };
    let data = with_progress(spec.episodes(), "searches", args.threads, |tick| {
        spec.run_with_inputs(args.inputs, tick)
    })??;
    anyhow::ensure!(
        !data.is_empty(),
        "no rows: no search detected the plume{}",
        if args.include_failures {
            ""
        } else {
            " and succeeded"
        }
    );
    write_atomic(&args.out, |w| data.write_csv(w))
        .map_err(|e| anyhow::anyhow!("{}: cannot write: {e}", args.out.display()))?;
    let columns = data.inputs.columns();
    println!(
        "{}: {} rows x {} columns from {} of {} searches ({} successful)",
        args.out.display(),
        data.len(),
        columns.len(),
        data.used,
        data.episodes,
        data.successes
    );
    for (name, (lo, hi)) in columns.iter().zip(data.column_ranges()) {
        println!("  {name:<6} [{lo:.2}, {hi:.2}]");
    }
    Ok(())
}
