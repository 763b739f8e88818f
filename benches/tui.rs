//! Dashboard benchmarks: one whole frame at 200 x 60 into ratatui's TestBackend with about
//! 3000 puffs (paper-test1 after a 300 s warm-up), for each marker; and a key press handled
//! and drawn (the loop's work between a key arriving and the screen changing, less the
//! terminal's own write). Run: `cargo bench --bench tui`.

use std::path::Path;

use anfis_osl::experiment::Preset;
use anfis_osl::tui::app::App;
use anfis_osl::tui::input::handle_key;
use anfis_osl::tui::keymap::{Key, Keymap};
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
