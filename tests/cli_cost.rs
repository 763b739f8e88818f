//! The cost model (docs/reliability.md, "The cost model"): each costly case is refused
//! before its work starts, with a message naming the estimate, what drives it and
//! `--allow-long`; ordinary research jobs pass. Run from a folder outside the repository.
//! The time guard only tells a refusal before the work from the work itself (hours).

// `ok` is not used by every test.
#[allow(dead_code)]
mod cli_common;

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

use cli_common::{ok, refused};

/// The repository's file `rel`, by absolute path.
fn repo(rel: &str) -> String {
    format!("{}/{rel}", env!("CARGO_MANIFEST_DIR"))
}

/// `anfis-osl` run in `dir`.
fn bin_in(dir: &Path) -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_anfis-osl"));
    c.current_dir(dir);
    c
}

/// A preset file in `dir`.
fn preset(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// The refusal of `args` in `dir`, which must come at once and name the estimate, the
/// ceiling, each of `drivers` and the flag.
fn refused_at_once(dir: &Path, args: &[&str], drivers: &[&str]) -> String {
    let t = Instant::now();
    let err = refused(bin_in(dir).args(args).output().expect("run anfis-osl"));
    assert!(
        t.elapsed() < Duration::from_secs(30),
        "{args:?}: refused only after {:?}",
        t.elapsed()
    );
    assert!(
        err.contains("is estimated at") && err.contains("--allow-long runs it anyway"),
        "{args:?}: {err}"
    );
    for d in drivers {
        assert!(err.contains(d), "{args:?}: `{d}` not named in {err}");
    }
    err
}

/// A 20-row training set of six inputs.
fn small_data(dir: &Path) -> String {
    let mut text = String::from("a,b,c,d,e,f,y\n");
    for r in 0..20 {
        let v: Vec<String> = (0..7).map(|c| ((r * 7 + c) % 11).to_string()).collect();
        text.push_str(&v.join(","));
        text.push('\n');
    }
    let p = dir.join("d.csv");
    std::fs::write(&p, text).unwrap();
    p.display().to_string()
}

#[test]
fn a_bayesian_map_of_hours_and_a_long_trace_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // A valid preset: a million cells, 10,000 release points per update.
    let map = preset(
        d,
        "map.ron",
        "(bayes: (cell_m: 0.1, history_m: 1000.0, release_every_m: 0.1, update_every_s: 0.1))",
    );
    let map = map.display().to_string();
    let e = refused_at_once(
        d,
        &["run", "--preset", &map, "--navigator", "bayes"],
        &["bayes.cell_m", "map.ron"],
    );
    assert!(e.contains(" h of CPU"), "{e}");
    // The same preset is cheap for the moth.
    ok(bin_in(d)
        .args(["run", "--preset", &map, "--navigator", "moth"])
        .output()
        .unwrap());
    // 1e8 control steps, a valid preset: its trace (streamed to disk when allowed) would be
    // 20 GB.
    let long = preset(
        d,
        "long.ron",
        "(wind: (nodes: (3, 3)), plume: (max_puffs: 100), infotaxis: (cell_m: 10.0), \
         episode: (dt: 0.01, time_limit_s: 999000.0, warmup_s: 0.0))",
    );
    let long = long.display().to_string();
    let trace = d.join("t.csv").display().to_string();
    refused_at_once(
        d,
        &["run", "--preset", &long, "--trace", &trace],
        &["episode.time_limit_s"],
    );
    assert!(!Path::new(&trace).exists());
}

