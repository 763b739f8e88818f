//! Navigator benchmarks: a whole episode with each instructor (warm-up included), on Test 2
//! and on slow-wind Test 1 where the Bayesian back-trace is longest. Run:
//! `cargo bench --bench nav`.

use std::path::Path;

use anfis_osl::base::Checked;
use anfis_osl::experiment::{NavigatorKind, Preset, build_navigator, run_episode};
use criterion::{Criterion, criterion_group, criterion_main};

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
        for kind in [NavigatorKind::Moth, NavigatorKind::Bayes] {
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
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
