//! RON model files (exact round trip, validation naming the field, atomic save) and CSV
//! data files (located errors).

use anfis_osl::anfis::file::{from_ron, to_ron};
use anfis_osl::anfis::{
    Control, MfKind, Model, TrainData, TrainParams, load_model, read_csv, save_model,
};
use proptest::prelude::*;
use std::path::Path;

fn trained(kind: MfKind) -> Model {
    let x: Vec<f64> = (0..60)
        .flat_map(|i| [i as f64 * 0.1, (i as f64 * 0.37).sin()])
        .collect();
    let y: Vec<f64> = x.chunks_exact(2).map(|r| r[0] * r[1] + 0.1).collect();
    let data = TrainData::new(x, y, 2).unwrap();
    let p = TrainParams {
        mfs: vec![2, 3],
        mf_kind: kind,
        epochs: 5,
        ..Default::default()
    };
    p.check()
        .unwrap()
        .fit(&data, None, |_, _| Control::Continue)
        .unwrap()
        .model
}

#[test]
fn save_load_round_trip_is_exact() {
    let dir = tempfile::tempdir().unwrap();
    for kind in MfKind::ALL {
        let m = trained(kind);
        let path = dir.path().join("m.ron");
        save_model(&m, &path).unwrap();
        let back = load_model(&path).unwrap();
        assert_eq!(back, m);
        assert!(back.training.as_ref().unwrap().rmse_train.len() == 5);
    }
    // Only the model file is left: the temporary file was renamed.
    let names: Vec<_> = std::fs::read_dir(dir.path())
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names, ["m.ron"]);
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 64,
        // The same cases every run (determinism): a failure is the code's, not the draw's.
        rng_seed: proptest::test_runner::RngSeed::Fixed(1),
        ..ProptestConfig::default()
    })]
    #[test]
    fn round_trip_of_arbitrary_values(v in proptest::collection::vec(-1e300f64..1e300, 12), w in 1e-300f64..1e300) {
        let mut m = trained(MfKind::Gauss);
        m.set_consequents(v.iter().cycle().take(m.consequents().len()).copied().collect()).unwrap();
        let mut p = m.premise_params();
        p[0] = w;
        p[1] = v[0];
        m.set_premise_params(&p).unwrap();
        let back = from_ron(&to_ron(&m).unwrap(), Path::new("x.ron")).unwrap();
        prop_assert_eq!(back, m);
    }
}

fn load_err(text: &str) -> String {
    from_ron(text, Path::new("bad.ron"))
        .unwrap_err()
        .to_string()
}

#[test]
fn loading_names_the_bad_field() {
    let good = to_ron(&trained(MfKind::Gauss)).unwrap();
    let e = load_err(&good.replacen("params: [", "params: [-", 1));
    assert!(
        e.contains("bad.ron") && e.contains("inputs[0].mfs[0].params[0]") && e.contains("positive"),
        "{e}"
    );
    let e = load_err(&good.replacen("\"gaussmf\"", "\"foomf\"", 1));
    assert!(
        e.contains("inputs[0].mfs[0].kind") && e.contains("trimf"),
        "{e}"
    );
    // A MATLAB type with the wrong parameter count, and one whose breakpoints are unordered.
    let e = load_err(&good.replacen("\"gaussmf\"", "\"trimf\"", 1));
    assert!(
        e.contains("inputs[0].mfs[0].params") && e.contains("trimf needs 3"),
        "{e}"
    );
    let mut tri = trained(MfKind::Tri);
    tri.inputs[0].mfs[0] = anfis_osl::anfis::Mf::Tri {
        a: 1.0,
        b: 0.0,
        c: 2.0,
    };
    let e = load_err(&to_ron(&tri).unwrap());
    assert!(
        e.contains("inputs[0].mfs[0].params[1]") && e.contains("non-decreasing"),
        "{e}"
    );
    let e = load_err(&good.replacen("version: 1", "version: 7", 1));
    assert!(e.contains("version"), "{e}");
    // Rules other than the grid are a rule list (genfis from clusters): one dropped leaves
    // a consequent row too many; a repeated or out-of-range one is refused where it is.
    let e = load_err(&good.replacen("rules: [[1, 1], ", "rules: [", 1));
    assert!(
        e.contains("consequents") && e.contains("6 rows, one per rule (5)"),
        "{e}"
    );
    let e = load_err(&good.replacen("rules: [[1, 1]", "rules: [[1, 2]", 1));
    assert!(
        e.contains("rules[1]") && e.contains("the same antecedents as rules[0]"),
        "{e}"
    );
    let e = load_err(&good.replacen("rules: [[1, 1]", "rules: [[1, 0]", 1));
    assert!(e.contains("rules[0][1]") && e.contains("1-based"), "{e}");
    let e = load_err(&good.replacen("consequents: [[", "consequents: [[1.0, ", 1));
    assert!(
        e.contains("consequents[0]") && e.contains("4 values"),
        "{e}"
    );
    let e = load_err(&good.replacen("params: [", "params: [1.0, ", 1));
    assert!(
        e.contains("inputs[0].mfs[0].params") && e.contains("3 values"),
        "{e}"
    );
    let e = load_err(&good.replacen("epochs_run: 5", "epochs_run: 4", 1));
    assert!(e.contains("training.rmse_train"), "{e}");
    let e = load_err(&good[..good.len() / 2]);
    assert!(e.contains("bad.ron") && e.contains("line"), "{e}");
    let e = load_model(Path::new("/nonexistent/m.ron"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("/nonexistent/m.ron"), "{e}");
}

#[test]
fn csv_files_give_located_errors() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("d.csv");
    std::fs::write(&path, "ux,uy,out\n1,2,3\n4,5,6\n").unwrap();
    let d = read_csv(&path).unwrap().into_train_data().unwrap();
    assert_eq!(d.input_names, ["ux", "uy"]);
    assert_eq!(d.output_name, "out");
    assert_eq!(d.x, [1.0, 2.0, 4.0, 5.0]);
    std::fs::write(&path, "1,2,3\n4,5,6\n7,8,x\n").unwrap();
    let e = read_csv(&path).unwrap_err().to_string();
    assert!(e.contains("d.csv") && e.contains("line 3, column 3"), "{e}");
    assert!(
        read_csv(&dir.path().join("missing.csv"))
            .unwrap_err()
            .to_string()
            .contains("missing.csv")
    );
}

