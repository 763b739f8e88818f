//! Navigators by name, built from a preset's parameters.

use std::fmt;
use std::str::FromStr;

use super::preset::Preset;
use crate::nav::{Bayes, Moth, NavContext, Navigator, Zigzag};

/// The navigators the command line and the dashboard can choose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NavigatorKind {
    Zigzag,
    Moth,
    Bayes,
}

impl NavigatorKind {
    pub const ALL: [NavigatorKind; 3] = [
        NavigatorKind::Zigzag,
        NavigatorKind::Moth,
        NavigatorKind::Bayes,
    ];

    pub fn name(self) -> &'static str {
        match self {
            NavigatorKind::Zigzag => "zigzag",
            NavigatorKind::Moth => "moth",
            NavigatorKind::Bayes => "bayes",
        }
    }
}

impl fmt::Display for NavigatorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for NavigatorKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| {
                let names: Vec<_> = Self::ALL.iter().map(|k| k.name()).collect();
                format!(
                    "unknown navigator `{s}` (choose from: {})",
                    names.join(", ")
                )
            })
    }
}

/// A fresh navigator of `kind` with the preset's parameters.
pub fn build_navigator(kind: NavigatorKind, preset: &Preset) -> Box<dyn Navigator> {
    let ctx = NavContext {
        area: preset.area.clone(),
        dt: preset.episode.dt,
    };
    match kind {
        NavigatorKind::Zigzag => Box::new(Zigzag::new(preset.zigzag.clone(), ctx)),
        NavigatorKind::Moth => Box::new(Moth::new(preset.moth.clone(), preset.zigzag.clone(), ctx)),
        NavigatorKind::Bayes => {
            Box::new(Bayes::new(preset.bayes.clone(), preset.zigzag.clone(), ctx))
        }
    }
}
