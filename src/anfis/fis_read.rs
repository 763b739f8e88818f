//! Reading MATLAB .fis files (see `fis`): sections, keys, MF and rule lines, each checked
//! against what a first-order Sugeno ANFIS grid can hold; errors name the section and line.

use std::path::{Path, PathBuf};

use super::error::{AnfisError, Result};
use super::mf::{Mf, MfKind};
use super::model::{InputVar, Model};

/// Reads a MATLAB .fis file (a first-order Sugeno system with gaussmf or gbellmf inputs,
/// as MATLAB's `anfis` writes) into a validated model; errors name the section and line.
pub fn read_fis(path: &Path) -> Result<Model> {
    let text = std::fs::read_to_string(path).map_err(|source| AnfisError::Io {
        path: path.to_path_buf(),
        source,
    })?;
    parse_fis(&text, path)
}

struct Line<'a> {
    no: usize,
    key: &'a str,
    value: &'a str,
}

struct Section<'a> {
    name: &'a str,
    line: usize,
    entries: Vec<Line<'a>>,
    /// Raw lines (for [Rules]).
    raw: Vec<(usize, &'a str)>,
}

struct Parser<'a> {
    path: PathBuf,
    sections: Vec<Section<'a>>,
}

impl<'a> Parser<'a> {
    fn err(&self, section: &str, line: usize, message: impl Into<String>) -> AnfisError {
        AnfisError::Fis {
            path: self.path.clone(),
            section: section.to_string(),
            line,
            message: message.into(),
        }
    }

    fn section(&self, name: &str) -> Result<&Section<'a>> {
        self.sections
            .iter()
            .find(|s| s.name == name)
            .ok_or_else(|| {
                let last = self.sections.last().map_or(1, |s| s.line);
                self.err(name, last, format!("section {name} is missing"))
            })
    }

    fn get<'s>(&self, sec: &'s Section<'a>, key: &str) -> Result<&'s Line<'a>> {
        sec.entries
            .iter()
            .find(|l| l.key == key)
            .ok_or_else(|| self.err(sec.name, sec.line, format!("{key}= is missing")))
    }

    fn string(&self, sec: &Section<'a>, key: &str) -> Result<(String, usize)> {
        let l = self.get(sec, key)?;
        let v = l.value.trim();
        let inner = v.strip_prefix('\'').and_then(|v| v.strip_suffix('\''));
        inner.map(|s| (s.to_string(), l.no)).ok_or_else(|| {
            self.err(
                sec.name,
                l.no,
                format!("{key}: expected a quoted string, got {v}"),
            )
        })
    }

    fn count(&self, sec: &Section<'a>, key: &str) -> Result<(usize, usize)> {
        let l = self.get(sec, key)?;
        l.value
            .trim()
            .parse::<usize>()
            .map(|v| (v, l.no))
            .map_err(|_| {
                self.err(
                    sec.name,
                    l.no,
                    format!("{key}: expected a whole number, got {}", l.value.trim()),
                )
            })
    }

    fn numbers(&self, sec: &str, line: usize, text: &str) -> Result<Vec<f64>> {
        let t = text.trim();
        let inner = t
            .strip_prefix('[')
            .and_then(|t| t.strip_suffix(']'))
            .ok_or_else(|| self.err(sec, line, format!("expected [numbers], got {t}")))?;
        inner
            .split(|c: char| c.is_whitespace() || c == ',')
            .filter(|s| !s.is_empty())
            .map(|s| {
                s.parse::<f64>()
                    .ok()
                    .filter(|v| v.is_finite())
                    .ok_or_else(|| self.err(sec, line, format!("`{s}` is not a finite number")))
            })
            .collect()
    }

    fn range(&self, sec: &Section<'a>) -> Result<[f64; 2]> {
        let l = self.get(sec, "Range")?;
        let v = self.numbers(sec.name, l.no, l.value)?;
        match v[..] {
            [lo, hi] if lo <= hi => Ok([lo, hi]),
            _ => Err(self.err(
                sec.name,
                l.no,
                format!(
                    "Range needs [min max] with min <= max, got {}",
                    l.value.trim()
                ),
            )),
        }
    }

    /// `MFk='label':'type',[params]` -> (label, type, params).
    fn mf(&self, sec: &Section<'a>, k: usize) -> Result<(String, String, Vec<f64>, usize)> {
        let key = format!("MF{k}");
        let l = self.get(sec, &key)?;
        let bad = || {
            self.err(
                sec.name,
                l.no,
                format!(
                    "{key}: expected 'label':'type',[params], got {}",
                    l.value.trim()
                ),
            )
        };
        let (head, params) = l.value.split_once(',').ok_or_else(bad)?;
        let (label, kind) = head.split_once(':').ok_or_else(bad)?;
        let unq = |s: &str| {
            s.trim()
                .strip_prefix('\'')
                .and_then(|s| s.strip_suffix('\''))
                .map(str::to_string)
        };
        let (label, kind) = (unq(label).ok_or_else(bad)?, unq(kind).ok_or_else(bad)?);
        Ok((label, kind, self.numbers(sec.name, l.no, params)?, l.no))
    }
}

