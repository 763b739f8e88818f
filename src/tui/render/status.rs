//! The sensor and status panel, two readings a line so it fits 80 x 24: time and speed, rho
//! and detection, wind, headings, phase, navigator, the searches racing beside it (a line
//! each), the episode's state, the toggles, the last result and the model in use.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

use crate::experiment::Outcome;
use crate::tui::app::App;
use crate::tui::cost;
use crate::tui::theme::Theme;

fn deg(rad: f64) -> String {
    // (+ 0.0 turns -0 into 0)
    format!("{:.0}°", rad.to_degrees().round() + 0.0)
}

fn on(b: bool) -> &'static str {
    if b { "on" } else { "off" }
}

/// The first of `forms` (longest first) that fits in `room` characters, else the last.
fn fitting(forms: Vec<String>, room: usize) -> String {
    let n = forms.len();
    forms
        .into_iter()
        .enumerate()
        .find(|(i, f)| f.chars().count() <= room || i + 1 == n)
        .map_or(String::new(), |(_, f)| f)
}

/// The panel's lines for an inner width of `width` columns (also what the tests read): the
/// lines with a seed shorten their words, never the seed.
pub fn lines<'a>(app: &App, theme: &Theme, width: u16) -> Vec<Line<'a>> {
    let room = usize::from(width);
    let ep = app.episode().get();
    let world = ep.world();
    let (l, v) = (theme.label, theme.value);
    let pair = |a: &str, x: String, b: &str, y: String| {
        Line::from(vec![
            Span::styled(format!("{a} "), l),
            Span::styled(format!("{x:<11}"), v),
            Span::styled(format!("{b} "), l),
            Span::styled(y, v),
        ])
    };
    let clock = app.episode().clock();
    let speed = match (app.episode().paused(), clock.lag_label()) {
        (true, _) => format!("{} paused", clock.label()),
        // Running slower than asked (or at "max"): the speed achieved.
        (false, Some(lag)) => lag,
        (false, None) => format!("{} running", clock.label()),
    };
    let mut out = vec![Line::from(vec![
        Span::styled("time ", l),
        // The race's time: a rival runs on after the episode ended.
        Span::styled(
            format!("{:<10}", format!("{:.1} s", app.episode().world().time_s())),
            v,
        ),
        Span::styled(speed, v),
    ])];
    match ep.last() {
        Some((r, d)) => {
            let det = if r.detected {
                Span::styled("DETECT", theme.good)
            } else {
                Span::styled("-", theme.dim)
            };
            out.push(Line::from(vec![
                Span::styled("rho  ", l),
                Span::styled(format!("{:<11.4}", r.rho), v),
                det,
            ]));
            out.push(pair(
                "u   ",
                format!("{:.2} m/s", r.wind_speed()),
                "phi  ",
                deg(r.wind_direction()),
            ));
            out.push(pair("psi ", deg(r.psi), "psi_c", deg(d.psi_c)));
        }
        None => {
            out.push(Line::styled("rho -  u -  phi -", theme.dim));
            out.push(Line::styled("psi -  psi_c -", theme.dim));
        }
    }
    // The navigator (then the one the next reset starts) and its phase.
    let nav = if app.episode().next_nav() == app.episode().nav() {
        app.episode().nav().to_string()
    } else {
        format!("{}→{}", app.episode().nav(), app.episode().next_nav())
    };
    let mut nav_line = vec![Span::styled("nav  ", l), Span::styled(nav, v)];
    if let Some((_, d)) = ep.last() {
        nav_line.push(Span::styled(" (", l));
        nav_line.push(Span::styled(
            d.phase.name().to_string(),
            theme.phase(d.phase),
        ));
        nav_line.push(Span::styled(")", l));
    }
    out.push(Line::from(nav_line));
    let state = if let Some(b) = app.episode().building() {
        let s = cost::estimate(app.preset().get()).warmup_s;
        let seed = b.seed();
        let forms = vec![
            format!("warming up seed {seed} (~{s:.0} s)..."),
            format!("warming up seed {seed}"),
            format!("seed {seed}"),
        ];
        (fitting(forms, room), theme.title)
    } else {
        match ep.outcome() {
            None => (
                format!("searching, {:.1} m off", world.distance_to_source()),
                v,
            ),
            Some(Outcome::Found) => ("found the source".into(), theme.good),
            Some(Outcome::TimeLimit) => ("time limit".into(), theme.bad),
            Some(Outcome::WrongDeclaration) => ("declared the wrong place".into(), theme.bad),
        }
    };
    out.push(Line::styled(state.0, state.1));
    // The searches racing beside it, after its own state.
    out.extend(rival_lines(app, theme, room));
    out.push(Line::from(vec![
        Span::styled("auto ", l),
        Span::styled(format!("{} ", on(app.episode().auto_next())), v),
        Span::styled("map ", l),
        Span::styled(format!("{} ", on(app.view().show_map())), v),
        Span::styled("puffs ", l),
        Span::styled(app.episode().world().plume().len().to_string(), v),
    ]));
    if let Some(last) = app.episode().last_result() {
        let (what, short) = match last.outcome {
            Outcome::Found => ("found", "found"),
            Outcome::TimeLimit => ("time limit", "timeout"),
            Outcome::WrongDeclaration => ("wrong place", "wrong"),
        };
        let (t, seed) = (last.time_s, last.seed);
        let forms = vec![
            format!("{what} {t:.1} s, seed {seed}"),
            format!("{short} {t:.1} s, seed {seed}"),
            format!("{short} {t:.0} s, seed {seed}"),
            format!("{short}, seed {seed}"),
            format!("seed {seed}"),
        ];
        out.push(Line::from(vec![
            Span::styled("last  ", l),
            Span::styled(fitting(forms, room.saturating_sub(6)), v),
        ]));
    }
    let model = app.model().name().unwrap_or("none (l loads)").to_string();
    out.push(Line::from(vec![
        Span::styled("model ", l),
        Span::styled(model, v),
    ]));
    out
}

