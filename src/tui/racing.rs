//! The race on [`App`]: who races, set by the `R` prompt or `--race`, checked (each
//! navigator, and what the copies of the world cost together) before the episode restarts
//! with it. The race's searches are stepped and counted by `episodes.rs`.

use crate::experiment::NavigatorKind;

use super::app::App;
use super::cost;
use super::race::{self, Entry};

impl App {
    /// The race prompt's first text: who races now, else the moth instructor (or the
    /// model's navigator when the episode runs moth).
    pub fn race_line(&self) -> String {
        let entries = self.episode().race().entries();
        if !entries.is_empty() {
            return entries
                .iter()
                .map(|e| e.word.as_str())
                .collect::<Vec<_>>()
                .join(" ");
        }
        let nav = self.episode().next_nav();
        let other = if nav == NavigatorKind::Moth {
            NavigatorKind::Anfis
        } else {
            NavigatorKind::Moth
        };
        other.to_string()
    }

    /// Races the entries `line` names beside the episode (an empty line ends the race) and
    /// restarts the episode with them on its seed; an error names the word or the bound at
    /// fault, and nothing changes.
    pub fn set_race(&mut self, line: &str) -> Result<String, String> {
        let current = self
            .model()
            .get()
            .map(|m| (m, self.model().name().unwrap_or("model")));
        let entries = race::parse_entries(line, current)?;
        if entries.is_empty() {
            let was = self.episode().race().on();
            self.episode_mut().race_mut().set_entries(Vec::new());
            return Ok(if was { "the race ends" } else { "no race" }.into());
        }
        self.check_race(&entries)?;
        let names: Vec<String> = entries.iter().map(|e| e.label.clone()).collect();
        self.episode_mut().race_mut().set_entries(entries);
        self.reset();
        // (The episode's name once it is installed: the anfis navigator with its model.)
        let first = self.episode().nav_label().to_string();
        Ok(format!("race: {first} vs {}", names.join(" vs ")))
    }

    /// Whether the preset bears a race of `entries` beside the next episode's navigator.
    pub fn check_race(&self, entries: &[Entry]) -> Result<(), String> {
        let navs: Vec<NavigatorKind> = std::iter::once(self.episode().next_nav())
            .chain(entries.iter().map(|e| e.nav))
            .collect();
        cost::check_race(self.preset().get(), &navs).map(|_| ())
    }
}
