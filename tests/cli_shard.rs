//! Sharded sweeps from the command line, as a user runs them: `eval` and `generate` with
//! `--shard K/N`, `merge` in any order, parameter sweeps, one world shared by the searches of a
//! (preset, seed), and the refusals.

mod cli_common;

use std::path::{Path, PathBuf};
use std::process::Output;

use cli_common::{bin, ok, redigested_shard};

fn run(args: &[&str], extra: &[&Path]) -> Output {
    bin().args(args).args(extra).output().expect("runs")
}

fn fails_with(out: Output, needle: &str) {
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success(), "should fail with `{needle}`");
    assert!(err.contains(needle), "`{needle}` not in: {err}");
}

const EVAL: [&str; 10] = [
    "eval",
    "--preset",
    "presets/paper-test2.ron",
    "--navigator",
    "moth",
    "--navigator",
    "bayes",
    "--seeds",
    "7",
    "--first-seed=3",
];

fn shards(dir: &Path, args: &[&str], flag: &str, n: usize) -> Vec<PathBuf> {
    (1..=n)
        .map(|k| {
            let path = dir.join(format!("shard-{k}.csv"));
            // Shards run with different thread counts: nothing depends on it.
            let threads = (k % 2 + 1).to_string();
            let shard = format!("{k}/{n}");
            ok(run(
                &[args, &["--shard", &shard, "--threads", &threads, flag]].concat(),
                &[&path],
            ));
            path
        })
        .collect()
}

#[test]
fn three_eval_shards_merge_into_the_unsharded_run_in_any_order() {
    let dir = tempfile::tempdir().expect("tempdir");
    let whole = dir.path().join("whole.csv");
    let json = ok(run(&[&EVAL[..], &["--json", "--csv"]].concat(), &[&whole]));
    let table = ok(run(&EVAL, &[]));
    let parts = shards(dir.path(), &EVAL, "--csv", 3);
    let want = std::fs::read(&whole).expect("csv");
    assert_eq!(String::from_utf8_lossy(&want).lines().count(), 1 + 2 * 7);
    for (i, order) in [[0, 1, 2], [2, 0, 1], [1, 2, 0]].iter().enumerate() {
        let merged = dir.path().join(format!("merged-{i}.csv"));
        let args: Vec<&Path> = order.iter().map(|&k| parts[k].as_path()).collect();
        let printed = ok(bin()
            .arg("merge")
            .args(&args)
            .arg("--json")
            .arg("--out")
            .arg(&merged)
            .output()
            .expect("runs"));
        assert_eq!(
            std::fs::read(&merged).expect("merged"),
            want,
            "order {order:?}"
        );
        assert_eq!(printed, json, "the same JSON summary");
    }
    let merged = dir.path().join("merged.csv");
    let printed = ok(bin()
        .arg("merge")
        .args(&parts)
        .arg("--out")
        .arg(&merged)
        .output()
        .expect("runs"));
    assert_eq!(printed, table, "the same table");
    // Each shard file says what it is a shard of.
    let text = std::fs::read_to_string(&parts[1]).expect("shard");
    let mut lines = text.lines();
    assert!(lines.next().is_some_and(|l| l.contains("eval shard 2/3")));
    let header = lines.next().expect("header");
    for needle in [
        "shard:(2,3)",
        "version:",
        "paper-test2",
        "\"moth\"",
        "seeds:[(3,7)]",
    ] {
        assert!(header.contains(needle), "{needle} in {header}");
    }
}

