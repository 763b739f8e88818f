//! Recorded plumes through the command line: `record` writes our simulator as a movie that
//! reads back identical at pixel centres, `run`/`eval` search in it (`--plume-movie` or the
//! preset's `plume_movie` section), and a malformed movie or section is refused with the
//! file and what is wrong, before any search.

use std::path::Path;

mod cli_common;

use anfis_osl::base::{Allow, Validate};
use anfis_osl::experiment::Preset;
use anfis_osl::sim::movie::{Movie, Var};
use anfis_osl::sim::{Environment, Picture, PictureGrid, Weighting};
use cli_common::{bin, ok, refused};

/// A small world: 40 m x 20 m, a plume developed for 60 s.
const PRESET: &str = "(area: (x_min: 0.0, x_max: 40.0, y_min: -10.0, y_max: 10.0), source: (x: 5.0, y: 0.0), wind: (u0: (1.0, 0.0), nodes: (9, 5)), robot: (start: (35.0, -6.0)), episode: (warmup_s: 60.0, time_limit_s: 120.0))";

fn record(dir: &Path) -> std::path::PathBuf {
    let preset = dir.join("p.ron");
    std::fs::write(&preset, PRESET).unwrap();
    let out = dir.join("m.zarr");
    ok(bin()
        .args(["record", "--preset"])
        .arg(&preset)
        .args([
            "--seconds",
            "60",
            "--fps",
            "5",
            "--cell",
            "0.5",
            "--seed",
            "4",
            "--out",
        ])
        .arg(&out)
        .output()
        .unwrap());
    out
}

#[test]
fn a_recorded_movie_reads_back_identical_at_pixel_centres() {
    let dir = tempfile::tempdir().unwrap();
    let path = record(dir.path());
    let movie = Movie::open(&path, Allow::flag(false)).unwrap();
    let g = movie.grid().clone();
    assert_eq!((g.frames, g.nx, g.ny, g.fps), (300, 80, 40, 5.0));
    // The same world, recomputed: every pixel of frames 0, 1 and 299 is the picture's value.
    let preset = Preset::parse(PRESET, "p.ron").unwrap();
    let mut env = Environment::new(preset.world(), 4);
    env.warm_up(60.0);
    let grid = PictureGrid {
        x_min: 0.0,
        x_max: 40.0,
        y_min: -10.0,
        y_max: 10.0,
        nx: 80,
        ny: 40,
    };
    let mut pic = Picture::new(grid);
    let mut nonzero = 0;
    for k in 0..300 {
        if k > 0 {
            for _ in 0..2 {
                env.advance();
            }
        }
        if ![0, 1, 299].contains(&k) {
            continue;
        }
        env.picture(&mut pic, Weighting::Concentration);
        let frame = movie.frame(Var::Concentration, k).unwrap();
        let want: Vec<f32> = pic.values.iter().map(|&v| v as f32).collect();
        assert_eq!(&*frame, want.as_slice(), "frame {k}");
        nonzero += want.iter().filter(|&&v| v > 0.0).count();
        let u = movie.frame(Var::WindU, k).unwrap();
        let (x, y) = g.centre(3, 7);
        assert_eq!(
            u[3 * 80 + 7],
            env.sense_wind(&anfis_osl::sim::Point2::new(x, y)).x as f32
        );
    }
    assert!(nonzero > 100, "the plume is in the movie: {nonzero} pixels");
}

