//! The dashboard in a recorded plume: `--plume-movie` makes the opened preset play the movie
//! (h5py's fixture, tests/data/movies), the field panel says so, and a movie that cannot be
//! used is refused before the terminal is touched, naming the flag and the file.

use std::path::{Path, PathBuf};

use crate::sim::movie::sidecar_path;
use crate::tui::theme::Colors;
use crate::tui::{Marker, Options, TuiError, build_app};

use super::render::screen;

fn options(dir: &Path, movie: PathBuf) -> Options {
    let preset = dir.join("in-movie.ron");
    // The 6 x 5 pixel movie at 1 m a pixel: the area inside it.
    std::fs::write(
        &preset,
        "(area: (x_min: 0.0, x_max: 6.0, y_min: 0.0, y_max: 5.0), source: (x: 1.0, y: 2.5),\n\
         robot: (start: (5.0, 1.0)), episode: (dt: 0.1, warmup_s: 0.0, time_limit_s: 20.0))\n",
    )
    .unwrap();
    Options {
        preset: Some(preset),
        model: None,
        navigator: Some(crate::experiment::NavigatorKind::Moth),
        seed: Some(3),
        colors: Colors::None,
        marker: Marker::Braille,
        keymap: None,
        paused: false,
        mouse: false,
        plume_movie: Some(movie),
        race: Vec::new(),
        figure: None,
    }
}

#[test]
fn plume_movie_plays_the_movie_in_the_opened_preset() {
    let dir = tempfile::tempdir().unwrap();
    let movie = dir.path().join("plif.h5");
    let fixture = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/movies/gzip_f32.h5");
    std::fs::copy(fixture, &movie).unwrap();
    std::fs::write(
        sidecar_path(&movie),
        "version: 1\nfps: 10.0\nspatial_unit: pixel\nh5_dataset: /exchange/data\n",
    )
    .unwrap();
    let mut a = build_app(&options(dir.path(), movie.clone())).unwrap();
    // The movie's uniform wind (1 m/s at frame 0) blows, not the preset's.
    let env = a.episode().get().world().environment();
    let played = env
        .movie()
        .and_then(|f| f.movie())
        .map(|m| m.path().to_path_buf());
    assert_eq!(played, Some(movie));
    a.advance(3);
    let trace = a.episode().get().trace();
    assert!(trace.len() >= 3, "{} steps", trace.len());
    for (k, row) in trace.iter().enumerate().take(3) {
        let w = row.readings.wind;
        let want = (1.0 + 0.25 * k as f64, -0.125 * k as f64);
        assert!(
            (w.x - want.0).abs() < 1e-9 && (w.y - want.1).abs() < 1e-9,
            "step {k}: {w:?}"
        );
    }
    let s = screen(&a, 80, 24, Marker::Braille, false);
    assert!(s.contains("recorded plume"), "{s}");
}

#[test]
fn a_plume_movie_that_cannot_be_used_is_refused_naming_the_flag_and_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let movie = dir.path().join("none.h5");
    match build_app(&options(dir.path(), movie)) {
        Err(e @ TuiError::Flag(_)) => {
            let e = e.to_string();
            assert!(
                e.starts_with("--plume-movie: ") && e.contains("none.h5"),
                "{e}"
            );
        }
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("a missing movie opened"),
    }
}
