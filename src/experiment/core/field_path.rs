//! A preset field by its dotted path (`noise.zeta`, `wind.u0`, `wind.u0.0`), the one way the
//! crate names, finds and changes a field: `Preset::fields` lists every field with its RON
//! text in the file's order (the dashboard's form), [`locate`] finds where a field is written
//! in RON text (so that a value found out of range after parsing is reported as
//! `file:line:col`), and [`set_field`] replaces one in the preset's RON value (parameter
//! sweeps). A path is the field names from the preset's top down, joined by `.`; a number
//! after a tuple picks one of its components (only [`set_field`] goes that deep).

use ron::{Number, Value};

/// One leaf of the preset: a field that is not itself a section of fields.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PresetField {
    /// The group (`wind`), or empty for a top-level field (`description`).
    pub group: String,
    /// The field's name in its group (`u0`).
    pub name: String,
    /// Its RON text (`(0.4, 0.0)`, `Some(1.0)`, `"text"`).
    pub text: String,
}

impl PresetField {
    /// The dotted path preset errors name (`wind.u0`).
    pub fn path(&self) -> String {
        if self.group.is_empty() {
            self.name.clone()
        } else {
            format!("{}.{}", self.group, self.name)
        }
    }
}

/// The leaves of a preset's compact RON text (as `ron::to_string` writes it) in the text's
/// order: what [`Preset::fields`](super::preset::Preset::fields) lists.
pub fn fields_in(text: &str) -> Vec<PresetField> {
    let chars: Vec<char> = text.chars().collect();
    let mut out = Vec::new();
    let mut i = 0;
    walk(&chars, &mut i, "", &mut out);
    out
}

/// Reads `(name: value, ...)` at `i`; structs inside are walked, anything else is a leaf.
fn walk(s: &[char], i: &mut usize, group: &str, out: &mut Vec<PresetField>) {
    if s.get(*i) != Some(&'(') {
        return;
    }
    *i += 1;
    while *i < s.len() && s[*i] != ')' {
        let start = *i;
        while *i < s.len() && s[*i] != ':' {
            *i += 1;
        }
        let name: String = s[start..*i].iter().collect::<String>().trim().to_string();
        *i += 1;
        if group.is_empty() && is_struct(s, *i) {
            walk(s, i, &name, out);
            *i += 1; // the struct's ')'
        } else {
            let v = *i;
            skip_value(s, i);
            out.push(PresetField {
                group: group.to_string(),
                name,
                text: spaced(&s[v..*i]),
            });
        }
        if s.get(*i) == Some(&',') {
            *i += 1;
        }
    }
}

/// Whether the value at `i` is a struct: `(` then an identifier and `:`.
fn is_struct(s: &[char], i: usize) -> bool {
    if s.get(i) != Some(&'(') {
        return false;
    }
    let rest = s[i + 1..]
        .iter()
        .take_while(|c| c.is_alphanumeric() || **c == '_');
    let n = rest.count();
    n > 0 && s.get(i + 1 + n) == Some(&':')
}

/// Moves `i` past one value: to the `,` or `)` that ends it at depth 0, minding strings.
fn skip_value(s: &[char], i: &mut usize) {
    let (mut depth, mut in_str, mut escaped) = (0usize, false, false);
    while *i < s.len() {
        let c = s[*i];
        if in_str {
            match c {
                _ if escaped => escaped = false,
                '\\' => escaped = true,
                '"' => in_str = false,
                _ => {}
            }
        } else {
            match c {
                '"' => in_str = true,
                '(' | '[' => depth += 1,
                ')' | ']' if depth == 0 => return,
                ')' | ']' => depth -= 1,
                ',' if depth == 0 => return,
                _ => {}
            }
        }
        *i += 1;
    }
}

