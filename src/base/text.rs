//! Input shown back to a person in a message: control characters escaped (a file name or a
//! field holding `ESC [ 2 J` must not drive the terminal, a newline must not forge a line) and
//! quoted excerpts capped (a message never echoes megabytes of input). The one place the error
//! paths (and the binary's printer) escape and cap what they quote.

use std::borrow::Cow;
use std::fmt::Write as _;
use std::path::Path;

/// The most characters of input an error quotes; a longer excerpt ends with how much more
/// there was.
pub const MAX_EXCERPT: usize = 80;

/// `c` as a message shows it: a control character (C0, DEL, C1) as `\u{1b}` (`\n`, `\t` and
/// `\r` by name), anything else itself.
fn push_escaped(out: &mut String, c: char) {
    match c {
        '\n' => out.push_str("\\n"),
        '\t' => out.push_str("\\t"),
        '\r' => out.push_str("\\r"),
        c if c.is_control() => {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        }
        c => out.push(c),
    }
}

/// `text` with every control character escaped, newlines included (for a name or a value).
pub fn escape(text: &str) -> Cow<'_, str> {
    if !text.chars().any(char::is_control) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    text.chars().for_each(|c| push_escaped(&mut out, c));
    Cow::Owned(out)
}

/// A whole message (several lines) as printed: control characters escaped except the line
/// breaks and tabs it is made of.
pub fn escape_message(text: &str) -> Cow<'_, str> {
    let unsafe_char = |c: char| c.is_control() && c != '\n' && c != '\t';
    if !text.chars().any(unsafe_char) {
        return Cow::Borrowed(text);
    }
    let mut out = String::with_capacity(text.len() + 8);
    for c in text.chars() {
        if unsafe_char(c) {
            push_escaped(&mut out, c);
        } else {
            out.push(c);
        }
    }
    Cow::Owned(out)
}

/// A path as a message shows it: lossy UTF-8, control characters escaped.
pub fn path(p: &Path) -> String {
    escape(&p.to_string_lossy()).into_owned()
}

/// The most characters of a parser's message (which may quote the input) an error keeps.
pub const MAX_MESSAGE: usize = 400;

/// At most `max` characters of `text`, escaped; a longer text is cut there and followed by
/// `... (N bytes in all)`.
pub fn clip(text: &str, max: usize) -> String {
    match text.char_indices().nth(max) {
        None => escape(text).into_owned(),
        Some((cut, _)) => format!("{}... ({} bytes in all)", escape(&text[..cut]), text.len()),
    }
}

/// A quoted value: at most [`MAX_EXCERPT`] characters of `text`, escaped ([`clip`]).
pub fn excerpt(text: &str) -> String {
    clip(text, MAX_EXCERPT)
}

/// A parser's message about the input (a RON error naming an unknown field, say): at most
/// [`MAX_MESSAGE`] characters, escaped ([`clip`]).
pub fn message(text: &str) -> String {
    clip(text, MAX_MESSAGE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn control_characters_are_escaped_and_the_rest_kept() {
        assert_eq!(escape("plain ünïcode"), "plain ünïcode");
        assert_eq!(escape("a\x1b[2Jb\nc\u{9b}d"), "a\\u{1b}[2Jb\\nc\\u{9b}d");
        assert_eq!(
            escape_message("line 1\n\tline\x072"),
            "line 1\n\tline\\u{7}2"
        );
        assert_eq!(
            path(Path::new("/tmp/x\x1b]0;t\x07.ron")),
            "/tmp/x\\u{1b}]0;t\\u{7}.ron"
        );
    }

    #[test]
    fn long_excerpts_are_capped() {
        let long = "x".repeat(5_000_000);
        let e = excerpt(&long);
        assert!(e.len() < 120, "{e}");
        assert!(e.ends_with("... (5000000 bytes in all)"), "{e}");
        assert_eq!(excerpt("short"), "short");
        // A cut never falls inside a character.
        let wide = "é".repeat(100);
        assert!(excerpt(&wide).starts_with(&"é".repeat(MAX_EXCERPT)));
    }
}
