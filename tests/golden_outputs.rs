//! A sample of shipped outputs compared byte for byte with golden files (issue 24): eval CSVs
//! (moth, Bayes, infotaxis and ANFIS searches; several starts; one thread and every core),
//! `run --trace` files, a `generate` data set and a `train`ed model. Speed work must keep every
//! result byte-identical; these files were written by the binary of commit a4560dd and guard
//! the simulator, the navigators, the sweeps' scheduling and the ANFIS engine at once.
//!
//! To write them again from a chosen binary (only when an output is meant to change):
//! `ANFIS_OSL_GOLDEN_BIN=path/to/anfis-osl cargo test --release --test golden_outputs -- --ignored bless`.

mod cli_common;

use std::path::{Path, PathBuf};
use std::process::Command;

use cli_common::{bin, ok};

/// Where the golden files live, relative to the repository's root.
const DIR: &str = "tests/data/golden";

/// One output: its golden file and the command that writes it to `{out}`.
struct Case {
    file: &'static str,
    args: &'static [&'static str],
}

const EVAL: &[&str] = &[
    "eval",
    "--preset",
    "presets/paper-test1.ron",
    "--preset",
    "presets/paper-test2.ron",
    "--preset",
    "presets/paper-test5.ron",
    "--navigator",
    "moth",
    "--navigator",
    "bayes",
    "--navigator",
    "infotaxis",
    "--navigator",
    "anfis",
    "--model",
    "models/fu-anfis.ron",
    "--seeds",
    "3",
    "--csv",
    "{out}",
];

/// The same sweep on one thread gives the same bytes.
const EVAL_ONE_THREAD: &[&str] = &[
    "eval",
    "--preset",
    "presets/paper-test1.ron",
    "--preset",
    "presets/paper-test2.ron",
    "--preset",
    "presets/paper-test5.ron",
    "--navigator",
    "moth",
    "--navigator",
    "bayes",
    "--navigator",
    "infotaxis",
    "--navigator",
    "anfis",
    "--model",
    "models/fu-anfis.ron",
    "--seeds",
    "3",
    "--threads",
    "1",
    "--csv",
    "{out}",
];

const CASES: &[Case] = &[
    Case {
        file: "eval.csv",
        args: EVAL,
    },
    Case {
        file: "eval.csv",
        args: EVAL_ONE_THREAD,
    },
    Case {
        file: "eval_starts.csv",
        args: &[
            "eval",
            "--preset",
            "presets/paper-test3.ron",
            "--preset",
            "presets/paper-test4.ron",
            "--navigator",
            "moth",
            "--navigator",
            "bayes",
            "--start",
            "60,-40",
            "--start",
            "45,10",
            "--seeds",
            "2",
            "--first-seed",
            "7",
            "--csv",
            "{out}",
        ],
    },
    Case {
        file: "eval_layout.csv",
        args: &[
            "eval",
            "--preset",
            "presets/random-wind-zeta3.ron",
            "--random-layout",
            "--navigator",
            "bayes",
            "--navigator",
            "infotaxis",
            "--seeds",
            "2",
            "--csv",
            "{out}",
        ],
    },
    Case {
        file: "trace_bayes.csv",
        args: &[
            "run",
            "--preset",
            "presets/paper-test2.ron",
            "--navigator",
            "bayes",
            "--seed",
            "2",
            "--trace",
            "{out}",
        ],
    },
    Case {
        file: "trace_infotaxis.csv",
        args: &[
            "run",
            "--preset",
            "presets/paper-test2.ron",
            "--navigator",
            "infotaxis",
            "--seed",
            "2",
            "--trace",
            "{out}",
        ],
    },
    Case {
        file: "generate.csv",
        args: &[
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
            "5",
            "--out",
            "{out}",
        ],
    },
    // Trained on the golden data set, so that the engine is checked on its own.
    Case {
        file: "model.ron",
        args: &[
            "train",
            "--data",
            "tests/data/golden/generate.csv",
            "--epochs",
            "3",
            "--out",
            "{out}",
        ],
    },
];

/// Runs `cmd` with `case`'s arguments, writing to `out`; returns the bytes written.
fn produce(mut cmd: Command, case: &Case, out: &Path) -> Vec<u8> {
    let out_s = out.to_str().expect("utf-8 temp path");
    let args: Vec<&str> = case
        .args
        .iter()
        .map(|a| if *a == "{out}" { out_s } else { a })
        .collect();
    ok(cmd.args(&args).output().expect("runs"));
    std::fs::read(out).expect("output written")
}

fn golden(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(DIR).join(file)
}

/// The first line that differs, for the failure message.
fn first_difference(a: &[u8], b: &[u8]) -> String {
    let (a, b) = (String::from_utf8_lossy(a), String::from_utf8_lossy(b));
    for (n, (x, y)) in a.lines().zip(b.lines()).enumerate() {
        if x != y {
            return format!("line {}:\n  golden: {x}\n  now:    {y}", n + 1);
        }
    }
    format!(
        "one is a prefix of the other ({} and {} lines)",
        a.lines().count(),
        b.lines().count()
    )
}

fn check(index: usize) {
    let case = &CASES[index];
    let dir = tempfile::tempdir().expect("tempdir");
    let now = produce(bin(), case, &dir.path().join(case.file));
    let want = std::fs::read(golden(case.file)).expect("golden file");
    assert!(
        now == want,
        "{} differs from {DIR}/{} ({:?}): {}",
        case.args[0],
        case.file,
        case.args,
        first_difference(&want, &now)
    );
}

#[test]
fn eval_csv_is_unchanged() {
    check(0);
}

#[test]
fn eval_csv_on_one_thread_is_unchanged() {
    check(1);
}

#[test]
fn eval_csv_with_starts_is_unchanged() {
    check(2);
}

#[test]
fn eval_csv_with_random_layouts_is_unchanged() {
    check(3);
}

#[test]
fn bayes_trace_is_unchanged() {
    check(4);
}

#[test]
fn infotaxis_trace_is_unchanged() {
    check(5);
}

#[test]
fn generated_data_are_unchanged() {
    check(6);
}

#[test]
fn trained_model_is_unchanged() {
    check(7);
}

/// Every case has its test above (a case added without one would go unchecked).
#[test]
fn every_case_is_checked() {
    assert_eq!(CASES.len(), 8);
}

/// Writes the golden files with the binary `ANFIS_OSL_GOLDEN_BIN` names, in order (the model
/// is trained on the data set written before it).
#[test]
#[ignore = "writes the golden files; run by hand with ANFIS_OSL_GOLDEN_BIN"]
fn bless() {
    let Some(exe) = std::env::var_os("ANFIS_OSL_GOLDEN_BIN") else {
        panic!("set ANFIS_OSL_GOLDEN_BIN to the binary whose outputs become the golden files");
    };
    std::fs::create_dir_all(golden("")).expect("golden dir");
    for case in CASES {
        let mut cmd = Command::new(&exe);
        cmd.current_dir(env!("CARGO_MANIFEST_DIR"));
        let dir = tempfile::tempdir().expect("tempdir");
        let bytes = produce(cmd, case, &dir.path().join(case.file));
        let path = golden(case.file);
        // The one-thread case shares its file with the one before it: they must agree.
        if case.args == EVAL_ONE_THREAD {
            let every_core = std::fs::read(&path).expect("eval.csv written before");
            assert!(every_core == bytes, "one thread and every core differ");
        }
        std::fs::write(&path, bytes).expect("golden written");
    }
}
