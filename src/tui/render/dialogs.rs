//! The popups: the file prompt (with its confirmations), the training set-up dialog, the
//! cancel question and the question on quitting with an unsaved training run, with the
//! two pieces the preset form shares: a centred bordered popup and an edited line with its
//! cursor.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Clear, Paragraph, Widget};

use super::centered;
use crate::tui::app::App;
use crate::tui::keymap::Action;
use crate::tui::lineedit::LineEdit;
use crate::tui::prompt::{Ask, Prompt};
use crate::tui::save::{self, Place};
use crate::tui::theme::Theme;
use crate::tui::train_setup::TrainSetup;

/// `lines` in a bordered box of at most `size` (w, h) cells, centred over `area`.
pub fn popup(
    lines: Vec<Line<'_>>,
    title: String,
    size: (u16, u16),
    theme: &Theme,
    area: Rect,
    buf: &mut Buffer,
) {
    boxed(lines, title, centered(area, size.0, size.1), theme, buf);
}

/// `lines` in a bordered box over `rect`, what was under it cleared.
fn boxed(lines: Vec<Line<'_>>, title: String, rect: Rect, theme: &Theme, buf: &mut Buffer) {
    Clear.render(rect, buf);
    Paragraph::new(lines)
        .block(
            Block::default()
                .borders(Borders::ALL)
                .title(title)
                .title_style(theme.title),
        )
        .render(rect, buf);
}

/// `lines` in a box over `rect` from line `scroll` on (clamped; how far it can scroll is left
/// in `app.view()` for the keys); `title` gets the first and last line shown (1-based)
/// and how many lines there are.
pub fn scrolled(
    app: &App,
    lines: Vec<Line<'_>>,
    scroll: usize,
    title: impl Fn(usize, usize, usize) -> String,
    rect: Rect,
    theme: &Theme,
    buf: &mut Buffer,
) {
    let h = rect.height.saturating_sub(2) as usize;
    let max = lines.len().saturating_sub(h);
    app.view().set_scroll_max(max);
    let start = scroll.min(max);
    let end = (start + h).min(lines.len());
    let title = title(start + 1, end, lines.len());
    boxed(lines[start..end].to_vec(), title, rect, theme, buf);
}

/// An edited line in `width` columns, the cursor shown reversed when `active`.
pub fn edit_line<'a>(e: &LineEdit, width: usize, theme: &Theme, active: bool) -> Vec<Span<'a>> {
    let style = if active { theme.highlight } else { theme.value };
    if !active {
        // Not being edited: the start of the text, cut with `…` when longer.
        let text = e.text();
        let shown: String = if text.chars().count() > width {
            let head: String = text.chars().take(width.saturating_sub(1)).collect();
            head + "…"
        } else {
            text
        };
        return vec![Span::styled(shown, style)];
    }
    let (shown, at) = e.window(width.saturating_sub(1).max(1));
    let chars: Vec<char> = shown.chars().collect();
    let before: String = chars[..at.min(chars.len())].iter().collect();
    let under: String = chars.get(at).map_or(" ".into(), |c| c.to_string());
    let after: String = chars
        .get(at + 1..)
        .map_or(String::new(), |r| r.iter().collect());
    vec![
        Span::styled(before, style),
        Span::styled(
            under,
            style.add_modifier(Modifier::REVERSED | Modifier::UNDERLINED),
        ),
        Span::styled(after, style),
    ]
}

/// Rows of matches shown at most.
const CANDIDATE_ROWS: usize = 3;

