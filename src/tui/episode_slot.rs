//! The dashboard's episode and what goes with it: the running episode, its seed and navigator
//! (and the name the statistics give it), the navigator the next reset uses, the episodes being
//! built (the next seed's, and a costly warm-up a reset asked for), how the last one ended,
//! the race beside it (`race.rs`), and the playback (paused, the clock, auto-next). Changed
//! only through its methods; the lifecycle that needs the preset and the model is
//! `episodes.rs`.

use crate::experiment::{Episode, NavigatorKind, Outcome};
use crate::sim::World;

use super::clock::Clock;
use super::error::TuiError;
use super::prefetch::Prefetch;
use super::race::Race;

/// How an episode ended, for the status panel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LastResult {
    pub outcome: Outcome,
    pub time_s: f64,
    pub seed: u64,
}

/// The episode in use.
pub struct EpisodeSlot {
    episode: Episode,
    seed: u64,
    /// The running episode's seed (`seed` is the next reset's once changed).
    running_seed: u64,
    /// The navigator of the running episode.
    nav: NavigatorKind,
    /// The navigator the next reset uses.
    next_nav: NavigatorKind,
    /// The running episode's navigator as the statistics name it (the anfis navigator with
    /// its model: `anfis:fu-anfis.ron`).
    nav_label: String,
    /// Whether the ended episode has been counted.
    recorded: bool,
    /// The next seed's episode, being built.
    prefetch: Option<Prefetch>,
    /// The episode a reset asked for, being built in the background (a costly warm-up).
    building: Option<Prefetch>,
    last_result: Option<LastResult>,
    paused: bool,
    clock: Clock,
    /// Start the next episode (next seed) when one ends.
    auto_next: bool,
    /// The searches racing beside the episode, and who races.
    race: Race,
}

impl EpisodeSlot {
    /// `episode`, run by `nav` on `seed`, running, with auto-next on.
    pub fn new(episode: Episode, nav: NavigatorKind, seed: u64) -> Self {
        Self {
            episode,
            seed,
            running_seed: seed,
            nav,
            next_nav: nav,
            nav_label: nav.to_string(),
            recorded: false,
            prefetch: None,
            building: None,
            last_result: None,
            paused: false,
            clock: Clock::default(),
            auto_next: true,
            race: Race::default(),
        }
    }

    /// The running episode.
    pub fn get(&self) -> &Episode {
        &self.episode
    }
    /// The race beside it.
    pub fn race(&self) -> &Race {
        &self.race
    }
    /// The race, to change who races or start and count its searches.
    pub fn race_mut(&mut self) -> &mut Race {
        &mut self.race
    }
    /// The race and the episode, to start the race beside it.
    pub fn race_and_episode(&mut self) -> (&mut Race, &Episode) {
        (&mut self.race, &self.episode)
    }
    /// Whether the episode and every search racing beside it have ended.
    pub fn over(&self) -> bool {
        self.episode.outcome().is_some() && self.race.ended()
    }
    /// The world as far as it has run: the episode's, or a rival's that runs on after the
    /// episode ended (the copies are one world at equal times).
    pub fn world(&self) -> &World {
        self.race
            .rivals()
            .iter()
            .map(|r| r.episode().world())
            .fold(self.episode.world(), |a, b| {
                if b.time_s() > a.time_s() { b } else { a }
            })
    }
    /// Its seed (the next reset's, once changed).
    pub fn seed(&self) -> u64 {
        self.seed
    }
    /// The running episode's seed.
    pub fn running_seed(&self) -> u64 {
        self.running_seed
    }
    /// The navigator of the running episode.
    pub fn nav(&self) -> NavigatorKind {
        self.nav
    }
    /// The navigator the next reset uses.
    pub fn next_nav(&self) -> NavigatorKind {
        self.next_nav
    }
    /// The running episode's navigator as the statistics name it.
    pub fn nav_label(&self) -> &str {
        &self.nav_label
    }
    /// The episode being built in the background for a reset, if any.
    pub fn building(&self) -> Option<&Prefetch> {
        self.building.as_ref()
    }
    /// Whether the next seed's episode is being built.
    pub fn prefetching(&self) -> bool {
        self.prefetch.is_some()
    }
    /// How the last ended episode ended.
    pub fn last_result(&self) -> Option<LastResult> {
        self.last_result
    }
    /// Whether the simulation is paused.
    pub fn paused(&self) -> bool {
        self.paused
    }
    /// The simulation clock.
    pub fn clock(&self) -> &Clock {
        &self.clock
    }
    /// Whether the next seed starts when an episode ends.
    pub fn auto_next(&self) -> bool {
        self.auto_next
    }

