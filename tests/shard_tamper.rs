//! Shards that cannot lie: `merge` refuses a truncated, edited or inconsistent shard file,
//! naming it (and the line where one is at fault), without a panic and without sizing anything
//! from a count the file gives. Edits are tried twice: as they are (the digest line catches
//! them) and with the digest recomputed, as a forger would (the checks of the rows against the
//! header catch them).

mod cli_common;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use cli_common::{bin, ok, redigested_shard, refused};

const EVAL: [&str; 10] = [
    "eval",
    "--preset",
    "presets/paper-test2.ron",
    "--navigator",
    "moth",
    "--navigator",
    "zigzag",
    "--seeds",
    "3",
    "--start=60,-40",
];

const GENERATE: [&str; 8] = [
    "generate",
    "--instructor",
    "moth",
    "--preset",
    "presets/paper-test2.ron",
    "--episodes",
    "4",
    "--every=5",
];

fn shards(dir: &Path, args: &[&str], flag: &str, n: usize) -> Vec<PathBuf> {
    (1..=n)
        .map(|k| {
            let path = dir.join(format!("shard-{k}.csv"));
            let shard = format!("{k}/{n}");
            ok(bin()
                .args(args)
                .args(["--shard", &shard, flag])
                .arg(&path)
                .output()
                .expect("runs"));
            path
        })
        .collect()
}

/// `lines` as a shard file whose digest line is recomputed over them (what a forger does).
fn redigested(lines: &[String]) -> String {
    redigested_shard(&lines.iter().map(|l| format!("{l}\n")).collect::<String>())
}

fn lines(path: &Path) -> Vec<String> {
    std::fs::read_to_string(path)
        .expect("shard")
        .lines()
        .map(str::to_string)
        .collect()
}

