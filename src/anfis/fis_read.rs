//! Reading MATLAB .fis files (see `fis`): the system, input, output and rule lines
//! (split by `fis_lex`), each checked against what a Sugeno ANFIS (a grid or a rule list)
//! can hold; errors name the section and line.

use std::path::Path;

use super::error::Result;
use super::fis_lex::{Parser, split_sections};
use super::mf::{Mf, MfKind};
use super::model::{InputVar, Model, checked_rules};
use super::output::OutputKind;
use super::rule_base::RuleBase;

/// Reads a MATLAB .fis file (a Sugeno system with any input MF type MATLAB's `anfis`
/// trains, as `anfis` writes it) into a validated model; errors name the section and line.
pub fn read_fis(path: &Path) -> Result<Model> {
    let text = super::data::read_text(path, crate::base::read::MAX_MODEL_FILE)?;
    parse_fis(&text, path)
}

/// Parses .fis text (see [`read_fis`]); `path` names it in errors.
pub fn parse_fis(text: &str, path: &Path) -> Result<Model> {
    let p = Parser {
        path: path.to_path_buf(),
        sections: split_sections(text, path)?,
    };
    let sys = p.section("[System]")?;
    let (ty, ty_line) = p.string(sys, "Type")?;
    if ty != "sugeno" {
        return Err(p.err(
            sys.name,
            ty_line,
            format!("Type='{ty}': only first-order Sugeno systems can be imported"),
        ));
    }
    for (key, want) in [("AndMethod", "prod"), ("DefuzzMethod", "wtaver")] {
        let (v, line) = p.string(sys, key)?;
        if v != want {
            return Err(p.err(sys.name, line, format!("{key}='{v}': ANFIS needs '{want}'")));
        }
    }
    let (name, _) = p.string(sys, "Name")?;
    let (n, _) = p.count(sys, "NumInputs")?;
    let (outs, outs_line) = p.count(sys, "NumOutputs")?;
    if outs != 1 {
        return Err(p.err(
            sys.name,
            outs_line,
            format!("NumOutputs={outs}: a Sugeno ANFIS has exactly 1 output"),
        ));
    }
    let (n_rules, rules_line) = p.count(sys, "NumRules")?;
    if n == 0 {
        return Err(p.err(sys.name, sys.line, "NumInputs=0"));
    }
    // No capacity from the file's counts: a huge NumInputs must fail on its missing
    // sections, not allocate.
    let mut inputs = Vec::new();
    for i in 1..=n {
        let sec_name = format!("[Input{i}]");
        let sec = p.section(&sec_name)?;
        let (vname, _) = p.string(sec, "Name")?;
        let range = p.range(sec)?;
        let (m, m_line) = p.count(sec, "NumMFs")?;
        if m == 0 {
            return Err(p.err(sec.name, m_line, "NumMFs=0"));
        }
        let (mut mfs, mut labels) = (Vec::new(), Vec::new());
        for k in 1..=m {
            let (label, kind, params, line) = p.mf(sec, k)?;
            let kind = MfKind::from_matlab_name(&kind).ok_or_else(|| {
                p.err(
                    sec.name,
                    line,
                    format!(
                        "MF{k} is '{kind}': not an input MF type ANFIS trains ({})",
                        all_matlab_names()
                    ),
                )
            })?;
            let mf = Mf::from_params(kind, &params).ok_or_else(|| {
                p.err(
                    sec.name,
                    line,
                    format!(
                        "MF{k}: {} needs {} parameters, got {:?}",
                        kind.matlab_name(),
                        kind.n_params(),
                        params
                    ),
                )
            })?;
            if let Some((q, message)) = mf.check() {
                return Err(p.err(
                    sec.name,
                    line,
                    format!(
                        "MF{k}: {} parameter {}: {message}",
                        kind.matlab_name(),
                        q + 1
                    ),
                ));
            }
            if let Some(first) = mfs.first().map(Mf::kind).filter(|&f| f != kind) {
                return Err(p.err(
                    sec.name,
                    line,
                    format!(
                        "MF{k} is '{}' but MF1 is '{}': ANFIS takes one MF type per input",
                        kind.matlab_name(),
                        first.matlab_name()
                    ),
                ));
            }
            mfs.push(mf);
            labels.push(label);
        }
        inputs.push(InputVar {
            name: vname,
            range,
            mfs,
            labels,
        });
    }
    if n_rules == 0 {
        return Err(p.err(sys.name, rules_line, "NumRules=0: a model needs a rule"));
    }
    let out = p.section("[Output1]")?;
    let (output_name, _) = p.string(out, "Name")?;
    let output_range = p.range(out)?;
    let (m, m_line) = p.count(out, "NumMFs")?;
    if m != n_rules {
        return Err(p.err(
            out.name,
            m_line,
            format!("NumMFs={m}: needs one output MF per rule ({n_rules})"),
        ));
    }
    let mut outputs = Vec::new();
    let mut output = None;
    for k in 1..=m {
        let (_, kind, params, line) = p.mf(out, k)?;
        let Some(this) = OutputKind::from_name(&kind) else {
            return Err(p.err(
                out.name,
                line,
                format!(
                    "MF{k} is '{kind}': only constant or linear (Sugeno) outputs can be imported"
                ),
            ));
        };
        if let Some(first) = output.filter(|&f| f != this) {
            return Err(p.err(
                out.name,
                line,
                format!(
                    "MF{k} is '{kind}' but MF1 is '{}': ANFIS needs one output MF type",
                    OutputKind::name(first)
                ),
            ));
        }
        output = Some(this);
        let want = this.regressors(n) + 1;
        if params.len() != want {
            return Err(p.err(
                out.name,
                line,
                format!(
                    "MF{k}: {kind} needs {want} parameters, got {}",
                    params.len()
                ),
            ));
        }
        // The model keeps n + 1 values per rule; a constant output's slopes are 0.
        let mut full = vec![0.0; n + 1 - want];
        full.extend(params);
        outputs.push(full);
    }
    let rules = p.section("[Rules]")?;
    if rules.raw.len() != n_rules {
        return Err(p.err(
            rules.name,
            rules.line,
            format!("{} rule lines for NumRules={n_rules}", rules.raw.len()),
        ));
    }
    // Every rule's antecedents (0-based) and output MF, in file order; a duplicate is refused
    // where it stands.
    let mut list: Vec<Vec<usize>> = Vec::with_capacity(n_rules);
    let mut outs_of_rule = Vec::with_capacity(n_rules);
    let mut seen = std::collections::HashSet::new();
    for &(line, text) in &rules.raw {
        let (tuple, out_mf) = parse_rule(&p, &inputs, m, line, text)?;
        if !seen.insert(tuple.clone()) {
            return Err(p.err(rules.name, line, "the same antecedents as an earlier rule"));
        }
        list.push(tuple);
        outs_of_rule.push(out_mf);
    }
    // The whole grid in any order is read as the grid (its rules in grid order); anything
    // else as a rule list in the file's order.
    let counts: Vec<usize> = inputs.iter().map(|v| v.mfs.len()).collect();
    let order: Vec<usize> = if checked_rules(&counts) == Some(n_rules) {
        let mut idx: Vec<usize> = (0..n_rules).collect();
        idx.sort_by_key(|&j| grid_index(&list[j], &counts));
        idx
    } else {
        (0..n_rules).collect()
    };
    let ordered: Vec<Vec<usize>> = order.iter().map(|&j| list[j].clone()).collect();
    let model = Model {
        name: name.trim().to_string(),
        inputs,
        output_name,
        output_range,
        output: output.unwrap_or_default(),
        rules: RuleBase::Grid,
        consequents: Vec::new(),
        training: None,
        navigator: None,
    };
    let mut model = model
        .with_rules(&ordered)
        .map_err(|e| p.err(rules.name, rules.line, e.to_string()))?;
    let consequents: Vec<f64> = order
        .iter()
        .flat_map(|&j| outputs[outs_of_rule[j]].iter().copied())
        .collect();
    model
        .set_consequents(consequents)
        .map_err(|e| p.err(out.name, out.line, e.to_string()))?;
    model
        .validate()
        .map_err(|e| p.err(sys.name, sys.line, e.to_string()))?;
    Ok(model)
}