/// A line per search racing beside the episode: its mark (its number without colour), its
/// name (shortened to the room, never its state) and its phase or how it ended and when.
fn rival_lines<'a>(app: &App, theme: &Theme, room: usize) -> Vec<Line<'a>> {
    let rivals = app.episode().race().rivals();
    (rivals.iter().enumerate())
        .map(|(k, r)| {
            let ep = r.episode();
            let t = ep.world().time_s();
            let (state, style) = match ep.outcome() {
                None => match ep.last() {
                    Some((_, d)) => (d.phase.name().to_string(), theme.phase(d.phase)),
                    None => ("-".to_string(), theme.dim),
                },
                Some(Outcome::Found) => (format!("found {t:.1} s"), theme.good),
                Some(Outcome::TimeLimit) => (format!("time limit {t:.0} s"), theme.bad),
                Some(Outcome::WrongDeclaration) => (format!("wrong place {t:.1} s"), theme.bad),
            };
            let mark = if theme.color {
                format!("{} {} ", theme.racer_char(k), k + 2)
            } else {
                format!("{} ", k + 2)
            };
            let name_room = room.saturating_sub(mark.chars().count() + state.chars().count() + 1);
            let label = &r.entry().label;
            let name: String = if label.chars().count() <= name_room {
                label.clone()
            } else {
                let keep = name_room.saturating_sub(1);
                label.chars().take(keep).chain(['…']).collect()
            };
            Line::from(vec![
                Span::styled(mark, theme.racer(k)),
                Span::styled(format!("{name} "), theme.value),
                Span::styled(state, style),
            ])
        })
        .collect()
}

/// Rows the panel takes in a column `avail` rows high: all its lines (as [`lines`] makes
/// them) and its borders when they fit, leaving a lower panel its rows.
pub fn height(app: &App, avail: u16) -> u16 {
    let readings = if app.episode().get().last().is_some() {
        3
    } else {
        2
    };
    let rivals = app.episode().race().rivals().len() as u16;
    let want = 2 + 1 + readings + 3 + rivals + u16::from(app.episode().last_result().is_some()) + 1;
    want.min(avail.saturating_sub(super::LOWER_MIN_H)).max(6)
}

pub fn render(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer, focused: bool) {
    let block = super::block("status".into(), focused, theme);
    let inner = block.inner(area);
    let lines = super::fit(lines(app, theme, inner.width), inner.height as usize, theme);
    Paragraph::new(lines).block(block).render(area, buf);
}
