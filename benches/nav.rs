//! Navigator benchmarks: a whole episode with each instructor and infotaxis (warm-up
//! included), on Test 2 and on slow-wind Test 1 where the Bayesian back-trace is longest; and
//! one infotaxis decision on the default 100 x 100 belief (the update, and the expected
//! entropy of each candidate heading). Run: `cargo bench --bench nav`.

use std::hint::black_box;
use std::path::Path;

use anfis_osl::base::Checked;
use anfis_osl::experiment::{NavigatorKind, Preset, build_navigator, run_episode};
use anfis_osl::nav::{Belief, InfotaxisParams, PlumeLikelihood};
use anfis_osl::sim::{Area, Point2};
use criterion::{Criterion, criterion_group, criterion_main};
use nalgebra::Vector2;

fn preset(name: &str) -> Checked<Preset> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("presets")
        .join(name);
    Preset::load(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("episode");
    g.sample_size(10);
    for (file, seed) in [("paper-test2.ron", 2), ("paper-test1.ron", 9)] {
        let p = preset(file);
        for kind in [
            NavigatorKind::Moth,
            NavigatorKind::Bayes,
            NavigatorKind::Infotaxis,
        ] {
            let r = run_episode(
                &p,
                build_navigator(kind, &p, None).expect("instructor"),
                seed,
                false,
            );
            eprintln!(
                "{file} {kind} seed {seed}: {:.1} s simulated, success {}",
                r.time_s, r.success
            );
            g.bench_function(format!("{kind} {file} seed {seed}"), |b| {
                b.iter(|| {
                    run_episode(
                        &p,
                        build_navigator(kind, &p, None).expect("instructor"),
                        seed,
                        false,
                    )
                })
            });
        }
    }
    // The general model: the infotaxis finder watches every step, so it costs about what
    // infotaxis does.
    let general = std::sync::Arc::new(
        anfis_osl::anfis::load_model(
            &Path::new(env!("CARGO_MANIFEST_DIR")).join("models/fu-anfis-general.ron"),
        )
        .unwrap_or_else(|e| panic!("{e}")),
    );
    for (file, seed) in [("paper-test2.ron", 2), ("paper-test1.ron", 9)] {
        let p = preset(file);
        let nav = || {
            build_navigator(NavigatorKind::Anfis, &p, Some(&general)).expect("the general model")
        };
        let r = run_episode(&p, nav(), seed, false);
        eprintln!(
            "{file} fu-anfis-general seed {seed}: {:.1} s simulated, success {}",
            r.time_s, r.success
        );
        g.bench_function(format!("fu-anfis-general {file} seed {seed}"), |b| {
            b.iter(|| run_episode(&p, nav(), seed, false))
        });
    }
    g.finish();
}

/// One decision of infotaxis with the default parameters, on a belief that has seen a few
/// windows in a Test 2 wind (1 m/s along +x).
fn decision(c: &mut Criterion) {
    let p = InfotaxisParams::default();
    let lik = PlumeLikelihood {
        along: Vector2::new(1.0, 0.0),
        hits_m: PlumeLikelihood::hits(p.rate_hz, 1.0, p.reach_m, p.decide_every_s),
        eps: p.eps,
        near_m: p.near_m,
        spread_m: p.spread_m,
        meander: 0.2,
        evidence: p.evidence,
    };
    let mut b = Belief::uniform(&Area::default(), p.cell_m);
    for (k, detected) in [true, false, true, true, false].into_iter().enumerate() {
        b.update(&Point2::new(60.0 - k as f64, 0.5), &lik, detected, p.mix);
    }
    let robot = Point2::new(55.0, 0.0);
    let mut g = c.benchmark_group("infotaxis decision");
    g.bench_function("update 100x100", |bench| {
        bench.iter(|| {
            let mut b = b.clone();
            b.update(black_box(&robot), &lik, true, p.mix);
            b
        })
    });
    // The decision's path (the candidates' shared sums in one pass over the belief, then
    // each one's cone in batches), and beside it the same one candidate at a time and the
    // straightforward loop (all equal to the bit).
    let points: Vec<Point2<f64>> = (0..p.headings)
        .map(|i| {
            let h = i as f64 * std::f64::consts::TAU / p.headings as f64;
            robot + Vector2::new(h.cos(), h.sin()) * p.lookahead_m
        })
        .collect();
    let cap = p.capture_radius_m;
    type Pass = fn(&Belief, &[Point2<f64>], &PlumeLikelihood, f64) -> f64;
    let passes: [(&str, Pass); 3] = [
        ("", |b, qs, lik, cap| {
            b.expected_entropies(qs, lik, cap)
                .into_iter()
                .fold(f64::INFINITY, f64::min)
        }),
        (" (one by one)", |b, qs, lik, cap| {
            qs.iter()
                .map(|q| b.expected_entropy(q, lik, cap))
                .fold(f64::INFINITY, f64::min)
        }),
        (" (reference loop)", |b, qs, lik, cap| {
            qs.iter()
                .map(|q| b.outcomes_reference(q, lik, cap).expected_entropy())
                .fold(f64::INFINITY, f64::min)
        }),
    ];
    for (name, pass) in passes {
        g.bench_function(
            format!("prepare + {} candidates 100x100{name}", p.headings),
            |bench| {
                let mut b = b.clone();
                bench.iter(|| {
                    b.prepare();
                    pass(&b, black_box(&points), &lik, cap)
                })
            },
        );
    }
    g.finish();
}

criterion_group!(benches, bench, decision);
criterion_main!(benches);
