//! The preset as the form's fields and back, through the preset's own RON: the preset's
//! leaves (`wind.u0`, `robot.max_turn_rate`, ...) in the file's order are listed by the
//! experiment's dotted-path module (`Preset::fields`), and the edited leaves are
//! joined into preset text again, one field a line, and parsed by `Preset::parse`: the same
//! validation, located errors and defaults as a preset file. Every field of the preset is
//! covered, whatever fields it gains.

use crate::experiment::Preset;
pub use crate::experiment::PresetField as Leaf;

/// The preset's leaves in the order of its file.
pub fn leaves(preset: &Preset) -> Vec<Leaf> {
    preset.fields()
}

/// Preset text from the leaves, one leaf a line; returns the text and each leaf's 1-based
/// line. `text_of(k)` gives leaf k's (edited) text.
pub fn join(leaves: &[Leaf], text_of: impl Fn(usize) -> String) -> (String, Vec<usize>) {
    let mut out = String::from("(\n");
    let mut lines = Vec::with_capacity(leaves.len());
    let mut line = 2;
    let mut open: Option<&str> = None;
    for (k, leaf) in leaves.iter().enumerate() {
        if open != Some(leaf.group.as_str()) {
            if open.is_some_and(|g| !g.is_empty()) {
                out.push_str("),\n");
                line += 1;
            }
            if !leaf.group.is_empty() {
                out.push_str(&format!("{}: (\n", leaf.group));
                line += 1;
            }
            open = Some(leaf.group.as_str());
        }
        out.push_str(&format!("{}: {},\n", leaf.name, text_of(k)));
        lines.push(line);
        line += 1;
    }
    if open.is_some_and(|g| !g.is_empty()) {
        out.push_str("),\n");
    }
    out.push(')');
    (out, lines)
}

/// The user's text for a leaf whose preset text was `original`, in RON: a tuple typed without
/// its parentheses gets them, a number for an optional value gets `Some(..)`, and text for a
/// string gets its quotes.
pub fn as_ron(original: &str, typed: &str) -> String {
    let t = typed.trim();
    let is_option = original.starts_with("Some(") || original == "None";
    if original.starts_with('"') && !t.starts_with('"') {
        let escaped = t.replace('\\', "\\\\").replace('"', "\\\"");
        format!("\"{escaped}\"")
    } else if original.starts_with('(') && !t.starts_with('(') {
        format!("({t})")
    } else if is_option && !(t.starts_with("Some(") || t == "None") && !t.is_empty() {
        format!("Some({t})")
    } else {
        t.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_leaf_round_trips_through_the_parser() {
        let p = Preset::default();
        let leaves = leaves(&p);
        let paths: Vec<String> = leaves.iter().map(Leaf::path).collect();
        for want in [
            "description",
            "wind.u0",
            "robot.max_turn_rate",
            "episode.seed",
        ] {
            assert!(paths.iter().any(|x| x == want), "{want} in {paths:?}");
        }
        assert!(leaves.len() > 50, "{}", leaves.len());
        let u0 = leaves.iter().find(|l| l.path() == "wind.u0").unwrap();
        assert_eq!(u0.text, "(0.4, 0.0)");
        let (text, lines) = join(&leaves, |k| leaves[k].text.clone());
        assert_eq!(lines.len(), leaves.len());
        let back = Preset::parse(&text, "form").unwrap_or_else(|e| panic!("{e}\n{text}"));
        assert_eq!(*back, p);
        let k = leaves
            .iter()
            .position(|l| l.path() == "episode.dt")
            .unwrap();
        assert_eq!(text.lines().nth(lines[k] - 1), Some("dt: 0.1,"));
    }

    #[test]
    fn typed_text_becomes_ron() {
        assert_eq!(as_ron("(0.4, 0.0)", "1e7, 0"), "(1e7, 0)");
        assert_eq!(as_ron("Some(1.0)", "2"), "Some(2)");
        assert_eq!(as_ron("Some(1.0)", "None"), "None");
        assert_eq!(as_ron("\"Fig. 8\"", "a \"b\""), "\"a \\\"b\\\"\"");
        assert_eq!(as_ron("0.1", " 0.2 "), "0.2");
    }
}
