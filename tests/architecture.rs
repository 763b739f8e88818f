//! The layering inside each folder of `src/`: no file imports a file of its own folder that
//! imports it back, directly or around a loop (docs/architecture.md, "Rooms").
//!
//! The check reads the sources as text: every `use` path and every `crate::`, `super::` or
//! `self::` path in code (comments and strings left out; `#[cfg(test)]` modules in the second
//! test only) is resolved to the file of the same folder that defines it, through the folder's
//! `mod.rs` re-exports where the path names an item of the folder's module. Bare paths
//! (`foo::bar` relative to a `mod.rs`) are not followed.

use std::collections::{BTreeMap, BTreeSet};
use std::fs;
use std::path::{Path, PathBuf};

/// A source file: its path and its module path below the crate root (`["tui", "app"]`).
struct File {
    path: PathBuf,
    module: Vec<String>,
    /// `mod.rs` or `lib.rs`: its own module is the folder's.
    is_folder_module: bool,
}

fn collect(dir: &Path, root: &Path, out: &mut Vec<File>) {
    let mut entries: Vec<_> = fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        if p.is_dir() {
            collect(&p, root, out);
        } else if p.extension().is_some_and(|e| e == "rs") {
            let rel = p.strip_prefix(root).unwrap().with_extension("");
            let mut module: Vec<String> = rel
                .iter()
                .map(|c| c.to_string_lossy().into_owned())
                .collect();
            let last = module.last().cloned().unwrap_or_default();
            if last == "main" && module.len() == 1 {
                continue; // the binary's root is its own crate
            }
            let is_folder_module = last == "mod" || (last == "lib" && module.len() == 1);
            if is_folder_module {
                module.pop();
            }
            out.push(File {
                path: p,
                module,
                is_folder_module,
            });
        }
    }
}

/// The code with comments, string and char literals blanked out.
fn strip(src: &str) -> String {
    let b: Vec<char> = src.chars().collect();
    let mut out = String::with_capacity(src.len());
    let mut i = 0;
    while i < b.len() {
        let c = b[i];
        let next = b.get(i + 1).copied();
        if c == '/' && next == Some('/') {
            while i < b.len() && b[i] != '\n' {
                i += 1;
            }
        } else if c == '/' && next == Some('*') {
            let mut depth = 0;
            while i < b.len() {
                if b[i] == '/' && b.get(i + 1) == Some(&'*') {
                    depth += 1;
                    i += 2;
                } else if b[i] == '*' && b.get(i + 1) == Some(&'/') {
                    depth -= 1;
                    i += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    i += 1;
                }
            }
            out.push(' ');
        } else if c == 'r'
            && (next == Some('"') || next == Some('#'))
            && !b[..i]
                .last()
                .is_some_and(|p| p.is_alphanumeric() || *p == '_')
        {
            // A raw string r"..." or r#"..."#.
            let mut j = i + 1;
            let mut hashes = 0;
            while b.get(j) == Some(&'#') {
                hashes += 1;
                j += 1;
            }
            if b.get(j) != Some(&'"') {
                out.push(c);
                i += 1;
                continue;
            }
            j += 1;
            'raw: while j < b.len() {
                if b[j] == '"' && (0..hashes).all(|k| b.get(j + 1 + k) == Some(&'#')) {
                    j += 1 + hashes;
                    break 'raw;
                }
                j += 1;
            }
            out.push_str("\"\"");
            i = j;
        } else if c == '"' {
            i += 1;
            while i < b.len() && b[i] != '"' {
                if b[i] == '\\' {
                    i += 1;
                }
                i += 1;
            }
            i += 1;
            out.push_str("\"\"");
        } else if c == '\'' {
            // A char literal ('x', '\n', '\u{..}') or a lifetime ('a).
            if next == Some('\\') {
                let mut j = i + 2;
                while j < b.len() && b[j] != '\'' {
                    j += 1;
                }
                i = j + 1;
                out.push_str("' '");
            } else if b.get(i + 2) == Some(&'\'') {
                i += 3;
                out.push_str("' '");
            } else {
                out.push(c);
                i += 1;
            }
        } else {
            out.push(c);
            i += 1;
        }
    }
    out
}

/// The code without its `#[cfg(test)] mod name { ... }` blocks.
fn drop_test_modules(src: &str) -> String {
    let mut out = String::new();
    let mut rest = src;
    while let Some(at) = rest.find("#[cfg(test)]") {
        out.push_str(&rest[..at]);
        let after = &rest[at + "#[cfg(test)]".len()..];
        let trimmed = after.trim_start();
        let is_mod = trimmed.starts_with("mod ")
            || trimmed.starts_with("pub mod ")
            || trimmed.starts_with("pub(crate) mod ");
        let brace = after.find('{');
        let semi = after.find(';');
        match (is_mod, brace) {
            (true, Some(open)) if semi.is_none_or(|s| s > open) => {
                let bytes = after.as_bytes();
                let mut depth = 0usize;
                let mut end = after.len();
                for (k, &ch) in bytes.iter().enumerate().skip(open) {
                    if ch == b'{' {
                        depth += 1;
                    } else if ch == b'}' {
                        depth -= 1;
                        if depth == 0 {
                            end = k + 1;
                            break;
                        }
                    }
                }
                rest = &after[end..];
            }
            _ => rest = after,
        }
    }
    out.push_str(rest);
    out
}

