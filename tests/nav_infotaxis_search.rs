//! Infotaxis finds the source: a small version of the goal (>= 90% in the paper's
//! Tests and at unseen source positions), over a few seeds of the shipped presets. Not timed:
//! its cost is `cargo bench --bench nav`.

use std::path::Path;

use anfis_osl::experiment::with_random_layouts;
use anfis_osl::experiment::{NavigatorKind, Preset, Sweep};

fn preset(name: &str) -> (String, anfis_osl::base::Checked<Preset>) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("presets")
        .join(format!("{name}.ron"));
    (
        name.to_string(),
        Preset::load(&path).expect("a shipped preset"),
    )
}

fn successes(presets: Vec<(String, anfis_osl::base::Checked<Preset>)>, seeds: u64) -> usize {
    let sweep = Sweep {
        presets,
        navigators: vec![NavigatorKind::Infotaxis.factory(None)],
        starts: Vec::new(),
        seeds: (1..=seeds).collect(),
    };
    let records = sweep.run(&|| {}).expect("the sweep runs");
    records.iter().filter(|r| r.result.success).count()
}

#[test]
fn infotaxis_finds_the_source_in_the_papers_tests_and_at_random_layouts() {
    // Measured with zigzag_max_s = 120 s (the default) by
    //   anfis-osl eval --preset presets/paper-test2.ron --preset presets/paper-test4.ron \
    //     --navigator infotaxis --seeds 10
    // 10 of 10 in Test 2, 9 of 10 in Test 4; the slack allows a change of the simulator's
    // random streams, not a navigator that stopped searching.
    let found = successes(vec![preset("paper-test2"), preset("paper-test4")], 10);
    assert!(
        found >= 15,
        "{found} of 20 searches found the source (measured 19)"
    );
    // Unseen sources: `eval --preset presets/paper-test3.ron --navigator infotaxis --seeds 10
    // --random-layout` found 9 of 10.
    let layouts = with_random_layouts(vec![preset("paper-test3")]).expect("the default layout");
    let found = successes(layouts, 10);
    assert!(
        found >= 7,
        "{found} of 10 random layouts found (measured 9)"
    );
}