#[test]
fn two_generate_shards_merge_into_the_unsharded_data() {
    let dir = tempfile::tempdir().expect("tempdir");
    let args = [
        "generate",
        "--instructor",
        "moth",
        "--instructor",
        "bayes",
        "--preset",
        "presets/paper-test2.ron",
        "--episodes",
        "3",
        "--every",
        "4",
        "--start",
        "60,-40",
        "--start",
        "80,30",
    ];
    let out = dir.path().join("data.csv");
    let whole = ok(run(&[&args[..], &["--out"]].concat(), &[&out]));
    let want = std::fs::read(&out).expect("data");
    let parts = shards(dir.path(), &args, "--out", 2);
    std::fs::remove_file(&out).expect("rm");
    let printed = ok(bin()
        .arg("merge")
        .arg(&parts[1])
        .arg(&parts[0])
        .arg("--out")
        .arg(&out)
        .output()
        .expect("runs"));
    assert_eq!(std::fs::read(&out).expect("merged"), want);
    assert_eq!(printed, whole, "the same summary lines");
    assert!(String::from_utf8_lossy(&want).lines().count() > 100);
}

#[test]
fn missing_repeated_and_foreign_shards_are_refused_by_name() {
    let dir = tempfile::tempdir().expect("tempdir");
    let parts = shards(dir.path(), &EVAL, "--csv", 3);
    let merge = |files: &[&Path]| {
        bin()
            .arg("merge")
            .args(files)
            .arg("--out")
            .arg(dir.path().join("out.csv"))
            .output()
            .expect("runs")
    };
    fails_with(merge(&[&parts[0], &parts[2]]), "missing shard 2/3");
    fails_with(merge(&[&parts[2], &parts[1]]), "missing shard 1/3");
    fails_with(
        merge(&[&parts[0], &parts[1], &parts[1], &parts[2]]),
        "are both shard 2/3",
    );
    assert!(!dir.path().join("out.csv").exists(), "nothing written");
    // A shard of another sweep: other seeds, another navigator, other shard counts.
    let other = dir.path().join("other.csv");
    let mut seeds = EVAL.to_vec();
    seeds[8] = "6";
    ok(run(
        &[&seeds[..], &["--shard", "2/3", "--csv"]].concat(),
        &[&other],
    ));
    fails_with(
        merge(&[&parts[0], &other, &parts[2]]),
        "other.csv: a shard of another sweep",
    );
    fails_with(merge(&[&parts[0], &other, &parts[2]]), "the seeds differ");
    let mut navs = EVAL.to_vec();
    navs[6] = "zigzag";
    ok(run(
        &[&navs[..], &["--shard", "2/3", "--csv"]].concat(),
        &[&other],
    ));
    fails_with(
        merge(&[&parts[0], &other, &parts[2]]),
        "the navigators differ",
    );
    ok(run(
        &[&EVAL[..], &["--shard", "2/4", "--csv"]].concat(),
        &[&other],
    ));
    fails_with(merge(&[&parts[0], &other, &parts[2]]), "shard 2/4, but");
    // Another version of the tool, a hand-edited row, a file that is no shard.
    let text = std::fs::read_to_string(&parts[1]).expect("shard");
    let version = text.replacen("version:\"", "version:\"9.", 1);
    std::fs::write(&other, redigested_shard(&version)).expect("write");
    fails_with(
        merge(&[&parts[0], &other, &parts[2]]),
        "the anfis-osl version differ",
    );
    // Line 5 is the first row (after two comment lines, the digest line and the heading).
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    lines[4] = lines[4].replacen(",moth,", ",bayes,", 1);
    let edited = lines.join("\n") + "\n";
    std::fs::write(&other, &edited).expect("write");
    fails_with(
        merge(&[&parts[0], &other, &parts[2]]),
        "other.csv:5: job 1 is not the episode its sweep has",
    );
    // An edit the rows' checks cannot see (a longer search time) is the digest's.
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut fields: Vec<&str> = lines[4].split(',').collect();
    fields[8] = "999.5";
    lines[4] = fields.join(",");
    std::fs::write(&other, lines.join("\n") + "\n").expect("write");
    fails_with(
        merge(&[&parts[0], &other, &parts[2]]),
        "other.csv:3: the file is not what was written",
    );
    let plain = dir.path().join("plain.csv");
    ok(run(&[&EVAL[..], &["--csv"]].concat(), &[&plain]));
    fails_with(merge(&[&plain]), "plain.csv:1: not a shard file");
    fails_with(merge(&[&dir.path().join("absent.csv")]), "absent.csv");
}

