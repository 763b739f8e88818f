//! An exported .fis loads in GNU Octave's fuzzy-logic-toolkit (`readfis`) and `evalfis` gives
//! the outputs of `anfis-osl predict`. `.ci/run` installs Octave; without it the test says so
//! and passes vacuously.

use std::process::Command;

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_anfis-osl"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

#[test]
fn octave_evalfis_matches_predict() {
    // Needs the real Octave: fails without it (`bash .ci/run` installs it), never skips.
    assert!(
        Command::new("octave").arg("--version").output().is_ok(),
        "octave is not installed (apt-get install octave-fuzzy-logic-toolkit)"
    );
    let dir = tempfile::tempdir().expect("tempdir");
    let fis = dir.path().join("fu.fis");
    let out = bin()
        .args(["export", "--model", "models/fu-anfis.ron", "--fis"])
        .arg(&fis)
        .output()
        .expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    // Rows spread inside every input's range (Octave's evalfis refuses values outside it).
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/fu-anfis.ron");
    let model = anfis_osl::anfis::load_model(&path).expect("shipped model");
    let rows: Vec<String> = (0..25)
        .map(|k| {
            let cells: Vec<String> = model
                .inputs
                .iter()
                .enumerate()
                .map(|(i, v)| {
                    // A different sweep per input, so the rows are not all on one diagonal.
                    let t = ((k * (i + 3)) % 25) as f64 / 24.0;
                    (v.range[0] + (v.range[1] - v.range[0]) * (0.02 + 0.96 * t)).to_string()
                })
                .collect();
            cells.join(",")
        })
        .collect();
    let data = dir.path().join("x.csv");
    std::fs::write(&data, rows.join("\n") + "\n").expect("write");
    let ours = bin()
        .args(["predict", "--model", "models/fu-anfis.ron", "--data"])
        .arg(&data)
        .output()
        .expect("runs");
    assert!(
        ours.status.success(),
        "{}",
        String::from_utf8_lossy(&ours.stderr)
    );
    let script = format!(
        "pkg load fuzzy-logic-toolkit\nfis = readfis('{}');\nx = csvread('{}');\nprintf('%.17g\\n', evalfis(x, fis));\n",
        fis.display(),
        data.display()
    );
    let oct = Command::new("octave")
        .args(["--no-gui", "--no-window-system", "-q", "--eval", &script])
        .output()
        .expect("octave runs");
    let parse = |b: &[u8]| -> Vec<f64> {
        String::from_utf8_lossy(b)
            .lines()
            .filter_map(|l| l.trim().parse().ok())
            .collect()
    };
    let (a, b) = (parse(&ours.stdout), parse(&oct.stdout));
    assert_eq!(a.len(), 25, "predict printed {a:?}");
    assert_eq!(
        b.len(),
        25,
        "octave printed {:?}; stderr {}",
        b,
        String::from_utf8_lossy(&oct.stderr)
    );
    for (x, y) in a.iter().zip(&b) {
        assert!(
            (x - y).abs() <= 1e-9 * (1.0 + x.abs()),
            "predict {x} vs evalfis {y}"
        );
    }
}
