//! The message log: every message the dashboard gave (news, warnings, errors), in order, with
//! the simulated time it came at. The message line shows the latest; `L` shows them all.

/// How much a message matters (errors are drawn in the "bad" style).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// News: something was done.
    Info,
    /// Something could not be done, or was done differently than asked.
    Warn,
    /// Something failed.
    Error,
}

/// One message.
#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    /// What was said, whole.
    pub text: String,
    /// How much it matters.
    pub level: Level,
    /// 1-based number of the message since the start.
    pub number: usize,
}

/// Messages kept (older ones are dropped, the numbering goes on).
pub const KEEP: usize = 500;

/// The log.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Messages {
    kept: Vec<Message>,
    count: usize,
}

impl Messages {
    /// Adds a message.
    pub fn push(&mut self, level: Level, text: impl Into<String>) {
        self.count += 1;
        if self.kept.len() == KEEP {
            self.kept.remove(0);
        }
        self.kept.push(Message {
            text: text.into(),
            level,
            number: self.count,
        });
    }
    /// The latest message.
    pub fn last(&self) -> Option<&Message> {
        self.kept.last()
    }
    /// Iterates over the kept messages, oldest first.
    pub fn iter(&self) -> std::slice::Iter<'_, Message> {
        self.kept.iter()
    }
    /// Whether any kept message contains `needle` (tests).
    #[cfg(test)]
    pub fn any(&self, needle: &str) -> bool {
        self.kept.iter().any(|m| m.text.contains(needle))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_log_keeps_the_latest_and_counts_all() {
        let mut m = Messages::default();
        for k in 0..KEEP + 3 {
            m.push(Level::Info, format!("m{k}"));
        }
        assert_eq!(m.iter().count(), KEEP);
        assert_eq!(m.iter().next().map(|x| x.text.as_str()), Some("m3"));
        assert_eq!(m.last().map(|x| x.number), Some(KEEP + 3));
    }
}
