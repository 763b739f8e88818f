//! Navigators by name, built from a preset's parameters.

use std::fmt;
use std::str::FromStr;
use std::sync::Arc;

use super::preset::Preset;
use crate::anfis::Model;
use crate::nav::{AnfisNav, Bayes, Moth, NavContext, Navigator, Zigzag};

/// The navigators the command line and the dashboard can choose.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum NavigatorKind {
    Zigzag,
    Moth,
    Bayes,
    /// Needs a trained model (six inputs u_x, u_y, rho, x, y, psi).
    Anfis,
}

impl NavigatorKind {
    pub const ALL: [NavigatorKind; 4] = [
        NavigatorKind::Zigzag,
        NavigatorKind::Moth,
        NavigatorKind::Bayes,
        NavigatorKind::Anfis,
    ];

    pub fn name(self) -> &'static str {
        match self {
            NavigatorKind::Zigzag => "zigzag",
            NavigatorKind::Moth => "moth",
            NavigatorKind::Bayes => "bayes",
            NavigatorKind::Anfis => "anfis",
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

/// A fresh navigator of `kind` with the preset's parameters; `model` drives the ANFIS
/// navigator (an error names what is missing or wrong).
pub fn build_navigator(
    kind: NavigatorKind,
    preset: &Preset,
    model: Option<&Arc<Model>>,
) -> Result<Box<dyn Navigator>, String> {
    let ctx = NavContext {
        area: preset.area.clone(),
        dt: preset.episode.dt,
    };
    let zz = preset.zigzag.clone();
    Ok(match kind {
        NavigatorKind::Zigzag => Box::new(Zigzag::new(zz, ctx)),
        NavigatorKind::Moth => Box::new(Moth::new(preset.moth.clone(), zz, ctx)),
        NavigatorKind::Bayes => Box::new(Bayes::new(preset.bayes.clone(), zz, ctx)),
        NavigatorKind::Anfis => {
            let model =
                model.ok_or("the anfis navigator needs a trained model (--model FILE.ron)")?;
            Box::new(AnfisNav::new(Arc::clone(model), zz, ctx)?)
        }
    })
}
