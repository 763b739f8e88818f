//! `anfis-osl train`: fit an ANFIS model to a CSV data set and save it as RON.

use anfis_osl::anfis::cluster::{FcmOptions, SubclustOptions};
use anfis_osl::anfis::{
    self, AnfisError, Checking, Control, EpochReport, Genfis, Method, MfKind, Model, OutputKind,
    Recipe, TrainParams, read_csv,
};
use anfis_osl::nav::Finder;
use anyhow::Context;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;

/// `--mf`: a MATLAB name (`trimf`, `gaussmf`, ...) or an alias (`gauss`, `gbell`).
fn parse_mf(s: &str) -> Result<MfKind, String> {
    MfKind::from_name(s).ok_or_else(|| format!("'{s}' is not one of {}", MfKind::names_list()))
}

/// Rule outputs on the command line (MATLAB's OutputMembershipFunctionType).
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum OutputArg {
    Linear,
    Constant,
}

/// How the initial rules are made on the command line (MATLAB genfis's option sets).
#[derive(Clone, Copy, PartialEq, clap::ValueEnum)]
pub enum GenfisArg {
    /// Every combination of --mfs MFs per input.
    Grid,
    /// Subtractive clustering (genfis2), one rule per cluster; --radius.
    Subclust,
    /// Fuzzy c-means (genfis3), one rule per cluster; --clusters.
    Fcm,
}

/// Learning method on the command line.
#[derive(Clone, Copy, clap::ValueEnum)]
pub enum MethodArg {
    Hybrid,
    Backprop,
}

/// Arguments of `train`. Defaults are MATLAB's anfis options except `--mfs 2 --mf gauss`.
#[derive(clap::Args)]
pub struct Args {
    /// Training data: numeric CSV, last column the output, optional header row.
    #[arg(long)]
    data: PathBuf,
    /// Checking data (same columns); the best-checking model can be saved with --out-check.
    #[arg(long)]
    checking: Option<PathBuf>,
    /// The initial rule base: a grid partition (--mfs), or one rule per cluster of
    /// subtractive clustering (--radius) or fuzzy c-means (--clusters), gaussmf inputs.
    #[arg(long, value_enum, default_value = "grid")]
    genfis: GenfisArg,
    /// Subclust's cluster radius in (0, 1] of each column's range: one for every input and
    /// the output, or a comma list, one per column (MATLAB's default 0.5).
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    radius: Option<Vec<f64>>,
    /// FCM's number of clusters (rules), at least 2.
    #[arg(long)]
    clusters: Option<usize>,
    /// Seed of FCM's random initial partition [default: 1].
    #[arg(long)]
    cluster_seed: Option<u64>,
    /// MFs per input of a grid: one number for all inputs, or a comma list, one per input
    /// [default: 2].
    #[arg(long, value_delimiter = ',')]
    mfs: Option<Vec<usize>>,
    /// Membership function type: a MATLAB name (gaussmf, gbellmf, trimf, trapmf, gauss2mf,
    /// pimf, dsigmf, psigmf, sigmf, smf, zmf) or the alias gauss or gbell.
    #[arg(long, value_parser = parse_mf, default_value = "gauss")]
    mf: MfKind,
    /// Maximum number of epochs.
    #[arg(long, default_value_t = 10)]
    epochs: usize,
    /// Initial step size.
    #[arg(long, default_value_t = 0.01, allow_negative_numbers = true)]
    step: f64,
    /// Step-size decrease rate.
    #[arg(long, default_value_t = 0.9, allow_negative_numbers = true)]
    step_dec: f64,
    /// Step-size increase rate.
    #[arg(long, default_value_t = 1.1, allow_negative_numbers = true)]
    step_inc: f64,
    /// Stop when the training RMSE is at or below this.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    error_goal: f64,
    /// Learning method.
    #[arg(long, value_enum, default_value = "hybrid")]
    method: MethodArg,
    /// Rule outputs: linear (first-order Sugeno) or constant (zero-order).
    #[arg(long, value_enum, default_value = "linear")]
    output: OutputArg,
    /// Where to save the model of the lowest training RMSE (RON).
    #[arg(long)]
    out: PathBuf,
    /// Where to save the model of the lowest checking RMSE (needs --checking).
    #[arg(long)]
    out_check: Option<PathBuf>,
    /// Write the learning curve as CSV: epoch,rmse_train,rmse_check,step,epochs, one row per epoch
    /// as training runs (`anfis-osl watch FILE` follows it).
    #[arg(long)]
    log: Option<PathBuf>,
    /// The plume finder the model's navigator runs before its first detection, recorded in
    /// the model file: zigzag (the paper's, the default) or infotaxis (docs/navigators.md).
    #[arg(long)]
    finder: Option<String>,
    /// Print a JSON summary on stdout.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    cost: super::cost::AllowLong,
}

