//! The membership-function panel: for each ANFIS input its MF curves over the input's range,
//! the current value marked with its grades, and the strongest rules firing now. While a
//! training run goes, it draws that run's latest epoch's model; its title names the model,
//! and when inputs do not fit it says how many are hidden.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::widgets::{Paragraph, Widget, Wrap};

use super::dots::Dots;
use crate::tui::app::App;
use crate::tui::model::{self, MfView};
use crate::tui::theme::Theme;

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
    let block = super::block(title, focused, theme);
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

fn draw_view(view: &MfView, theme: &Theme, inner: Rect, buf: &mut Buffer) {
    let n = view.inputs.len() as u16;
    // Every input gets a line; with room, a label line and up to 4 rows of curves each,
    // otherwise the label and the curves share one line. Rules get what is left (up to 3).
    let two_line = inner.height >= 2 * n;
    let curve_h = if two_line {
        (inner.height.saturating_sub(3) / n)
            .saturating_sub(1)
            .clamp(1, 4)
    } else {
        1
    };
    let used = if two_line { n * (1 + curve_h) } else { n };
    let rule_rows = inner
        .height
        .saturating_sub(used)
        .min(3)
        .min(view.rules.len() as u16);
    // When not every input fits, the last row says how many are hidden.
    let fits = if two_line { n * 2 } else { n };
    let hint = u16::from(inner.height < fits);
    let avail = inner.height.saturating_sub(rule_rows).saturating_sub(hint);
    let styles = [theme.train, theme.check, theme.good, theme.bad];
    let mut y = inner.y;
    let mut drawn = 0usize;
    for input in &view.inputs {
        if y + 1 > inner.y + avail {
            break;
        }
        drawn += 1;
        let [lo, hi] = input.range;
        let grades: Vec<String> = match input.value {
            Some(x) => input
                .mfs
                .iter()
                .map(|m| format!("{:.2}", m.eval(x)))
                .collect(),
            None => Vec::new(),
        };
        let head = match (input.value, two_line) {
            (Some(x), true) => format!(
                "{} = {x:.3} [{lo:.3}, {hi:.3}] mu {}",
                input.name,
                grades.join(" ")
            ),
            (None, true) => format!("{} [{lo:.3}, {hi:.3}]", input.name),
            (Some(x), false) => format!("{} {x:.2} {}", input.name, grades.join(" ")),
            (None, false) => input.name.clone(),
        };
        let text_w = if two_line {
            inner.width
        } else {
            (inner.width / 2).min(24)
        };
        buf.set_stringn(inner.x, y, &head, text_w as usize, theme.label);
        let (x0, h) = if two_line {
            y += 1;
            (inner.x, curve_h.min((inner.y + avail).saturating_sub(y)))
        } else {
            (inner.x + text_w, 1)
        };
        if h == 0 {
            continue;
        }
        let w = inner.width - (x0 - inner.x);
        let mut dots = Dots::new(w as usize, h as usize);
        for (k, mf) in input.mfs.iter().enumerate() {
            dots.plot(
                |t| Some(mf.eval(lo + t * (hi - lo))),
                styles[k % styles.len()],
            );
        }
        let plot = Rect {
            x: x0,
            y,
            width: w,
            height: h,
        };
        dots.write(plot, buf);
        if let Some(x) = input.value.filter(|_| hi > lo && w > 0) {
            let f = ((x - lo) / (hi - lo)).clamp(0.0, 1.0);
            let col = plot.x + (f * (w - 1) as f64).round() as u16;
            for r in 0..h {
                if let Some(c) = buf.cell_mut((col, y + r)) {
                    if c.symbol() == " " {
                        c.set_char('│');
                    }
                    c.set_style(theme.highlight);
                }
            }
        }
        y += h;
    }
    if drawn < view.inputs.len() && inner.height > 0 {
        let msg = format!(
            "▾ {} of {} inputs shown (z zooms)",
            drawn,
            view.inputs.len()
        );
        let row = inner.y + inner.height - 1;
        buf.set_stringn(inner.x, row, msg, inner.width as usize, theme.dim);
        return;
    }
    for (label, w) in view.rules.iter().take(rule_rows as usize) {
        if y >= inner.y + inner.height {
            break;
        }
        buf.set_stringn(
            inner.x,
            y,
            format!("{w:.2} {label}"),
            inner.width as usize,
            theme.value,
        );
        y += 1;
    }
}
