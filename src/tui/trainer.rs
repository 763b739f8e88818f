//! Training on [`App`]: the set-up dialog's submit (everything checked, the generation's cost
//! too, before a thread starts), the job's messages, and its end: done (the new model drives
//! at once when it can), cancelled (discarded, or its best model so far kept, as the user
//! chose) or failed.

use super::app::{App, Mode, Panel};
use super::cost;
use super::messages::Level;
use super::model::{self, Model};
use super::train::{Job, JobMsg};
use super::train_cost::{self, ROWS_PER_SEARCH, csv_shape};
use super::train_run::RunEnd;
use super::train_setup::{Checking, Data, Row, TrainSetup};
use super::train_spec::{CheckSpec, DataSpec, TrainSpec};
use crate::base::read::{MAX_DATA_FILE, check_readable};
use crate::experiment::NavigatorKind;

/// Most wall time the data generation of one run may take, estimated (s).
pub const MAX_GENERATE_S: f64 = 600.0;

impl App {
    /// Opens the set-up dialog (with the last set-up), unless a run is under way.
    pub fn open_train_setup(&mut self) {
        if self.training().running() {
            self.say(Level::Warn, "training is already running (x cancels it)");
            return;
        }
        let mut setup = self.training().last_setup().cloned().unwrap_or_default();
        // On its first row, without the errors, matches and question of the last time.
        setup.selected = 0;
        setup.errors.clear();
        setup.candidates.clear();
        self.mode = Mode::TrainSetup(setup);
        self.refresh_train_preview();
    }

    /// Recomputes what the open dialog's set-up will cost (after every key but enter: an
    /// edit also withdraws a confirmation asked for).
    pub fn refresh_train_preview(&mut self) {
        let measured = self.training().measured();
        if let Mode::TrainSetup(s) = &mut self.mode {
            s.confirm = false;
            s.preview = preview_of(s, measured);
        }
    }

    /// Why the spec cannot start: files that cannot be read, a generation too costly.
    fn spec_problems(&self, spec: &TrainSpec) -> Vec<String> {
        let mut out = Vec::new();
        let file = |label: &str, p: &std::path::Path| {
            check_readable(p, Some(MAX_DATA_FILE))
                .err()
                .map(|e| format!("{label}: {}: {e}", p.display()))
        };
        match &spec.data {
            DataSpec::Csv(p) => out.extend(file("CSV file", p)),
            DataSpec::Generate {
                instructor,
                searches,
                starts,
            } => {
                if let Some(why) = self.cannot_run_instructor(*instructor) {
                    out.push(why);
                } else {
                    // The cost model `generate` consults: the instructor's work included.
                    let batch = crate::experiment::cost::Batch {
                        presets: vec![self.preset().get()],
                        navigators: vec![crate::experiment::cost::NavCost {
                            kind: *instructor,
                            model: None,
                        }],
                        starts: starts.len().max(1),
                        seeds: *searches,
                        share: 1.0,
                        share_world: true,
                        threads: 0,
                        bytes_per_step: 56.0,
                        keep_trace: true,
                    };
                    let n = batch.episodes();
                    let cores = rayon::current_num_threads().max(1) as f64;
                    let s = batch.estimate().cpu_s / cores;
                    if s > MAX_GENERATE_S {
                        out.push(format!(
                            "generating {n} searches would take about {s:.0} s (at most \
                             {MAX_GENERATE_S} s): fewer searches, or a CSV file"
                        ));
                    }
                }
            }
        }
        if let CheckSpec::File(p) = &spec.checking {
            out.extend(file("checking CSV file", p));
        }
        out
    }

    fn cannot_run_instructor(&self, k: NavigatorKind) -> Option<String> {
        cost::check(self.preset().get(), k)
            .err()
            .map(|why| format!("the {k} instructor on this preset: {why}"))
    }

    /// Enter in the dialog: a checked set-up starts the job; otherwise the dialog shows why.
    pub fn finish_train_setup(&mut self) {
        let Mode::TrainSetup(setup) = &self.mode else {
            return;
        };
        let setup = setup.clone();
        match &setup.preview {
            Some(Err(why)) => {
                return self.refuse_setup(vec![format!("{}: {why}", Row::Mfs.label())]);
            }
            Some(Ok(p)) if p.needs_confirm() && !setup.confirm => {
                let ask = format!(
                    "this run is estimated at {} (over {}): enter again to start it, or \
                     change the set-up",
                    train_cost::duration(p.total_s),
                    train_cost::duration(train_cost::CONFIRM_S)
                );
                self.refuse_setup(vec![ask]);
                if let Mode::TrainSetup(s) = &mut self.mode {
                    s.confirm = true;
                }
                return;
            }
            _ => {}
        }
        let inputs = setup_inputs(&setup);
        let result = setup.spec(self.preset().get()).and_then(|spec| {
            let problems = self.spec_problems(&spec);
            if problems.is_empty() {
                Ok(spec)
            } else {
                Err(problems)
            }
        });
        let started = result.and_then(|spec| {
            let what = match &spec.data {
                DataSpec::Generate {
                    instructor,
                    searches,
                    starts,
                } => format!(
                    "{} {instructor} searches (seeds from {})",
                    searches * starts.len().max(1),
                    model::train_seed(self.episode().seed(), 0)
                ),
                DataSpec::Csv(p) => p.display().to_string(),
            };
            let epochs = spec.params.epochs;
            let params = spec.params.clone();
            model::start_training(spec, self.preset().get(), self.episode().seed())
                .map(|job| {
                    let text = format!("training started: {epochs} epochs on {what}");
                    (job, text, params)
                })
                .map_err(|e| vec![e.to_string()])
        });
        match started {
            Ok((job, text, params)) => {
                self.training_mut().remember(setup);
                self.mode = Mode::Normal;
                self.begin_job(job);
                if let Some(n) = inputs {
                    self.training_mut().set_plan(n, params);
                }
                // The run's panel comes into view.
                self.view_mut().focus_on(Panel::Training);
                self.say(Level::Info, text);
            }
            Err(errors) => self.refuse_setup(errors),
        }
    }

