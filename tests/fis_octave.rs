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
    if Command::new("octave").arg("--version").output().is_err() {
        eprintln!("SKIPPED: octave is not installed (apt-get install octave-fuzzy-logic-toolkit)");
        return;
    }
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
    // Inputs spread over the data's ranges: u_x, u_y, rho, x, y, psi.
    let rows: Vec<String> = (0..25)
        .map(|k| {
            let t = k as f64 / 24.0;
            format!(
                "{},{},{},{},{},{}",
                0.2 + 1.5 * t,
                -0.3 + 0.6 * t,
                10.0 * t * t,
                20.0 + 30.0 * t,
                -20.0 + 25.0 * t,
                6.2 * t
            )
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
