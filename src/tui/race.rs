//! A race: one to three more searches beside the dashboard's episode, each in a copy of its
//! world taken before the first step ([`Episode::beside`]: the same preset and seed, so the
//! same wind and plume bit for bit; the robots change neither), stepped in lockstep with it.
//! Each search ends on its own, as `anfis-osl run` of its navigator and seed would, and is
//! counted in the statistics under its own name; the race is over when every one has ended.
//! Each copy simulates the world again: a race of n robots costs n times the simulation,
//! which the cost check (`cost::check_race`) bounds.

use std::path::Path;
use std::sync::Arc;

use crate::base::Checked;
use crate::experiment::{Episode, EpisodeResult, NavigatorKind, Preset, build_navigator};

use super::builtin;
use super::error::TuiError;
use super::model::{self, Model};

/// Robots besides the episode's at most (four in all: the field's racer colours).
pub const MAX_RIVALS: usize = 3;

/// Who races beside the episode: a navigator, and the model that drives it for anfis.
#[derive(Clone)]
pub struct Entry {
    pub nav: NavigatorKind,
    pub model: Option<Arc<Model>>,
    /// Its name in the statistics, the log and the status (`moth`, `anfis:fu-anfis.ron`).
    pub label: String,
    /// The word that named it (the race prompt offers it again).
    pub word: String,
}

impl std::fmt::Debug for Entry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.label)
    }
}

/// The statistics' name of the anfis navigator driven by the model shown as `name`: its file
/// name, or its name without what is in parentheses (`anfis:fu-anfis.ron`).
pub fn anfis_label(name: &str) -> String {
    let file = name.rsplit('/').next().unwrap_or(name);
    format!("anfis:{}", file.split(" (").next().unwrap_or(file))
}

/// The entries a race line names, each word a navigator (`anfis`: driven by `current`, the
/// dashboard's model) or a model file (`models/x.ron`, `builtin:fu-anfis.ron`) that drives
/// the anfis navigator; words are separated by spaces or commas. An empty line is no race.
/// An error names the word at fault and what is wrong.
pub fn parse_entries(
    line: &str,
    current: Option<(&Arc<Model>, &str)>,
) -> Result<Vec<Entry>, String> {
    let words: Vec<&str> = line
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|w| !w.is_empty())
        .collect();
    if words.len() > MAX_RIVALS {
        return Err(format!(
            "{} robots named: a race has up to {MAX_RIVALS} beside the episode's",
            words.len()
        ));
    }
    words.into_iter().map(|w| entry(w, current)).collect()
}

fn entry(word: &str, current: Option<(&Arc<Model>, &str)>) -> Result<Entry, String> {
    let shown = crate::base::text::escape(word);
    if let Ok(nav) = word.parse::<NavigatorKind>() {
        if nav != NavigatorKind::Anfis {
            return Ok(Entry {
                nav,
                model: None,
                label: nav.to_string(),
                word: word.to_string(),
            });
        }
        let (m, name) = current.ok_or_else(|| {
            "anfis: no model is loaded (l loads one; or name a model file)".to_string()
        })?;
        model::can_drive(m).map_err(|why| format!("anfis: the model cannot drive: {why}"))?;
        return Ok(Entry {
            nav,
            model: Some(Arc::clone(m)),
            label: anfis_label(name),
            word: word.to_string(),
        });
    }
    let path = Path::new(word);
    let is_model = builtin::name_in(path).is_some()
        || word.contains('/')
        || path.extension().is_some_and(|e| e == "ron");
    if !is_model {
        return Err(format!(
            "`{shown}`: not a navigator ({}) nor a model file (.ron)",
            NavigatorKind::names()
        ));
    }
    let (m, name) = match builtin::name_in(path) {
        Some(n) => (
            builtin::model_named(&n),
            format!("{}{n}.ron", builtin::PREFIX),
        ),
        None => (model::load(path), word.to_string()),
    };
    let m = m.map_err(|e| e.to_string())?;
    model::can_drive(&m).map_err(|why| format!("{shown}: the model cannot drive: {why}"))?;
    Ok(Entry {
        nav: NavigatorKind::Anfis,
        model: Some(Arc::new(m)),
        label: anfis_label(&name),
        word: word.to_string(),
    })
}

/// One search beside the episode.
pub struct Rival {
    entry: Entry,
    episode: Episode,
    /// Whether its end (or its being cut short) has been counted.
    recorded: bool,
}

impl Rival {
    pub fn entry(&self) -> &Entry {
        &self.entry
    }
    pub fn episode(&self) -> &Episode {
        &self.episode
    }
}

/// The race: who races (kept from reset to reset) and the searches of the running episode.
#[derive(Default)]
pub struct Race {
    entries: Vec<Entry>,
    rivals: Vec<Rival>,
}

impl Race {
    /// Who races beside the episode (empty: no race).
    pub fn entries(&self) -> &[Entry] {
        &self.entries
    }
    /// Whether a race is on.
    pub fn on(&self) -> bool {
        !self.entries.is_empty()
    }
    /// The running episode's rivals, in the entries' order.
    pub fn rivals(&self) -> &[Rival] {
        &self.rivals
    }
    /// Races `entries` from the next episode on (none: the race ends at once).
    pub fn set_entries(&mut self, entries: Vec<Entry>) {
        if entries.is_empty() {
            self.rivals.clear();
        }
        self.entries = entries;
    }

    /// The rivals of `leader`, an episode of `preset` and `seed` that has not stepped yet;
    /// an error says which navigator cannot be built.
    pub fn start(
        &mut self,
        leader: &Episode,
        preset: &Checked<Preset>,
        seed: u64,
    ) -> Result<(), TuiError> {
        let mut rivals = Vec::with_capacity(self.entries.len());
        for e in &self.entries {
            let nav = build_navigator(e.nav, preset, e.model.as_ref())?;
            let episode =
                leader
                    .beside(preset, nav, seed, true)
                    .ok_or(super::error::Refusal::CannotRun(
                        "a race starts with its episode (reset)".into(),
                    ))?;
            rivals.push(Rival {
                entry: e.clone(),
                episode,
                recorded: false,
            });
        }
        self.rivals = rivals;
        Ok(())
    }

    /// One control step of every rival that has not ended; whether any took one.
    pub fn step(&mut self) -> bool {
        let mut any = false;
        for r in &mut self.rivals {
            if r.episode.outcome().is_none() {
                r.episode.step();
                any = true;
            }
        }
        any
    }

    /// Whether every rival has ended.
    pub fn ended(&self) -> bool {
        self.rivals.iter().all(|r| r.episode.outcome().is_some())
    }

    /// What the rivals that ended and were not counted yet measured (each once), named by
    /// their labels.
    pub fn take_ends(&mut self) -> Vec<EpisodeResult> {
        let mut out = Vec::new();
        for r in &mut self.rivals {
            if !r.recorded && r.episode.outcome().is_some() {
                r.recorded = true;
                let mut result = r.episode.result();
                result.navigator = r.entry.label.clone();
                out.push(result);
            }
        }
        out
    }

    /// The rivals cut short by what replaces them (stepped, not ended, not counted): their
    /// labels and times (s). Every rival is dropped.
    pub fn take_cut(&mut self) -> Vec<(String, f64)> {
        std::mem::take(&mut self.rivals)
            .into_iter()
            .filter(|r| {
                !r.recorded && r.episode.outcome().is_none() && r.episode.world().time_s() > 0.0
            })
            .map(|r| (r.entry.label, r.episode.world().time_s()))
            .collect()
    }
}
