//! The paper's Table III presets, for the tests that evaluate the shipped models.

use std::ops::RangeInclusive;
use std::path::Path;

use anfis_osl::base::Checked;
use anfis_osl::experiment::Preset;

/// `presets/paper-test{k}.ron` for each k in `tests`, each named `paper-test{k}`.
pub fn paper_presets(tests: RangeInclusive<u32>) -> Vec<(String, Checked<Preset>)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    tests
        .map(|k| {
            let name = format!("paper-test{k}");
            let p = Preset::load(&root.join(format!("presets/{name}.ron")))
                .unwrap_or_else(|e| panic!("{e}"));
            (name, p)
        })
        .collect()
}
