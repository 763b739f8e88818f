//! The preset form: every field of the preset, grouped as in a preset file, each an editable
//! line; applied as a whole through `Preset::parse` (`form_ron.rs`), so it validates exactly
//! as a file does, and each error marks its field. Changing U0 keeps the preset's turbulence
//! rule when it follows one (docs/simulator.md: `noise.gain = 0.6 |U0|`,
//! `plume.sigma = 0.5 sqrt(|U0|)`). Plain state; `render/form.rs` draws it.

use crate::base::Checked;
use crate::experiment::{Preset, PresetError};

use super::form_ron::{Leaf, as_ron, join, leaves};
use super::lineedit::LineEdit;

/// Seeds the dashboard runs are below this; training searches use the seeds from it on
/// (`model::TRAIN_SEEDS`), so no training search is an episode the dashboard then runs.
pub const SEED_LIMIT: u64 = 1 << 63;

/// One field.
#[derive(Debug, Clone, PartialEq)]
pub struct Field {
    /// Where it stands in the preset.
    pub leaf: Leaf,
    /// What the user typed (the leaf's text to start with, tuples without parentheses).
    pub edit: LineEdit,
    /// Whether the last apply found this field wrong.
    pub bad: bool,
}

/// The form.
#[derive(Debug, Clone, PartialEq)]
pub struct Form {
    pub fields: Vec<Field>,
    pub selected: usize,
    /// Why the last apply failed, each naming its field.
    pub errors: Vec<String>,
    /// The preset follows the turbulence rule: a new U0 brings its gain and sigma.
    pub turbulence_rule: bool,
}

/// A unit for a field's label, from the preset's documentation.
pub fn unit(path: &str) -> &'static str {
    match path {
        "wind.u0" | "robot.speed" | "noise.gain" => "m/s",
        "wind.k_x" | "wind.k_y" | "plume.growth" => "m^2/s",
        "plume.r0_sq" => "m^2",
        "plume.sigma" => "m/s^0.5",
        "noise.bandwidth" | "robot.max_turn_rate" => "rad/s",
        "robot.heading" => "rad",
        "source.release_rate" => "puffs/s",
        "episode.dt" => "s",
        "robot.start" => "m",
        p if p.starts_with("area.") || p == "source.x" || p == "source.y" => "m",
        p if p.ends_with("_s") => "s",
        p if p.ends_with("_m") => "m",
        p if p.ends_with("_deg") => "deg",
        _ => "",
    }
}

/// A tuple's text as typed in the form: without its parentheses.
fn shown(text: &str) -> &str {
    text.strip_prefix('(')
        .and_then(|t| t.strip_suffix(')'))
        .unwrap_or(text)
}

fn speed(u0: (f64, f64)) -> f64 {
    u0.0.hypot(u0.1)
}

/// Four significant digits, as the shipped presets write the rule's values.
fn four_digits(v: f64) -> String {
    if v == 0.0 || !v.is_finite() {
        return format!("{v}");
    }
    let decimals = (3 - v.abs().log10().floor() as i32).max(0) as usize;
    let s = format!("{v:.decimals$}");
    if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    }
}

/// Whether `a` is `b` within a relative 1e-3 (the presets round to four digits).
fn near(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-3 * b.abs().max(1e-9)
}

impl Form {
    /// The form filled from `preset`, with `seed` as the episode seed shown.
    pub fn from_preset(preset: &Preset, seed: u64) -> Self {
        let mut p = preset.clone();
        p.episode.seed = seed;
        let fields = leaves(&p)
            .into_iter()
            .map(|leaf| Field {
                edit: LineEdit::new(shown(&leaf.text)),
                leaf,
                bad: false,
            })
            .collect();
        let u = speed((p.wind.u0.x, p.wind.u0.y));
        Self {
            fields,
            selected: 0,
            errors: Vec::new(),
            turbulence_rule: u > 0.0
                && near(p.noise.gain, 0.6 * u)
                && near(p.plume.sigma, 0.5 * u.sqrt()),
        }
    }

