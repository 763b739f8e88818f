//! The message log: every message the dashboard gave (news, warnings, errors), in order, with
//! the simulated time it came at. The message line shows the latest, except that an
//! episode's result does not hide a more important message ([`Messages::shown`]); `L` shows
//! them all.

/// How much a message matters (errors are drawn in the "bad" style).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// How an episode ended (or that it was cut short): below news on the message line.
    Episode,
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

/// Messages kept (older ones are dropped, episodes' lines first, the numbering goes on).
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
            // At speed, episodes' lines would push every other message out.
            let oldest = self.kept.iter().position(|m| m.level == Level::Episode);
            self.kept.remove(oldest.unwrap_or(0));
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
    /// What the message line shows: the latest message, unless it is an episode's result and
    /// the latest other message is a warning or an error (which stays until the next other
    /// message) or news followed by only one result (news stays over the episode it came in).
    pub fn shown(&self) -> Option<&Message> {
        let last = self.kept.last()?;
        let results = self
            .kept
            .iter()
            .rev()
            .take_while(|m| m.level == Level::Episode)
            .count();
        match self.kept.iter().rev().nth(results) {
            Some(m) if results > 0 && m.level != Level::Info => Some(m),
            Some(m) if results == 1 => Some(m),
            _ => Some(last),
        }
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

    #[test]
    fn an_episodes_result_hides_no_more_important_message() {
        let shown = |m: &Messages| m.shown().map(|x| x.text.clone());
        let mut m = Messages::default();
        assert_eq!(shown(&m), None);
        m.push(Level::Episode, "r1");
        assert_eq!(shown(&m).as_deref(), Some("r1"), "alone, a result is shown");
        m.push(Level::Info, "news");
        m.push(Level::Episode, "r2");
        assert_eq!(
            shown(&m).as_deref(),
            Some("news"),
            "news outlives one result"
        );
        m.push(Level::Episode, "r3");
        assert_eq!(shown(&m).as_deref(), Some("r3"));
        m.push(Level::Warn, "careful");
        for k in 0..5 {
            m.push(Level::Episode, format!("r{k}"));
        }
        assert_eq!(shown(&m).as_deref(), Some("careful"), "a warning stays");
        m.push(Level::Info, "more news");
        assert_eq!(shown(&m).as_deref(), Some("more news"));
        assert_eq!(m.iter().filter(|x| x.level == Level::Episode).count(), 8);
        for k in 0..2 * KEEP {
            m.push(Level::Episode, format!("r{k}"));
        }
        assert_eq!(m.iter().count(), KEEP);
        assert!(
            m.any("careful") && m.any("news"),
            "episodes' lines go first"
        );
    }
}