#[test]
fn searches_run_in_a_recorded_movie_and_bad_movies_are_refused_before_them() {
    let dir = tempfile::tempdir().unwrap();
    let movie = record(dir.path());
    let preset = dir.path().join("search.ron");
    std::fs::write(&preset, PRESET.replace("warmup_s: 60.0", "warmup_s: 0.0")).unwrap();
    let run = |extra: &[&str]| {
        bin()
            .args(["run", "--preset"])
            .arg(&preset)
            .args(["--navigator", "moth", "--json", "--plume-movie"])
            .arg(&movie)
            .args(extra)
            .output()
            .unwrap()
    };
    let v: serde_json::Value = serde_json::from_str(ok(run(&[])).trim()).unwrap();
    assert_eq!(v["success"], true, "{v}");
    // The same bytes twice (the movie is read, not drawn).
    assert_eq!(ok(run(&[])), ok(run(&[])));
    let eval = ok(bin()
        .args(["eval", "--preset"])
        .arg(&preset)
        .args([
            "--navigator",
            "moth",
            "--navigator",
            "infotaxis",
            "--seeds",
            "2",
            "--plume-movie",
        ])
        .arg(&movie)
        .output()
        .unwrap());
    assert!(
        eval.contains("moth") && eval.contains("infotaxis"),
        "{eval}"
    );
    // A search area larger than the movie, named before the search.
    let wide = dir.path().join("wide.ron");
    std::fs::write(
        &wide,
        PRESET
            .replace("x_max: 40.0", "x_max: 60.0")
            .replace("warmup_s: 60.0", "warmup_s: 0.0"),
    )
    .unwrap();
    let e = refused(
        bin()
            .args(["run", "--preset"])
            .arg(&wide)
            .arg("--plume-movie")
            .arg(&movie)
            .output()
            .unwrap(),
    );
    assert!(
        e.contains("plume_movie.path") && e.contains("smaller than the search area x 0..60 m"),
        "{e}"
    );
    // A section with a bad value is located in the preset's text.
    let bad = dir.path().join("bad.ron");
    let text = format!(
        "(\n  plume_movie: Some((path: {:?}, m_per_unit: -1.0)),\n)",
        movie.display().to_string()
    );
    std::fs::write(&bad, text).unwrap();
    let e = refused(bin().args(["run", "--preset"]).arg(&bad).output().unwrap());
    assert!(
        e.contains("bad.ron:2:") && e.contains("plume_movie.m_per_unit"),
        "{e}"
    );
    // A movie that is not one.
    let e = refused(
        bin()
            .args(["run", "--preset"])
            .arg(&preset)
            .arg("--plume-movie")
            .arg(&preset)
            .output()
            .unwrap(),
    );
    assert!(
        e.contains("--plume-movie") && e.contains("not a plume movie"),
        "{e}"
    );
    // The preset's own world is unchanged without a movie.
    assert!(
        Preset::parse(PRESET, "p.ron")
            .unwrap()
            .plume_movie
            .is_none()
    );
    assert!(
        anfis_osl::sim::movie::MovieConfig::default()
            .check()
            .is_err(),
        "a movie needs a path"
    );
}

/// The end policy is read bare (`end: hold`) or as a string (`end: "hold"`), and a movie's
/// preset passes through parameter sweeps (which handle presets as RON values, where a bare
/// variant name was lost: "Expected enum EndPolicy but found a unit value").
#[test]
fn a_movie_preset_passes_through_parameter_sweeps_with_its_end_policy() {
    let dir = tempfile::tempdir().unwrap();
    let movie = record(dir.path());
    let write = |name: &str, end: &str| {
        let p = dir.path().join(name);
        let text = PRESET.replace("warmup_s: 60.0", "warmup_s: 0.0").replacen(
            "(area:",
            &format!("(plume_movie: Some((path: {movie:?}, end: {end})), area:"),
            1,
        );
        std::fs::write(&p, text).unwrap();
        p
    };
    let eval = |preset: &Path, set: &[&str]| {
        let csv = dir.path().join("e.csv");
        ok(bin()
            .args([
                "eval",
                "--navigator",
                "moth",
                "--navigator",
                "infotaxis",
                "--seeds",
                "2",
                "--preset",
            ])
            .arg(preset)
            .args(set)
            .arg("--csv")
            .arg(&csv)
            .output()
            .unwrap());
        std::fs::read_to_string(&csv).unwrap()
    };
    let bare = eval(&write("bare.ron", "hold"), &[]);
    assert_eq!(
        eval(&write("quoted.ron", "\"hold\""), &[]).replace("quoted,", "bare,"),
        bare
    );
    let looped = write("loop.ron", "loop");
    let swept = eval(&looped, &["--set", "infotaxis.rate_hz=4,10"]);
    assert!(
        swept.contains("rate_hz=4") && swept.contains("rate_hz=10"),
        "{swept}"
    );
    let e = refused(
        bin()
            .args(["run", "--preset"])
            .arg(write("bad.ron", "forever"))
            .output()
            .unwrap(),
    );
    assert!(
        e.contains("bad.ron:1:")
            && e.contains("`forever`")
            && e.contains("`loop`, `hold`, or `end`"),
        "{e}"
    );
}
