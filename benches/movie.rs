//! A control step of a search in a plume movie against the same search in the simulator,
//! side by side in one run: moth on paper-test2, each step timed alone (a finished episode is
//! replaced by the next seed's outside the timing). The movie is `ANFIS_OSL_MOVIE` (the 10 GB
//! one `python python/bench/movie_big.py DIR` writes, DIR/big.zarr) or, without it, a movie
//! written here over the same area: 1000 x 1000 pixels of 0.1 m, 40 frames at 10 fps
//! (looped), in plume_nav_sim's chunks (8, 64, 64). Run: `cargo bench --bench movie`.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anfis_osl::experiment::{Episode, NavigatorKind, Preset, build_navigator};
use anfis_osl::sim::movie::{MovieGrid, WindLayout, ZarrWriter};
use criterion::{Criterion, criterion_group, criterion_main};

const PRESET: &str = "presets/paper-test2.ron";

/// Frame `t`: a band meandering about y = 0 downwind of x = 20 m, cut into puffs.
fn frame(g: &MovieGrid, t: usize) -> Vec<f32> {
    let ts = t as f64 / g.fps;
    let mut f = Vec::with_capacity(g.frame_len());
    for i in 0..g.ny {
        for j in 0..g.nx {
            let (x, y) = g.centre(i, j);
            let d = x - 20.0;
            let c = if d < 0.0 {
                0.0
            } else {
                let centre =
                    (0.5 + 0.08 * d) * (std::f64::consts::TAU * (0.02 * d - 0.03 * ts)).sin();
                let sigma = 0.4 + 0.06 * d;
                let band = (-0.5 * ((y - centre) / sigma).powi(2)).exp() / (1.0 + 0.05 * d);
                let puff = (std::f64::consts::TAU * (d - ts) / 3.0)
                    .sin()
                    .max(0.0)
                    .powi(2);
                5.0 * band * (0.2 + puff)
            };
            f.push(if c < 1e-3 { 0.0 } else { c as f32 });
        }
    }
    f
}

fn movie(dir: &Path) -> PathBuf {
    if let Some(p) = std::env::var_os("ANFIS_OSL_MOVIE") {
        return PathBuf::from(p);
    }
    let g = MovieGrid {
        frames: 40,
        ny: 1000,
        nx: 1000,
        fps: 10.0,
        pixel_to_grid: (0.1, 0.1),
        origin: (-50.0, 0.0),
    };
    let path = dir.join("bench.zarr");
    let mut w = ZarrWriter::create(
        &path,
        g.clone(),
        [8, 64, 64],
        WindLayout::None,
        "float32",
        &[],
    )
    .unwrap_or_else(|e| panic!("{e}"));
    for t in 0..g.frames {
        w.push(&frame(&g, t), None)
            .unwrap_or_else(|e| panic!("{e}"));
    }
    w.finish().unwrap_or_else(|e| panic!("{e}"))
}

/// Mean time of one control step over `iters` steps, new seeds as episodes end.
fn steps(preset: &anfis_osl::base::Checked<Preset>, iters: u64) -> Duration {
    let nav =
        || build_navigator(NavigatorKind::Moth, preset, None).unwrap_or_else(|e| panic!("{e}"));
    let mut seed = 1;
    let mut ep = Episode::new(preset, nav(), seed, false);
    let mut total = Duration::ZERO;
    for _ in 0..iters {
        let t = Instant::now();
        let done = ep.step();
        total += t.elapsed();
        if done.is_some() {
            seed += 1;
            ep = Episode::new(preset, nav(), seed, false);
        }
    }
    total
}

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let dir = tempfile::tempdir().unwrap_or_else(|e| panic!("{e}"));
    let sim = Preset::load(&root.join(PRESET)).unwrap_or_else(|e| panic!("{e}"));
    let path = movie(dir.path());
    let t = Instant::now();
    let rec = sim
        .with_plume_movie(&path)
        .unwrap_or_else(|e| panic!("{e}"));
    eprintln!(
        "opened {} in {:.2} s",
        path.display(),
        t.elapsed().as_secs_f64()
    );
    let mut g = c.benchmark_group("movie");
    g.sample_size(20);
    g.bench_function("moth step paper-test2 simulator", |b| {
        b.iter_custom(|n| steps(&sim, n))
    });
    g.bench_function("moth step paper-test2 movie", |b| {
        b.iter_custom(|n| steps(&rec, n))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
