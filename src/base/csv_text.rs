//! Text fields in the CSV files the tool writes (preset, navigator and column names), guarded
//! against spreadsheet formula injection (OWASP, "CSV Injection"): a field that begins with
//! `=`, `+`, `-`, `@`, a tab or a carriage return is written with a single quote before it,
//! inside double quotes (`"'=HYPERLINK(...)"`), so a spreadsheet shows it as text. Numbers are
//! never guarded (a negative number stays `-1.5`): only the fields a writer passes through
//! [`guard`] are. Our own readers take the quote off again ([`unguard`]), so every name
//! round-trips; a field that already begins with a quote before one of those characters gets
//! one more, which is what makes the round trip exact.

use std::borrow::Cow;

/// Whether a spreadsheet could read `field` as a formula (or a name quoted to look like one).
fn needs_guard(field: &str) -> bool {
    match field.as_bytes().first() {
        Some(b'=' | b'+' | b'-' | b'@' | b'\t' | b'\r') => true,
        Some(b'\'') => needs_guard(&field[1..]),
        _ => false,
    }
}

/// `field` as written into a CSV: with a single quote before it when it could be read as a
/// formula. Write it with a [`writer`], which puts such a field in double quotes.
pub fn guard(field: &str) -> Cow<'_, str> {
    if needs_guard(field) {
        Cow::Owned(format!("'{field}"))
    } else {
        Cow::Borrowed(field)
    }
}

/// A field [`guard`] wrote, as it was before.
pub fn unguard(field: &str) -> &str {
    match field.strip_prefix('\'') {
        Some(rest) if needs_guard(rest) => rest,
        _ => field,
    }
}

/// A CSV writer that puts guarded fields (any field holding a single quote) in double quotes;
/// every other field is written as `csv::Writer::from_writer` writes it.
pub fn writer<W: std::io::Write>(w: W) -> csv::Writer<W> {
    csv::WriterBuilder::new()
        .comment(Some(b'\''))
        .from_writer(w)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn written(fields: &[&str]) -> String {
        let mut out = writer(Vec::new());
        out.write_record(fields.iter().map(|f| guard(f).into_owned()))
            .unwrap();
        String::from_utf8(out.into_inner().unwrap()).unwrap()
    }

    #[test]
    fn formula_like_names_are_quoted_and_read_back() {
        assert_eq!(
            written(&["=1+2", "+x", "-cmd", "@SUM(A1)", "plain", "paper-test2"]),
            "\"'=1+2\",\"'+x\",\"'-cmd\",\"'@SUM(A1)\",plain,paper-test2\n"
        );
        for name in [
            "=1+2", "'=x", "''=x", "'plain", "'", "", "-", "\tx", "a=b", "é",
        ] {
            assert_eq!(unguard(&guard(name)), name, "{name:?}");
        }
        // Numbers are not passed through `guard`: a negative number is written as it is.
        let mut out = writer(Vec::new());
        out.write_record(["-1.5", "2"]).unwrap();
        assert_eq!(out.into_inner().unwrap(), b"-1.5,2\n");
    }
}