/// `(0.4,0.0)` as people write it: `(0.4, 0.0)` (strings untouched).
fn spaced(v: &[char]) -> String {
    let mut out = String::new();
    let mut in_str = false;
    let mut prev = ' ';
    for &c in v {
        if c == '"' && prev != '\\' {
            in_str = !in_str;
        }
        out.push(c);
        if c == ',' && !in_str {
            out.push(' ');
        }
        prev = c;
    }
    out
}

/// 1-based (line, column) of the field named by the dotted `path` (`wind.k_x`), if present.
/// A small scanner: it skips strings, chars and comments and follows `name: (` nesting; it
/// does not validate RON (the parser already has).
pub fn locate(src: &str, path: &str) -> Option<(usize, usize)> {
    let want: Vec<&str> = path.split('.').filter(|s| !s.is_empty()).collect();
    if want.is_empty() {
        return None;
    }
    // Each open bracket pushes the field it belongs to (or None).
    let mut stack: Vec<Option<String>> = Vec::new();
    let mut pending: Option<String> = None;
    let bytes = src.as_bytes();
    let (mut i, mut line, mut col) = (0usize, 1usize, 1usize);
    let advance = |i: &mut usize, line: &mut usize, col: &mut usize, n: usize| {
        for &b in &bytes[*i..(*i + n).min(bytes.len())] {
            if b == b'\n' {
                *line += 1;
                *col = 1;
            } else if (b & 0xC0) != 0x80 {
                *col += 1;
            }
        }
        *i += n;
    };
    while i < bytes.len() {
        let b = bytes[i];
        match b {
            b'/' if bytes.get(i + 1) == Some(&b'/') => {
                let n = src[i..].find('\n').unwrap_or(src.len() - i);
                advance(&mut i, &mut line, &mut col, n);
            }
            b'/' if bytes.get(i + 1) == Some(&b'*') => {
                let n = src[i + 2..].find("*/").map_or(src.len() - i, |k| k + 4);
                advance(&mut i, &mut line, &mut col, n);
            }
            b'"' | b'\'' => {
                let mut k = i + 1;
                while k < bytes.len() && bytes[k] != b {
                    k += if bytes[k] == b'\\' { 2 } else { 1 };
                }
                let n = k + 1 - i;
                advance(&mut i, &mut line, &mut col, n);
            }
            b'(' | b'[' | b'{' => {
                stack.push(pending.take());
                advance(&mut i, &mut line, &mut col, 1);
            }
            b')' | b']' | b'}' => {
                stack.pop();
                pending = None;
                advance(&mut i, &mut line, &mut col, 1);
            }
            b',' => {
                pending = None;
                advance(&mut i, &mut line, &mut col, 1);
            }
            _ if b.is_ascii_alphabetic() || b == b'_' => {
                let start = i;
                let mut k = i;
                while k < bytes.len() && (bytes[k].is_ascii_alphanumeric() || bytes[k] == b'_') {
                    k += 1;
                }
                let ident = &src[start..k];
                let (l0, c0) = (line, col);
                advance(&mut i, &mut line, &mut col, k - start);
                let rest = src[k..].trim_start();
                if rest.starts_with(':') && !rest.starts_with("::") {
                    // A field: its full path is the named brackets above it plus itself.
                    let mut full: Vec<&str> = stack.iter().flatten().map(String::as_str).collect();
                    full.push(ident);
                    if full == want {
                        return Some((l0, c0));
                    }
                    pending = Some(ident.to_string());
                }
            }
            _ => advance(&mut i, &mut line, &mut col, 1),
        }
    }
    None
}