#[test]
fn one_shared_world_gives_the_results_of_one_world_each() {
    let dir = tempfile::tempdir().expect("tempdir");
    let eval = [
        "eval",
        "--preset",
        "presets/paper-test2.ron",
        "--preset",
        "presets/paper-test4.ron",
        "--navigator",
        "moth",
        "--navigator",
        "bayes",
        "--navigator",
        "zigzag",
        "--navigator",
        "anfis",
        "--model",
        "models/fu-anfis.ron",
        "--start",
        "60,-40",
        "--start",
        "85,25",
        "--seeds",
        "3",
        "--csv",
    ];
    let (a, b) = (dir.path().join("shared.csv"), dir.path().join("own.csv"));
    let shared = ok(run(&eval, &[&a]));
    let own = ok(run(
        &[&eval[..]].concat(),
        &[&b, Path::new("--no-share-world")],
    ));
    assert_eq!(std::fs::read(&a).expect("a"), std::fs::read(&b).expect("b"));
    assert_eq!(shared, own);
    let generate = [
        "generate",
        "--instructor",
        "moth",
        "--preset",
        "presets/paper-test3.ron",
        "--driver",
        "models/fu-anfis.ron",
        "--include-failures",
        "--start",
        "60,-40",
        "--start",
        "85,25",
        "--episodes",
        "2",
        "--out",
    ];
    ok(run(&generate, &[&a]));
    ok(run(&generate, &[&b, Path::new("--no-share-world")]));
    assert_eq!(std::fs::read(&a).expect("a"), std::fs::read(&b).expect("b"));
    // Layouts drawn per seed (source, start): the shared world is the seed's layout too.
    let layouts = [
        "eval",
        "--preset",
        "presets/paper-test2.ron",
        "--random-layout",
        "--navigator",
        "moth",
        "--navigator",
        "infotaxis",
        "--seeds",
        "4",
        "--csv",
    ];
    ok(run(&layouts, &[&a]));
    ok(run(&layouts, &[&b, Path::new("--no-share-world")]));
    assert_eq!(std::fs::read(&a).expect("a"), std::fs::read(&b).expect("b"));
}

#[test]
fn a_parameter_sweep_runs_through_shards_and_merge() {
    let dir = tempfile::tempdir().expect("tempdir");
    let eval = [
        "eval",
        "--preset",
        "presets/paper-test2.ron",
        "--set",
        "noise.zeta=1,5",
        "--set",
        "wind.u0.0=0.6, 1.2",
        "--navigator",
        "moth",
        "--seeds",
        "2",
    ];
    let whole = dir.path().join("whole.csv");
    let table = ok(run(&[&eval[..], &["--csv"]].concat(), &[&whole]));
    let lines: Vec<&str> = table.lines().collect();
    assert_eq!(lines.len(), 5, "{table}");
    assert!(
        lines[0].contains("noise.zeta") && lines[0].contains("wind.u0.0"),
        "{table}"
    );
    assert!(
        lines[4].starts_with("paper-test2") && lines[4].contains(" 5 ") && lines[4].contains("1.2")
    );
    let csv = std::fs::read_to_string(&whole).expect("csv");
    assert!(
        csv.contains("paper-test2 noise.zeta=5 wind.u0.0=1.2,moth,"),
        "{csv}"
    );
    let parts = shards(dir.path(), &eval, "--csv", 3);
    let merged = dir.path().join("merged.csv");
    let printed = ok(bin()
        .arg("merge")
        .args(&parts)
        .arg("--out")
        .arg(&merged)
        .output()
        .expect("runs"));
    assert_eq!(std::fs::read_to_string(&merged).expect("merged"), csv);
    assert_eq!(printed, table);
    // The same sweep from a file, the base preset relative to it.
    let file = dir.path().join("sweep.ron");
    let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/paper-test2.ron");
    std::fs::write(
        &file,
        format!(
            "(presets: [{:?}], set: [(\"noise.zeta\", [1, 5]), (\"wind.u0.0\", [0.6, 1.2])])",
            base.display().to_string()
        ),
    )
    .expect("write");
    let from_file = dir.path().join("file.csv");
    ok(bin()
        .args(["eval", "--navigator", "moth", "--seeds", "2", "--sweep"])
        .arg(&file)
        .arg("--csv")
        .arg(&from_file)
        .output()
        .expect("runs"));
    assert_eq!(std::fs::read_to_string(&from_file).expect("csv"), csv);
}

