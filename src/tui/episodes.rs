//! The episode lifecycle on [`App`]: resets (the next seed's episode prefetched; a costly
//! warm-up built in the background while the screen says so), stepping, and what an ended
//! episode leaves (the statistics, the status panel's last result, a line in the message log
//! that hides no more important message), and an episode cut short by what replaces it
//! (counted apart, and said in the log too). A reset that cannot start pauses the simulation
//! and says why; nothing here loops on a failure.

use crate::experiment::core::batch::EpisodeRecord;
use crate::experiment::{Episode, EpisodeResult, NavigatorKind, Outcome};

use super::app::{App, LastResult};
use super::cost;
use super::error::TuiError;
use super::form::SEED_LIMIT;
use super::messages::Level;
use super::model;
use super::prefetch::{self, Prefetch};

/// The seed after `s` (the dashboard's seeds stay below 2^63, see [`SEED_LIMIT`]).
pub fn next_seed(s: u64) -> u64 {
    (s + 1) % SEED_LIMIT
}

impl App {
    /// Why `nav` cannot run now, if it cannot: the anfis navigator without a model that
    /// drives, or the preset too costly for it.
    pub fn cannot_run(&self, nav: NavigatorKind) -> Option<String> {
        if nav == NavigatorKind::Anfis {
            match self.model().get() {
                None => {
                    return Some(
                        "the anfis navigator needs a model: l loads one, t trains one".into(),
                    );
                }
                Some(m) => {
                    if let Err(why) = model::can_drive(m) {
                        return Some(format!("the model cannot drive the anfis navigator: {why}"));
                    }
                }
            }
        }
        cost::check(self.preset().get(), nav).err()
    }

    /// Pauses with an error message.
    fn halt(&mut self, why: String) {
        self.episode_mut().set_paused(true);
        self.say(Level::Error, why);
    }

    /// Restarts the episode with the current seed and the chosen navigator. The prefetched
    /// episode is used when it is the one asked for; a warm-up estimated above
    /// [`cost::BACKGROUND_WARMUP_S`] is built in the background.
    pub fn reset(&mut self) {
        let (nav, seed) = (self.episode().next_nav(), self.episode().seed());
        if let Some(why) = self.cannot_run(nav) {
            self.halt(format!("cannot start {nav} on seed {seed}: {why}"));
            return;
        }
        let background = cost::estimate(self.preset().get()).warmup_s > cost::BACKGROUND_WARMUP_S;
        self.episode_mut().set_building(None);
        let ready = self.episode_mut().take_prefetch();
        let ready = ready.filter(|p| p.is_for(self.preset().get(), nav, self.model().get(), seed));
        let pending = match ready {
            Some(p) if !background => return self.install(p.wait(), nav, seed),
            Some(p) => Some(p),
            None if !background => {
                let built = prefetch::build(self.preset().get(), nav, self.model().get(), seed);
                return self.install(built, nav, seed);
            }
            None => Prefetch::start(self.preset().get(), nav, self.model().get(), seed),
        };
        match pending {
            Some(p) => {
                self.episode_mut().set_building(Some(p));
                self.poll_building();
            }
            None => {
                let built = prefetch::build(self.preset().get(), nav, self.model().get(), seed);
                self.install(built, nav, seed);
            }
        }
    }

    /// Takes the background episode once it is built; true when it was.
    pub fn poll_building(&mut self) -> bool {
        let Some((result, nav, seed)) = self.episode_mut().take_built() else {
            return false;
        };
        self.install(result, nav, seed);
        true
    }

    fn install(&mut self, built: Result<Episode, TuiError>, nav: NavigatorKind, seed: u64) {
        match built {
            Ok(e) => {
                self.record_end();
                self.cut_short();
                // The model by its file name, or its name without what is in parentheses.
                let label = match (nav, self.model().name()) {
                    (NavigatorKind::Anfis, Some(name)) => super::race::anfis_label(name),
                    _ => nav.to_string(),
                };
                self.episode_mut().install(e, nav, label, seed);
                self.start_race(seed);
            }
            Err(e) => self.halt(format!("cannot start {nav} on seed {seed}: {e}")),
        }
    }

    /// Starts building the next seed's episode in the background, unless that is under way.
    fn prefetch_next(&mut self) {
        let nav = self.episode().next_nav();
        if !self.episode().prefetching() && self.cannot_run(nav).is_none() {
            let seed = next_seed(self.episode().seed());
            let p = Prefetch::start(self.preset().get(), nav, self.model().get(), seed);
            self.episode_mut().set_prefetch(p);
        }
    }