fn split_sections<'a>(text: &'a str, path: &Path) -> Result<Vec<Section<'a>>> {
    let mut sections: Vec<Section<'a>> = Vec::new();
    for (i, raw) in text.lines().enumerate() {
        let no = i + 1;
        let line = raw.trim();
        if line.is_empty() || line.starts_with('%') || line.starts_with('#') {
            continue;
        }
        if line.starts_with('[')
            && line.ends_with(']')
            && !line.contains('=')
            && !line.contains(',')
        {
            sections.push(Section {
                name: line,
                line: no,
                entries: Vec::new(),
                raw: Vec::new(),
            });
            continue;
        }
        let Some(sec) = sections.last_mut() else {
            return Err(AnfisError::Fis {
                path: path.to_path_buf(),
                section: "(none)".into(),
                line: no,
                message: "text before the first [section]".into(),
            });
        };
        sec.raw.push((no, line));
        if let Some((k, v)) = line.split_once('=') {
            sec.entries.push(Line {
                no,
                key: k.trim(),
                value: v,
            });
        }
    }
    Ok(sections)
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
    let mut inputs = Vec::with_capacity(n);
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
                    format!("MF{k} is '{kind}': only gaussmf and gbellmf inputs can be imported"),
                )
            })?;
            let mf = Mf::from_params(kind, &params)
                .filter(|mf| mf.width() > 0.0)
                .ok_or_else(|| {
                    p.err(
                        sec.name,
                        line,
                        format!(
                            "MF{k}: {} needs {} parameters with a positive width, got {:?}",
                            kind.matlab_name(),
                            kind.n_params(),
                            params
                        ),
                    )
                })?;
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
    let grid: usize = inputs.iter().map(|v| v.mfs.len()).product();
    if n_rules != grid {
        return Err(p.err(
            sys.name,
            rules_line,
            format!("NumRules={n_rules}: an ANFIS grid of these inputs has {grid} rules"),
        ));
    }
    let out = p.section("[Output1]")?;
    let (output_name, _) = p.string(out, "Name")?;
    let output_range = p.range(out)?;
    let (m, m_line) = p.count(out, "NumMFs")?;
    if m != n_rules {
        return Err(p.err(
            out.name,
            m_line,
            format!("NumMFs={m}: needs one linear output MF per rule ({n_rules})"),
        ));
    }
    let mut outputs = Vec::with_capacity(m);
    for k in 1..=m {
        let (_, kind, params, line) = p.mf(out, k)?;
        if kind != "linear" {
            return Err(p.err(
                out.name,
                line,
                format!("MF{k} is '{kind}': only linear (first-order) outputs can be imported"),
            ));
        }
        if params.len() != n + 1 {
            return Err(p.err(
                out.name,
                line,
                format!(
                    "MF{k}: linear needs {} parameters, got {}",
                    n + 1,
                    params.len()
                ),
            ));
        }
        outputs.push(params);
    }
    let mut consequents = vec![f64::NAN; n_rules * (n + 1)];
    let mut seen = vec![false; n_rules];
    let rules = p.section("[Rules]")?;
    if rules.raw.len() != n_rules {
        return Err(p.err(
            rules.name,
            rules.line,
            format!("{} rule lines for NumRules={n_rules}", rules.raw.len()),
        ));
    }
    for &(line, text) in &rules.raw {
        let (idx, out_mf) = parse_rule(&p, &inputs, m, line, text)?;
        if seen[idx] {
            return Err(p.err(rules.name, line, "the same antecedents as an earlier rule"));
        }
        seen[idx] = true;
        consequents[idx * (n + 1)..(idx + 1) * (n + 1)].copy_from_slice(&outputs[out_mf]);
    }
    let model = Model {
        name: name.trim().to_string(),
        inputs,
        output_name,
        output_range,
        consequents,
        training: None,
    };
    model
        .validate()
        .map_err(|e| p.err(sys.name, sys.line, e.to_string()))?;
    Ok(model)
}

/// One rule line `i1 i2 .. in, o (w) : c` -> (grid index, 0-based output MF).
fn parse_rule(
    p: &Parser<'_>,
    inputs: &[InputVar],
    n_out: usize,
    line: usize,
    text: &str,
) -> Result<(usize, usize)> {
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
    let mut r = 0;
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
        r = r * v.mfs.len() + (k as usize - 1);
    }
    Ok((r, out - 1))
}