/// Matches of the last tab, in rows that fit `width` (the last says how many are left).
fn candidates<'a>(names: &[String], width: usize, theme: &Theme) -> Vec<Line<'a>> {
    let mut rows: Vec<String> = vec![String::new()];
    for (k, n) in names.iter().enumerate() {
        let len = |s: &String| s.chars().count();
        if len(rows.last().unwrap_or(&String::new())) + n.chars().count() + 2 > width {
            if rows.len() == CANDIDATE_ROWS {
                if let Some(last) = rows.last_mut() {
                    last.push_str(&format!("… {} more", names.len() - k));
                }
                break;
            }
            rows.push(String::new());
        }
        if let Some(last) = rows.last_mut() {
            last.push_str(n);
            last.push_str("  ");
        }
    }
    rows.into_iter()
        .filter(|r| !r.is_empty())
        .map(|r| Line::styled(r, theme.dim))
        .collect()
}

pub fn render_prompt(prompt: &Prompt, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let w = 72u16.min(area.width);
    let inner_w = w.saturating_sub(2) as usize;
    let mut lines = vec![Line::from(edit_line(&prompt.edit, inner_w, theme, true))];
    lines.extend(candidates(&prompt.candidates, inner_w, theme));
    let ask = match &prompt.asked {
        Some(Ask::Outside(Place::Outside { resolved, creates })) => {
            let made = creates
                .as_ref()
                .map_or(String::new(), |c| format!(", creating {}", c.display()));
            Some(format!(
                "{} is outside {}/ and {}/ of this folder{made}: enter again to write there, \
                 esc to cancel",
                resolved.display(),
                save::FOLDERS[0],
                save::FOLDERS[1]
            ))
        }
        Some(Ask::Outside(Place::Inside)) | None => None,
        Some(Ask::Overwrite) => Some(
            "the file exists: enter again to replace it (the old one is kept as NAME.~N~), \
             esc to keep it"
                .into(),
        ),
    };
    for chunk in ask.iter().flat_map(|a| wrap(a, inner_w)) {
        lines.push(Line::styled(chunk, theme.bad));
    }
    for chunk in prompt.error.iter().flat_map(|e| wrap(e, inner_w)) {
        lines.push(Line::styled(chunk, theme.bad));
    }
    lines.push(Line::styled(
        "enter ok · tab completes · ctrl-u clears · esc cancels",
        theme.dim,
    ));
    let h = lines.len() as u16 + 2;
    let title = format!(" {} ", prompt.purpose.title());
    popup(lines, title, (w, h), theme, area, buf);
}

