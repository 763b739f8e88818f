//! The dashboard's state and its plain state-transition functions: no terminal and no clock,
//! so every transition is tested directly (`tests/tui_app.rs`). (The one thread it starts
//! builds the next episode ahead of time, see `prefetch.rs`; results do not depend on it.)

use std::path::PathBuf;
use std::sync::Arc;

use crate::base::Checked;
use crate::experiment::{Episode, NavigatorKind, Outcome, Preset, build_navigator};

use super::clock::Clock;
use super::error::TuiError;
use super::form::Form;
use super::keymap::{Action, Keymap};
use super::model::Model;
use super::prefetch::{self, Prefetch};
use super::prompt::{Prompt, Purpose};
use super::train::{Job, JobMsg};
pub use super::train::{TrainStatus, Training};

/// What has the keyboard.
#[derive(Debug, Clone, PartialEq)]
pub enum Mode {
    Normal,
    Help,
    Form(Form),
    Prompt(Prompt),
}

/// How an episode ended, for the status panel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LastResult {
    pub outcome: Outcome,
    pub time_s: f64,
    pub seed: u64,
}

pub struct App {
    pub preset: Checked<Preset>,
    pub keymap: Keymap,
    pub seed: u64,
    /// The navigator of the running episode.
    pub nav: NavigatorKind,
    /// The navigator the next reset uses.
    pub next_nav: NavigatorKind,
    pub episode: Episode,
    pub paused: bool,
    pub clock: Clock,
    pub show_map: bool,
    /// Start the next episode (next seed) when one ends.
    pub auto_next: bool,
    pub mode: Mode,
    pub episodes: usize,
    pub successes: usize,
    pub last_result: Option<LastResult>,
    /// One line of news for the user (errors included).
    pub message: Option<String>,
    /// The ANFIS model: shown in the MF panel, driving the anfis navigator.
    pub model: Option<Arc<Model>>,
    pub model_path: Option<PathBuf>,
    pub training: Option<Training>,
    pub job: Option<Job<Model>>,
    /// The best model of the running job so far (saved on SIGHUP).
    pub snapshot: Option<Model>,
    pub quit: bool,
    recorded: bool,
    /// The next seed's episode, being built.
    prefetch: Option<Prefetch>,
}

impl App {
    /// The dashboard on `preset`, paused or running, with the preset's seed.
    pub fn new(preset: Checked<Preset>, keymap: Keymap) -> Result<App, TuiError> {
        let seed = preset.episode.seed;
        let nav = NavigatorKind::ALL[0];
        let episode = prefetch::build(&preset, nav, None, seed)?;
        Ok(App {
            preset,
            keymap,
            seed,
            nav,
            next_nav: nav,
            episode,
            paused: false,
            clock: Clock::default(),
            show_map: true,
            auto_next: true,
            mode: Mode::Normal,
            episodes: 0,
            successes: 0,
            last_result: None,
            message: None,
            model: None,
            model_path: None,
            training: None,
            job: None,
            snapshot: None,
            quit: false,
            recorded: false,
            prefetch: None,
        })
    }

    /// Whether the simulation should be advancing by the clock.
    pub fn running(&self) -> bool {
        !self.paused && !self.quit
    }

    /// Restarts the episode with the current seed and the chosen navigator.
    pub fn reset(&mut self) {
        let (nav, seed) = (self.next_nav, self.seed);
        let ready = self
            .prefetch
            .take()
            .and_then(|p| p.take(&self.preset, nav, self.model.as_ref(), seed));
        match ready.unwrap_or_else(|| prefetch::build(&self.preset, nav, self.model.as_ref(), seed))
        {
            Ok(e) => {
                self.episode = e;
                self.nav = nav;
                self.recorded = false;
                self.clock.clear();
            }
            Err(e) => self.message = Some(format!("cannot start the episode: {e}")),
        }
    }

    /// The navigator after `k` that can run now: the anfis navigator only with a model.
    pub fn next_usable(&self, k: NavigatorKind) -> NavigatorKind {
        let mut n = next_kind(k);
        while n == NavigatorKind::Anfis && self.model.is_none() && n != k {
            n = next_kind(n);
        }
        n
    }

    /// Takes a new model: the MF panel shows it, and the anfis navigator, when it accepts the
    /// model (six OSL inputs), is chosen for the next reset.
    pub fn set_model(&mut self, m: Model) {
        let m = Arc::new(m);
        if build_navigator(NavigatorKind::Anfis, &self.preset, Some(&m)).is_ok() {
            self.next_nav = NavigatorKind::Anfis;
        }
        self.model = Some(m);
        self.prefetch = None;
    }

    /// Starts building the next seed's episode in the background, unless that is under way.
    fn prefetch_next(&mut self) {
        if self.prefetch.is_none() {
            self.prefetch = Prefetch::start(
                &self.preset,
                self.next_nav,
                self.model.as_ref(),
                self.seed.wrapping_add(1),
            );
        }
    }

