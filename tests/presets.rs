//! Presets: every shipped one loads and steps; bad ones give located errors; seeds decide all.

use std::path::Path;

use anfis_osl::base::Validate;
use anfis_osl::experiment::{NavigatorKind, Preset, build_navigator, run_episode};
use anfis_osl::sim::{Point2, World};

fn shipped() -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(Path::new(env!("CARGO_MANIFEST_DIR")).join("presets"))
        .expect("presets folder")
        .map(|e| e.expect("entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "ron"))
        .collect();
    v.sort();
    v
}

#[test]
fn every_shipped_preset_loads_and_steps() {
    let presets = shipped();
    for name in [
        "default",
        "paper-fig8",
        "paper-test1",
        "paper-test2",
        "paper-test3",
        "paper-test4",
        "paper-test5",
    ] {
        assert!(
            presets
                .iter()
                .any(|p| p.file_stem().is_some_and(|s| s == name)),
            "{name}.ron is shipped"
        );
    }
    for path in presets {
        let p = Preset::load(&path).unwrap_or_else(|e| panic!("{e}"));
        let mut w = World::new(p.world(), 1);
        for _ in 0..200 {
            w.step(0.1);
            let r = w.sense();
            assert!(
                r.rho.is_finite() && r.wind_speed().is_finite() && r.position.x.is_finite(),
                "{}: {r:?}",
                path.display()
            );
        }
        assert!(!w.plume().is_empty(), "{}: puffs released", path.display());
    }
}

#[test]
fn shipped_presets_name_every_field() {
    // A preset written out in full must parse back to the shipped file's values, and the
    // shipped file must mention every top-level section.
    for path in shipped() {
        let text = std::fs::read_to_string(&path).expect("readable");
        for section in [
            "area:", "source:", "wind:", "noise:", "plume:", "robot:", "sensor:", "episode:",
            "zigzag:",
        ] {
            assert!(text.contains(section), "{} names {section}", path.display());
        }
        let p = Preset::load(&path).expect("loads");
        let again = Preset::parse(&p.to_ron(), "round-trip").expect("round trip parses");
        assert_eq!(p, again);
    }
}

fn error_of(src: &str) -> String {
    match Preset::parse(src, "bad.ron") {
        Ok(_) => panic!("accepted a bad preset: {src}"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn bad_presets_give_located_errors() {
    let e = error_of("(\n  wind: (k_x: 10.0 k_y: 3.0),\n)");
    assert!(e.starts_with("bad.ron:2:"), "syntax error located: {e}");

    let e = error_of("(\n  wind: (\n    kx: 10.0,\n  ),\n)");
    assert!(
        e.starts_with("bad.ron:3:") && e.contains("kx"),
        "unknown field named: {e}"
    );

    let e = error_of("(\n  noise: (zeta: \"three\"),\n)");
    assert!(
        e.starts_with("bad.ron:2:") && e.contains("noise.zeta"),
        "type error names the field: {e}"
    );

    let e = error_of("(\n  wind: (\n    k_x: -1.0,\n  ),\n)");
    assert!(
        e.contains("bad.ron:3:5: field `wind.k_x`") && e.contains(">= 0"),
        "range error located: {e}"
    );

    let e = error_of("(plume: (sigma: NaN))");
    assert!(
        e.contains("bad.ron:1:10: field `plume.sigma`") && e.contains("finite"),
        "NaN refused: {e}"
    );

    let e = error_of("(robot: (start: (150.0, 0.0)))");
    assert!(
        e.contains("field `robot.start`") && e.contains("outside the area"),
        "{e}"
    );

    let e = error_of("(episode: (dt: 0.0), zigzag: (theta_deg: 120.0))");
    assert!(
        e.contains("episode.dt") && e.contains("zigzag.theta_deg"),
        "all errors listed: {e}"
    );

    let e = error_of("(area: (x_max: -10.0))");
    assert!(
        e.contains("field `area.x_max`") && e.contains("bad.ron:1:"),
        "{e}"
    );

    let e = Preset::load(Path::new("no/such/preset.ron"))
        .expect_err("missing file")
        .to_string();
    assert!(e.contains("no/such/preset.ron"), "{e}");
}

#[test]
fn same_seed_same_trace_other_seed_other_trace() {
    let p = Preset::default()
        .check()
        .expect("the default preset is valid");
    let run = |seed| {
        let nav = build_navigator(NavigatorKind::Zigzag, &p, None).expect("zigzag");
        run_episode(&p, nav, seed, true)
    };
    let (a, b, c) = (run(4), run(4), run(5));
    assert!(a.trace.len() > 100);
    assert_eq!(a, b, "same seed, identical result and trace");
    assert_ne!(a.trace, c.trace, "another seed, another trace");
}

#[test]
fn plume_does_not_depend_on_the_robot() {
    let p = Preset::default()
        .check()
        .expect("the default preset is valid");
    let mut w1 = World::new(p.world(), 9);
    let mut w2 = World::new(p.world(), 9);
    for k in 0..500 {
        w1.step(0.0);
        w2.step(if k % 7 == 0 { 1.0 } else { -0.3 });
    }
    let puffs = |w: &World| w.plume().puffs().collect::<Vec<_>>();
    assert_eq!(puffs(&w1), puffs(&w2));
    let at = Point2::new(33.0, 7.0);
    assert_eq!(w1.wind().at(&at), w2.wind().at(&at));
}

#[test]
fn values_that_would_make_the_work_unbounded_are_refused() {
    for (src, field) in [
        ("(wind: (k_x: 1e9))", "wind.k_x"),
        ("(wind: (u0: (1e7, 0.0)))", "wind.u0"),
        ("(episode: (warmup_s: 1e12))", "episode.warmup_s"),
        (
            "(episode: (success_radius_m: 1e300))",
            "episode.success_radius_m",
        ),
        ("(robot: (speed: 1.8e19))", "robot.speed"),
        ("(plume: (q: 1e300))", "plume.q"),
        ("(source: (release_rate: 1e9))", "source.release_rate"),
    ] {
        let e = error_of(src);
        assert!(
            e.contains(&format!("field `{field}`")) && e.contains("must be at most"),
            "{src}: {e}"
        );
    }
    // Each value in range, but together an episode would take hours: refused by its cost.
    let e = error_of("(wind: (k_x: 1000.0, k_y: 1000.0, nodes: (1000, 1000)))");
    assert!(
        e.contains("field `episode`") && e.contains("wind-grid updates"),
        "{e}"
    );
    let e = error_of("(episode: (time_limit_s: 900000.0), plume: (max_puffs: 1000000))");
    assert!(e.contains("puff updates"), "{e}");
    let e =
        error_of("(area: (x_max: 10000.0, y_min: -5000.0, y_max: 5000.0), bayes: (cell_m: 0.1))");
    assert!(
        e.contains("field `bayes.cell_m`") && e.contains("cells"),
        "{e}"
    );
}

#[test]
fn the_infotaxis_section_is_bounded_and_its_cost_checked_before_a_search() {
    for (src, field, what) in [
        (
            "(infotaxis: (headings: 0))",
            "infotaxis.headings",
            "must be 1 to",
        ),
        (
            "(infotaxis: (headings: 65))",
            "infotaxis.headings",
            "must be 1 to",
        ),
        ("(infotaxis: (cell_m: 0.01))", "infotaxis.cell_m", ">= 0.1"),
        (
            "(infotaxis: (cell_m: 1e5))",
            "infotaxis.cell_m",
            "must be at most",
        ),
        (
            "(infotaxis: (decide_every_s: 0.0))",
            "infotaxis.decide_every_s",
            "> 0",
        ),
        (
            "(infotaxis: (decide_every_s: 1e9))",
            "infotaxis.decide_every_s",
            "must be at most",
        ),
        ("(infotaxis: (eps: 1.0))", "infotaxis.eps", "(0, 1)"),
        (
            "(infotaxis: (evidence: 1.5))",
            "infotaxis.evidence",
            "(0, 1]",
        ),
        ("(infotaxis: (mix: 1.0))", "infotaxis.mix", "[0, 1)"),
        (
            "(infotaxis: (lookahead_m: 1e300))",
            "infotaxis.lookahead_m",
            "must be at most",
        ),
        (
            "(infotaxis: (wind_window_s: 1e7))",
            "infotaxis.wind_window_s",
            "must be at most",
        ),
        (
            "(infotaxis: (zigzag_max_s: -1.0))",
            "infotaxis.zigzag_max_s",
            ">= 0",
        ),
        ("(infotaxis: (unknown: 1.0))", "infotaxis", "unknown"),
    ] {
        let e = error_of(src);
        assert!(
            e.contains(&format!("`{field}")) && e.contains(what),
            "{src}: {e}"
        );
    }
    // Too many cells for the area: refused by their count, before any work.
    let e = error_of(
        "(area: (x_max: 10000.0, y_min: -5000.0, y_max: 5000.0), infotaxis: (cell_m: 1.0))",
    );
    assert!(
        e.contains("field `infotaxis.cell_m`") && e.contains("cells"),
        "{e}"
    );
    // Cells and headings in range, but a long search deciding often would take hours.
    let e = error_of(
        "(episode: (time_limit_s: 100000.0), infotaxis: (cell_m: 0.5, headings: 64, decide_every_s: 0.1))",
    );
    assert!(
        e.contains("field `infotaxis`") && e.contains("belief cells"),
        "{e}"
    );
    // The defaults cost well under the bound on every shipped preset.
    for path in shipped() {
        let p = Preset::load(&path).expect("a shipped preset loads");
        let t = p.episode.time_limit_s;
        assert!(p.infotaxis.work(&p.area, t, p.episode.dt) < 1e9, "{path:?}");
    }
}