/// A grid rule's index (last input fastest) from its 0-based MF indices; only called when
/// the grid's rule count fits in a `usize`.
fn grid_index(tuple: &[usize], counts: &[usize]) -> usize {
    tuple.iter().zip(counts).fold(0, |r, (&a, &m)| r * m + a)
}

/// One rule line `i1 i2 .. in, o (w) : c` -> (0-based MF index per input, 0-based output MF).
fn parse_rule(
    p: &Parser<'_>,
    inputs: &[InputVar],
    n_out: usize,
    line: usize,
    text: &str,
) -> Result<(Vec<usize>, usize)> {
    let sec = "[Rules]";
    let bad = |m: String| p.err(sec, line, m);
    let (lhs, rest) = text.split_once(',').ok_or_else(|| {
        bad(format!(
            "expected `antecedents, output (weight) : connective`, got {text}"
        ))
    })?;
    let (out_w, conn) = rest
        .split_once(':')
        .ok_or_else(|| bad("missing `: connective`".into()))?;
    match conn.trim() {
        "1" => {}
        "2" => {
            return Err(bad(
                "OR rules (connective 2) cannot be imported: ANFIS rules are AND".into(),
            ));
        }
        c => return Err(bad(format!("connective `{c}`: expected 1 (AND)"))),
    }
    let (out, w) = out_w
        .split_once('(')
        .ok_or_else(|| bad("missing (weight)".into()))?;
    let w: f64 = w
        .trim()
        .trim_end_matches(')')
        .trim()
        .parse()
        .map_err(|_| bad(format!("weight `{}` is not a number", w.trim())))?;
    if w != 1.0 {
        return Err(bad(format!("weight {w}: ANFIS rules have weight 1")));
    }
    let out: usize = out.trim().parse().map_err(|_| {
        bad(format!(
            "output index `{}` is not a whole number",
            out.trim()
        ))
    })?;
    if out == 0 || out > n_out {
        return Err(bad(format!("output index {out} outside 1..{n_out}")));
    }
    let idx: Vec<&str> = lhs.split_whitespace().collect();
    if idx.len() != inputs.len() {
        return Err(bad(format!(
            "{} antecedents for {} inputs",
            idx.len(),
            inputs.len()
        )));
    }
    let mut tuple = Vec::with_capacity(inputs.len());
    for (i, (s, v)) in idx.iter().zip(inputs).enumerate() {
        let k: i64 = s
            .parse()
            .map_err(|_| bad(format!("antecedent `{s}` is not a whole number")))?;
        if k < 1 || k as usize > v.mfs.len() {
            return Err(bad(format!(
                "input {} antecedent {k}: ANFIS rules name one of its {} MFs (no 0 or negated terms)",
                i + 1,
                v.mfs.len()
            )));
        }
        tuple.push(k as usize - 1);
    }
    Ok((tuple, out - 1))
}

/// The MATLAB names of every input MF family, for messages.
pub(crate) fn all_matlab_names() -> String {
    let names: Vec<&str> = MfKind::ALL.iter().map(|k| k.matlab_name()).collect();
    names.join(", ")
}