    /// Moves the selection down (wrapping).
    pub fn next(&mut self) {
        self.selected = (self.selected + 1) % self.fields.len().max(1);
    }
    /// Moves the selection up (wrapping).
    pub fn prev(&mut self) {
        let n = self.fields.len().max(1);
        self.selected = (self.selected + n - 1) % n;
    }
    /// Moves the selection to the next group's first field (`forward`) or the previous
    /// group's.
    pub fn jump_group(&mut self, forward: bool) {
        let group = |k: usize| self.fields[k].leaf.group.clone();
        let Some(here) = self.fields.get(self.selected).map(|f| f.leaf.group.clone()) else {
            return;
        };
        let n = self.fields.len();
        let mut k = self.selected;
        if forward {
            while k + 1 < n && group(k) == here {
                k += 1;
            }
        } else {
            while k > 0 && group(k) == here {
                k -= 1;
            }
            let g = group(k);
            while k > 0 && group(k - 1) == g {
                k -= 1;
            }
        }
        self.selected = k;
    }
    /// Selects the field at `path` (`wind.u0`); false if there is none.
    #[cfg(test)]
    pub fn select_path(&mut self, path: &str) -> bool {
        match self.fields.iter().position(|f| f.leaf.path() == path) {
            Some(k) => {
                self.selected = k;
                true
            }
            None => false,
        }
    }
    /// The selected field's editor.
    pub fn selected_edit(&mut self) -> Option<&mut LineEdit> {
        self.fields.get_mut(self.selected).map(|f| &mut f.edit)
    }
    /// Replaces the selected field's text.
    #[cfg(test)]
    pub fn set_selected_text(&mut self, text: &str) {
        if let Some(e) = self.selected_edit() {
            e.set(text);
        }
    }

    fn typed(&self, path: &str) -> Option<String> {
        let f = self.fields.iter().find(|f| f.leaf.path() == path)?;
        Some(as_ron(&f.leaf.text, &f.edit.text()))
    }

    fn changed(&self, path: &str) -> bool {
        self.fields
            .iter()
            .find(|f| f.leaf.path() == path)
            .is_some_and(|f| as_ron(&f.leaf.text, &f.edit.text()) != f.leaf.text)
    }

    /// With the rule, a changed U0 (and gain and sigma left as they were) gives the gain and
    /// sigma of the rule; returns the texts to use for them.
    fn rule_values(&self) -> Option<(String, String)> {
        if !self.turbulence_rule
            || !self.changed("wind.u0")
            || self.changed("noise.gain")
            || self.changed("plume.sigma")
        {
            return None;
        }
        let u0 = self.typed("wind.u0")?;
        let inner = u0.strip_prefix('(')?.strip_suffix(')')?;
        let (x, y) = inner.split_once(',')?;
        let (x, y): (f64, f64) = (x.trim().parse().ok()?, y.trim().parse().ok()?);
        let u = speed((x, y));
        (u.is_finite() && u > 0.0).then(|| (four_digits(0.6 * u), four_digits(0.5 * u.sqrt())))
    }

