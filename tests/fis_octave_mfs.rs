//! Every membership-function type against GNU Octave's fuzzy-logic-toolkit: the values of
//! `Mf::eval` against `evalmf` to 1e-12, and a model of each type with linear and with
//! constant outputs, trained by `anfis-osl train --mf TYPE --output KIND`, exported to .fis and evaluated by `evalfis` against `anfis-osl predict`
//! to 1e-9. gbellmf is left out of the second check: the toolkit refuses a gbellmf whose b
//! is not an integer, which training gives (MATLAB allows it); tests/anfis_fis.rs checks
//! gbellmf models by their own round trip instead. Octave is a real part of these tests
//! (`.ci/run` installs it): without it they fail.

use anfis_osl::anfis::{Mf, MfKind};
use std::process::Command;

fn bin() -> Command {
    let mut c = Command::new(env!("CARGO_BIN_EXE_anfis-osl"));
    c.current_dir(env!("CARGO_MANIFEST_DIR"));
    c
}

/// Runs an Octave script with the toolkit loaded and returns the numbers it printed.
fn octave(script: &str) -> Vec<f64> {
    let full = format!("pkg load fuzzy-logic-toolkit\n{script}");
    let out = Command::new("octave")
        .args(["--no-gui", "--no-window-system", "-q", "--eval", &full])
        .output()
        .expect("GNU Octave runs (apt-get install octave-fuzzy-logic-toolkit)");
    assert!(
        out.status.success(),
        "octave failed: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| l.trim().parse().ok())
        .collect()
}

/// One parameter set per type that the toolkit accepts (strict breakpoints, integer
/// gbellmf b) and where its definitions agree with MATLAB's (dsigmf's difference is
/// non-negative, so Octave's clamp and MATLAB's absolute value coincide).
fn cases() -> Vec<Mf> {
    vec![
        Mf::Gauss { sigma: 0.8, c: 0.3 },
        Mf::GBell {
            a: 1.1,
            b: 3.0,
            c: -0.2,
        },
        Mf::Tri {
            a: -1.3,
            b: 0.4,
            c: 1.9,
        },
        Mf::Trap {
            a: -1.7,
            b: -0.5,
            c: 0.8,
            d: 1.6,
        },
        Mf::Gauss2 {
            sigma1: 0.6,
            c1: -0.4,
            sigma2: 0.9,
            c2: 0.7,
        },
        Mf::Pi {
            a: -1.8,
            b: -0.3,
            c: 0.2,
            d: 1.5,
        },
        Mf::DSig {
            a1: 4.0,
            c1: -0.9,
            a2: 4.0,
            c2: 0.8,
        },
        Mf::PSig {
            a1: 3.0,
            c1: -0.7,
            a2: -5.0,
            c2: 1.1,
        },
        Mf::Sig { a: -2.7, c: 0.35 },
        Mf::S { a: -1.2, b: 1.4 },
        Mf::Z { a: -0.6, b: 1.7 },
    ]
}

#[test]
fn every_mf_type_matches_octave_evalmf() {
    let mfs = cases();
    let kinds: Vec<MfKind> = mfs.iter().map(Mf::kind).collect();
    assert_eq!(kinds, MfKind::ALL.to_vec(), "a case per type");
    // Points across every branch, the breakpoints themselves included.
    let mut xs: Vec<f64> = (0..=80).map(|k| -2.0 + 4.0 * k as f64 / 80.0).collect();
    for mf in &mfs {
        xs.extend(mf.params());
    }
    // evalmf takes a strictly increasing domain.
    xs.sort_by(f64::total_cmp);
    xs.dedup();
    let xs_text: Vec<String> = xs.iter().map(|x| format!("{x:?}")).collect();
    let mut script = format!("x = [{}];\n", xs_text.join(" "));
    for mf in &mfs {
        let p: Vec<String> = mf.params().iter().map(|v| format!("{v:?}")).collect();
        script += &format!(
            "printf('%.17g\\n', evalmf(x, [{}], '{}'));\n",
            p.join(" "),
            mf.kind().matlab_name()
        );
    }
    let got = octave(&script);
    assert_eq!(got.len(), xs.len() * mfs.len(), "octave printed {got:?}");
    let mut worst = 0.0f64;
    for (mf, theirs) in mfs.iter().zip(got.chunks_exact(xs.len())) {
        for (x, t) in xs.iter().zip(theirs) {
            let ours = mf.eval(*x);
            worst = worst.max((ours - t).abs());
            assert!(
                (ours - t).abs() <= 1e-12,
                "{} at x = {x}: ours {ours}, evalmf {t}",
                mf.kind().matlab_name()
            );
        }
    }
    eprintln!(
        "evalmf: {} types x {} points, largest difference {worst:e}",
        mfs.len(),
        xs.len()
    );
}

fn run_ok(cmd: &mut Command) -> String {
    let out = cmd.output().expect("runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

#[test]
fn a_trained_model_of_each_type_matches_octave_evalfis() {
    let dir = tempfile::tempdir().expect("tempdir");
    // y = sin(2 x1) x2 + 0.3 x1 on a 12 x 12 grid over [-1, 1]^2.
    let mut rows = vec!["x1,x2,y".to_string()];
    for i in 0..12 {
        for j in 0..12 {
            let (a, b) = (-1.0 + i as f64 / 5.5, -1.0 + j as f64 / 5.5);
            rows.push(format!("{a},{b},{}", (2.0 * a).sin() * b + 0.3 * a));
        }
    }
    let data = dir.path().join("d.csv");
    std::fs::write(&data, rows.join("\n") + "\n").expect("write");
    // Inside the ranges (evalfis refuses values outside them), off the training grid.
    let probe: Vec<String> = (0..30)
        .map(|k| {
            let t = k as f64 / 29.0;
            let u = ((k * 7) % 30) as f64 / 29.0;
            format!("{},{}", -0.98 + 1.96 * t, -0.98 + 1.96 * u)
        })
        .collect();
    let x = dir.path().join("x.csv");
    std::fs::write(&x, probe.join("\n") + "\n").expect("write");
    // Every type but gbellmf, with linear (first-order) and constant (zero-order) outputs.
    // And rule lists from clusters (gaussmf inputs, one MF per rule on each input).
    let mut cases: Vec<(String, Vec<&str>, &str)> = MfKind::ALL
        .into_iter()
        .filter(|k| *k != MfKind::GBell)
        .flat_map(|k| {
            [
                (
                    k.matlab_name().to_string(),
                    vec!["--mf", k.matlab_name(), "--mfs", "3"],
                    "linear",
                ),
                (
                    k.matlab_name().to_string(),
                    vec!["--mf", k.matlab_name(), "--mfs", "3"],
                    "constant",
                ),
            ]
        })
        .collect();
    for output in ["linear", "constant"] {
        let sub = vec!["--genfis", "subclust", "--radius", "0.4"];
        cases.push(("subclust".to_string(), sub, output));
        let fcm = vec!["--genfis", "fcm", "--clusters", "5"];
        cases.push(("fcm".to_string(), fcm, output));
    }
    let mut ours = Vec::new();
    let mut script = format!("x = csvread('{}');\n", x.display());
    for (kind, how, output) in &cases {
        let name = format!("{kind}-{output}");
        let model = dir.path().join(format!("{name}.ron"));
        let fis = dir.path().join(format!("{name}.fis"));
        run_ok(
            bin()
                .args(["train", "--epochs", "8", "--step", "0.05"])
                .args(how)
                .args(["--output", output])
                .arg("--data")
                .arg(&data)
                .arg("--out")
                .arg(&model),
        );
        run_ok(
            bin()
                .arg("export")
                .arg("--model")
                .arg(&model)
                .arg("--fis")
                .arg(&fis),
        );
        let text = std::fs::read_to_string(&fis).expect("fis");
        assert!(text.contains(&format!("'out1mf1':'{output}',[")), "{text}");
        if how[0] == "--genfis" {
            // One rule per cluster: as many rules as each input has MFs (not their grid).
            let count = |key: &str| {
                text.lines()
                    .find_map(|l| l.strip_prefix(key))
                    .and_then(|v| v.trim().parse::<usize>().ok())
            };
            let (rules, mfs) = (count("NumRules="), count("NumMFs="));
            assert!(
                rules.is_some_and(|r| r >= 2) && rules == mfs,
                "{name}: {text}"
            );
        }
        let printed = run_ok(
            bin()
                .arg("predict")
                .arg("--model")
                .arg(&model)
                .arg("--data")
                .arg(&x),
        );
        let values: Vec<f64> = printed
            .lines()
            .filter_map(|l| l.trim().parse().ok())
            .collect();
        assert_eq!(
            values.len(),
            probe.len(),
            "{name}: predict printed {printed}"
        );
        ours.push(values);
        script += &format!(
            "printf('%.17g\\n', evalfis(x, readfis('{}')));\n",
            fis.display()
        );
    }
    let theirs = octave(&script);
    assert_eq!(
        theirs.len(),
        probe.len() * cases.len(),
        "octave printed {theirs:?}"
    );
    for (((kind, _, output), o), t) in cases
        .iter()
        .zip(&ours)
        .zip(theirs.chunks_exact(probe.len()))
    {
        let worst = o
            .iter()
            .zip(t)
            .map(|(a, b)| (a - b).abs() / (1.0 + a.abs()))
            .fold(0.0, f64::max);
        let name = format!("{kind} {output}");
        eprintln!("{name}: predict vs evalfis, largest relative difference {worst:e}");
        assert!(worst <= 1e-9, "{name}: predict {o:?} vs evalfis {t:?}");
    }
    // The trained trimf model still has ordered breakpoints (training kept them).
    let tri = anfis_osl::anfis::load_model(&dir.path().join("trimf-linear.ron")).expect("model");
    assert!(
        tri.inputs
            .iter()
            .flat_map(|v| &v.mfs)
            .all(|mf| mf.check().is_none())
    );
}