/// Replaces the field at dotted `path` with `new`; the error says what is wrong with the path
/// or the value's shape.
pub fn set_field(root: &mut Value, path: &str, new: &Value) -> Result<(), String> {
    let mut at = root;
    let mut walked = String::new();
    for seg in path.split('.') {
        // (A field named on the command line: quoted escaped and capped.)
        let quoted = crate::base::text::excerpt(seg);
        let here = if walked.is_empty() {
            "the preset".to_string()
        } else {
            format!("`{walked}`")
        };
        at = match at {
            Value::Map(m) => {
                let names: Vec<String> = m.keys().map(key_text).collect();
                m.get_mut(&Value::String(seg.to_string())).ok_or_else(|| {
                    format!(
                        "{here} has no field `{quoted}` (it has: {})",
                        names.join(", ")
                    )
                })?
            }
            Value::Seq(items) => {
                let n = items.len();
                seg.parse::<usize>()
                    .ok()
                    .and_then(|i| items.get_mut(i))
                    .ok_or_else(|| match n {
                        0 => format!("{here} is an empty list: it has no component `{quoted}`"),
                        _ => format!("{here} is a tuple: pick a component 0 to {}", n - 1),
                    })?
            }
            Value::Option(Some(inner)) => match inner.as_mut() {
                Value::Map(_) | Value::Seq(_) => {
                    return Err(format!("{here} is optional: set it whole"));
                }
                _ => return Err(format!("{here} is a value, it has no field `{quoted}`")),
            },
            _ => return Err(format!("{here} is a value, it has no field `{quoted}`")),
        };
        if !walked.is_empty() {
            walked.push('.');
        }
        walked.push_str(seg);
    }
    *at = match (&*at, new) {
        (Value::Seq(old), v) if !matches!(v, Value::Seq(_)) => {
            let example = value_text(&Value::Seq(old.clone()));
            return Err(format!(
                "`{walked}` is a tuple like {example}: give tuples, or set one component as \
                 `{walked}.0`"
            ));
        }
        (Value::Option(_), v) if !matches!(v, Value::Option(_)) => {
            Value::Option(Some(Box::new(v.clone())))
        }
        _ => new.clone(),
    };
    Ok(())
}

/// A value's canonical text: numbers as Rust prints them (`1`, `0.5`), tuples and lists as
/// `(a,b)`, options as `Some(v)` / `None`.
pub fn value_text(v: &Value) -> String {
    let list = |items: Vec<String>| format!("({})", items.join(","));
    match v {
        Value::Bool(b) => b.to_string(),
        Value::Char(c) => format!("{c:?}"),
        Value::String(s) => format!("{s:?}"),
        Value::Bytes(b) => format!("{b:?}"),
        Value::Unit => "()".to_string(),
        Value::Option(None) => "None".to_string(),
        Value::Option(Some(v)) => format!("Some({})", value_text(v)),
        Value::Seq(items) => list(items.iter().map(value_text).collect()),
        Value::Map(m) => list(
            m.iter()
                .map(|(k, v)| format!("{}:{}", key_text(k), value_text(v)))
                .collect(),
        ),
        Value::Number(n) => match *n {
            Number::I8(i) => i.to_string(),
            Number::I16(i) => i.to_string(),
            Number::I32(i) => i.to_string(),
            Number::I64(i) => i.to_string(),
            Number::U8(i) => i.to_string(),
            Number::U16(i) => i.to_string(),
            Number::U32(i) => i.to_string(),
            Number::U64(i) => i.to_string(),
            other => other.into_f64().to_string(),
        },
    }
}

fn key_text(k: &Value) -> String {
    match k {
        Value::String(s) => s.clone(),
        other => value_text(other),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_nested_fields() {
        let src = "// c: (\n(\n  wind: ( u0: (1.0, 0.0), k_x: 10.0 /* x: */ ),\n  name: \"a: (\",\n  noise: (zeta: 3.0),\n)";
        assert_eq!(locate(src, "wind.k_x"), Some((3, 27)));
        assert_eq!(locate(src, "wind"), Some((3, 3)));
        assert_eq!(locate(src, "noise.zeta"), Some((5, 11)));
        assert_eq!(locate(src, "zeta"), None);
        assert_eq!(locate(src, "wind.zeta"), None);
    }
}