    /// The preset with the form's values and what was adjusted (the turbulence rule), or
    /// every problem found, each naming its field (those fields are marked).
    pub fn apply(&mut self) -> Result<(Checked<Preset>, Vec<String>), Vec<String>> {
        let rule = self.rule_values();
        let leaves: Vec<Leaf> = self.fields.iter().map(|f| f.leaf.clone()).collect();
        // Each field must be one value on its own: a stray `)` would end its group early,
        // and the parser would blame a later field.
        let mut errors = Vec::new();
        for f in &mut self.fields {
            let t = as_ron(&f.leaf.text, &f.edit.text());
            f.bad = false;
            if let Err(e) = ron::from_str::<ron::Value>(&t) {
                f.bad = true;
                errors.push(format!(
                    "{}: `{}` is not one value ({})",
                    f.leaf.path(),
                    f.edit.text(),
                    e.code
                ));
            }
        }
        if !errors.is_empty() {
            return Err(errors);
        }
        let text_of = |k: usize| -> String {
            let f = &self.fields[k];
            match (&rule, f.leaf.path().as_str()) {
                (Some((g, _)), "noise.gain") => g.clone(),
                (Some((_, s)), "plume.sigma") => s.clone(),
                _ => as_ron(&f.leaf.text, &f.edit.text()),
            }
        };
        let (text, lines) = join(&leaves, text_of);
        let result = Preset::parse(&text, "form").map_err(|e| self.located(e, &lines));
        let preset = result.and_then(|p| {
            if p.episode.seed >= SEED_LIMIT {
                self.mark("episode.seed");
                Err(vec![format!(
                    "episode.seed: the dashboard's seeds are below 2^63 (training searches use \
                     those above), got {}",
                    p.episode.seed
                )])
            } else {
                Ok(p)
            }
        });
        let notes = match &rule {
            Some((g, s)) => vec![format!(
                "the preset's turbulence rule: noise.gain = 0.6 |U0| = {g}, plume.sigma = \
                 0.5 sqrt(|U0|) = {s}"
            )],
            None => Vec::new(),
        };
        preset.map(|p| (p, notes))
    }

    fn mark(&mut self, path: &str) {
        for f in &mut self.fields {
            let p = f.leaf.path();
            if p == path || path.starts_with(&format!("{p}.")) || (f.leaf.group == path) {
                f.bad = true;
            }
        }
    }

    /// The parser's errors in the form's words: each names its field, which is marked.
    fn located(&mut self, e: PresetError, lines: &[usize]) -> Vec<String> {
        match e {
            PresetError::Parse { line, what, .. } => {
                let k = lines.iter().rposition(|&l| l <= line).unwrap_or(0);
                let path = self
                    .fields
                    .get(k)
                    .map(|f| f.leaf.path())
                    .unwrap_or_default();
                self.mark(&path);
                vec![format!("{path}: {what}")]
            }
            PresetError::Invalid { errors, .. } => errors
                .into_iter()
                .map(|e| {
                    self.mark(&e.error.path);
                    format!("{}: {}", e.error.path, e.error.message)
                })
                .collect(),
            PresetError::Io { error, .. } => vec![error.to_string()],
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_errors_and_the_turbulence_rule() {
        let preset = Preset::default();
        let mut f = Form::from_preset(&preset, 9);
        assert!(f.turbulence_rule, "the default follows the rule");
        let (p, notes) = f.apply().unwrap();
        assert_eq!(p.episode.seed, 9);
        assert_eq!(
            *p,
            Preset {
                episode: p.episode.clone(),
                ..preset.clone()
            }
        );
        assert!(notes.is_empty());

        assert!(f.select_path("noise.zeta"));
        f.set_selected_text("-1");
        assert!(f.select_path("robot.start"));
        f.set_selected_text("1e9, 0");
        let errs = f.apply().unwrap_err();
        assert!(errs.iter().any(|e| e.starts_with("noise.zeta")), "{errs:?}");
        assert!(
            errs.iter().any(|e| e.starts_with("robot.start")),
            "{errs:?}"
        );
        assert_eq!(f.fields.iter().filter(|x| x.bad).count(), 2);

        let mut f = Form::from_preset(&preset, 1);
        assert!(f.select_path("wind.u0"));
        f.set_selected_text("1.0, 0.0");
        let (p, notes) = f.apply().unwrap();
        assert_eq!((p.noise.gain, p.plume.sigma), (0.6, 0.5));
        assert!(notes[0].contains("turbulence rule"), "{notes:?}");

        let mut f = Form::from_preset(&preset, 1);
        f.select_path("episode.seed");
        f.set_selected_text(&u64::MAX.to_string());
        let errs = f.apply().unwrap_err();
        assert!(errs[0].contains("2^63"), "{errs:?}");
        f.select_path("episode.dt");
        f.set_selected_text("0.1)");
        let errs = f.apply().unwrap_err();
        assert!(errs[0].starts_with("episode.dt"), "{errs:?}");
    }
}
