//! The statistics panel: a table, one line per (preset, navigator, start) group under its
//! preset's name: found out of ended, the success rate and its 95% Wilson interval (%), the
//! mean and median search time of the successes (s), and the episodes cut short. Narrow, the
//! navigators' names are shortened first, then the median, the interval and the mean are
//! left out in that order (the last row says which, and that `z` shows them); the rows
//! scroll (the scroll keys of the keymap) when they do not fit.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::Line;
use ratatui::widgets::{Paragraph, Widget, Wrap};

use super::title::cut;
use crate::tui::app::App;
use crate::tui::keymap::Action;
use crate::tui::stats::{Row, cells};
use crate::tui::theme::Theme;

/// The columns after the navigator's, in [`cells`] order.
const HEADERS: [&str; 6] = ["found", "%", "ci", "mean", "med", "cut"];
/// Which columns go when the panel is narrow, first first (median, interval, mean).
const DROP: [usize; 3] = [4, 2, 3];
/// A navigator's name is shortened to this before a column is left out.
const NAME_MIN: usize = 6;

/// A line of the table's body.
#[derive(Debug, Clone, PartialEq)]
pub enum Body {
    /// A preset's name, over its groups.
    Preset(String),
    /// A group's line; `true` for the group running now.
    Group(String, bool),
}

/// The table laid out for a width.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub header: String,
    pub body: Vec<Body>,
    /// The columns left out for the width.
    pub dropped: Vec<&'static str>,
}

fn chars(s: &str) -> usize {
    s.chars().count()
}

/// A navigator's name in `w` characters: whole, then without `.ron`, then the model's name
/// alone (`anfis:fu-anfis.ron` -> `fu-anfis`), then without `builtin:`
/// (`anfis:builtin:fu-anfis.ron` -> `fu-anfis`), then cut.
fn short_name(name: &str, w: usize) -> String {
    let bare = name.strip_suffix(".ron").unwrap_or(name);
    let model = bare.strip_prefix("anfis:").unwrap_or(bare);
    let stem = model
        .strip_prefix(crate::tui::builtin::PREFIX)
        .unwrap_or(model);
    [name, bare, model, stem]
        .into_iter()
        .find(|s| chars(s) <= w)
        .map_or_else(|| cut(stem, w), str::to_string)
}

/// The table of `rows` for `width` columns, presets newest first, each one's groups newest
/// first; `running` is the (preset, navigator) running now.
pub fn table(rows: &[Row], width: usize, running: (&str, &str)) -> Table {
    let all: Vec<[String; 6]> = rows.iter().map(cells).collect();
    let w: Vec<usize> = (0..6)
        .map(|i| {
            all.iter()
                .map(|c| chars(&c[i]))
                .fold(chars(HEADERS[i]), usize::max)
        })
        .collect();
    let name_full = rows.iter().map(|r| chars(&r.navigator)).fold(3, usize::max);
    let mut keep: Vec<usize> = (0..6).collect();
    let need = |keep: &[usize]| keep.iter().map(|&i| w[i] + 1).sum::<usize>();
    let mut dropped = Vec::new();
    for d in DROP {
        if name_full.min(NAME_MIN) + need(&keep) <= width {
            break;
        }
        keep.retain(|&i| i != d);
        dropped.push(HEADERS[d]);
    }
    let name_w = width.saturating_sub(need(&keep)).min(name_full);
    let line = |name: String, c: &[String]| {
        let mut s = format!("{name:<name_w$}");
        for &i in &keep {
            s.push_str(&format!(" {:>1$}", c[i], w[i]));
        }
        s
    };
    let heads: Vec<String> = HEADERS.iter().map(|h| h.to_string()).collect();
    let nav_head = if name_w >= 9 { "navigator" } else { "nav" };
    let header = line(cut(nav_head, name_w), &heads);
    let mut presets: Vec<&str> = Vec::new();
    for r in rows {
        if !presets.contains(&r.preset.as_str()) {
            presets.push(&r.preset);
        }
    }
    let mut body = Vec::new();
    for p in presets.iter().rev() {
        body.push(Body::Preset(cut(p, width)));
        for (r, c) in rows.iter().zip(&all).rev().filter(|(r, _)| r.preset == *p) {
            let now = (r.preset.as_str(), r.navigator.as_str()) == running;
            body.push(Body::Group(line(short_name(&r.navigator, name_w), c), now));
        }
    }
    Table {
        header,
        body,
        dropped,
    }
}

/// The first of `forms` that fits `width`, else the last cut.
fn fitting(forms: Vec<String>, width: usize) -> String {
    let last = forms.last().cloned().unwrap_or_default();
    forms
        .into_iter()
        .find(|f| chars(f) <= width)
        .unwrap_or_else(|| cut(&last, width))
}

pub fn render(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer, focused: bool) {
    let block = super::block("stats · c exports CSV".into(), focused, theme);
    let inner = block.inner(area);
    let rows = app.stats().rows();
    if rows.is_empty() {
        let line = Line::styled(
            "no episode has ended yet: each is counted here, per preset and navigator (cut: those a reset or a switch cut short)",
            theme.dim,
        );
        Paragraph::new(vec![line])
            .wrap(Wrap { trim: true })
            .block(block)
            .render(area, buf);
        app.view().set_stats_limits(0, 0);
        return;
    }
    let (width, height) = (inner.width as usize, inner.height as usize);
    let running = (app.preset().name(), app.episode().nav_label());
    let t = table(rows, width, running);
    let mut room = height.saturating_sub(1);
    let scrolls = t.body.len() > room;
    if scrolls || !t.dropped.is_empty() {
        room = room.saturating_sub(1);
    }
    let max = t.body.len().saturating_sub(room);
    app.view().set_stats_limits(max, room);
    let from = app.view().stats_scroll().min(max);
    let mut lines = vec![Line::styled(t.header, theme.label)];
    for b in t.body.iter().skip(from).take(room) {
        lines.push(match b {
            Body::Preset(p) => Line::styled(p.clone(), theme.title),
            Body::Group(g, true) => Line::styled(g.clone(), theme.highlight),
            Body::Group(g, false) => Line::styled(g.clone(), theme.value),
        });
    }
    if scrolls || !t.dropped.is_empty() {
        let keys = |a: Action| {
            app.keymap()
                .keys(a)
                .first()
                .map_or_else(String::new, |k| k.to_string())
        };
        let (up, down) = (keys(Action::ScrollUp), keys(Action::ScrollDown));
        let (a, b, n) = (from + 1, (from + room).min(t.body.len()), t.body.len());
        let z = t.dropped.join(", ");
        let forms = match (scrolls, z.is_empty()) {
            (true, true) => vec![
                format!("rows {a}-{b} of {n} · {up}/{down} scroll"),
                format!("rows {a}-{b} of {n} · {up}/{down}"),
                format!("{a}-{b}/{n} {up}/{down}"),
            ],
            (true, false) => vec![
                format!("rows {a}-{b} of {n} · {up}/{down} scroll · z shows {z}"),
                format!("rows {a}-{b} of {n} · {up}/{down} · z: {z}"),
                format!("{a}-{b}/{n} {up}/{down} · z: {z}"),
            ],
            (false, _) => vec![format!("z shows {z}"), format!("z: {z}")],
        };
        lines.push(Line::styled(fitting(forms, width), theme.dim));
    }
    Paragraph::new(lines).block(block).render(area, buf);
}
