//! Finds where a field sits in RON text, so that a value found out of range after parsing can
//! still be reported as `file:line:col`. A small scanner: it skips strings, chars and comments
//! and follows `name: (` nesting; it does not validate RON (the parser already has).

/// 1-based (line, column) of the field named by the dotted `path` (`wind.k_x`), if present.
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

#[cfg(test)]
mod tests {
    use super::locate;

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