#[test]
fn a_model_without_rules_is_refused_naming_rules() {
    let input = r#"(name: "x", range: (0.0, 1.0), mfs: [(label: "a", kind: "gaussmf", params: [0.5, 0.0]), (label: "b", kind: "gaussmf", params: [0.5, 1.0])])"#;
    let text = format!(
        r#"(format: "anfis-osl-model", version: 1, name: "w", inputs: [{}], output: (name: "y", range: (0.0, 1.0)), rules: [], consequents: [], training: None)"#,
        vec![input; 64].join(",")
    );
    let e = from_ron(&text, Path::new("wide.ron"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("wide.ron: rules: no rules"), "{e}");
}

#[test]
fn shipped_models_load_and_save_to_the_same_bytes() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let mut seen = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "ron") {
            continue;
        }
        let text = std::fs::read_to_string(&path).unwrap();
        let model = from_ron(&text, &path).unwrap();
        assert_eq!(to_ron(&model).unwrap(), text, "{}", path.display());
        seen += 1;
    }
    assert!(seen >= 5, "{seen} shipped models");
}

#[test]
fn constant_output_models_round_trip_and_old_files_read_as_linear() {
    use anfis_osl::anfis::OutputKind;
    let x: Vec<f64> = (0..60)
        .flat_map(|i| [i as f64 * 0.1, (i as f64 * 0.37).sin()])
        .collect();
    let y: Vec<f64> = x.chunks_exact(2).map(|r| r[0] * r[1] + 0.1).collect();
    let data = TrainData::new(x, y, 2).unwrap();
    let p = TrainParams {
        mfs: vec![2, 3],
        output: OutputKind::Constant,
        epochs: 5,
        ..Default::default()
    };
    let m = p
        .check()
        .unwrap()
        .fit(&data, None, |_, _| Control::Continue)
        .unwrap()
        .model;
    assert_eq!(m.output, OutputKind::Constant);
    let text = to_ron(&m).unwrap();
    assert!(
        text.contains("kind: Some(\"constant\")") || text.contains("kind: \"constant\""),
        "{text}"
    );
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("c.ron");
    save_model(&m, &path).unwrap();
    assert_eq!(load_model(&path).unwrap(), m);
    // A linear model's file has no output kind (the files written before it existed).
    let lin = to_ron(&trained(MfKind::Gauss)).unwrap();
    assert!(
        !lin.contains("constant") && !lin.contains("kind: Some"),
        "{lin}"
    );
    let e = load_err(&text.replacen("\"constant\"", "\"quadratic\"", 1));
    assert!(e.contains("output.kind") && e.contains("quadratic"), "{e}");
}