    /// The dialog stays open and shows why.
    fn refuse_setup(&mut self, errors: Vec<String>) {
        if let Mode::TrainSetup(s) = &mut self.mode {
            s.errors = errors;
        }
    }

    /// Takes over a started training job.
    pub fn begin_job(&mut self, job: Job<Model>) {
        self.training_mut().begin(job);
    }

    /// The answer of the cancel dialog: stop after the current epoch, keeping the best
    /// model so far or not.
    pub fn cancel_training(&mut self, keep: bool) {
        self.mode = Mode::Normal;
        if !self.training_mut().cancel(keep) {
            return;
        }
        let then = if keep {
            "its best model so far is kept"
        } else {
            "it is discarded"
        };
        self.say(
            Level::Info,
            format!("cancelling the training after this epoch: {then}"),
        );
    }

    /// One message from the training job.
    pub fn on_job_msg(&mut self, msg: JobMsg<Model>) {
        match self.training_mut().on_msg(msg) {
            None => {}
            Some(RunEnd::Said(level, text)) => self.say(level, text),
            Some(RunEnd::Model {
                model,
                name,
                cancelled,
                best,
            }) => {
                let cannot = self.take_model(*model, name, None);
                self.model_mut().mark_unsaved_run();
                self.finished_model(cancelled, best, cannot);
            }
        }
    }

    /// After a run gave a model: it drives at once when it can (`cannot`: why not).
    fn finished_model(&mut self, cancelled: bool, best: usize, cannot: Option<String>) {
        let how = if cancelled {
            format!("training cancelled: the best model so far (epoch {best}) is loaded")
        } else {
            format!("training done: the best model (epoch {best}) is loaded")
        };
        match cannot {
            None => {
                self.reset();
                self.say(
                    Level::Info,
                    format!(
                        "{how} and drives now (seed {}); w saves it",
                        self.episode().seed()
                    ),
                );
            }
            Some(why) => self.say(Level::Warn, format!("{how}; {why}; w saves it")),
        }
    }
}

/// The model's inputs the set-up trains: the six a generation writes, or a CSV file's columns
/// but the last; `None` when the file cannot be read.
fn setup_inputs(s: &TrainSetup) -> Option<usize> {
    match s.data() {
        Data::Generate => Some(crate::nav::InputRow::PAPER.names().len()),
        Data::Csv => csv_shape(std::path::Path::new(s.text(Row::CsvFile).trim()))
            .map(|(columns, _, _)| columns.saturating_sub(1)),
    }
}

/// What the dialog's set-up will cost; `None` while a row it needs does not parse or the
/// data file cannot be read (the checks on enter name those).
fn preview_of(
    s: &TrainSetup,
    measured: Option<train_cost::Measured>,
) -> Option<Result<train_cost::Preview, String>> {
    let genfis = s.genfis().ok()?;
    let mfs: Vec<usize> = if genfis == crate::anfis::Genfis::Grid {
        s.text(Row::Mfs)
            .split(',')
            .map(|t| t.trim().parse::<usize>())
            .collect::<Result<_, _>>()
            .ok()?
    } else {
        crate::anfis::TrainParams::default().mfs
    };
    let epochs = s.text(Row::Epochs).trim().parse::<usize>().ok()?;
    let (inputs, rows, exact) = match s.data() {
        Data::Generate => {
            let searches = s.text(Row::Searches).trim().parse::<usize>().ok()?;
            let starts = s
                .text(Row::Starts)
                .split(';')
                .filter(|p| !p.trim().is_empty())
                .count()
                .max(1);
            let inputs = crate::nav::InputRow::PAPER.names().len();
            (inputs, searches * starts * ROWS_PER_SEARCH, false)
        }
        Data::Csv => {
            let (columns, rows, exact) =
                csv_shape(std::path::Path::new(s.text(Row::CsvFile).trim()))?;
            (columns.saturating_sub(1), rows, exact)
        }
    };
    let train_rows = match s.checking() {
        Checking::Split => match s.text(Row::SplitEvery).trim().parse::<usize>() {
            Ok(k) if k > 1 => rows - rows / k,
            _ => rows,
        },
        _ => rows,
    };
    let params = crate::anfis::TrainParams {
        genfis,
        mfs,
        mf_kind: s.mf_kind(),
        output: s.output(),
        epochs,
        ..crate::anfis::TrainParams::default()
    };
    Some(train_cost::preview(
        (train_rows, exact),
        inputs,
        &params,
        measured,
    ))
}