pub fn run(args: Args) -> anyhow::Result<()> {
    anyhow::ensure!(
        args.out_check.is_none() || args.checking.is_some(),
        "--out-check needs --checking data"
    );
    let mut outputs = vec![args.out.as_path()];
    outputs.extend(args.out_check.as_deref());
    outputs.extend(args.log.as_deref());
    let mut inputs = vec![args.data.as_path()];
    inputs.extend(args.checking.as_deref());
    super::common::check_outputs(&outputs, &inputs)?;
    let finder = match &args.finder {
        Some(f) => Some(Finder::from_name(f).map_err(|e| anyhow::anyhow!("--finder: {e}"))?),
        None => None,
    };
    let data = read_csv(&args.data)?;
    let checking = match &args.checking {
        Some(p) => Checking::Set {
            name: p.display().to_string(),
            data: read_csv(p)?,
        },
        None => Checking::None,
    };
    let genfis = match args.genfis {
        GenfisArg::Grid => {
            anyhow::ensure!(
                args.radius.is_none() && args.clusters.is_none(),
                "--radius and --clusters need --genfis subclust or --genfis fcm"
            );
            anyhow::ensure!(
                args.cluster_seed.is_none(),
                "--cluster-seed is fcm's: a grid draws nothing"
            );
            Genfis::Grid
        }
        GenfisArg::Subclust => {
            anyhow::ensure!(
                args.clusters.is_none() && args.cluster_seed.is_none(),
                "--clusters and --cluster-seed are fcm's: subclust finds its clusters from --radius"
            );
            Genfis::Subclust(SubclustOptions {
                radii: args.radius.clone().unwrap_or_else(|| vec![0.5]),
                ..SubclustOptions::default()
            })
        }
        GenfisArg::Fcm => {
            anyhow::ensure!(
                args.radius.is_none(),
                "--radius is subclust's: fcm takes --clusters"
            );
            let clusters = args
                .clusters
                .ok_or_else(|| anyhow::anyhow!("--genfis fcm needs --clusters N"))?;
            Genfis::Fcm(FcmOptions {
                seed: args.cluster_seed.unwrap_or(1),
                ..FcmOptions::new(clusters)
            })
        }
    };
    // A clustered start makes one MF per input per cluster: --mfs is the grid's alone.
    anyhow::ensure!(
        args.mfs.is_none() || matches!(genfis, Genfis::Grid),
        "--mfs is the grid's: a clustered start makes one MF per input for each cluster"
    );
    let params = TrainParams {
        genfis,
        mfs: args.mfs.clone().unwrap_or_else(|| vec![2]),
        mf_kind: args.mf,
        output: match args.output {
            OutputArg::Linear => OutputKind::Linear,
            OutputArg::Constant => OutputKind::Constant,
        },
        epochs: args.epochs,
        error_goal: args.error_goal,
        initial_step: args.step,
        step_decrease: args.step_dec,
        step_increase: args.step_inc,
        method: match args.method {
            MethodArg::Hybrid => Method::Hybrid,
            MethodArg::Backprop => Method::Backprop,
        },
    };
    let prepared = Recipe {
        data,
        checking,
        params,
    }
    .prepare()?;
    let names = ["--epochs", "--mfs", "--data"];
    prepared.check_cost(names, args.cost.allow())?;
    // A clustered rule base's size is known once it is made: its epochs are checked then.
    let init = prepared
        .initial_model()
        .with_context(|| format!("training on {}", args.data.display()))?;
    prepared.check_model_cost(&init, names, args.cost.allow())?;
    let mut log = match &args.log {
        Some(p) => Some(anfis::log::LogWriter::create(p).map_err(cannot_write)?),
        None => None,
    };
    let mut log_error = None;
    let bar = progress_bar(args.epochs as u64);
    let started = Instant::now();
    let mut outcome = prepared
        .fit_from(init, |r: &EpochReport, _: &Model| {
            if let Some(Err(e)) = log.as_mut().map(|w| w.append(r)) {
                log_error = Some(e);
                return Control::Cancel;
            }
            bar.set_position(r.epoch as u64);
            bar.set_message(match r.rmse_check {
                Some(c) => format!("rmse {:.6}  check {c:.6}  step {:.4}", r.rmse_train, r.step),
                None => format!("rmse {:.6}  step {:.4}", r.rmse_train, r.step),
            });
            Control::Continue
        })
        .with_context(|| format!("training on {}", args.data.display()))?;
    let seconds = started.elapsed().as_secs_f64();
    // The log, whole, replaces the old one only now (a refused or failed training, or a
    // failed write, drops it and keeps the old log).
    if log_error.is_none()
        && let Some(w) = log.take()
    {
        w.finish().map_err(cannot_write)?;
    }
    bar.finish_and_clear();
    if let Some(f) = finder {
        f.record(&mut outcome.model);
        if let Some(m) = outcome.best_check.as_mut() {
            f.record(m);
        }
    }
    anfis::save_model(&outcome.model, &args.out)?;
    if let (Some(path), Some(m)) = (&args.out_check, &outcome.best_check) {
        anfis::save_model(m, path)?;
    }
    if let Some(e) = log_error {
        return Err(cannot_write(e));
    }
    let epochs_run = outcome.history.len();
    let first = outcome.history[0].rmse_train;
    let best = outcome
        .history
        .iter()
        .map(|r| r.rmse_train)
        .fold(f64::INFINITY, f64::min);
    let best_check = outcome
        .history
        .iter()
        .filter_map(|r| r.rmse_check)
        .reduce(f64::min);
    let meta = outcome.model.training.as_ref();
    if args.json {
        let v = serde_json::json!({
            "epochs_run": epochs_run,
            "rmse_train_first": first,
            "rmse_train_best": best,
            "rmse_check_best": best_check,
            "best_epoch": meta.map(|m| m.best_epoch),
            "final_step": outcome.final_step,
            "stop_reason": outcome.stop.name(),
            "seconds": seconds,
            "seconds_per_epoch": seconds / epochs_run as f64,
        });
        outln!("{}", serde_json::to_string_pretty(&v)?)?;
    } else {
        outln!(
            "{} rows, {} inputs, {} rules; {epochs_run} epochs in {seconds:.3} s ({}), stop: {}",
            prepared.train.rows(),
            prepared.train.n_inputs(),
            outcome.model.n_rules(),
            prepared.params.params().method.name(),
            outcome.stop.name()
        )?;
        outln!(
            "training RMSE {first:.6} -> best {best:.6} (epoch {}), final step {:.6}",
            meta.map(|m| m.best_epoch).unwrap_or(0),
            outcome.final_step
        )?;
        if let Some(c) = best_check {
            outln!("checking RMSE best {c:.6}")?;
        }
        outln!("model saved to {}", args.out.display())?;
    }
    Ok(())
}

/// An engine error of writing a file, worded as every command words it (`FILE: cannot
/// write: CAUSE`).
pub(crate) fn cannot_write(e: AnfisError) -> anyhow::Error {
    match e {
        AnfisError::Io { path, source } => {
            anyhow::anyhow!("{}: cannot write: {source}", path.display())
        }
        other => other.into(),
    }
}

fn progress_bar(len: u64) -> ProgressBar {
    if !std::io::stderr().is_terminal() {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::with_draw_target(Some(len), ProgressDrawTarget::stderr());
    if let Ok(style) = ProgressStyle::with_template("epoch {pos}/{len} {bar:30} {msg} [{elapsed}]")
    {
        bar.set_style(style);
    }
    bar
}
