//! The shipped default preset and FU-ANFIS model, built into the binary (they are small), so
//! the dashboard opens on them from any folder; the files in the working directory win when
//! they are there.

use std::path::Path;

use super::error::TuiError;
use super::model::Model;
use crate::base::Checked;
use crate::experiment::Preset;

/// Where the shipped default preset is in the repository.
pub const SHIPPED_PRESET: &str = "presets/default.ron";
/// Where the shipped FU-ANFIS model is in the repository.
pub const SHIPPED_MODEL: &str = "models/fu-anfis.ron";

/// How the built-in preset is named on screen.
pub const PRESET_NAME: &str = "builtin:default.ron";
/// How the built-in model is named on screen.
pub const MODEL_NAME: &str = "builtin:fu-anfis.ron";

const PRESET_TEXT: &str = include_str!("../../presets/default.ron");
const MODEL_TEXT: &str = include_str!("../../models/fu-anfis.ron");

/// The built-in copy of `presets/default.ron`.
pub fn preset() -> Result<Checked<Preset>, TuiError> {
    Ok(Preset::parse(PRESET_TEXT, "built-in presets/default.ron")?)
}

/// The built-in copy of `models/fu-anfis.ron`.
pub fn model() -> Result<Model, TuiError> {
    Ok(crate::anfis::file::from_ron(
        MODEL_TEXT,
        Path::new("built-in models/fu-anfis.ron"),
    )?)
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_built_in_copies_are_the_shipped_files() {
        let dir = env!("CARGO_MANIFEST_DIR");
        let file = |p: &str| std::fs::read_to_string(format!("{dir}/{p}")).unwrap();
        assert_eq!(super::PRESET_TEXT, file(super::SHIPPED_PRESET));
        assert_eq!(super::MODEL_TEXT, file(super::SHIPPED_MODEL));
        assert!(super::preset().is_ok() && super::model().is_ok());
    }
}