    /// Advances up to `steps` control steps; returns how many were taken. An episode that ends
    /// is counted, and with `auto_next` the next seed starts at once; when it cannot start (or
    /// is still warming up) stepping stops here.
    pub fn advance(&mut self, steps: usize) -> usize {
        if self.episode().building().is_some() && !self.poll_building() {
            return 0;
        }
        if steps > 0 {
            self.prefetch_next();
        }
        let mut taken = 0;
        while taken < steps {
            if self.episode_mut().step() {
                taken += 1;
            }
            self.record_rival_ends();
            if self.episode().get().outcome().is_some() {
                self.record_end();
            }
            if self.episode().over() {
                if !self.episode().auto_next() {
                    self.episode_mut().set_paused(true);
                    break;
                }
                let seed = next_seed(self.episode().seed());
                self.episode_mut().set_seed(seed);
                self.reset();
                if self.episode().building().is_some() || self.episode().over() {
                    break;
                }
            }
        }
        taken
    }

    /// Counts the running episode as cut short if it took a step and has not ended (once):
    /// the statistics' cut column, a line in the log. Called before it is replaced, with the
    /// preset it ran on in place.
    pub fn cut_short(&mut self) {
        let seed = self.episode().running_seed();
        let start = self.preset().get().robot.start;
        let preset = self.preset().name().to_string();
        for (nav, time_s) in self.episode_mut().race_mut().take_cut() {
            self.stats_mut().push_cut(&preset, &nav, start);
            self.say(
                Level::Episode,
                format!("{nav}, seed {seed}: cut short at {time_s:.1} s (stats: cut)"),
            );
        }
        if !self.episode_mut().take_cut() {
            return;
        }
        let seed = self.episode().running_seed();
        let nav = self.episode().nav_label().to_string();
        let time_s = self.episode().get().world().time_s();
        let start = self.preset().get().robot.start;
        let preset = self.preset().name().to_string();
        self.stats_mut().push_cut(&preset, &nav, start);
        self.say(
            Level::Episode,
            format!("{nav}, seed {seed}: cut short at {time_s:.1} s (stats: cut)"),
        );
    }

    /// Starts the searches racing beside the episode just installed, if a race is on; when
    /// one cannot be built the race ends, saying why.
    fn start_race(&mut self, seed: u64) {
        if !self.episode().race().on() {
            return;
        }
        // The preset may have changed since the race was set (the form, another preset).
        let entries = self.episode().race().entries().to_vec();
        if let Err(why) = self.check_race(&entries) {
            self.episode_mut().race_mut().set_entries(Vec::new());
            self.say(Level::Error, format!("the race ends: {why}"));
            return;
        }
        let preset = self.preset().get().clone();
        let (race, leader) = self.episode_mut().race_and_episode();
        if let Err(e) = race.start(leader, &preset, seed) {
            race.set_entries(Vec::new());
            self.say(Level::Error, format!("the race ends: {e}"));
        }
    }

    /// Counts the searches racing beside the episode that have ended (each once): the
    /// statistics and a line in the log each.
    fn record_rival_ends(&mut self) {
        let ended = self.episode_mut().race_mut().take_ends();
        let start = self.preset().get().robot.start;
        for result in ended {
            self.say(Level::Episode, end_line(&result));
            let preset = self.preset().name().to_string();
            self.stats_mut().push(EpisodeRecord {
                preset,
                navigator: result.navigator.clone(),
                start_x: start.x,
                start_y: start.y,
                result,
            });
        }
    }

    /// Counts an ended episode (once): the statistics, the status panel, a line in the log.
    fn record_end(&mut self) {
        let Some(outcome) = self.episode_mut().take_end() else {
            return;
        };
        let (seed, navigator) = (
            self.episode().running_seed(),
            self.episode().nav_label().to_string(),
        );
        let ep = self.episode().get();
        let world = ep.world();
        let at = world.robot().position;
        let start = self.preset().get().robot.start;
        let result = EpisodeResult {
            navigator: navigator.clone(),
            seed,
            success: outcome == Outcome::Found,
            outcome,
            time_s: world.time_s(),
            first_detection_s: ep.first_detection_s(),
            path_length_m: ep.path_length_m(),
            final_x: at.x,
            final_y: at.y,
            steps: ep.trace().len(),
            trace: Vec::new(),
        };
        self.episode_mut().set_last_result(LastResult {
            outcome,
            time_s: result.time_s,
            seed,
        });
        self.say(Level::Episode, end_line(&result));
        let preset = self.preset().name().to_string();
        self.stats_mut().push(EpisodeRecord {
            preset,
            navigator,
            start_x: start.x,
            start_y: start.y,
            result,
        });
    }
}

/// The log's line for an ended search: `moth, seed 3: found the source in 61.8 s`.
fn end_line(r: &EpisodeResult) -> String {
    let words = match r.outcome {
        Outcome::Found => "found the source in",
        Outcome::TimeLimit => "time limit at",
        Outcome::WrongDeclaration => "declared the wrong place at",
    };
    format!(
        "{}, seed {}: {words} {:.1} s",
        r.navigator, r.seed, r.time_s
    )
}