#[test]
fn bad_shards_sweeps_and_sizes_are_refused_naming_the_flag() {
    let eval = |extra: &[&str]| {
        let base = [
            "eval",
            "--preset",
            "presets/paper-test2.ron",
            "--navigator",
            "moth",
        ];
        run(&[&base[..], extra].concat(), &[])
    };
    for bad in ["0/3", "4/3", "2", "a/b"] {
        fails_with(
            eval(&["--shard", bad, "--csv", "/tmp/x.csv"]),
            &format!("shard `{bad}`"),
        );
    }
    fails_with(eval(&["--shard", "1/2"]), "--csv");
    fails_with(eval(&["--set", "noise.zeta"]), "expected FIELD=V1,V2");
    fails_with(eval(&["--set", "wind.speed=1"]), "no field `speed`");
    fails_with(eval(&["--set", "noise.zeta=-1"]), "noise.zeta=-1");
    fails_with(eval(&["--seeds", "100000000000"]), "--seeds 100000000000");
    fails_with(
        eval(&["--first-seed", "18446744073709551615", "--seeds", "2"]),
        "--first-seed",
    );
    let many: Vec<String> = (1..=400).map(|v| v.to_string()).collect();
    let (a, b) = (
        format!("noise.zeta={}", many.join(",")),
        format!("wind.k_x={}", many.join(",")),
    );
    fails_with(eval(&["--set", &a, "--set", &b]), "more than 100000");
    // Refused before any work: were they not, these would run for hours, so they are given
    // a minute and then stopped.
    let refused_soon = |extra: &[&str], needle: &str| {
        let base = [
            "eval",
            "--preset",
            "presets/paper-test2.ron",
            "--navigator",
            "moth",
        ];
        let mut child = bin()
            .args(base)
            .args(extra)
            .stdout(std::process::Stdio::piped())
            .stderr(std::process::Stdio::piped())
            .spawn()
            .expect("spawns");
        let start = std::time::Instant::now();
        while child.try_wait().expect("waits").is_none() {
            if start.elapsed().as_secs() > 60 {
                let _ = child.kill();
                let _ = child.wait();
                panic!("{extra:?} was not refused: it ran");
            }
            std::thread::sleep(std::time::Duration::from_millis(50));
        }
        fails_with(child.wait_with_output().expect("output"), needle);
    };
    refused_soon(
        &["--seeds", "9000000", "--navigator", "bayes"],
        "--shard K/N",
    );
    // 9e6 pairs, half of them in shard 1/2, x 2 navigators x 2 starts: 1.8e7 episodes.
    let dir = tempfile::tempdir().expect("tempdir");
    let csv = dir.path().join("x.csv");
    let big = [
        "--seeds",
        "9000000",
        "--navigator",
        "bayes",
        "--start",
        "61,1",
        "--start",
        "62,2",
        "--shard",
        "1/2",
        "--csv",
        csv.to_str().expect("utf-8 path"),
    ];
    refused_soon(&big, "in shard 1/2");
    assert!(!csv.exists(), "a refused shard writes nothing");
}