#[test]
fn eval_batches_are_refused_by_their_estimate_before_anything_is_built() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    // The default preset with 0.1 m cells: seconds a search, a thousand of them refused.
    let fine = preset(d, "fine.ron", "(bayes: (cell_m: 0.1))");
    let fine = fine.display().to_string();
    refused_at_once(
        d,
        &[
            "eval",
            "--preset",
            &fine,
            "--navigator",
            "bayes",
            "--seeds",
            "1000",
        ],
        &["1000 seeds (--seeds)", "--navigator"],
    );
    // 2,000 presets x 2,000 sources: refused by the count before any is placed.
    let mut args: Vec<String> = vec!["eval".into(), "--navigator".into(), "moth".into()];
    for k in 0..2000 {
        let p = preset(d, &format!("p{k}.ron"), "()");
        args.extend(["--preset".into(), p.display().to_string()]);
        args.extend(["--source".into(), format!("{},0", 10.0 + k as f64 * 0.01)]);
    }
    let t = Instant::now();
    let err = refused(bin_in(d).args(&args).output().unwrap());
    assert!(t.elapsed() < Duration::from_secs(30), "{:?}", t.elapsed());
    assert!(
        err.contains("2000 presets (--preset, --sweep) x 2000 --source") && err.contains("100000"),
        "{err}"
    );
    // An axis of 100,001 values (a sweep file: one argument that long passes what a
    // command line holds) is checked for repeats in linear time, then counted.
    let values: Vec<String> = (1..=100_001).map(|v| v.to_string()).collect();
    let p2 = repo("presets/paper-test2.ron");
    let sweep = d.join("s.ron");
    std::fs::write(
        &sweep,
        format!(
            "(presets: [\"{p2}\"], set: [(\"noise.zeta\", [{}])])",
            values.join(",")
        ),
    )
    .unwrap();
    let sweep = sweep.display().to_string();
    let t = Instant::now();
    let err = refused(
        bin_in(d)
            .args(["eval", "--sweep", &sweep, "--navigator", "moth"])
            .output()
            .unwrap(),
    );
    assert!(t.elapsed() < Duration::from_secs(30), "{:?}", t.elapsed());
    assert!(err.contains("100001 values of noise.zeta"), "{err}");
}

#[test]
fn training_and_benches_beyond_the_ceiling_are_refused() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let data = small_data(d);
    let out = d.join("m.ron").display().to_string();
    let e = refused_at_once(
        d,
        &[
            "train",
            "--data",
            &data,
            "--epochs",
            "1000000000",
            "--out",
            &out,
        ],
        &["1000000000 epochs (--epochs)", "20 rows (--data)"],
    );
    assert!(e.contains("64 rules"), "{e}");
    // 3 MFs on 6 inputs: 729 rules, 5103 consequents solved each epoch, seconds an epoch.
    refused_at_once(
        d,
        &[
            "train", "--data", &data, "--mfs", "3", "--epochs", "5000", "--out", &out,
        ],
        &["729 rules", "5103 consequents", "--mfs"],
    );
    assert!(!Path::new(&out).exists());
    refused_at_once(
        d,
        &["bench", "anfis", "--epochs", "1000000000"],
        &["--epochs"],
    );
    let p2 = repo("presets/paper-test2.ron");
    let err = refused(
        bin_in(d)
            .args(["bench", "sim", "--preset", &p2, "--seconds", "1e300"])
            .output()
            .unwrap(),
    );
    assert!(
        err.contains("--seconds 1e300") && err.contains("control steps"),
        "{err}"
    );
}

#[test]
fn a_mean_picture_of_hours_is_refused_and_an_ordinary_transect_runs() {
    let dir = tempfile::tempdir().unwrap();
    let d = dir.path();
    let trace = d.join("t.csv").display().to_string();
    let def = repo("presets/default.ron");
    ok(bin_in(d)
        .args([
            "run",
            "--preset",
            &def,
            "--navigator",
            "zigzag",
            "--trace",
            &trace,
        ])
        .output()
        .unwrap());
    // Puffs grown over the whole picture: each of 2,700 pictures splats every cell.
    let wide = preset(d, "wide.ron", "(plume: (growth: 1.0))")
        .display()
        .to_string();
    let fig = d.join("f.svg").display().to_string();
    refused_at_once(
        d,
        &[
            "plot",
            "trajectory",
            "--preset",
            &wide,
            "--trace",
            &trace,
            "--grid",
            "2000",
            "--sample-s",
            "0.1",
            "--out",
            &fig,
        ],
        &["--grid", "--sample-s"],
    );
    // The transect: 155 points x 1200 s, refused before as 2e10 puff evaluations,
    // takes seconds.
    let csv = ok(bin_in(d)
        .args([
            "plume-stats",
            "--preset",
            &def,
            "--x",
            "60",
            "--from",
            "0",
            "--to",
            "1200",
            "--dy",
            "0.5",
            "--y-min",
            "-38.5",
            "--y-max",
            "38.5",
        ])
        .output()
        .unwrap());
    assert_eq!(csv.lines().count(), 156, "a header and 155 points");
    // A transect of a day at 0.01 m is refused by its estimate, naming what drives it.
    refused_at_once(
        d,
        &[
            "plume-stats",
            "--preset",
            &def,
            "--x",
            "60",
            "--from",
            "0",
            "--to",
            "90000",
            "--dy",
            "0.01",
        ],
        &["points (dy, y range)", "steps (from, to"],
    );
}
