//! MATLAB .fis export and import: exact round trip, hand-computed values, located errors.

use std::path::Path;

use anfis_osl::anfis::{load_model, parse_fis, to_fis};
use approx::assert_relative_eq;

/// Two inputs, two gaussmf each, four linear rules, written by hand.
const HAND: &str = "[System]
Name='hand'
Type='sugeno'
Version=2.0
NumInputs=2
NumOutputs=1
NumRules=4
AndMethod='prod'
OrMethod='probor'
ImpMethod='prod'
AggMethod='sum'
DefuzzMethod='wtaver'

[Input1]
Name='a'
Range=[0 2]
NumMFs=2
MF1='lo':'gaussmf',[1 0]
MF2='hi':'gaussmf',[1 2]

[Input2]
Name='b'
Range=[0 1]
NumMFs=2
MF1='lo':'gaussmf',[0.5 0]
MF2='hi':'gaussmf',[0.5 1]

[Output1]
Name='out'
Range=[-1 5]
NumMFs=4
MF1='r1':'linear',[1 0 0]
MF2='r2':'linear',[0 1 0]
MF3='r3':'linear',[0 0 2]
MF4='r4':'linear',[1 1 1]

[Rules]
1 1, 1 (1) : 1
1 2, 2 (1) : 1
2 1, 3 (1) : 1
2 2, 4 (1) : 1
";

#[test]
fn hand_written_fis_evaluates_to_hand_computed_values() {
    let m = parse_fis(HAND, Path::new("hand.fis")).expect("valid");
    assert_eq!(m.inputs[0].labels, ["lo", "hi"]);
    let (a, b) = (0.5f64, 0.25f64);
    let g = |x: f64, s: f64, c: f64| (-(x - c).powi(2) / (2.0 * s * s)).exp();
    let w = [
        g(a, 1.0, 0.0) * g(b, 0.5, 0.0),
        g(a, 1.0, 0.0) * g(b, 0.5, 1.0),
        g(a, 1.0, 2.0) * g(b, 0.5, 0.0),
        g(a, 1.0, 2.0) * g(b, 0.5, 1.0),
    ];
    let f = [a, b, 2.0, a + b + 1.0];
    let expected = w.iter().zip(f).map(|(w, f)| w * f).sum::<f64>() / w.iter().sum::<f64>();
    assert_relative_eq!(
        m.eval(&[a, b]).expect("eval"),
        expected,
        max_relative = 1e-14
    );
    // Rules listed out of order land on the same grid cells.
    let shuffled = HAND.replace(
        "1 1, 1 (1) : 1\n1 2, 2 (1) : 1",
        "1 2, 2 (1) : 1\n1 1, 1 (1) : 1",
    );
    let m2 = parse_fis(&shuffled, Path::new("s.fis")).expect("valid");
    assert_eq!(
        m2.eval(&[a, b]).expect("eval"),
        m.eval(&[a, b]).expect("eval")
    );
}

#[test]
fn export_import_round_trip_is_exact() {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/fu-anfis.ron");
    let m = load_model(&path).expect("shipped model");
    let back = parse_fis(&to_fis(&m), Path::new("fu.fis")).expect("re-import");
    assert_eq!(
        back.inputs, m.inputs,
        "names, ranges, MF parameters and labels, bit for bit"
    );
    assert_eq!(back.consequents(), m.consequents());
    assert_eq!(back.output_range, m.output_range);
    for x in [
        [1.0, 0.1, 2.0, 40.0, -3.0, 3.0],
        [0.3, -0.2, 0.0, 25.0, 5.0, 1.0],
    ] {
        assert_eq!(back.eval(&x).expect("eval"), m.eval(&x).expect("eval"));
    }
    // And for a hand-written file: parse -> write -> parse gives the same model.
    let h = parse_fis(HAND, Path::new("hand.fis")).expect("valid");
    assert_eq!(
        parse_fis(&to_fis(&h), Path::new("again.fis"))
            .expect("valid")
            .inputs,
        h.inputs
    );
}

fn error_of(text: &str) -> String {
    match parse_fis(text, Path::new("bad.fis")) {
        Ok(_) => panic!("accepted a bad .fis"),
        Err(e) => e.to_string(),
    }
}

