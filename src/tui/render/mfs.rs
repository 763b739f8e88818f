//! The membership-function panel: for each ANFIS input its MF curves over the input's range
//! (`mf_input.rs` draws one input), the current reading marked with its grades, and the
//! strongest rules firing now. While a training run goes, it draws that run's latest epoch's
//! model; its title names the model, and when inputs do not fit it says how many are hidden.
//!
//! Layout: every input gets the same rows, as many as the panel allows (up to
//! [`MAX_ROWS`]); from two rows on, an input is a block (label column and curves over its
//! rows), else one row. The rules go beside the curves when the panel is wide enough
//! ([`rules_width`] plus curves of [`MIN_CURVE_W`]), else below them (up to 3).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::{Paragraph, Widget, Wrap};

use super::mf_input::{self, draw_block, draw_row};
use crate::tui::app::App;
use crate::tui::model::{self, MfView};
use crate::tui::theme::Theme;

/// Most text rows one input's curves get.
pub const MAX_ROWS: u16 = 10;
/// Fewest columns of curves beside the rules column.
const MIN_CURVE_W: u16 = 24;
/// Rules listed below the curves at most.
const RULES_BELOW: u16 = 3;
const RULES_TITLE: &str = "rules firing now";

/// The model drawn and its title: the running training's latest epoch, else the model in use.
fn shown(app: &App) -> Option<(MfView, String)> {
    let readings = app.episode().get().last().map(|(r, _)| r);
    if let (Some(m), Some(t)) = (app.training().snapshot(), app.training().progress()) {
        let epoch = t.history.last().map_or(0, |r| r.epoch);
        return Some((
            model::mf_view(m, readings),
            format!("training, epoch {epoch}"),
        ));
    }
    let m = app.model().get()?;
    let name = app.model().name().unwrap_or("model").to_string();
    // The model driving the episode: the navigator's own row, its memory included.
    if let Some((driving, row)) = app.episode().get().navigator().model_row()
        && (std::ptr::eq(driving, &**m) || driving == &**m)
        && app.episode().get().last().is_some()
    {
        return Some((model::mf_view_row(m, row), name));
    }
    Some((model::mf_view(m, readings), name))
}

pub fn render(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer, focused: bool) {
    let got = shown(app);
    let title = match &got {
        Some((_, name)) => format!("MFs · {name}"),
        None => "membership functions".into(),
    };
    let room = usize::from(area.width).saturating_sub(4 + usize::from(focused));
    let block = super::block(super::title::fit(&title, room), focused, theme);
    let inner = block.inner(area);
    block.render(area, buf);
    let Some((view, _)) = got.filter(|(v, _)| !v.inputs.is_empty()) else {
        Paragraph::new("no model loaded: l loads one, t trains one")
            .style(theme.dim)
            .wrap(Wrap { trim: true })
            .render(inner, buf);
        return;
    };
    draw_view(&view, theme, inner, buf);
}

/// The rules column's width: its widest line.
fn rules_width(view: &MfView) -> u16 {
    let widest = view
        .rules
        .iter()
        .map(|(label, _)| label.chars().count() + 5)
        .max()
        .unwrap_or(0);
    widest.max(RULES_TITLE.len()) as u16
}

/// The label column of a block: the widest name and reading, and the grades on one row
/// where a third of the panel holds them (else they wrap).
fn label_width(view: &MfView, inner: Rect) -> u16 {
    let widest = view
        .inputs
        .iter()
        .map(|i| {
            mf_input::head(i)
                .chars()
                .count()
                .max(mf_input::grades_width(i))
        })
        .max()
        .unwrap_or(0) as u16;
    widest.clamp(4, (inner.width / 3).max(9))
}

/// How the panel is laid out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Plan {
    /// Text rows per input.
    pub rows: u16,
    /// The label column of a block, or the name column of one-row inputs.
    pub label_w: u16,
    /// The rules column's width when the rules are beside the curves.
    pub rules_beside: Option<u16>,
}

/// The layout of `view` in `inner`.
pub fn plan(view: &MfView, inner: Rect) -> Plan {
    let n = (view.inputs.len() as u16).max(1);
    let label_w = label_width(view, inner);
    let rules_w = rules_width(view);
    let beside = (!view.rules.is_empty() && inner.width >= label_w + 1 + MIN_CURVE_W + 1 + rules_w)
        .then_some(rules_w);
    let below = if beside.is_some() {
        0
    } else {
        RULES_BELOW.min(view.rules.len() as u16)
    };
    // The curves before the rules: two rows an input where the panel has them.
    let mut rows = inner.height.saturating_sub(below) / n;
    if rows < 2 {
        rows = inner.height / n;
    }
    let rows = rows.clamp(1, MAX_ROWS);
    let label_w = if rows >= 2 {
        label_w
    } else {
        view.inputs
            .iter()
            .map(|i| i.name.chars().count() as u16)
            .max()
            .unwrap_or(1)
    };
    Plan {
        rows,
        label_w,
        rules_beside: beside,
    }
}

fn draw_view(view: &MfView, theme: &Theme, inner: Rect, buf: &mut Buffer) {
    let p = plan(view, inner);
    let mut curves = inner;
    if let Some(w) = p.rules_beside {
        curves.width = inner.width.saturating_sub(w + 1);
        let x = inner.x + inner.width - w;
        buf.set_stringn(x, inner.y, RULES_TITLE, usize::from(w), theme.dim);
        for (k, (label, s)) in view.rules.iter().enumerate() {
            let y = inner.y + 1 + k as u16;
            if y >= inner.y + inner.height {
                break;
            }
            let line = format!("{s:.2} {label}");
            buf.set_stringn(x, y, line, usize::from(w), theme.value);
        }
    }
    let n = view.inputs.len() as u16;
    // When not every input fits, the last row says how many are hidden.
    let hint = u16::from(inner.height < n * p.rows);
    let avail = inner.height.saturating_sub(hint);
    let fits = (avail / p.rows) as usize;
    let mut y = inner.y;
    for input in view.inputs.iter().take(fits) {
        let rect = Rect {
            x: curves.x,
            y,
            width: curves.width,
            height: p.rows,
        };
        if p.rows >= 2 {
            draw_block(input, theme, rect, p.label_w, buf);
        } else {
            draw_row(input, theme, rect, p.label_w, buf);
        }
        y += p.rows;
    }
    if fits < view.inputs.len() {
        let msg = format!("▾ {} of {} inputs shown (z zooms)", fits, view.inputs.len());
        let row = inner.y + inner.height.saturating_sub(1);
        buf.set_stringn(inner.x, row, msg, usize::from(inner.width), theme.dim);
        return;
    }
    if p.rules_beside.is_some() {
        return;
    }
    for (label, s) in view.rules.iter().take(usize::from(RULES_BELOW)) {
        if y >= inner.y + inner.height {
            break;
        }
        let line = format!("{s:.2} {label}");
        buf.set_stringn(inner.x, y, line, usize::from(inner.width), theme.value);
        y += 1;
    }
}
