//! The shipped default preset and FU-ANFIS model the dashboard opens on from any folder (the
//! built-in copies of [`crate::experiment::builtin`]); the files in the working directory win
//! when they are there.

use super::error::TuiError;
use super::model::Model;
use crate::base::Checked;
use crate::experiment::{Preset, builtin};

/// Where the shipped default preset is in the repository.
pub const SHIPPED_PRESET: &str = "presets/default.ron";
/// Where the shipped FU-ANFIS model is in the repository.
pub const SHIPPED_MODEL: &str = "models/fu-anfis.ron";

/// How the built-in preset is named on screen.
pub const PRESET_NAME: &str = "builtin:default.ron";
/// How the built-in model is named on screen.
pub const MODEL_NAME: &str = "builtin:fu-anfis.ron";

/// The built-in copy of `presets/default.ron`.
pub fn preset() -> Result<Checked<Preset>, TuiError> {
    Ok(builtin::preset("default")?)
}

/// The built-in copy of `models/fu-anfis.ron`.
pub fn model() -> Result<Model, TuiError> {
    builtin::model("fu-anfis").map_err(TuiError::Anfis)
}

/// How names of the built-in copies begin on screen and in the `o` and `l` prompts.
pub const PREFIX: &str = "builtin:";

/// The shipped name in `builtin:NAME` or `builtin:NAME.ron` (as the title shows it); `None`
/// for a path.
pub fn name_in(text: &std::path::Path) -> Option<String> {
    let rest = text.to_str()?.strip_prefix(PREFIX)?;
    Some(rest.strip_suffix(".ron").unwrap_or(rest).to_string())
}

/// The built-in copy of the shipped preset `name` (`builtin:paper-test2.ron`); an unknown
/// name lists the built-in ones.
pub fn preset_named(name: &str) -> Result<Checked<Preset>, TuiError> {
    Ok(builtin::preset(name)?)
}

/// The built-in copy of the shipped model `name`; an unknown name lists the built-in ones.
pub fn model_named(name: &str) -> Result<Model, TuiError> {
    builtin::model(name).map_err(TuiError::Anfis)
}