    /// The next reset runs `seed`.
    pub fn set_seed(&mut self, seed: u64) {
        self.seed = seed;
    }
    /// The next reset uses `nav`.
    pub fn choose(&mut self, nav: NavigatorKind) {
        self.next_nav = nav;
    }
    /// Pauses or resumes.
    pub fn set_paused(&mut self, paused: bool) {
        self.paused = paused;
    }
    /// Pauses or resumes, forgetting the time owed.
    pub fn toggle_pause(&mut self) {
        self.paused = !self.paused;
        self.clock.clear();
    }
    /// Turns auto-next on or off.
    pub fn set_auto_next(&mut self, on: bool) {
        self.auto_next = on;
    }
    /// The clock, to change its speed or feed it wall time.
    pub fn clock_mut(&mut self) -> &mut Clock {
        &mut self.clock
    }

    /// Forgets the next seed's episode (the preset, seed or model changed).
    pub fn drop_prefetch(&mut self) {
        self.prefetch = None;
    }
    /// Takes the next seed's episode being built, if any.
    pub fn take_prefetch(&mut self) -> Option<Prefetch> {
        self.prefetch.take()
    }
    /// The next seed's episode is being built by `p`.
    pub fn set_prefetch(&mut self, p: Option<Prefetch>) {
        self.prefetch = p;
    }
    /// The episode a reset asked for is being built by `p` (`None`: nothing is).
    pub fn set_building(&mut self, p: Option<Prefetch>) {
        self.building = p;
    }
    /// The background episode, its navigator and seed, once it is built (it is then no
    /// longer building).
    pub fn take_built(&mut self) -> Option<(Result<Episode, TuiError>, NavigatorKind, u64)> {
        let p = self.building.as_mut()?;
        let result = p.try_take()?;
        let (nav, seed) = (p.nav(), p.seed());
        self.building = None;
        Some((result, nav, seed))
    }

    /// Runs `episode` of `seed`, by `nav` named `label` in the statistics, from a clean clock.
    pub fn install(&mut self, episode: Episode, nav: NavigatorKind, label: String, seed: u64) {
        self.episode = episode;
        self.running_seed = seed;
        self.nav = nav;
        self.nav_label = label;
        self.recorded = false;
        self.clock.clear();
    }
    /// Takes one control step of the episode and of every search racing beside it, each
    /// unless it has ended; true when any took one.
    pub fn step(&mut self) -> bool {
        let mut stepped = self.race.step();
        if self.episode.outcome().is_none() {
            self.episode.step();
            stepped = true;
        }
        stepped
    }
    /// How the episode ended, the first time this is asked after it ended (it is counted
    /// once); `None` while it runs or once counted.
    pub fn take_end(&mut self) -> Option<Outcome> {
        if self.recorded {
            return None;
        }
        let outcome = self.episode.outcome()?;
        self.recorded = true;
        Some(outcome)
    }
    /// Whether the running episode is cut short by what replaces it: it took a step, has
    /// not ended and was not counted (it is then counted, once).
    pub fn take_cut(&mut self) -> bool {
        let cut = !self.recorded
            && self.episode.outcome().is_none()
            && self.episode.world().time_s() > 0.0;
        self.recorded |= cut;
        cut
    }
    /// The status panel's last result.
    pub fn set_last_result(&mut self, r: LastResult) {
        self.last_result = Some(r);
    }
}
