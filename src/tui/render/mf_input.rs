//! One input of the membership-function panel: its MFs as curves over the input's range,
//! each in its own colour (`Theme::mf`) and, without colour, its own stroke (solid, dotted,
//! dashed, sparse) with its number at its peak; the current reading as a highlighted column;
//! and beside the curves the input's name, the reading and its grade in every MF, whole.
//!
//! On several rows (a "block") the label column holds the name and reading, then the grades
//! (wrapped, never cut), then the range; on one row the name is on the left and the grades on
//! the right of the curves.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Modifier;
use ratatui::text::{Line, Span};

use super::dots::Dots;
use crate::tui::model::InputView;
use crate::tui::theme::Theme;

/// A number as the panel prints it: two decimals, one from 100 on.
pub fn num(v: f64) -> String {
    if v.abs() >= 100.0 {
        format!("{v:.1}")
    } else {
        format!("{v:.2}")
    }
}

/// The grades of the reading in each MF, two decimals each (`0.44`, `1.00`, `0.00`).
pub fn grades(input: &InputView) -> Vec<String> {
    match input.value {
        Some(x) => input
            .mfs
            .iter()
            .map(|m| format!("{:.2}", m.eval(x)))
            .collect(),
        None => Vec::new(),
    }
}

/// The first label row of a block: the name and the reading.
pub fn head(input: &InputView) -> String {
    match input.value {
        Some(x) => format!("{} {}", input.name, num(x)),
        None => input.name.clone(),
    }
}

/// The grades' total width on one row (`0.44 0.94`).
pub fn grades_width(input: &InputView) -> usize {
    let g = grades(input);
    g.iter().map(|s| s.chars().count()).sum::<usize>() + g.len().saturating_sub(1)
}

/// Whether pixel column `x` is drawn in the stroke of MF `k` without colour: solid, dotted,
/// dashed, sparse, then again.
fn stroke(k: usize, x: usize) -> bool {
    match k % 4 {
        0 => true,
        1 => x.is_multiple_of(2),
        2 => x % 4 < 2,
        _ => x.is_multiple_of(6),
    }
}

/// The grades as spans, each in its MF's style, the largest bold.
fn grade_spans<'a>(input: &InputView, theme: &Theme) -> Vec<Span<'a>> {
    let g = grades(input);
    let top = input
        .value
        .and_then(|x| {
            (0..input.mfs.len())
                .max_by(|&a, &b| input.mfs[a].eval(x).total_cmp(&input.mfs[b].eval(x)))
        })
        .unwrap_or(usize::MAX);
    let mut out = Vec::new();
    for (k, s) in g.into_iter().enumerate() {
        if k > 0 {
            out.push(Span::raw(" "));
        }
        let mut st = theme.mf[k % theme.mf.len()];
        if k == top {
            st = st.add_modifier(Modifier::BOLD);
        }
        out.push(Span::styled(s, st));
    }
    out
}

/// Draws the curves of `input` over `plot` (with a one-dot margin at the top when there is
/// more than one row, so the bells of one input do not touch the next's tails), the peaks
/// numbered when `numbers`, and the reading's column.
fn curves(input: &InputView, theme: &Theme, plot: Rect, numbers: bool, buf: &mut Buffer) {
    if plot.width == 0 || plot.height == 0 {
        return;
    }
    let [lo, hi] = input.range;
    let mut dots = Dots::new(usize::from(plot.width), usize::from(plot.height));
    let ph = dots.px_h() as f64;
    let scale = if plot.height > 1 { 1.0 - 1.0 / ph } else { 1.0 };
    for (k, mf) in input.mfs.iter().enumerate() {
        let style = theme.mf[k % theme.mf.len()];
        let f = |t: f64| Some(scale * mf.eval(lo + t * (hi - lo)));
        if theme.color {
            dots.plot(f, style);
        } else {
            dots.plot_stroke(f, style, |x| stroke(k, x));
        }
    }
    dots.write(plot, buf);
    let column = |v: f64| -> Option<u16> {
        let f = (v - lo) / (hi - lo);
        (hi > lo && (0.0..=1.0).contains(&f))
            .then(|| plot.x + (f * f64::from(plot.width - 1)).round() as u16)
    };
    if numbers {
        // Each MF's number where it peaks over the range, on the row its peak is drawn.
        let mut used: Vec<(u16, u16)> = Vec::new();
        let w = usize::from(plot.width);
        for (k, mf) in input.mfs.iter().enumerate().take(9) {
            let at = |i: usize| mf.eval(lo + (i as f64 + 0.5) / w as f64 * (hi - lo));
            let Some(i) = (0..w).max_by(|&a, &b| at(a).total_cmp(&at(b))) else {
                continue;
            };
            let v = scale * at(i);
            let px = ((1.0 - v.clamp(0.0, 1.0)) * (ph - 1.0)).round() as u16;
            let cell = (plot.x + i as u16, plot.y + (px / 4).min(plot.height - 1));
            if used.contains(&cell) {
                continue;
            }
            used.push(cell);
            if let Some(c) = buf.cell_mut(cell) {
                let style = theme.mf[k % theme.mf.len()].add_modifier(Modifier::BOLD);
                c.set_char(char::from(b'1' + k as u8)).set_style(style);
            }
        }
    }
    if let Some(col) = input.value.and_then(column) {
        for r in 0..plot.height {
            if let Some(c) = buf.cell_mut((col, plot.y + r)) {
                if c.symbol() == " " {
                    c.set_char('│');
                }
                c.set_style(theme.highlight);
            }
        }
    }
}