/// `a::b::{c, d::{e, f as g}}` as `[a,b,c]`, `[a,b,d,e]`, `[a,b,d,f]`.
fn expand_use(body: &str, prefix: &[String], out: &mut Vec<Vec<String>>) {
    let s = body.trim();
    if s.is_empty() {
        return;
    }
    if let Some(open) = s.find('{') {
        let head = s[..open].trim().trim_end_matches("::");
        let inner = s[open + 1..].trim_end().strip_suffix('}').unwrap_or("");
        let mut p = prefix.to_vec();
        p.extend(
            head.split("::")
                .map(str::trim)
                .filter(|x| !x.is_empty())
                .map(String::from),
        );
        let mut depth = 0;
        let mut part = String::new();
        for ch in inner.chars() {
            match ch {
                '{' => depth += 1,
                '}' => depth -= 1,
                _ => {}
            }
            if ch == ',' && depth == 0 {
                expand_use(&part, &p, out);
                part.clear();
            } else {
                part.push(ch);
            }
        }
        expand_use(&part, &p, out);
    } else {
        let s = s.split(" as ").next().unwrap_or(s);
        let mut p = prefix.to_vec();
        p.extend(
            s.split("::")
                .map(str::trim)
                .filter(|x| !x.is_empty())
                .map(String::from),
        );
        out.push(p);
    }
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// Every path the code names: `use` trees and inline `crate::`/`super::`/`self::` paths.
fn paths(code: &str) -> Vec<Vec<String>> {
    let mut out = Vec::new();
    let chars: Vec<char> = code.chars().collect();
    let text: String = chars.iter().collect();
    // `use` statements.
    let mut from = 0;
    while let Some(at) = text[from..].find("use ") {
        let start = from + at;
        let before = text[..start].chars().last();
        from = start + 4;
        if before.is_some_and(is_ident) {
            continue;
        }
        if let Some(end) = text[from..].find(';') {
            expand_use(&text[from..from + end], &[], &mut out);
        }
    }
    // Inline paths.
    for root in ["crate", "super", "self"] {
        let mut from = 0;
        while let Some(at) = text[from..].find(root) {
            let start = from + at;
            from = start + root.len();
            let before = text[..start].chars().last();
            if before.is_some_and(|c| is_ident(c) || c == ':') {
                continue;
            }
            let mut end = from;
            let bytes = text.as_bytes();
            while text[end..].starts_with("::") {
                let seg = end + 2;
                let mut k = seg;
                while k < bytes.len() && is_ident(bytes[k] as char) {
                    k += 1;
                }
                if k == seg {
                    break;
                }
                end = k;
            }
            if end > from {
                out.push(text[start..end].split("::").map(String::from).collect());
            }
        }
    }
    out
}

/// The absolute module path a path names, from a file whose own module is `module`.
fn resolve(module: &[String], p: &[String]) -> Option<Vec<String>> {
    let first = p.first()?;
    let mut cur = module.to_vec();
    let mut rest = p;
    match first.as_str() {
        "crate" => return Some(p[1..].to_vec()),
        "self" => rest = &p[1..],
        "super" => {
            while rest.first().is_some_and(|s| s == "super") {
                cur.pop();
                rest = &rest[1..];
            }
        }
        _ => return None,
    }
    cur.extend(rest.iter().filter(|s| *s != "self").cloned());
    Some(cur)
}

/// Names re-exported by a folder module (`pub use x::{A, B}`) and the child module they come
/// from.
fn reexports(folder_module: &str) -> BTreeMap<String, String> {
    let code = strip(folder_module);
    let mut out = BTreeMap::new();
    let mut from = 0;
    while let Some(at) = code[from..].find("pub") {
        let start = from + at;
        from = start + 3;
        let after = code[from..].trim_start();
        let after = if after.starts_with('(') {
            after
                .split_once(')')
                .map(|x| x.1)
                .unwrap_or("")
                .trim_start()
        } else {
            after
        };
        if let Some(body) = after.strip_prefix("use ")
            && let Some(end) = body.find(';')
        {
            let mut trees = Vec::new();
            expand_use(&body[..end], &[], &mut trees);
            for mut t in trees {
                if t.first().is_some_and(|s| s == "self") {
                    t.remove(0);
                }
                if t.len() >= 2 && !matches!(t[0].as_str(), "crate" | "super") {
                    out.insert(t[t.len() - 1].clone(), t[0].clone());
                }
            }
        }
    }
    out
}

#[test]
fn no_import_circle_inside_a_folder() {
    check_folders(false);
}

/// Test modules too (`#[cfg(test)] mod tests` beside the code, `src/tui/tests/`).
#[test]
fn no_import_circle_inside_a_folder_with_the_tests() {
    check_folders(true);
}

fn check_folders(with_tests: bool) {
    // ARCHITECTURE_SRC checks another tree (a branch's worktree) with the same rules.
    let root = std::env::var_os("ARCHITECTURE_SRC")
        .map(PathBuf::from)
        .unwrap_or_else(|| Path::new(env!("CARGO_MANIFEST_DIR")).join("src"));
    let mut files = Vec::new();
    collect(&root, &root, &mut files);
    let by_module: BTreeMap<Vec<String>, usize> = files
        .iter()
        .enumerate()
        .map(|(i, f)| (f.module.clone(), i))
        .collect();
    let folder_of = |i: usize| files[i].path.parent().unwrap().to_path_buf();
    let sources: Vec<String> = files
        .iter()
        .map(|f| fs::read_to_string(&f.path).unwrap())
        .collect();

    let mut edges: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); files.len()];
    for (i, f) in files.iter().enumerate() {
        let code = strip(&sources[i]);
        let code = if with_tests {
            code
        } else {
            drop_test_modules(&code)
        };
        let folder_module: Vec<String> = if f.is_folder_module {
            f.module.clone()
        } else {
            f.module[..f.module.len() - 1].to_vec()
        };
        for p in paths(&code) {
            let Some(abs) = resolve(&f.module, &p) else {
                continue;
            };
            if abs.len() <= folder_module.len() || abs[..folder_module.len()] != folder_module[..] {
                continue;
            }
            let name = &abs[folder_module.len()];
            let mut child = folder_module.clone();
            child.push(name.clone());
            let target = match by_module.get(&child) {
                Some(&t) => Some(t),
                None => by_module.get(&folder_module).map(|&m| {
                    reexports(&sources[m])
                        .get(name)
                        .and_then(|from| {
                            let mut c = folder_module.clone();
                            c.push(from.clone());
                            by_module.get(&c).copied()
                        })
                        .unwrap_or(m)
                }),
            };
            if let Some(t) = target
                && t != i
                && folder_of(t) == folder_of(i)
            {
                edges[i].insert(t);
            }
        }
    }

    // Tarjan's strongly connected components: any of more than one file is a circle.
    struct Tarjan<'a> {
        edges: &'a [BTreeSet<usize>],
        index: Vec<Option<usize>>,
        low: Vec<usize>,
        stack: Vec<usize>,
        on: Vec<bool>,
        next: usize,
        found: Vec<Vec<usize>>,
    }
    impl Tarjan<'_> {
        fn visit(&mut self, v: usize) {
            self.index[v] = Some(self.next);
            self.low[v] = self.next;
            self.next += 1;
            self.stack.push(v);
            self.on[v] = true;
            for &w in self.edges[v].iter() {
                match self.index[w] {
                    None => {
                        self.visit(w);
                        self.low[v] = self.low[v].min(self.low[w]);
                    }
                    Some(iw) if self.on[w] => self.low[v] = self.low[v].min(iw),
                    _ => {}
                }
            }
            if Some(self.low[v]) == self.index[v] {
                let mut comp = Vec::new();
                while let Some(w) = self.stack.pop() {
                    self.on[w] = false;
                    comp.push(w);
                    if w == v {
                        break;
                    }
                }
                if comp.len() > 1 {
                    self.found.push(comp);
                }
            }
        }
    }
    let n = files.len();
    let mut t = Tarjan {
        edges: &edges,
        index: vec![None; n],
        low: vec![0; n],
        stack: Vec::new(),
        on: vec![false; n],
        next: 0,
        found: Vec::new(),
    };
    for v in 0..n {
        if t.index[v].is_none() {
            t.visit(v);
        }
    }
    let name = |i: usize| {
        files[i]
            .path
            .strip_prefix(&root)
            .unwrap()
            .display()
            .to_string()
    };
    let report: Vec<String> = t
        .found
        .iter()
        .map(|comp| {
            let set: BTreeSet<usize> = comp.iter().copied().collect();
            let mut lines = vec![format!("a circle of {} files:", comp.len())];
            for &f in &set {
                let to: Vec<String> = edges[f]
                    .iter()
                    .filter(|x| set.contains(x))
                    .map(|&x| name(x))
                    .collect();
                lines.push(format!("  {} -> {}", name(f), to.join(", ")));
            }
            lines.join("\n")
        })
        .collect();
    assert!(
        report.is_empty(),
        "import circles inside folders of src/:\n{}",
        report.join("\n")
    );
    // The check sees imports at all: the dashboard's app imports its own folder's files.
    let app = by_module[&vec!["tui".to_string(), "app".to_string()]];
    assert!(!edges[app].is_empty(), "no import found in src/tui/app.rs");
}
