//! What each keymap action does to the [`App`], with the feedback it gives; and applying a
//! preset from the form or a file (checked for cost first).

use crate::base::Checked;
use crate::experiment::{NavigatorKind, Preset};

use super::app::{App, Mode, Panel};
use super::episodes::next_seed;
use super::form::Form;
use super::keymap::Action;
use super::messages::Level;
use super::prompt::Purpose;

impl App {
    /// Applies one keymap action.
    pub fn apply(&mut self, action: Action) {
        match action {
            Action::Quit if self.run_to_save() && self.mode != Mode::QuitSave => {
                self.mode = Mode::QuitSave;
            }
            Action::Quit => self.request_quit(false),
            Action::Help => {
                self.mode = match self.mode {
                    Mode::Help { .. } => Mode::Normal,
                    _ => Mode::Help { scroll: 0 },
                }
            }
            Action::MessageLog => {
                self.mode = match self.mode {
                    Mode::Log { .. } => Mode::Normal,
                    _ => Mode::Log { scroll: usize::MAX },
                }
            }
            Action::Pause => {
                self.episode_mut().toggle_pause();
            }
            Action::Step => {
                self.episode_mut().set_paused(true);
                self.advance(1);
            }
            Action::SpeedDown => self.episode_mut().clock_mut().slower(),
            Action::SpeedUp => self.episode_mut().clock_mut().faster(),
            Action::Reset => self.reset(),
            Action::NewSeed => {
                let seed = next_seed(self.episode().seed());
                self.episode_mut().set_seed(seed);
                self.reset();
            }
            Action::NextNavigator => {
                let nav = self.next_usable(self.episode().next_nav());
                self.episode_mut().choose(nav);
                self.say(Level::Info, format!("next navigator: {nav} (r starts it)"));
            }
            Action::SwitchNavigator => {
                let nav = self.next_usable(self.episode().nav());
                self.episode_mut().choose(nav);
                self.reset();
            }
            Action::ToggleMap => {
                let state = if self.view_mut().toggle_map() {
                    "shown"
                } else {
                    "hidden"
                };
                let note = if self.episode().nav() == NavigatorKind::Bayes {
                    ""
                } else {
                    " (only the bayes navigator has one)"
                };
                self.say(Level::Info, format!("probability map: {state}{note}"));
            }
            Action::ToggleAuto => {
                let on = !self.episode().auto_next();
                self.episode_mut().set_auto_next(on);
                self.say(
                    Level::Info,
                    if on {
                        "auto: on, the next seed starts when an episode ends"
                    } else {
                        "auto: off, an ended episode pauses"
                    },
                );
            }
            Action::FocusNext | Action::FocusPrev => {
                let c = Panel::CYCLE;
                let i = c
                    .iter()
                    .position(|&p| p == self.view().focus())
                    .unwrap_or(0);
                let j = if action == Action::FocusNext {
                    (i + 1) % c.len()
                } else {
                    (i + c.len() - 1) % c.len()
                };
                self.view_mut().focus_on(c[j]);
            }
            Action::Zoom => {
                let zoom = !self.view().zoomed();
                self.view_mut().set_zoom(zoom);
            }
            Action::ScrollUp | Action::ScrollDown | Action::PageUp | Action::PageDown => {
                self.scroll_stats(action)
            }
            Action::Train => self.open_train_setup(),
            Action::CancelTrain => {
                if self.training().running() {
                    self.mode = Mode::CancelTrain;
                } else {
                    self.say(Level::Warn, "no training is running");
                }
            }
            Action::Watch => self.open_prompt(Purpose::Watch),
            Action::SaveModel => {
                if self.model().get().is_some() {
                    self.open_prompt(Purpose::SaveModel);
                } else {
                    self.say(Level::Warn, "no model to save");
                }
            }
            Action::LoadModel => self.open_prompt(Purpose::LoadModel),
            Action::Race => self.open_prompt(Purpose::Race),
            Action::EditPreset => {
                self.mode = Mode::Form(Form::from_preset(
                    self.preset().get(),
                    self.episode().seed(),
                ))
            }
            Action::OpenPreset => self.open_prompt(Purpose::OpenPreset),
            Action::SavePreset => self.open_prompt(Purpose::SavePreset),
            Action::ExportStats => {
                if self.stats().records().is_empty() {
                    self.say(Level::Warn, "no episode has ended yet: nothing to export");
                } else {
                    self.open_prompt(Purpose::ExportStats);
                }
            }
            Action::ExportFrame => {
                // The text is the dashboard at the terminal's size (80 x 24 without one).
                let size = crossterm::terminal::size().unwrap_or((80, 24));
                match self.export_frame(size) {
                    Ok(done) => self.say(Level::Info, done),
                    Err(e) => self.say(Level::Error, format!("frame not written: {e}")),
                }
            }
            Action::Suspend => self.request_suspend(),
        }
    }

    /// Scrolls the statistics table when its panel is focused; else says where the keys work.
    fn scroll_stats(&mut self, action: Action) {
        if self.view().focus() != Panel::Stats {
            let keys = self.keymap().keys_text(action);
            self.say(
                Level::Info,
                format!("{keys} scrolls the statistics: tab to them first"),
            );
            return;
        }
        let page = self.view().stats_page().max(1) as isize;
        let rows = match action {
            Action::ScrollUp => -1,
            Action::ScrollDown => 1,
            Action::PageUp => -page,
            _ => page,
        };
        self.view_mut().scroll_stats(rows);
    }

    /// Replaces the preset (named `name`) and restarts on `seed`, if the preset can run with
    /// the chosen navigator; else says why and keeps the old one.
    pub fn switch_preset(
        &mut self,
        preset: Checked<Preset>,
        name: String,
        seed: u64,
    ) -> Result<(), String> {
        let old = self.preset_mut().swap(preset);
        if let Some(why) = self.cannot_run(self.episode().next_nav()) {
            self.preset_mut().swap(old);
            return Err(why);
        }
        // The running episode is counted under the preset it ran on.
        let new = self.preset_mut().swap(old);
        self.cut_short();
        self.preset_mut().swap(new);
        self.preset_mut().rename(name);
        self.episode_mut().set_seed(seed % super::form::SEED_LIMIT);
        self.episode_mut().drop_prefetch();
        self.reset();
        Ok(())
    }

    /// Applies the form: a valid preset whose cost the dashboard can bear replaces the
    /// current one and restarts the episode; otherwise the form stays with the reasons.
    pub fn finish_form(&mut self) {
        let Mode::Form(form) = &mut self.mode else {
            return;
        };
        let (preset, notes) = match form.apply() {
            Ok(v) => v,
            Err(errors) => {
                form.errors = errors;
                return;
            }
        };
        let seed = preset.episode.seed;
        let name = self.preset().next_edit_name();
        let mode = std::mem::replace(&mut self.mode, Mode::Normal);
        match self.switch_preset(preset, name, seed) {
            Ok(()) => {
                self.preset_mut().count_edit();
                let mut text = format!("preset applied as {}", self.preset().name());
                for n in notes {
                    text.push_str("; ");
                    text.push_str(&n);
                }
                self.say(Level::Info, text);
            }
            Err(why) => {
                self.mode = mode;
                if let Mode::Form(form) = &mut self.mode {
                    form.errors = vec![why];
                }
            }
        }
    }
}
