//! MATLAB Fuzzy Logic Toolbox `.fis` text files (method.md section 6) for first-order Sugeno
//! systems with inputs of any MF type MATLAB's `anfis` trains (one type per input) and one
//! linear or constant output MF per rule: the form MATLAB's `anfis` produces. Writing keeps names and labels and prints every number exactly (shortest
//! round-trip form, at most 17 significant digits); reading refuses what this model cannot
//! represent, naming the section and line (`fis_read`).

use std::fmt::Write as _;

use super::model::Model;

pub use super::fis_read::{parse_fis, read_fis};

/// The model as MATLAB .fis text: `[System]`, one `[InputK]` per input, `[Output1]` with
/// one linear or constant MF per rule, `[Rules]` in grid order; [`parse_fis`] reads it back exactly.
pub fn to_fis(model: &Model) -> String {
    let mut s = String::new();
    let n = model.n_inputs();
    let rules = model.n_rules();
    let _ = writeln!(
        s,
        "[System]\nName='{}'\nType='sugeno'\nVersion=2.0",
        quote(&model.name)
    );
    let _ = writeln!(s, "NumInputs={n}\nNumOutputs=1\nNumRules={rules}");
    let _ = writeln!(
        s,
        "AndMethod='prod'\nOrMethod='probor'\nImpMethod='prod'\nAggMethod='sum'\nDefuzzMethod='wtaver'"
    );
    for (i, v) in model.inputs.iter().enumerate() {
        let _ = writeln!(
            s,
            "\n[Input{}]\nName='{}'\nRange=[{} {}]\nNumMFs={}",
            i + 1,
            quote(&v.name),
            v.range[0],
            v.range[1],
            v.mfs.len()
        );
        for (k, (mf, label)) in v.mfs.iter().zip(&v.labels).enumerate() {
            let params: Vec<String> = mf.params().iter().map(|p| p.to_string()).collect();
            let _ = writeln!(
                s,
                "MF{}='{}':'{}',[{}]",
                k + 1,
                quote(label),
                mf.kind().matlab_name(),
                params.join(" ")
            );
        }
    }
    let _ = writeln!(
        s,
        "\n[Output1]\nName='{}'\nRange=[{} {}]\nNumMFs={rules}",
        quote(&model.output_name),
        model.output_range[0],
        model.output_range[1]
    );
    // MATLAB writes a constant output MF with its one parameter.
    let skip = n - model.regressors();
    for (r, c) in model.consequents().chunks_exact(n + 1).enumerate() {
        let params: Vec<String> = c[skip..].iter().map(|p| p.to_string()).collect();
        let _ = writeln!(
            s,
            "MF{}='out1mf{}':'{}',[{}]",
            r + 1,
            r + 1,
            model.output.name(),
            params.join(" ")
        );
    }
    let _ = writeln!(s, "\n[Rules]");
    for r in 0..rules {
        let ante: Vec<String> = model.rule(r).iter().map(|k| (k + 1).to_string()).collect();
        let _ = writeln!(s, "{}, {} (1) : 1", ante.join(" "), r + 1);
    }
    s
}

/// Names may not hold a quote in .fis text.
fn quote(name: &str) -> String {
    name.replace('\'', "")
}