/// `text` in lines of at most `width` characters, broken at spaces (a longer word is cut).
pub fn wrap(text: &str, width: usize) -> Vec<String> {
    let width = width.max(1);
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        let (n, w) = (line.chars().count(), word.chars().count());
        if n > 0 && n + 1 + w > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
        while line.chars().count() > width {
            let head: String = line.chars().take(width).collect();
            line = line.chars().skip(width).collect();
            lines.push(head);
        }
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// A dialog's width on `area`: `base` columns at 80, growing with the terminal up to `max`.
pub fn dialog_width(area: Rect, base: u16, max: u16) -> u16 {
    area.width
        .saturating_sub(4)
        .clamp(base.min(area.width), max.max(base))
        .min(area.width)
}

/// Columns a row of radio choices takes: `(•) name ` each.
fn radio_width(choices: &[&str]) -> usize {
    choices.iter().map(|c| c.chars().count() + 5).sum()
}

pub fn render_setup(s: &TrainSetup, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let w = dialog_width(area, 76, 120);
    let label_w = 20usize;
    let value_w = (w as usize).saturating_sub(label_w + 4);
    let rows = s.rows();
    let selected = s.selected.min(rows.len().saturating_sub(1));
    let mut lines = Vec::new();
    for (k, &r) in rows.iter().enumerate() {
        let active = k == selected;
        let mut spans = vec![Span::styled(
            format!("{:>label_w$}  ", r.label()),
            theme.label,
        )];
        if r.choices().is_empty() {
            spans.extend(edit_line(s.edit(r), value_w, theme, active));
        } else if radio_width(&r.choices()) > value_w {
            // Too many choices for one line (the MF types): the chosen one, and where it is.
            let choices = r.choices();
            let k = s.choice(r).min(choices.len().saturating_sub(1));
            let style = if active {
                theme.highlight
            } else {
                theme.value.add_modifier(Modifier::BOLD)
            };
            spans.push(Span::styled(format!("< {} >", choices[k]), style));
            spans.push(Span::styled(
                format!("  {} of {}", k + 1, choices.len()),
                theme.dim,
            ));
        } else {
            for (i, c) in r.choices().iter().enumerate() {
                let chosen = i == s.choice(r);
                let style = match (chosen, active) {
                    (true, true) => theme.highlight,
                    (true, false) => theme.value.add_modifier(Modifier::BOLD),
                    _ => theme.dim,
                };
                let mark = if chosen { "(•)" } else { "( )" };
                spans.push(Span::styled(format!("{mark} {c} "), style));
            }
        }
        lines.push(Line::from(spans));
    }
    let inner_w = (w as usize).saturating_sub(2);
    lines.extend(candidates(&s.candidates, inner_w, theme));
    // What the set-up will cost, before enter; why the engine would refuse it.
    let mut tail: Vec<Line<'_>> = Vec::new();
    match &s.preview {
        Some(Ok(p)) => {
            for l in p.lines() {
                for chunk in wrap(&l, inner_w) {
                    tail.push(Line::styled(chunk, theme.value));
                }
            }
        }
        // (Once enter refused it, the error below says it.)
        Some(Err(why)) if s.errors.is_empty() => {
            let text = format!("{}: {why}", crate::tui::train_setup::Row::Mfs.label());
            for chunk in wrap(&text, inner_w) {
                tail.push(Line::styled(chunk, theme.bad));
            }
        }
        Some(Err(_)) | None => {}
    }
    // Errors wrap at the dialog's edge: none is cut.
    for e in &s.errors {
        for chunk in wrap(e, inner_w) {
            tail.push(Line::styled(chunk, theme.bad));
        }
    }
    let tail_n = tail.len();
    lines.extend(tail);
    lines.push(Line::styled(
        "enter starts · up/down move · left/right choose · tab completes · esc",
        theme.dim,
    ));
    let h = (lines.len() as u16 + 2).min(area.height);
    // At 80 x 24 the dialog may not fit: keep the selected row in view.
    let room = h.saturating_sub(2) as usize;
    let skip = (selected + 1).saturating_sub(room.saturating_sub(tail_n + 1));
    let lines = lines.into_iter().skip(skip).collect();
    popup(
        lines,
        " train an ANFIS model ".into(),
        (w, h),
        theme,
        area,
        buf,
    );
}

pub fn render_cancel(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let best = app
        .training()
        .progress()
        .and_then(|t| t.best_check().or(t.best_train()));
    let keep = match best {
        Some((e, v)) => format!("k  keep the best model so far (epoch {e}, rmse {v:.4})"),
        None => "k  keep the best model so far (no epoch has ended yet)".into(),
    };
    let lines = vec![
        Line::styled(
            "d  discard the run (the dashboard's model stays)",
            theme.value,
        ),
        Line::styled(keep, theme.value),
        Line::styled("esc  go on training", theme.dim),
    ];
    popup(
        lines,
        " cancel the training? ".into(),
        (64, 5),
        theme,
        area,
        buf,
    );
}

/// The question on quitting with a training run not saved; the quit keys from the keymap.
pub fn render_quit(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let what = if app.training().running() {
        "a training run is in progress"
    } else {
        "the trained model is not saved"
    };
    let lines = vec![
        Line::styled(what, theme.value),
        Line::styled(
            format!(
                "s  save it to {}/{}-N.ron (the next free N) and quit",
                save::AUTOSAVE_DIR,
                save::AUTOSAVE_STEM
            ),
            theme.value,
        ),
        Line::styled(
            format!(
                "{}  quit without saving",
                app.keymap().keys_text(Action::Quit)
            ),
            theme.value,
        ),
        Line::styled("esc  stay", theme.dim),
    ];
    popup(lines, " quit? ".into(), (66, 6), theme, area, buf);
}
