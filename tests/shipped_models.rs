//! The shipped models load, take the six OSL inputs and are what reproduce.md says.

use std::path::Path;

mod paper_common;

use anfis_osl::anfis::load_model;
use anfis_osl::nav::InputRow;

#[test]
fn shipped_models_are_64_rule_osl_models_trained_500_epochs() {
    for name in ["mo-anfis", "ba-anfis", "fu-anfis-bc", "fu-anfis"] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("models")
            .join(format!("{name}.ron"));
        let m = load_model(&path).unwrap_or_else(|e| panic!("{e}"));
        InputRow::PAPER
            .check_model(&m)
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(m.n_rules(), 64, "{name}");
        assert_eq!(m.mf_counts(), vec![2; 6], "{name}");
        let t = m.training.as_ref().expect("training metadata");
        assert_eq!(t.epochs_run, 500, "{name}");
        assert_eq!(t.rmse_train.len(), 500, "{name}");
        let y = m
            .eval(&[1.0, 0.0, 1.0, 40.0, -5.0, 3.0])
            .expect("evaluates");
        assert!(y.is_finite());
    }
}

/// Issue 5's bar, over the seeds docs/results.md reports (1-50, disjoint from the training
/// data's seeds 1001-1020 and 2001-2020): FU-ANFIS, both the paper's recipe and the DAgger
/// round, finds the source in at least 90% of the searches of Tests 1-4, with a mean search
/// time no worse than the slower instructor's.
#[test]
fn fu_anfis_meets_the_papers_bar_in_tests_1_to_4() {
    use anfis_osl::experiment::{NavigatorKind, Sweep};
    use anfis_osl::experiment::{Summary, summarize};
    use paper_common::paper_presets;
    use std::sync::Arc;

    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let presets = paper_presets(1..=4);
    let run = |navigators: Vec<NavigatorKind>, model: Option<Arc<anfis_osl::anfis::Model>>| {
        let sweep = Sweep {
            presets: presets.clone(),
            navigators: navigators
                .iter()
                .map(|k| k.factory(model.clone()))
                .collect(),
            starts: Vec::new(),
            seeds: (1..=50).collect(),
        };
        let records = sweep.run(&|| {}).unwrap_or_else(|e| panic!("{e}"));
        summarize(&records)
    };
    let find = |summary: &[Summary], preset: &str, nav: &str| -> Summary {
        summary
            .iter()
            .find(|s| s.preset == preset && s.navigator == nav)
            .cloned()
            .unwrap_or_else(|| panic!("{preset} {nav} missing"))
    };
    // The instructors once, then each model over the same seeds.
    let instructors = run(vec![NavigatorKind::Moth, NavigatorKind::Bayes], None);
    for name in ["fu-anfis-bc", "fu-anfis"] {
        let model =
            load_model(&root.join(format!("models/{name}.ron"))).unwrap_or_else(|e| panic!("{e}"));
        let summary = run(vec![NavigatorKind::Anfis], Some(Arc::new(model)));
        for (preset, _) in &presets {
            let fu = find(&summary, preset, "anfis");
            let slower = ["moth", "bayes"]
                .iter()
                .filter_map(|n| find(&instructors, preset, n).mean_time_s)
                .fold(0.0f64, f64::max);
            let fu_time = fu.mean_time_s.unwrap_or(f64::INFINITY);
            println!(
                "{name}, {preset}: {}/{} in {fu_time:.1} s; slower instructor {slower:.1} s",
                fu.successes, fu.episodes
            );
            assert!(
                fu.success_rate >= 0.9,
                "{name}, {preset}: found the source in {}/{}",
                fu.successes,
                fu.episodes
            );
            assert!(
                fu_time <= slower,
                "{name}, {preset}: took {fu_time:.1} s, the slower instructor {slower:.1} s"
            );
        }
    }
}
