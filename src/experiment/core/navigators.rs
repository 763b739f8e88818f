//! Navigators by name, and navigator factories: what a batch or a data generator runs. The
//! built-in navigators are [`NavigatorKind`]s (with a model for the ANFIS one); a library
//! user's own navigator runs through the same batches by implementing [`NavigatorFactory`]
//! (or wrapping a closure with [`navigator_fn`]).

use std::fmt;
use std::str::FromStr;
use std::sync::Arc;

use super::preset::Preset;
use crate::anfis::Model;
use crate::base::{Checked, fingerprint};
use crate::nav::{AnfisNav, Bayes, Infotaxis, Moth, NavError, Navigator, Phase, Zigzag};

/// The table of built-in navigators: each line gives the variant, its name on the command
/// line and in reports, and the phases its path is drawn in (the dashboard's legend). Adding
/// a navigator is one line here, then the compiler points to its arm in [`build_navigator`]
/// (docs/architecture.md, "Adding a navigator").
macro_rules! navigator_table {
    ($($(#[$doc:meta])* $kind:ident => $name:literal, [$($phase:ident),*];)*) => {
        /// The navigators the command line and the dashboard can choose.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum NavigatorKind {
            $($(#[$doc])* $kind,)*
        }

        impl NavigatorKind {
            /// Every built-in navigator, in the table's order.
            pub const ALL: [NavigatorKind; [$($name),*].len()] = [$(NavigatorKind::$kind),*];

            /// The name on the command line and in reports.
            pub fn name(self) -> &'static str {
                match self {
                    $(NavigatorKind::$kind => $name,)*
                }
            }

            /// The phases this navigator's path can be in, in the order a legend lists them.
            pub fn phases(self) -> &'static [Phase] {
                match self {
                    $(NavigatorKind::$kind => &[$(Phase::$phase),*],)*
                }
            }
        }
    };
}

navigator_table! {
    /// Zigzag plume finding only.
    Zigzag => "zigzag", [Zigzag];
    /// The moth-inspired instructor.
    Moth => "moth", [Zigzag, Surge, Cast];
    /// The Bayesian instructor.
    Bayes => "bayes", [Zigzag, Bayes];
    /// Infotaxis: the entropy-minimising search over a belief of source cells.
    Infotaxis => "infotaxis", [Zigzag, Infotaxis];
    /// Needs a trained model (the inputs its file names; the paper's six by default).
    Anfis => "anfis", [Zigzag, Anfis];
}

/// A navigator name that is none of [`NavigatorKind::ALL`].
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown navigator `{0}` (choose from: {names})", names = NavigatorKind::names())]
pub struct UnknownNavigator(pub String);

impl NavigatorKind {
    /// Every name, comma-separated, in [`NavigatorKind::ALL`]'s order.
    pub fn names() -> String {
        Self::ALL.map(Self::name).join(", ")
    }

    /// A factory of this navigator; `model` drives the ANFIS navigator.
    pub fn factory(self, model: Option<Arc<Model>>) -> Arc<dyn NavigatorFactory> {
        Arc::new(BuiltIn { kind: self, model })
    }
}

impl fmt::Display for NavigatorKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for NavigatorKind {
    type Err = UnknownNavigator;
    fn from_str(s: &str) -> Result<Self, UnknownNavigator> {
        Self::ALL
            .into_iter()
            .find(|k| k.name() == s)
            .ok_or_else(|| UnknownNavigator(s.to_string()))
    }
}

/// A fresh navigator of `kind` with the preset's parameters; `model` drives the ANFIS
/// navigator (an error names what is missing or wrong).
pub fn build_navigator(
    kind: NavigatorKind,
    preset: &Checked<Preset>,
    model: Option<&Arc<Model>>,
) -> Result<Box<dyn Navigator>, NavError> {
    let (ctx, zz) = (preset.nav_context(), preset.zigzag_params());
    Ok(match kind {
        NavigatorKind::Zigzag => Box::new(Zigzag::new(zz, ctx)),
        NavigatorKind::Moth => Box::new(Moth::new(preset.moth_params(), zz, ctx)),
        NavigatorKind::Bayes => Box::new(Bayes::new(preset.bayes_params(), zz, ctx)),
        NavigatorKind::Infotaxis => Box::new(Infotaxis::new(preset.infotaxis_params(), zz, ctx)),
        NavigatorKind::Anfis => {
            let model = model.ok_or(NavError::NoModel)?;
            Box::new(AnfisNav::new(
                Arc::clone(model),
                zz,
                preset.infotaxis_params(),
                ctx,
            )?)
        }
    })
}

/// Makes a fresh navigator for each episode of a batch.
pub trait NavigatorFactory: Send + Sync {
    /// The name reports give the navigator.
    fn name(&self) -> &str;
    /// A navigator for one episode on `preset`.
    fn build(&self, preset: &Checked<Preset>) -> Result<Box<dyn Navigator>, NavError>;
    /// What tells this navigator from another of the same name, for checking that shards ran
    /// the same sweep (a built-in one adds its model's fingerprint). The name by default.
    fn identity(&self) -> String {
        self.name().to_string()
    }
    /// The built-in navigator this is, if it is one: lets a sweep estimate its cost and start
    /// the costliest work first. `None` by default (the cost of a user's own is unknown).
    fn built_in(&self) -> Option<&BuiltIn> {
        None
    }
}

/// A built-in navigator with its model.
#[derive(Clone)]
pub struct BuiltIn {
    /// Which navigator.
    pub kind: NavigatorKind,
    /// The model of the ANFIS navigator.
    pub model: Option<Arc<Model>>,
}

impl NavigatorFactory for BuiltIn {
    fn name(&self) -> &str {
        self.kind.name()
    }
    fn build(&self, preset: &Checked<Preset>) -> Result<Box<dyn Navigator>, NavError> {
        build_navigator(self.kind, preset, self.model.as_ref())
    }
    fn built_in(&self) -> Option<&BuiltIn> {
        Some(self)
    }
    fn identity(&self) -> String {
        match &self.model {
            Some(m) => format!("{} model {}", self.kind, model_fingerprint(m)),
            None => self.kind.name().to_string(),
        }
    }
}

/// The [`fingerprint`] of a model's RON text.
pub fn model_fingerprint(model: &Model) -> String {
    crate::anfis::file::to_ron(model)
        .map_or_else(|e| format!("unwritable ({e})"), |t| fingerprint(&t))
}

/// A factory from a closure, named `name` in reports.
pub fn navigator_fn<F>(name: impl Into<String>, build: F) -> Arc<dyn NavigatorFactory>
where
    F: Fn(&Checked<Preset>) -> Result<Box<dyn Navigator>, NavError> + Send + Sync + 'static,
{
    Arc::new(FnFactory {
        name: name.into(),
        build,
    })
}

struct FnFactory<F> {
    name: String,
    build: F,
}

impl<F> NavigatorFactory for FnFactory<F>
where
    F: Fn(&Checked<Preset>) -> Result<Box<dyn Navigator>, NavError> + Send + Sync,
{
    fn name(&self) -> &str {
        &self.name
    }
    fn build(&self, preset: &Checked<Preset>) -> Result<Box<dyn Navigator>, NavError> {
        (self.build)(preset)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_names_every_navigator_once() {
        assert_eq!(
            UnknownNavigator("x".into()).to_string(),
            "unknown navigator `x` (choose from: zigzag, moth, bayes, infotaxis, anfis)"
        );
        for k in NavigatorKind::ALL {
            assert_eq!(k.name().parse::<NavigatorKind>(), Ok(k));
            assert_eq!(
                k.phases()[0],
                Phase::Zigzag,
                "{k}: every search starts finding"
            );
        }
    }
}
