//! Dashboard benchmarks: one whole frame at 200 x 60 into ratatui's TestBackend with about
//! 3000 puffs (paper-test1 after a 300 s warm-up), for each marker; and a key press handled
//! and drawn (the loop's work between a key arriving and the screen changing, less the
//! terminal's own write); and the frame with a model and a training run in their panels.
//! Run: `cargo bench --bench tui`.

use std::path::Path;

use anfis_osl::anfis::{MfKind, Model};
use anfis_osl::experiment::Preset;
use anfis_osl::tui::app::{App, TrainStatus, Training};
use anfis_osl::tui::input::handle_key;
use anfis_osl::tui::keymap::{Key, Keymap};
use anfis_osl::tui::train::EpochInfo;
use anfis_osl::tui::{Marker, Theme, Ui};
use criterion::{Criterion, criterion_group, criterion_main};
use ratatui::Terminal;
use ratatui::backend::TestBackend;

fn app() -> App {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/paper-test1.ron");
    let mut p = Preset::load(&path).unwrap_or_else(|e| panic!("{e}"));
    p.episode.warmup_s = 300.0;
    let mut a = App::new(p, &path, Keymap::default()).unwrap_or_else(|e| panic!("{e}"));
    a.advance(300);
    a.paused = true;
    a
}

fn model() -> Model {
    let names: Vec<String> = ["u_x", "u_y", "rho", "x", "y", "psi"]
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
    let mut a = app();
    eprintln!("frame bench: {} puffs", a.episode.world().plume().len());
    for (name, marker) in [
        ("braille", Marker::Braille),
        ("halfblock", Marker::HalfBlock),
        ("block", Marker::Block),
    ] {
        let mut term = Terminal::new(TestBackend::new(200, 60)).unwrap_or_else(|e| panic!("{e}"));
        let mut ui = Ui::new(Theme::new(true), marker);
        g.bench_function(format!("frame 200x60 paper-test1 {name}"), |b| {
            b.iter(|| {
                term.draw(|f| ui.draw(f, &a))
                    .unwrap_or_else(|e| panic!("{e}"));
            })
        });
    }
    // The same frame with a 6-input, 64-rule model in the MF panel and 50 epochs of curves.
    let mut full = app();
    full.set_model(model());
    full.training = Some(Training {
        history: (1..=50)
            .map(|e| EpochInfo {
                epoch: e,
                epochs: 50,
                rmse_train: 0.5 / e as f64,
                rmse_check: Some(0.6 / e as f64),
                step: 0.01,
                seconds: e as f64 * 0.03,
            })
            .collect(),
        status: TrainStatus::Done,
        elapsed_s: 1.5,
    });
    let mut term = Terminal::new(TestBackend::new(200, 60)).unwrap_or_else(|e| panic!("{e}"));
    let mut ui = Ui::new(Theme::new(true), Marker::Braille);
    g.bench_function(
        "frame 200x60 paper-test1 braille, model and training",
        |b| {
            b.iter(|| {
                term.draw(|f| ui.draw(f, &full))
                    .unwrap_or_else(|e| panic!("{e}"));
            })
        },
    );
    let mut term = Terminal::new(TestBackend::new(200, 60)).unwrap_or_else(|e| panic!("{e}"));
    let mut ui = Ui::new(Theme::new(true), Marker::Braille);
    g.bench_function("key to frame 200x60 (help toggle)", |b| {
        b.iter(|| {
            handle_key(&mut a, Key::ch('?'));
            term.draw(|f| ui.draw(f, &a))
                .unwrap_or_else(|e| panic!("{e}"));
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
