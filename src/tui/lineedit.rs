//! One line of editable text with a cursor, as shells edit it: left/right, home/end (and
//! ctrl-a/ctrl-e), backspace/delete, ctrl-u (to the start), ctrl-k (to the end), ctrl-w (the
//! word before). The file prompt, the preset form and the training dialog all edit through
//! it. Plain state; `render/edit.rs` draws it.

use super::keys::{Key, KeyCode};

/// Longest text kept (characters).
pub const MAX_CHARS: usize = 400;

/// The text and the cursor (a character index, 0 ..= length).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct LineEdit {
    chars: Vec<char>,
    cursor: usize,
}

impl LineEdit {
    /// `text` with the cursor at its end.
    pub fn new(text: &str) -> Self {
        let mut e = Self::default();
        e.set(text);
        e
    }
    /// Replaces the text; the cursor goes to the end.
    pub fn set(&mut self, text: &str) {
        self.chars = text.chars().take(MAX_CHARS).collect();
        self.cursor = self.chars.len();
    }
    /// The text.
    pub fn text(&self) -> String {
        self.chars.iter().collect()
    }
    /// The cursor's character index.
    #[cfg(test)]
    pub fn cursor(&self) -> usize {
        self.cursor
    }
    /// Whether the text is empty.
    #[cfg(test)]
    pub fn is_empty(&self) -> bool {
        self.chars.is_empty()
    }
    /// Types `c` at the cursor (control characters are ignored).
    pub fn insert(&mut self, c: char) {
        if !c.is_control() && self.chars.len() < MAX_CHARS {
            self.chars.insert(self.cursor, c);
            self.cursor += 1;
        }
    }

    /// Handles an editing key; false when the key is not an editing key (the caller's).
    pub fn handle(&mut self, key: Key) -> bool {
        let n = self.chars.len();
        match (key.code, key.ctrl) {
            (KeyCode::Left, _) | (KeyCode::Char('b'), true) => {
                self.cursor = self.cursor.saturating_sub(1)
            }
            (KeyCode::Right, _) | (KeyCode::Char('f'), true) => {
                self.cursor = (self.cursor + 1).min(n)
            }
            (KeyCode::Home, _) | (KeyCode::Char('a'), true) => self.cursor = 0,
            (KeyCode::End, _) | (KeyCode::Char('e'), true) => self.cursor = n,
            (KeyCode::Backspace, _) | (KeyCode::Char('h'), true) => {
                if self.cursor > 0 {
                    self.cursor -= 1;
                    self.chars.remove(self.cursor);
                }
            }
            (KeyCode::Delete, _) | (KeyCode::Char('d'), true) => {
                if self.cursor < n {
                    self.chars.remove(self.cursor);
                }
            }
            (KeyCode::Char('u'), true) => {
                self.chars.drain(..self.cursor);
                self.cursor = 0;
            }
            (KeyCode::Char('k'), true) => self.chars.truncate(self.cursor),
            (KeyCode::Char('w'), true) => {
                let mut start = self.cursor;
                while start > 0 && self.chars[start - 1] == ' ' {
                    start -= 1;
                }
                while start > 0 && !matches!(self.chars[start - 1], ' ' | '/' | ',') {
                    start -= 1;
                }
                self.chars.drain(start..self.cursor);
                self.cursor = start;
            }
            (KeyCode::Char(c), false) if !key.alt => self.insert(c),
            _ => return false,
        }
        true
    }

    /// The part of the text shown in `width` columns, scrolled so the cursor is visible, and
    /// the cursor's column in it.
    pub fn window(&self, width: usize) -> (String, usize) {
        if width == 0 {
            return (String::new(), 0);
        }
        let start = (self.cursor + 1).saturating_sub(width);
        let shown: String = self.chars[start..].iter().take(width).collect();
        (shown, self.cursor - start)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn keys(e: &mut LineEdit, ks: &[Key]) {
        for &k in ks {
            assert!(e.handle(k), "{k} edits");
        }
    }

    #[test]
    fn cursor_movement_and_shell_keys() {
        let mut e = LineEdit::new("models/fu.ron");
        keys(&mut e, &[Key::plain(KeyCode::Home), Key::ch('x')]);
        assert_eq!(e.text(), "xmodels/fu.ron");
        keys(
            &mut e,
            &[Key::plain(KeyCode::End), Key::plain(KeyCode::Left)],
        );
        keys(
            &mut e,
            &[Key::plain(KeyCode::Left), Key::plain(KeyCode::Left)],
        );
        keys(&mut e, &[Key::plain(KeyCode::Backspace)]);
        assert_eq!(e.text(), "xmodels/furon");
        keys(
            &mut e,
            &[Key::plain(KeyCode::Delete), Key::ch('.'), Key::ch('r')],
        );
        assert_eq!(e.text(), "xmodels/fu.ron");
        keys(&mut e, &[Key::ctrl('w')]);
        assert_eq!(e.text(), "xmodels/on");
        keys(&mut e, &[Key::ctrl('u')]);
        assert_eq!((e.text().as_str(), e.cursor()), ("on", 0));
        keys(&mut e, &[Key::ctrl('e'), Key::ctrl('a'), Key::ctrl('k')]);
        assert!(e.is_empty());
        assert!(
            !e.handle(Key::plain(KeyCode::Enter)),
            "enter is the caller's"
        );
    }

    #[test]
    fn the_window_follows_the_cursor() {
        let e = LineEdit::new("abcdefghij");
        assert_eq!(e.window(4), ("hij".to_string(), 3));
        let mut e = e;
        e.handle(Key::plain(KeyCode::Home));
        assert_eq!(e.window(4), ("abcd".to_string(), 0));
    }
}
