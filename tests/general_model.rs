//! `models/fu-anfis-general.ron` (docs/reproduce.md) at layouts it never saw: a small version
//! of docs/results.md's generalization table (random layouts x the paper's Tests 1-5 winds,
//! seeds 1-20; the training searches ran on seeds 1001-1150 with other winds).
//!
//! The goal (at least 95% success on average over 50 layouts per wind, none below
//! 85%, no slower than 1.1x the faster instructor) is not reached yet (docs/results.md says by
//! how much); this test guards the level the model does reach, so that a change that loses it
//! fails: over these 100 searches at least 90% found, at least 80% in each wind, and on the
//! searches both found, no slower than 1.25x the moth in total.

use std::path::Path;
use std::sync::Arc;

use anfis_osl::anfis::load_model;
use anfis_osl::base::Checked;
use anfis_osl::experiment::layout::with_random_layouts;
use anfis_osl::experiment::{NavigatorKind, Preset, Sweep};
use anfis_osl::nav::{Finder, InputRow};

#[test]
fn the_general_model_searches_at_unseen_layouts_and_winds() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let model =
        load_model(&root.join("models/fu-anfis-general.ron")).unwrap_or_else(|e| panic!("{e}"));
    let inputs = InputRow::for_model(&model).unwrap_or_else(|e| panic!("{e}"));
    assert!(!inputs.names().contains(&"x") && !inputs.names().contains(&"y"));
    assert_eq!(Finder::for_model(&model), Ok(Finder::Infotaxis));

    let presets: Vec<(String, Checked<Preset>)> = (1..=5)
        .map(|k| {
            let name = format!("paper-test{k}");
            let p = Preset::load(&root.join(format!("presets/{name}.ron")))
                .unwrap_or_else(|e| panic!("{e}"));
            (name, p)
        })
        .collect();
    let presets = with_random_layouts(presets).unwrap_or_else(|(n, e)| panic!("{n}: {e}"));
    let sweep = Sweep {
        presets: presets.clone(),
        navigators: vec![
            NavigatorKind::Anfis.factory(Some(Arc::new(model))),
            NavigatorKind::Moth.factory(None),
        ],
        starts: Vec::new(),
        seeds: (1..=20).collect(),
    };
    let records = sweep.run(&|| {}).unwrap_or_else(|e| panic!("{e}"));
    let time = |preset: &str, nav: &str, seed: u64| -> Option<f64> {
        let r = records
            .iter()
            .find(|r| r.preset == preset && r.navigator == nav && r.result.seed == seed)
            .unwrap_or_else(|| panic!("{preset} {nav} {seed} missing"));
        r.result.success.then_some(r.result.time_s)
    };
    let (mut found, mut both_anfis, mut both_moth) = (0, 0.0, 0.0);
    for (preset, _) in &presets {
        let mut here = 0;
        for seed in 1..=20 {
            let (a, m) = (time(preset, "anfis", seed), time(preset, "moth", seed));
            here += usize::from(a.is_some());
            if let (Some(a), Some(m)) = (a, m) {
                both_anfis += a;
                both_moth += m;
            }
        }
        println!("{preset}: {here}/20 found");
        assert!(here >= 16, "{preset}: found the source in {here}/20");
        found += here;
    }
    let ratio = both_anfis / both_moth;
    println!("{found}/100 found; {ratio:.2}x the moth's time where both found it");
    assert!(found >= 90, "found the source in {found}/100");
    assert!(ratio <= 1.25, "{ratio:.2}x the moth's time");
}
