//! The shipped presets and models, built in (they are small): the dashboard opens on the
//! default ones from any folder, and the Python package ships them all. A name is the file's
//! stem (`paper-test2`, `fu-anfis`); the files in `presets/` and `models/` are the sources.

use std::path::PathBuf;

use super::preset::{Preset, PresetError};
use crate::anfis::{AnfisError, Model};
use crate::base::Checked;

macro_rules! shipped {
    ($dir:literal: $($name:literal),* $(,)?) => {
        [$(($name, include_str!(concat!("../../../", $dir, "/", $name, ".ron")))),*]
    };
}

/// Every shipped preset: its name and its RON text (`presets/<name>.ron`).
pub const PRESETS: [(&str, &str); 10] = shipped!("presets":
    "default",
    "fig8-moved-source",
    "paper-fig8",
    "paper-test1",
    "paper-test2",
    "paper-test3",
    "paper-test4",
    "paper-test5",
    "random-wind-zeta3",
    "random-wind-zeta5",
);

/// Every shipped model: its name and its RON text (`models/<name>.ron`).
pub const MODELS: [(&str, &str); 5] = shipped!("models":
    "ba-anfis",
    "fu-anfis",
    "fu-anfis-bc",
    "fu-anfis-general",
    "mo-anfis",
);

/// The name errors give the built-in copy of `dir/<name>.ron`.
fn label(dir: &str, name: &str) -> String {
    format!("built-in {dir}/{name}.ron")
}

/// The shipped preset `name`, checked. A name no preset has is an error naming the ones
/// there are (a missing file, as a path that names no file is).
pub fn preset(name: &str) -> Result<Checked<Preset>, PresetError> {
    let file = label("presets", name);
    match PRESETS.iter().find(|(n, _)| *n == name) {
        Some((_, text)) => Preset::parse(text, &file),
        None => Err(PresetError::Io {
            file,
            error: missing("preset", &preset_names()),
        }),
    }
}

/// The shipped model `name`. A name no model has is an error naming the ones there are.
pub fn model(name: &str) -> Result<Model, AnfisError> {
    let path = PathBuf::from(label("models", name));
    match MODELS.iter().find(|(n, _)| *n == name) {
        Some((_, text)) => crate::anfis::file::from_ron(text, &path),
        None => Err(AnfisError::Io {
            path,
            source: missing("model", &model_names()),
        }),
    }
}

fn missing(what: &str, names: &str) -> std::io::Error {
    std::io::Error::new(
        std::io::ErrorKind::NotFound,
        format!("no built-in {what} has this name (built in: {names})"),
    )
}

/// The shipped preset names, comma-separated.
pub fn preset_names() -> String {
    PRESETS.map(|(n, _)| n).join(", ")
}

/// The shipped model names, comma-separated.
pub fn model_names() -> String {
    MODELS.map(|(n, _)| n).join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every file in presets/ and models/ is built in, as it is on disk, and loads.
    #[test]
    fn the_built_in_copies_are_the_shipped_files() {
        let dir = env!("CARGO_MANIFEST_DIR");
        for (folder, names) in [
            ("presets", PRESETS.map(|(n, t)| (n, t)).to_vec()),
            ("models", MODELS.map(|(n, t)| (n, t)).to_vec()),
        ] {
            let mut on_disk: Vec<String> = std::fs::read_dir(format!("{dir}/{folder}"))
                .unwrap()
                .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .filter_map(|f| f.strip_suffix(".ron").map(str::to_string))
                .collect();
            on_disk.sort();
            let built_in: Vec<String> = names.iter().map(|(n, _)| n.to_string()).collect();
            assert_eq!(built_in, on_disk, "{folder}/");
            for (name, text) in names {
                let file = std::fs::read_to_string(format!("{dir}/{folder}/{name}.ron")).unwrap();
                assert_eq!(text, file, "{folder}/{name}.ron");
            }
        }
        for (name, _) in PRESETS {
            assert!(preset(name).is_ok(), "{name}");
        }
        for (name, _) in MODELS {
            assert!(model(name).is_ok(), "{name}");
        }
        let e = preset("nope").unwrap_err().to_string();
        assert!(
            e.contains("presets/nope.ron") && e.contains("paper-test2"),
            "{e}"
        );
        let e = model("nope").unwrap_err().to_string();
        assert!(e.contains("models/nope.ron"), "{e}");
    }
}
