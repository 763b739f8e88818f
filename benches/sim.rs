//! Simulator benchmarks: one control step on paper-test2 (U0 = (1, 0), a steady ~800 live
//! puffs) and a 200 x 120 concentration picture with about 3000 puffs (paper-test1 after
//! 300 s). Slow-wind stepping is measured by `anfis-osl bench sim --preset
//! presets/paper-test1.ron`, whose fixed duration keeps the puff count fixed too (here the
//! plume would keep growing across criterion's iterations). Run: `cargo bench --bench sim`.

use std::path::Path;

use anfis_osl::experiment::Preset;
use anfis_osl::sim::{Picture, PictureGrid, Weighting, World};
use criterion::{Criterion, criterion_group, criterion_main};

fn world(preset: &str, warmup_s: f64) -> World {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("presets")
        .join(preset);
    let p = Preset::load(&path).unwrap_or_else(|e| panic!("{e}"));
    let mut w = World::new(p.world(), 1);
    w.warm_up(warmup_s);
    w
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("sim");
    g.sample_size(30);
    let mut w = world("paper-test2.ron", 120.0);
    g.bench_function("step paper-test2", |b| b.iter(|| w.step(0.01)));
    let slow = world("paper-test1.ron", 300.0);
    let grid = PictureGrid {
        x_min: 0.0,
        x_max: 100.0,
        y_min: -50.0,
        y_max: 50.0,
        nx: 200,
        ny: 120,
    };
    let mut pic = Picture::new(grid);
    eprintln!("picture bench: {} puffs", slow.plume().len());
    g.bench_function("picture 200x120 paper-test1", |b| {
        b.iter(|| slow.picture(&mut pic, Weighting::Concentration))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
