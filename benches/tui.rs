//! Dashboard benchmarks: one whole frame at 200 x 60 into ratatui's TestBackend with about
//! 3000 puffs (paper-test1 after a 300 s warm-up), for each marker; and a key press handled
//! and drawn (the loop's work between a key arriving and the screen changing, less the
//! terminal's own write); the frame with a model and a training run in their panels; and the
//! same at 80 x 24, the SSH size; and the dashboard's statistics counting an episode with
//! none and with 9,900 counted before it. Run: `cargo bench --bench tui`.

use std::path::Path;
use std::time::{Duration, Instant};

use anfis_osl::anfis::{EpochReport, MfKind, Model};
use anfis_osl::base::Validate;
use anfis_osl::experiment::{EpisodeRecord, Summaries};
use anfis_osl::experiment::{EpisodeResult, Outcome, Preset};
use anfis_osl::tui::{Headless, Marker};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};

fn dashboard(marker: Marker) -> Headless {
    sized(marker, 200, 60)
}

fn sized(marker: Marker, w: u16, h: u16) -> Headless {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/paper-test1.ron");
    let mut p = Preset::load(&path)
        .unwrap_or_else(|e| panic!("{e}"))
        .into_inner();
    p.episode.warmup_s = 300.0;
    let p = p.check().unwrap_or_else(|e| panic!("{e}"));
    let mut d = Headless::new(p, w, h, marker, true).unwrap_or_else(|e| panic!("{e}"));
    d.advance(300);
    d
}

fn model() -> Model {
    let names: Vec<String> = anfis_osl::nav::InputRow::PAPER
        .names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let ranges = [
        [-0.5, 1.5],
        [-1.0, 1.0],
        [0.0, 20.0],
        [0.0, 100.0],
        [-50.0, 50.0],
        [-3.2, 3.2],
    ];
    Model::grid(
        &names,
        &ranges,
        &[2; 6],
        MfKind::Gauss,
        "psi_c",
        [-3.2, 3.2],
    )
    .unwrap_or_else(|e| panic!("{e}"))
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("tui");
    g.sample_size(50);
    for (name, marker) in [
        ("braille", Marker::Braille),
        ("halfblock", Marker::HalfBlock),
        ("block", Marker::Block),
    ] {
        let mut d = dashboard(marker);
        eprintln!("frame bench: {} puffs", d.puffs());
        g.bench_function(format!("frame 200x60 paper-test1 {name}"), |b| {
            b.iter(|| d.draw().unwrap_or_else(|e| panic!("{e}")))
        });
    }
    // The same frame with a 6-input, 64-rule model in the MF panel and 50 epochs of curves.
    let history = || {
        (1..=50)
            .map(|e| EpochReport {
                epoch: e,
                epochs: 50,
                rmse_train: 0.5 / e as f64,
                rmse_check: Some(0.6 / e as f64),
                step: 0.01,
                seconds: 0.03,
            })
            .collect()
    };
    let mut full = dashboard(Marker::Braille);
    full.set_model(model());
    full.show_training(history(), true);
    g.bench_function(
        "frame 200x60 paper-test1 braille, model and training",
        |b| b.iter(|| full.draw().unwrap_or_else(|e| panic!("{e}"))),
    );
    let mut small = sized(Marker::Braille, 80, 24);
    small.set_model(model());
    small.show_training(history(), true);
    g.bench_function("frame 80x24 paper-test1 braille, model and training", |b| {
        b.iter(|| small.draw().unwrap_or_else(|e| panic!("{e}")))
    });
    g.bench_function("key to frame 80x24 (help toggle)", |b| {
        b.iter(|| {
            small.press("?").unwrap_or_else(|e| panic!("{e}"));
            small.draw().unwrap_or_else(|e| panic!("{e}"));
        })
    });
    let mut d = dashboard(Marker::Braille);
    g.bench_function("key to frame 200x60 (help toggle)", |b| {
        b.iter(|| {
            d.press("?").unwrap_or_else(|e| panic!("{e}"));
            d.draw().unwrap_or_else(|e| panic!("{e}"));
        })
    });
    g.finish();
}

/// Episode `i` of a dashboard session: three (preset, navigator) groups, four in five found
/// the source, at times spread over 10-290 s in 0.1 s steps, one in twenty a wrong declaration.
fn episode(i: usize) -> EpisodeRecord {
    let success = !i.is_multiple_of(5);
    let outcome = match (success, i % 20) {
        (true, _) => Outcome::Found,
        (false, 0) => Outcome::WrongDeclaration,
        (false, _) => Outcome::TimeLimit,
    };
    let navigator = ["moth", "bayes", "anfis:fu-anfis.ron"][i % 3].to_string();
    EpisodeRecord {
        preset: "default.ron".to_string(),
        navigator: navigator.clone(),
        start_x: 60.0,
        start_y: -40.0,
        result: EpisodeResult {
            navigator,
            seed: i as u64,
            success,
            outcome,
            time_s: ((i * 7919) % 2800 + 100) as f64 * 0.1,
            first_detection_s: Some(5.0),
            path_length_m: 100.0,
            final_x: 20.0,
            final_y: 0.0,
            steps: 1000,
            trace: Vec::new(),
        },
    }
}

/// The dashboard counts each ended episode once into its statistics (`Summaries::add`, what
/// its `Stats::push` calls): 100 episodes counted after none (the first 100 of 10,000) and
/// after 9,900 (the last 100), per episode side by side.
fn stats(c: &mut Criterion) {
    let records: Vec<EpisodeRecord> = (0..10_000).map(episode).collect();
    let mut g = c.benchmark_group("tui stats");
    g.throughput(Throughput::Elements(100));
    for (name, before) in [("first 100 of 10000", 0), ("last 100 of 10000", 9_900)] {
        let mut counted = Summaries::default();
        for r in &records[..before] {
            counted.add(r);
        }
        let batch = &records[before..before + 100];
        g.bench_function(format!("count an episode, {name}"), |b| {
            b.iter_custom(|iters| {
                let mut total = Duration::ZERO;
                for _ in 0..iters {
                    let mut table = counted.clone();
                    let t = Instant::now();
                    for r in batch {
                        table.add(r);
                    }
                    total += t.elapsed();
                    std::hint::black_box(&table);
                }
                total
            })
        });
    }
    // What the next frame then pays once: every group's row made from the counts.
    let mut all = Summaries::default();
    for r in &records {
        all.add(r);
    }
    g.throughput(Throughput::Elements(1));
    g.bench_function("rows of 10000 episodes", |b| b.iter(|| all.rows()));
    g.finish();
}

criterion_group!(benches, bench, stats);
criterion_main!(benches);