    /// Advances up to `steps` control steps; returns how many were taken. An episode that ends
    /// is counted, and with `auto_next` the next seed starts at once.
    pub fn advance(&mut self, steps: usize) -> usize {
        let mut taken = 0;
        if steps > 0 {
            self.prefetch_next();
        }
        while taken < steps {
            if self.episode.outcome().is_none() {
                self.episode.step();
                taken += 1;
            }
            if self.episode.outcome().is_some() {
                self.record_end();
                if self.auto_next {
                    self.seed = self.seed.wrapping_add(1);
                    self.reset();
                } else {
                    self.paused = true;
                    break;
                }
            }
        }
        taken
    }

    fn record_end(&mut self) {
        if self.recorded {
            return;
        }
        if let Some(outcome) = self.episode.outcome() {
            self.recorded = true;
            self.episodes += 1;
            if outcome == Outcome::Found {
                self.successes += 1;
            }
            self.last_result = Some(LastResult {
                outcome,
                time_s: self.episode.world().time_s(),
                seed: self.seed,
            });
        }
    }

    /// Applies one keymap action.
    pub fn apply(&mut self, action: Action) {
        match action {
            Action::Quit => self.quit = true,
            Action::Help => {
                self.mode = if self.mode == Mode::Help {
                    Mode::Normal
                } else {
                    Mode::Help
                }
            }
            Action::Pause => {
                self.paused = !self.paused;
                self.clock.clear();
            }
            Action::Step => {
                self.paused = true;
                self.advance(1);
            }
            Action::SpeedDown => self.clock.slower(),
            Action::SpeedUp => self.clock.faster(),
            Action::Reset => self.reset(),
            Action::NewSeed => {
                self.seed = self.seed.wrapping_add(1);
                self.reset();
            }
            Action::NextNavigator => self.next_nav = self.next_usable(self.next_nav),
            Action::SwitchNavigator => {
                self.next_nav = self.next_usable(self.nav);
                self.reset();
            }
            Action::ToggleMap => self.show_map = !self.show_map,
            Action::ToggleAuto => self.auto_next = !self.auto_next,
            Action::Train => self.start_training(),
            Action::CancelTrain => match &self.job {
                Some(job) => {
                    job.cancel();
                    self.message = Some("cancelling the training...".into());
                }
                None => self.message = Some("no training is running".into()),
            },
            Action::SaveModel => {
                if self.model.is_some() {
                    self.open_prompt(Purpose::SaveModel);
                } else {
                    self.message = Some("no model to save".into());
                }
            }
            Action::LoadModel => self.open_prompt(Purpose::LoadModel),
            Action::EditPreset => {
                self.mode = Mode::Form(Form::from_preset(&self.preset, self.seed))
            }
            Action::SavePreset => self.open_prompt(Purpose::SavePreset),
        }
    }

    /// Applies the form: a valid preset replaces the current one and restarts the episode.
    pub fn finish_form(&mut self) {
        let Mode::Form(form) = &mut self.mode else {
            return;
        };
        match form.apply(&self.preset) {
            Ok((preset, seed)) => {
                self.preset = preset;
                self.seed = seed;
                self.mode = Mode::Normal;
                self.reset();
                self.message = Some("preset applied".into());
            }
            Err(errors) => form.errors = errors,
        }
    }

    fn start_training(&mut self) {
        if self.job.is_some() {
            self.message = Some("training is already running (x cancels it)".into());
            return;
        }
        self.open_prompt(Purpose::TrainData);
    }

    /// Takes over a started training job.
    pub fn begin_job(&mut self, job: Job<Model>) {
        self.job = Some(job);
        self.snapshot = None;
        self.training = Some(Training {
            history: Vec::new(),
            status: TrainStatus::Running,
            elapsed_s: 0.0,
        });
        self.message = Some("training started".into());
    }

    /// One message from the training job.
    pub fn on_job_msg(&mut self, msg: JobMsg<Model>) {
        let Some(t) = &mut self.training else {
            return;
        };
        match msg {
            JobMsg::Epoch(info, snapshot) => {
                t.elapsed_s = t.elapsed_s.max(info.seconds);
                t.history.push(info);
                if snapshot.is_some() {
                    self.snapshot = snapshot;
                }
            }
            JobMsg::Finished(result) => {
                let cancelled = self.job.as_ref().is_some_and(|j| j.is_cancelled());
                self.job = None;
                self.snapshot = None;
                match result {
                    Ok(m) => {
                        t.status = if cancelled {
                            TrainStatus::Cancelled
                        } else {
                            TrainStatus::Done
                        };
                        self.set_model(m);
                        self.model_path = None;
                        self.message =
                            Some("training ended: the new model is loaded (w saves it)".into());
                    }
                    Err(e) => {
                        self.message = Some(format!("training failed: {e}"));
                        t.status = TrainStatus::Failed(e.to_string());
                    }
                }
            }
        }
    }
}

/// The navigator after `k` in [`NavigatorKind::ALL`], wrapping.
pub fn next_kind(k: NavigatorKind) -> NavigatorKind {
    let all = NavigatorKind::ALL;
    let i = all.iter().position(|&n| n == k).unwrap_or(0);
    all[(i + 1) % all.len()]
}
