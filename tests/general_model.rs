//! `models/fu-anfis-general.ron` (docs/reproduce.md) and infotaxis at layouts they never
//! saw: a small version of docs/results.md's generalization table (random layouts x the
//! paper's Tests 1-5 winds, seeds 1-20; the model's training searches ran on seeds 1001-1300
//! in other winds).
//!
//! The goals (docs/results.md, "Random layouts") are over 50 layouts per wind; 20 give a
//! wider spread, so each bar here has some slack: the general model finds the source in at
//! least 93 of the 100 searches (the goal: 95% on average) and in at least 16 of 20 in each
//! wind (one search under the goal's 85%), and where both found it, takes at most 1.15x the
//! moth's time (the goal: 1.1x); infotaxis finds it in at least 17 of 20 in each of Tests
//! 1-4 (one search under the goal's 90%).

use std::path::Path;
use std::sync::Arc;

mod paper_common;

use anfis_osl::anfis::load_model;
use anfis_osl::experiment::with_random_layouts;
use anfis_osl::experiment::{NavigatorKind, Sweep};
use anfis_osl::nav::{Finder, InputRow};
use paper_common::paper_presets;

#[test]
fn the_general_model_searches_at_unseen_layouts_and_winds() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let model =
        load_model(&root.join("models/fu-anfis-general.ron")).unwrap_or_else(|e| panic!("{e}"));
    let inputs = InputRow::for_model(&model).unwrap_or_else(|e| panic!("{e}"));
    assert!(!inputs.names().contains(&"x") && !inputs.names().contains(&"y"));
    assert_eq!(Finder::for_model(&model), Ok(Finder::Infotaxis));

    let presets = paper_presets(1..=5);
    let presets = with_random_layouts(presets).unwrap_or_else(|(n, e)| panic!("{n}: {e}"));
    let sweep = Sweep {
        presets: presets.clone(),
        navigators: vec![
            NavigatorKind::Anfis.factory(Some(Arc::new(model))),
            NavigatorKind::Moth.factory(None),
            NavigatorKind::Infotaxis.factory(None),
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
    for (k, (preset, _)) in presets.iter().enumerate() {
        let (mut here, mut infotaxis) = (0, 0);
        for seed in 1..=20 {
            let (a, m) = (time(preset, "anfis", seed), time(preset, "moth", seed));
            here += usize::from(a.is_some());
            infotaxis += usize::from(time(preset, "infotaxis", seed).is_some());
            if let (Some(a), Some(m)) = (a, m) {
                both_anfis += a;
                both_moth += m;
            }
        }
        println!("{preset}: general {here}/20, infotaxis {infotaxis}/20 found");
        assert!(here >= 16, "{preset}: the general model found {here}/20");
        if k < 4 {
            assert!(infotaxis >= 17, "{preset}: infotaxis found {infotaxis}/20");
        }
        found += here;
    }
    let ratio = both_anfis / both_moth;
    println!("general: {found}/100 found; {ratio:.3}x the moth's time where both found it");
    assert!(found >= 93, "the general model found {found}/100");
    assert!(ratio <= 1.15, "{ratio:.3}x the moth's time");
}