#[test]
fn refuses_what_it_cannot_represent_with_located_errors() {
    let e = error_of(&HAND.replace("Type='sugeno'", "Type='mamdani'"));
    assert!(
        e.starts_with("bad.fis: line 3 ([System])") && e.contains("Sugeno"),
        "{e}"
    );
    let e = error_of(&HAND.replace("MF2='hi':'gaussmf',[1 2]", "MF2='hi':'trimf',[1 2 3]"));
    assert!(
        e.contains("line 19 ([Input1])") && e.contains("trimf"),
        "{e}"
    );
    let e = error_of(&HAND.replace("2 2, 4 (1) : 1", "2 2, 4 (1) : 2"));
    assert!(e.contains("line 41 ([Rules])") && e.contains("OR"), "{e}");
    let e = error_of(&HAND.replace("2 2, 4 (1) : 1\n", ""));
    assert!(e.contains("[Rules]") && e.contains("3 rule lines"), "{e}");
    let e = error_of(&HAND.replace("NumRules=4", "NumRules=5"));
    assert!(
        e.contains("([Output1])") && e.contains("NumMFs=4: needs one output MF per rule (5)"),
        "{e}"
    );
    // Rules other than the whole grid are a rule list (as genfis from clusters writes).
    let three = HAND
        .replace("NumRules=4", "NumRules=3")
        .replace("NumMFs=4", "NumMFs=3")
        .replace("MF4='r4':'linear',[1 1 1]\n", "")
        .replace("2 2, 4 (1) : 1\n", "");
    let m = parse_fis(&three, Path::new("three.fis")).expect("a rule list");
    assert_eq!(m.n_rules(), 3);
    assert!(matches!(m.rule_base(), anfis_osl::anfis::RuleBase::List(_)));
    let back = parse_fis(&anfis_osl::anfis::to_fis(&m), Path::new("back.fis")).expect("back");
    assert_eq!(back, m, "a rule list is written and read back exactly");
    // Constant outputs are read (below); mixing them with linear ones is not.
    let e = error_of(&HAND.replace("MF4='r4':'linear',[1 1 1]", "MF4='r4':'constant',[1]"));
    assert!(
        e.contains("([Output1])") && e.contains("one output MF type"),
        "{e}"
    );
    let e = error_of(&HAND.replace("MF4='r4':'linear',[1 1 1]", "MF4='r4':'triangular',[1]"));
    assert!(
        e.contains("([Output1])") && e.contains("constant or linear"),
        "{e}"
    );
    let e = error_of(&HAND.replace("MF3='r3':'linear',[0 0 2]", "MF3='r3':'linear',[0 2]"));
    assert!(e.contains("line 34") && e.contains("3 parameters"), "{e}");
    let e = error_of(&HAND.replace("2 1, 3 (1) : 1", "1 1, 3 (1) : 1"));
    assert!(e.contains("line 40") && e.contains("earlier rule"), "{e}");
    let e = error_of(&HAND.replace("2 1, 3 (1) : 1", "0 1, 3 (1) : 1"));
    assert!(
        e.contains("line 40") && e.contains("no 0 or negated"),
        "{e}"
    );
    let e = error_of(&HAND.replace("MF1='lo':'gaussmf',[1 0]", "MF1='lo':'gaussmf',[0 0]"));
    assert!(
        e.contains("line 18") && e.contains("width 0 must be positive"),
        "{e}"
    );
    // Every type MATLAB's anfis trains is read; each keeps its constraints.
    let tri = HAND
        .replace("MF1='lo':'gaussmf',[1 0]", "MF1='lo':'trimf',[-1 0 1]")
        .replace("MF2='hi':'gaussmf',[1 2]", "MF2='hi':'trimf',[2 1 3]");
    let e = error_of(&tri);
    assert!(
        e.contains("line 19 ([Input1])") && e.contains("non-decreasing"),
        "{e}"
    );
    let ok = parse_fis(&tri.replace("[2 1 3]", "[1 2 3]"), Path::new("tri.fis")).expect("valid");
    assert_eq!(ok.inputs[0].mfs[1].params(), vec![1.0, 2.0, 3.0]);
    let e = error_of(&HAND.replace("[Input2]", "[InputTwo]"));
    assert!(e.contains("[Input2] is missing"), "{e}");
    let e = error_of(&HAND.replace("Range=[0 1]", "Range=[0 x]"));
    assert!(e.contains("line 23") && e.contains("`x`"), "{e}");
}

#[test]
fn every_mf_type_round_trips_through_fis_text() {
    use anfis_osl::anfis::{MfKind, Model};
    let names = vec!["u".to_string(), "v".to_string()];
    for kind in MfKind::ALL {
        let mut m = Model::grid(
            &names,
            &[[-1.0, 2.0], [0.0, 0.5]],
            &[3, 2],
            kind,
            "y",
            [0.0, 1.0],
        )
        .expect("grid");
        let c: Vec<f64> = (0..m.consequents().len())
            .map(|k| k as f64 * 0.37 - 1.1)
            .collect();
        m.set_consequents(c).expect("consequents");
        let text = to_fis(&m);
        assert!(
            text.contains(&format!(":'{}',[", kind.matlab_name())),
            "{text}"
        );
        let back = parse_fis(&text, Path::new("k.fis")).expect("valid");
        assert_eq!(back.inputs, m.inputs, "{}", kind.matlab_name());
        assert_eq!(back.consequents(), m.consequents());
    }
}

#[test]
fn constant_outputs_round_trip_with_one_parameter_per_rule() {
    use anfis_osl::anfis::{MfKind, Model, OutputKind};
    let names = vec!["u".to_string(), "v".to_string()];
    let mut m = Model::grid(
        &names,
        &[[-1.0, 2.0], [0.0, 0.5]],
        &[3, 2],
        MfKind::Trap,
        "y",
        [0.0, 1.0],
    )
    .expect("grid")
    .with_output(OutputKind::Constant);
    let c: Vec<f64> = (0..m.n_rules())
        .flat_map(|j| [0.0, 0.0, j as f64 * 0.25 - 0.3])
        .collect();
    m.set_consequents(c).expect("consequents");
    let text = to_fis(&m);
    assert!(text.contains("MF1='out1mf1':'constant',[-0.3]"), "{text}");
    let back = parse_fis(&text, Path::new("c.fis")).expect("valid");
    assert_eq!(back, m);
    assert_eq!(
        back.eval(&[0.4, 0.1]).unwrap(),
        m.eval(&[0.4, 0.1]).unwrap()
    );
    let e = error_of(&text.replace("'constant',[-0.3]", "'constant',[-0.3 1]"));
    assert!(e.contains("constant needs 1 parameters"), "{e}");
}
