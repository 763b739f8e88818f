//! The preset form: the preset's main parameters as editable text fields, parsed and checked
//! as a whole when applied. Plain state; `render/form.rs` draws it.

use nalgebra::{Point2, Vector2};

use crate::base::{Checked, Validate};
use crate::experiment::Preset;

/// The fields, in order.
pub const LABELS: [&str; 7] = [
    "U0 east (m/s)",
    "U0 north (m/s)",
    "noise zeta",
    "start x (m)",
    "start y (m)",
    "threshold",
    "seed",
];

#[derive(Debug, Clone, PartialEq)]
pub struct Form {
    pub texts: Vec<String>,
    pub selected: usize,
    /// Why the last apply failed.
    pub errors: Vec<String>,
}

impl Form {
    /// The form filled from `preset`, with `seed` as the seed shown.
    pub fn from_preset(preset: &Preset, seed: u64) -> Self {
        let texts = vec![
            preset.wind.u0.x.to_string(),
            preset.wind.u0.y.to_string(),
            preset.noise.zeta.to_string(),
            preset.robot.start.x.to_string(),
            preset.robot.start.y.to_string(),
            preset.sensor.threshold.to_string(),
            seed.to_string(),
        ];
        Self {
            texts,
            selected: 0,
            errors: Vec::new(),
        }
    }

    pub fn next(&mut self) {
        self.selected = (self.selected + 1) % LABELS.len();
    }
    pub fn prev(&mut self) {
        self.selected = (self.selected + LABELS.len() - 1) % LABELS.len();
    }
    pub fn type_char(&mut self, c: char) {
        if let Some(t) = self.texts.get_mut(self.selected)
            && t.len() < 24
            && (c.is_ascii_digit() || matches!(c, '.' | '-' | '+' | 'e' | 'E'))
        {
            t.push(c);
        }
    }
    pub fn backspace(&mut self) {
        if let Some(t) = self.texts.get_mut(self.selected) {
            t.pop();
        }
    }

    /// The preset with the form's values, or every problem found (each naming its field).
    pub fn apply(&self, preset: &Preset) -> Result<(Checked<Preset>, u64), Vec<String>> {
        let mut errors = Vec::new();
        let mut num = |i: usize| -> f64 {
            match self.texts[i].trim().parse::<f64>() {
                Ok(v) if v.is_finite() => v,
                _ => {
                    errors.push(format!(
                        "{}: `{}` is not a number",
                        LABELS[i], self.texts[i]
                    ));
                    f64::NAN
                }
            }
        };
        let mut p = preset.clone();
        p.wind.u0 = Vector2::new(num(0), num(1));
        p.noise.zeta = num(2);
        p.robot.start = Point2::new(num(3), num(4));
        p.sensor.threshold = num(5);
        let seed = match self.texts[6].trim().parse::<u64>() {
            Ok(s) => s,
            Err(_) => {
                errors.push(format!(
                    "{}: `{}` is not a whole number >= 0",
                    LABELS[6], self.texts[6]
                ));
                0
            }
        };
        if !errors.is_empty() {
            return Err(errors);
        }
        p.episode.seed = seed;
        match p.check() {
            Ok(p) => Ok((p, seed)),
            Err(errors) => Err(errors.iter().map(|e| e.to_string()).collect()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trip_and_errors() {
        let preset = Preset::default();
        let mut f = Form::from_preset(&preset, 9);
        let (p, seed) = f.apply(&preset).unwrap();
        assert_eq!(seed, 9);
        assert_eq!(p.wind.u0, preset.wind.u0);
        f.texts[0] = "abc".into();
        f.texts[6] = "-1".into();
        let errs = f.apply(&preset).unwrap_err();
        assert_eq!(errs.len(), 2, "{errs:?}");
        f.texts[0] = "1".into();
        f.texts[6] = "3".into();
        f.texts[3] = "1e9".into();
        let errs = f.apply(&preset).unwrap_err();
        assert!(errs.iter().any(|e| e.contains("start")), "{errs:?}");
    }
}
