//! What the dashboard's tests share: the default preset with a short warm-up, an app on it,
//! key presses, a model of the six OSL inputs, a job drained the way the loop drains it.

use std::path::Path;

use crate::anfis::{MfKind, Model};
use crate::base::{Checked, Validate};
use crate::experiment::Preset;
use crate::tui::app::App;
use crate::tui::input::handle_key;
use crate::tui::keymap::{Key, KeyCode, Keymap};

/// The default preset with `warmup_s` of warm-up and a time limit, so tests stay fast.
pub fn preset_with(warmup_s: f64, time_limit_s: f64) -> Checked<Preset> {
    let mut p = Preset::load(Path::new("presets/default.ron"))
        .expect("default preset")
        .into_inner();
    p.episode.warmup_s = warmup_s;
    p.episode.time_limit_s = time_limit_s;
    p.check().expect("valid")
}

/// The default preset with a 20 s warm-up.
pub fn preset() -> Checked<Preset> {
    preset_with(20.0, 300.0)
}

/// An app on [`preset`], with the default keys.
pub fn app() -> App {
    App::new(preset(), Keymap::default()).expect("app")
}

pub fn press(app: &mut App, c: char) {
    handle_key(app, Key::ch(c));
}

pub fn code(app: &mut App, k: KeyCode) {
    handle_key(app, Key::plain(k));
}

/// A grid model over the six OSL inputs (untrained: its consequents are 0).
pub fn six_input_model() -> Model {
    let names: Vec<String> = crate::nav::InputRow::PAPER
        .names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let ranges = [
        [-0.5, 1.5],
        [-1.0, 1.0],
        [0.0, 20.0],
        [0.0, 100.0],
        [-50.0, 50.0],
        [0.0, 6.3],
    ];
    Model::grid(
        &names,
        &ranges,
        &[2; 6],
        MfKind::Gauss,
        "psi_c",
        [-3.2, 3.2],
    )
    .expect("grid")
}

/// Drains the running job into the app the way the loop does, until it ends.
pub fn drain(a: &mut App) {
    while let Some(job) = a.training_mut().job_mut() {
        match job.try_recv() {
            Some(m) => a.on_job_msg(m),
            None => std::thread::sleep(std::time::Duration::from_millis(1)),
        }
    }
}

/// z = sinc(x) sinc(y) on an 11 x 11 grid (Jang's example) as a CSV file in `dir`.
pub fn sinc_csv(dir: &Path) -> std::path::PathBuf {
    let mut csv = String::from("a,b,z\n");
    let sinc = |v: f64| if v == 0.0 { 1.0 } else { v.sin() / v };
    for i in 0..11 {
        for j in 0..11 {
            let (x, y) = (-10.0 + 2.0 * i as f64, -10.0 + 2.0 * j as f64);
            csv.push_str(&format!("{x},{y},{}\n", sinc(x) * sinc(y)));
        }
    }
    let data = dir.join("sinc.csv");
    std::fs::write(&data, csv).expect("write the CSV");
    data
}
