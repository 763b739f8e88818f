//! The sensor and status panel: time, rho, detection, wind, headings, phase, speed, the episode's
//! outcome and the running count of episodes and successes.

use crate::experiment::Outcome;
use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Block, Borders, Paragraph, Widget, Wrap};

use crate::tui::app::App;
use crate::tui::theme::Theme;

fn deg(rad: f64) -> String {
    // (+ 0.0 turns -0 into 0)
    format!("{:.0}°", rad.to_degrees().round() + 0.0)
}

/// The panel's lines (also what the tests read).
pub fn lines<'a>(app: &App, theme: &Theme) -> Vec<Line<'a>> {
    let ep = &app.episode;
    let world = ep.world();
    let row = |label: &str, value: String, style| {
        Line::from(vec![
            Span::styled(format!("{label:<9}"), theme.label),
            Span::styled(value, style),
        ])
    };
    let v = theme.value;
    let mut out = vec![row("time", format!("{:.1} s", world.time_s()), v)];
    match ep.last() {
        Some((r, d)) => {
            let det = if r.detected {
                Span::styled(" DETECT", theme.good)
            } else {
                Span::styled(" -", theme.dim)
            };
            let mut rho = row("rho", format!("{:.4}", r.rho), v);
            rho.spans.push(det);
            out.push(rho);
            out.push(row("u", format!("{:.2} m/s", r.wind_speed()), v));
            out.push(row("phi", deg(r.wind_direction()), v));
            out.push(row("psi", deg(r.psi), v));
            out.push(row("psi_c", deg(d.psi_c), v));
            out.push(row(
                "phase",
                d.phase.name().to_string(),
                theme.phase(d.phase),
            ));
        }
        None => {
            for l in ["rho", "u", "phi", "psi", "psi_c", "phase"] {
                out.push(row(l, "-".into(), theme.dim));
            }
        }
    }
    let nav = if app.next_nav == app.nav {
        app.nav.to_string()
    } else {
        format!("{} (next: {})", app.nav, app.next_nav)
    };
    out.push(row("nav", nav, v));
    let run = if app.paused { "paused" } else { "running" };
    out.push(row("speed", format!("{} {run}", app.clock.label()), v));
    let state = match ep.outcome() {
        None => (
            format!("searching, {:.1} m off", world.distance_to_source()),
            v,
        ),
        Some(Outcome::Found) => ("found the source".into(), theme.good),
        Some(Outcome::TimeLimit) => ("time limit".into(), theme.bad),
        Some(Outcome::WrongDeclaration) => ("declared the wrong place".into(), theme.bad),
    };
    out.push(row("episode", state.0, state.1));
    if let Some(last) = app.last_result {
        let what = match last.outcome {
            Outcome::Found => "found",
            Outcome::TimeLimit => "time limit",
            Outcome::WrongDeclaration => "wrong declaration",
        };
        out.push(row(
            "last",
            format!("{what} at {:.1} s (seed {})", last.time_s, last.seed),
            v,
        ));
    }
    out.push(row(
        "count",
        format!("{} episodes, {} found", app.episodes, app.successes),
        v,
    ));
    out.push(row("puffs", world.plume().len().to_string(), v));
    if let Some(m) = &app.message {
        out.push(Line::styled(m.clone(), theme.title));
    }
    out
}

pub fn render(app: &App, theme: &Theme, area: Rect, buf: &mut Buffer) {
    let block = Block::default()
        .borders(Borders::ALL)
        .title(" sensor & status ")
        .title_style(theme.title);
    Paragraph::new(lines(app, theme))
        .block(block)
        .wrap(Wrap { trim: true })
        .render(area, buf);
}
