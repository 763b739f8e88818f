//! Simulator benchmarks: one control step on paper-test2 (U0 = (1, 0), a steady ~800 live
//! puffs), a 200 x 120 concentration picture with about 3000 puffs (paper-test1 after
//! 300 s), and point concentration at 300, 3000 and 20000 puffs (paper-test1's slow wind, the
//! release rate set so that 300 s of it leave that many puffs): summed over every puff, through
//! the spatial index once built (what each further robot in a shared world pays), and the
//! index's build. Slow-wind stepping is measured by `anfis-osl bench sim
//! --preset presets/paper-test1.ron`, whose fixed duration keeps the puff count fixed too (here
//! the plume would keep growing across criterion's iterations). Run: `cargo bench --bench sim`.

use std::path::Path;

use anfis_osl::base::Validate;
use anfis_osl::experiment::Preset;
use anfis_osl::sim::{Environment, Picture, PictureGrid, PlumeIndex, Point2, Weighting, World};
use criterion::{BatchSize, Criterion, criterion_group, criterion_main};

fn preset(name: &str) -> Preset {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("presets")
        .join(name);
    (*Preset::load(&path).unwrap_or_else(|e| panic!("{e}"))).clone()
}

/// One environment step from the same state, the puffs stepped by the vector step and by the
/// scalar reference, and with no puffs at all: paper-test2 (about 800 puffs) and paper-test1
/// after 300 s (slow wind, about 3000).
fn puffs(c: &mut Criterion) {
    let mut g = c.benchmark_group("puffs");
    g.sample_size(40);
    for (name, warmup_s) in [("paper-test2.ron", 120.0), ("paper-test1.ron", 300.0)] {
        let p = preset(name).check().unwrap_or_else(|e| panic!("{e}"));
        let mut env = Environment::new(p.world(), 1);
        env.warm_up(warmup_s);
        let mut bare = preset(name);
        bare.source.release_rate = 0.0;
        let bare = bare.check().unwrap_or_else(|e| panic!("{e}"));
        let mut no_puffs = Environment::new(bare.world(), 1);
        no_puffs.warm_up(warmup_s);
        eprintln!("puffs bench {name}: {} puffs", env.plume().len());
        let n = env.plume().len();
        g.bench_function(format!("{name} {n} puffs, vector"), |b| {
            b.iter_batched_ref(|| env.clone(), |e| e.advance(), BatchSize::PerIteration)
        });
        g.bench_function(format!("{name} {n} puffs, scalar reference"), |b| {
            b.iter_batched_ref(
                || env.clone(),
                |e| e.advance_scalar_reference(),
                BatchSize::PerIteration,
            )
        });
        g.bench_function(format!("{name} no puffs"), |b| {
            b.iter_batched_ref(
                || no_puffs.clone(),
                |e| e.advance(),
                BatchSize::PerIteration,
            )
        });
    }
    g.finish();
}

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
    puffs(c);
    concentration(c);
}

/// Where a searching robot reads: crosswind transects from 5 m to 70 m downwind of the source.
fn robot_points() -> Vec<Point2<f64>> {
    let mut p = Vec::new();
    for x in [25.0, 30.0, 40.0, 50.0, 60.0, 70.0, 80.0, 90.0] {
        for k in 0..8 {
            p.push(Point2::new(x, -8.0 + 16.0 * k as f64 / 7.0));
        }
    }
    p
}

fn concentration(c: &mut Criterion) {
    let mut g = c.benchmark_group("concentration");
    g.sample_size(30);
    let points = robot_points();
    for n in [300usize, 3000, 20000] {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/paper-test1.ron");
        let mut p = (*Preset::load(&path).unwrap_or_else(|e| panic!("{e}"))).clone();
        p.source.release_rate = n as f64 / 300.0;
        p.plume.max_puffs = n;
        let p = p.check().unwrap_or_else(|e| panic!("{e}"));
        let mut w = World::new(p.world(), 1);
        w.warm_up(300.0);
        let plume = w.plume();
        eprintln!("concentration bench: {} puffs", plume.len());
        let sum = |f: &dyn Fn(&Point2<f64>) -> f64| points.iter().map(f).sum::<f64>();
        g.bench_function(format!("{n} puffs, 64 points, direct"), |b| {
            b.iter(|| sum(&|q| plume.concentration_direct(q)))
        });
        let index = PlumeIndex::new(plume);
        g.bench_function(format!("{n} puffs, 64 points, indexed"), |b| {
            b.iter(|| sum(&|q| index.concentration_at(plume, q)))
        });
        g.bench_function(format!("{n} puffs, index build"), |b| {
            b.iter(|| PlumeIndex::new(plume))
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
