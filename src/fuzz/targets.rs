//! The parsers under fuzzing, each with its corpus of shipped files: presets, models (RON),
//! MATLAB .fis, numeric CSV data, training logs, traces and keymaps.

use std::path::{Path, PathBuf};

use super::mutate::{Tally, Target, fuzz, iterations};

pub(super) fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Every file of `dir` ending in `ext`.
pub(super) fn files(dir: &str, ext: &str) -> Vec<Vec<u8>> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(root().join(dir))
        .map(|d| d.flatten().map(|e| e.path()).collect())
        .unwrap_or_default();
    v.retain(|p| p.extension().is_some_and(|x| x == ext));
    v.sort();
    v.iter().filter_map(|p| std::fs::read(p).ok()).collect()
}

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).into_owned()
}

fn preset(b: &[u8]) -> Result<(), String> {
    crate::experiment::Preset::parse(&text(b), "fuzz.ron")
        .map(|_| ())
        .map_err(|e| e.to_string())
}

fn model(b: &[u8]) -> Result<(), String> {
    let m =
        crate::anfis::file::from_ron(&text(b), Path::new("fuzz.ron")).map_err(|e| e.to_string())?;
    // A model that loads must evaluate and write back without a panic.
    let row = vec![0.5; m.n_inputs()];
    m.eval(&row).map_err(|e| e.to_string())?;
    crate::anfis::to_fis(&m);
    Ok(())
}

fn fis(b: &[u8]) -> Result<(), String> {
    let m = crate::anfis::parse_fis(&text(b), Path::new("fuzz.fis")).map_err(|e| e.to_string())?;
    m.eval(&vec![0.5; m.n_inputs()])
        .map_err(|e| e.to_string())?;
    Ok(())
}

fn data(b: &[u8]) -> Result<(), String> {
    let d = crate::anfis::parse_csv(&text(b), Path::new("fuzz.csv")).map_err(|e| e.to_string())?;
    d.into_train_data().map(|_| ()).map_err(|e| e.to_string())
}

fn log(b: &[u8]) -> Result<(), String> {
    crate::anfis::log::parse_log(&text(b), Path::new("log.csv"))
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[cfg(feature = "plot")]
fn trace(b: &[u8]) -> Result<(), String> {
    crate::plot::trajectory::parse_trace(&text(b), "trace.csv")
        .map(|_| ())
        .map_err(|e| e.to_string())
}

#[cfg(feature = "tui")]
fn keymap(b: &[u8]) -> Result<(), String> {
    crate::tui::keymap::Keymap::with_overrides(&text(b), "keys.ron")
        .map(|_| ())
        .map_err(|e| e.to_string())
}

/// Small, real inputs of the formats that have no shipped file.
fn data_corpus() -> Vec<Vec<u8>> {
    vec![
        b"u_x,u_y,rho,x,y,psi,psi_c\n1.0,0.1,0.3,40,-5,3.1,0.2\n0.9,0.0,0.0,41,-5,3.0,-0.1\n"
            .to_vec(),
        b"1,2,3\n4,5,6\n7,8,9\n".to_vec(),
    ]
}

fn log_corpus() -> Vec<Vec<u8>> {
    vec![
        b"epoch,rmse_train,rmse_check,step\n1,0.5,0.6,0.01\n2,0.4,0.55,0.01\n".to_vec(),
        b"epoch,rmse_train,rmse_check,step\n1,0.5,,0.01\n".to_vec(),
        b"epoch,rmse_train,rmse_check,step,epochs\n1,0.5,0.6,0.01,9\n2,0.4,,0.01,9\n".to_vec(),
    ]
}

fn trace_corpus() -> Vec<Vec<u8>> {
    vec![
        b"t,x,y,psi,rho,u_x,u_y,phase,psi_c,est_x,est_y\n0.0,60,-40,1.57,0,1,0,zigzag,0,,\n0.1,60,-39.9,1.57,0.5,1,0,surge,0.1,,\n0.2,59.9,-39.9,3.1,0.5,1,0,declared,0,20,0\n"
            .to_vec(),
    ]
}

fn keymap_corpus() -> Vec<Vec<u8>> {
    vec![
        br#"{ "quit": ["q", "ctrl-c"], "pause": ["space"], "help": ["?"] }"#.to_vec(),
        br#"{ "step": ["s", "right"], "speed_up": ["+"] }"#.to_vec(),
    ]
}

/// The .fis corpus: the shipped models written as .fis.
fn fis_corpus() -> Vec<Vec<u8>> {
    files("models", "ron")
        .iter()
        .filter_map(|b| crate::anfis::file::from_ron(&text(b), Path::new("m.ron")).ok())
        .map(|m| crate::anfis::to_fis(&m).into_bytes())
        .collect()
}

pub(super) fn run(name: &str, target: Target, corpus: Vec<Vec<u8>>, seed: u64) -> Tally {
    assert!(!corpus.is_empty(), "{name}: empty corpus");
    let t = fuzz(target, &corpus, iterations(300), seed);
    println!(
        "fuzz {name}: {} tried, {} accepted, {} refused, {} crashes, {} hangs",
        t.tried,
        t.accepted,
        t.refused,
        t.crashes.len(),
        t.hangs.len()
    );
    assert!(t.crashes.is_empty(), "{name}: panics on {:#?}", t.crashes);
    assert!(t.hangs.is_empty(), "{name}: hangs on {:#?}", t.hangs);
    t
}

#[test]
fn presets() {
    let corpus = files("presets", "ron");
    let t = run("preset", preset, corpus.clone(), 1);
    assert!(t.accepted >= corpus.len(), "every shipped preset parses");
}

#[test]
fn models() {
    let corpus = files("models", "ron");
    let t = run("model", model, corpus.clone(), 2);
    assert!(t.accepted >= corpus.len(), "every shipped model loads");
}

#[test]
fn fis_files() {
    let corpus = fis_corpus();
    let t = run("fis", fis, corpus.clone(), 3);
    assert!(
        t.accepted >= corpus.len(),
        "every exported model reads back"
    );
}

#[test]
fn csv_data() {
    run("csv data", data, data_corpus(), 4);
}

#[test]
fn training_logs() {
    run("training log", log, log_corpus(), 5);
}

#[cfg(feature = "plot")]
#[test]
fn traces() {
    run("trace", trace, trace_corpus(), 6);
}

#[cfg(feature = "tui")]
#[test]
fn keymaps() {
    run("keymap", keymap, keymap_corpus(), 7);
}