/// `spans` written at (x, y) in at most `w` columns.
fn put(spans: Vec<Span<'_>>, x: u16, y: u16, w: u16, buf: &mut Buffer) {
    buf.set_line(x, y, &Line::from(spans), w);
}

/// The grades in rows of at most `w` columns, no grade split.
fn grade_rows<'a>(input: &InputView, theme: &Theme, w: usize) -> Vec<Vec<Span<'a>>> {
    let per_row = ((w + 1) / 5).max(1);
    let spans: Vec<Span<'a>> = grade_spans(input, theme)
        .into_iter()
        .filter(|s| s.content != " ")
        .collect();
    spans
        .chunks(per_row)
        .map(|c| {
            let mut row = Vec::new();
            for (i, s) in c.iter().enumerate() {
                if i > 0 {
                    row.push(Span::raw(" "));
                }
                row.push(s.clone());
            }
            row
        })
        .collect()
}

/// Draws `input` over `rect` of two rows or more: the label column of `label_w` on the left
/// (name and reading, the grades, the range), the curves right of it.
pub fn draw_block(input: &InputView, theme: &Theme, rect: Rect, label_w: u16, buf: &mut Buffer) {
    let mut y = rect.y;
    let end = rect.y + rect.height;
    let head_spans = match input.value {
        Some(x) => vec![
            Span::styled(
                format!("{} ", input.name),
                theme.label.add_modifier(Modifier::BOLD),
            ),
            Span::styled(num(x), theme.value),
        ],
        None => vec![Span::styled(
            input.name.clone(),
            theme.label.add_modifier(Modifier::BOLD),
        )],
    };
    put(head_spans, rect.x, y, label_w, buf);
    y += 1;
    for row in grade_rows(input, theme, usize::from(label_w)) {
        if y >= end {
            break;
        }
        put(row, rect.x, y, label_w, buf);
        y += 1;
    }
    let [lo, hi] = input.range;
    let range = format!("{}..{}", num(lo), num(hi));
    if y < end && range.chars().count() <= usize::from(label_w) {
        buf.set_stringn(rect.x, y, range, usize::from(label_w), theme.dim);
    }
    let x0 = rect.x + label_w + 1;
    let plot = Rect {
        x: x0,
        y: rect.y,
        width: rect.width.saturating_sub(label_w + 1),
        height: rect.height,
    };
    curves(input, theme, plot, true, buf);
}

/// Draws `input` on the one row of `rect`: the name in `name_w` columns, the curves, and the
/// grades whole at the right (the curves give way to them).
pub fn draw_row(input: &InputView, theme: &Theme, rect: Rect, name_w: u16, buf: &mut Buffer) {
    let name = theme.label.add_modifier(Modifier::BOLD);
    buf.set_stringn(rect.x, rect.y, &input.name, usize::from(name_w), name);
    let gw = grades_width(input) as u16;
    let right = if gw > 0 { gw + 1 } else { 0 };
    let cw = rect.width.saturating_sub(name_w + 1 + right);
    let plot = Rect {
        x: rect.x + name_w + 1,
        y: rect.y,
        width: cw,
        height: 1,
    };
    curves(input, theme, plot, false, buf);
    if gw > 0 {
        let gx = (rect.x + rect.width)
            .saturating_sub(gw)
            .max(rect.x + name_w + 1);
        put(
            grade_spans(input, theme),
            gx,
            rect.y,
            rect.x + rect.width - gx,
            buf,
        );
    }
}