/// Merges `parts` with `tampered` in place of the first; the refusal must name `tampered`,
/// contain `needle`, come within seconds, and write nothing.
fn refused_naming(parts: &[PathBuf], tampered: &Path, needle: &str) -> String {
    let out = parts[0].with_file_name("merged.csv");
    let started = Instant::now();
    let result = bin()
        .arg("merge")
        .arg(tampered)
        .args(&parts[1..])
        .arg("--out")
        .arg(&out)
        .output()
        .expect("runs");
    let took = started.elapsed();
    let err = refused(result);
    let name = tampered.file_name().expect("name").to_string_lossy();
    assert!(err.contains(&*name), "{name} not named in: {err}");
    assert!(err.contains(needle), "`{needle}` not in: {err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(took < Duration::from_secs(5), "took {took:?}: {err}");
    assert!(!out.exists(), "a refused merge writes nothing");
    err
}

/// Field `column` of data row `row` (0-based, after the CSV heading) replaced by `value`.
fn edit(lines: &[String], row: usize, column: usize, value: &str) -> Vec<String> {
    let mut l = lines.to_vec();
    let mut fields: Vec<String> = l[4 + row].split(',').map(str::to_string).collect();
    fields[column] = value.to_string();
    l[4 + row] = fields.join(",");
    l
}

#[test]
fn edited_and_truncated_eval_shards_are_refused_by_name() {
    let dir = tempfile::tempdir().expect("tempdir");
    let parts = shards(dir.path(), &EVAL, "--csv", 2);
    let honest = lines(&parts[0]);
    assert!(honest[2].starts_with("# sha256:"), "{}", honest[2]);
    let bad = dir.path().join("tampered.csv");
    let write = |text: String| std::fs::write(&bad, text).expect("write");
    let joined = |l: &[String]| l.iter().map(|l| format!("{l}\n")).collect::<String>();

    // Truncated: a row dropped, a row cut in the middle, the file cut inside the header.
    write(joined(&honest[..honest.len() - 1]));
    refused_naming(&parts, &bad, "truncated");
    let text = joined(&honest);
    write(text[..text.len() - 7].to_string());
    refused_naming(&parts, &bad, "tampered.csv");
    write(text[..honest[0].len() + 20].to_string());
    refused_naming(&parts, &bad, "tampered.csv:2");

    // Edited rows (columns: job,preset,navigator,start_x,start_y,seed,success,outcome,time_s).
    let success = honest[4].split(',').nth(6).expect("success").to_string();
    let flipped = if success == "true" { "false" } else { "true" };
    // Those the rows' checks cannot see (a longer time, another path length or end point)
    // are the digest's; the others are refused by whichever check meets them first.
    for (column, value) in [(8, "999.5"), (10, "1.25"), (11, "0")] {
        write(joined(&edit(&honest, 0, column, value)));
        refused_naming(
            &parts,
            &bad,
            "tampered.csv:3: the file is not what was written",
        );
    }
    for (column, value) in [(6, flipped), (8, "NaN"), (4, "-41"), (5, "99"), (8, "1.5")] {
        write(joined(&edit(&honest, 0, column, value)));
        refused_naming(&parts, &bad, "tampered.csv:");
    }
    // The same edits with the digest recomputed: the rows are checked against the header.
    let forged = |column, value: &str| redigested(&edit(&honest, 0, column, value));
    write(forged(8, "NaN"));
    refused_naming(
        &parts,
        &bad,
        "tampered.csv:5: `time_s`: NaN is not a finite number",
    );
    write(forged(6, flipped));
    let needle = format!("tampered.csv:5: `success` {flipped} with outcome");
    refused_naming(&parts, &bad, &needle);
    write(forged(4, "-41"));
    refused_naming(&parts, &bad, "is not the episode its sweep has there");
    write(forged(0, "1"));
    refused_naming(&parts, &bad, "job 1 is not one of shard 1/2's");
    let mut swapped = honest.clone();
    swapped.swap(4, 5);
    write(redigested(&swapped));
    refused_naming(&parts, &bad, "out of order or repeated");
    // A row dropped and the digest recomputed: the header still counts it.
    write(redigested(&honest[..honest.len() - 1]));
    refused_naming(&parts, &bad, "truncated");
    // An extra row: more than the header counts.
    let mut extra = honest.clone();
    extra.push(honest[honest.len() - 1].clone());
    write(redigested(&extra));
    refused_naming(&parts, &bad, "more rows than the");
}

#[test]
fn inconsistent_and_forged_headers_are_refused_without_a_panic_or_an_allocation() {
    let dir = tempfile::tempdir().expect("tempdir");
    let parts = shards(dir.path(), &EVAL, "--csv", 2);
    let honest = lines(&parts[0]);
    let bad = dir.path().join("forged.csv");
    let header = |from: &str, to: &str| {
        let mut l = honest.clone();
        assert!(l[1].contains(from), "{from} in {}", l[1]);
        l[1] = l[1].replacen(from, to, 1);
        std::fs::write(&bad, redigested(&l)).expect("write");
    };
    // Counts that disagree with the lists (this panicked with an index out of bounds).
    header("presets:1,", "presets:2,");
    refused_naming(
        &parts,
        &bad,
        "forged.csv:2: the header counts 2 presets but lists 1",
    );
    header("navigators:2,", "navigators:3,");
    refused_naming(&parts, &bad, "counts 3 navigators but lists 2");
    header("seeds:3)", "seeds:4)");
    refused_naming(&parts, &bad, "counts 4 seeds but lists 3");
    // A header row count that is not the shard's episodes.
    let rows = format!("rows:{}", honest.len() - 4);
    header(&rows, "rows:2");
    refused_naming(&parts, &bad, "the header counts 2 rows");
    // A sweep of ten million episodes claimed by a small file (this allocated 1.76 GB).
    let mut l = honest.clone();
    l[1] = l[1].replacen("seeds:3)", "seeds:5000000)", 1).replacen(
        "seeds:[(1,3)]",
        "seeds:[(1,5000000)]",
        1,
    );
    std::fs::write(&bad, redigested(&l)).expect("write");
    refused_naming(&parts, &bad, "forged.csv:2: the header counts");
    // Not a shard number, and an old format.
    header("shard:(1,2)", "shard:(3,2)");
    refused_naming(&parts, &bad, "shard 3/2 is no shard");
    header("format:2", "format:1");
    refused_naming(&parts, &bad, "shard format 1");
    // A digest line removed.
    let mut l = honest.clone();
    l.remove(2);
    std::fs::write(&bad, l.join("\n") + "\n").expect("write");
    refused_naming(&parts, &bad, "forged.csv:3: no digest line");
}

#[test]
fn a_truncated_or_edited_generate_shard_is_refused_not_merged_short() {
    let dir = tempfile::tempdir().expect("tempdir");
    let parts = shards(dir.path(), &GENERATE, "--out", 2);
    let honest = lines(&parts[0]);
    assert!(honest.len() > 10, "a shard with rows: {}", honest.len());
    let bad = dir.path().join("cut.csv");
    let joined = |l: &[String]| l.iter().map(|l| format!("{l}\n")).collect::<String>();
    // Half the rows gone: the merge used to keep the rest and report "2 of 2 searches".
    std::fs::write(&bad, joined(&honest[..honest.len() / 2])).expect("write");
    refused_naming(&parts, &bad, "truncated");
    std::fs::write(&bad, redigested(&honest[..honest.len() / 2])).expect("write");
    refused_naming(&parts, &bad, "truncated");
    std::fs::write(&bad, joined(&edit(&honest, 3, 2, "0.5"))).expect("write");
    refused_naming(&parts, &bad, "digest does not match");
    std::fs::write(&bad, redigested(&edit(&honest, 3, 2, "inf"))).expect("write");
    refused_naming(&parts, &bad, "is not a finite number");
    // A tally that is not the shard's searches.
    let mut l = honest.clone();
    l[1] = l[1].replacen("episodes:2,", "episodes:3,", 1);
    std::fs::write(&bad, redigested(&l)).expect("write");
    refused_naming(&parts, &bad, "cut.csv:2: a tally of 3 searches");
    // The honest shards still merge into the unsharded data.
    let whole = dir.path().join("whole.csv");
    ok(bin()
        .args(GENERATE)
        .arg("--out")
        .arg(&whole)
        .output()
        .expect("runs"));
    let merged = dir.path().join("merged.csv");
    let printed = ok(bin()
        .arg("merge")
        .args(&parts)
        .arg("--out")
        .arg(&merged)
        .output()
        .expect("runs"));
    assert_eq!(
        std::fs::read(&merged).expect("merged"),
        std::fs::read(&whole).expect("whole")
    );
    assert!(printed.contains("of 4 searches"), "{printed}");
}

#[test]
fn a_preset_named_like_a_formula_is_guarded_in_csv_and_merges_back() {
    let dir = tempfile::tempdir().expect("tempdir");
    let preset = dir.path().join("=HYPERLINK(1).ron");
    std::fs::copy(
        Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/paper-test2.ron"),
        &preset,
    )
    .expect("copy");
    let preset = preset.to_str().expect("utf-8 path");
    let eval = [
        "eval",
        "--preset",
        preset,
        "--navigator",
        "moth",
        "--seeds",
        "2",
        "--start=60,-40",
    ];
    let whole = dir.path().join("whole.csv");
    ok(bin()
        .args(eval)
        .arg("--csv")
        .arg(&whole)
        .output()
        .expect("runs"));
    let text = std::fs::read_to_string(&whole).expect("csv");
    let row = text.lines().nth(1).expect("a row");
    assert!(
        row.starts_with("\"'=HYPERLINK(1)\",moth,60,-40,"),
        "guarded name, negative number as it is: {row}"
    );
    let parts = shards(dir.path(), &eval, "--csv", 2);
    let merged = dir.path().join("merged.csv");
    ok(bin()
        .arg("merge")
        .args(&parts)
        .arg("--out")
        .arg(&merged)
        .output()
        .expect("runs"));
    assert_eq!(std::fs::read_to_string(&merged).expect("merged"), text);
}
