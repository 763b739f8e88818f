//! docs/dashboard.md's keymap table is the keymap's own: this test fails when they differ.
//! `UPDATE_DOCS=1 cargo test --lib tui::tests::docs` rewrites the table from the keymap.

use crate::tui::Keymap;

const START: &str =
    "<!-- keymap:start (generated: UPDATE_DOCS=1 cargo test --lib tui::tests::docs) -->\n";
const END: &str = "<!-- keymap:end -->";

#[test]
fn the_docs_keymap_table_matches_the_keymap() {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/docs/dashboard.md");
    let doc = std::fs::read_to_string(path).expect("docs/dashboard.md");
    let (Some(a), Some(b)) = (doc.find(START), doc.find(END)) else {
        panic!("docs/dashboard.md lacks the keymap markers");
    };
    let table = Keymap::default().markdown_table();
    let current = &doc[a + START.len()..b];
    if current != table {
        if std::env::var_os("UPDATE_DOCS").is_some() {
            let new = format!("{}{START}{table}{}", &doc[..a], &doc[b..]);
            std::fs::write(path, new).expect("write docs/dashboard.md");
        } else {
            panic!("docs/dashboard.md's keymap table is out of date:\n{table}");
        }
    }
}
