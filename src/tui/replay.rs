//! `anfis-osl replay TRACE.csv [MORE.csv ...]`: recorded searches in their world simulated
//! again (`experiment::Replay`), the field panel at the cursor's step with each path so far
//! (several traces of one preset and seed replay as a race, each robot in its colour), a
//! timeline and each trace's readings at the cursor. Drawn the same on the screen
//! (`replay_screen.rs`) and as text (`--at T`).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

use super::render::field::{FieldScratch, Racer, Scene, render as field};
use super::theme::{Colors, Marker, Theme};
use crate::experiment::Replay;
use crate::nav::Phase;

/// What a replay shows besides its traces: names for the title, the play state.
#[derive(Debug, Clone)]
pub struct ReplayView {
    /// The traces' file names, in the order given.
    pub files: Vec<String>,
    /// The preset's name.
    pub preset: String,
    /// The seed its world was simulated with.
    pub seed: u64,
    /// Playing, or paused.
    pub playing: bool,
    /// Times real time when playing.
    pub speed: f64,
}

/// The speeds `+` and `-` step through (times real time).
pub const SPEEDS: [f64; 9] = [0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0, 64.0];

/// The most traces replayed together.
pub const MAX_TRACES: usize = 4;

/// The phases in the traces, in [`Phase::ALL`]'s order (the legend's).
pub fn phases(replays: &[Replay]) -> Vec<Phase> {
    let seen: Vec<Phase> = (replays
        .iter()
        .flat_map(|r| r.rows().iter().map(|row| row.phase)))
    .collect();
    Phase::ALL
        .into_iter()
        .filter(|p| seen.contains(p))
        .collect()
}

/// Lines below the field: the timeline, the readings of each trace, the keys.
fn status_h(traces: usize) -> u16 {
    2 + traces as u16
}

/// The timeline: `t 12.3 / 59.7 s ▕██████░░░░░░▏ x4 ▶`.
fn timeline(replay: &Replay, view: &ReplayView, width: usize, theme: &Theme) -> Line<'static> {
    let (t, end) = (
        replay.row().readings.t,
        replay.rows().last().map_or(0.0, |r| r.readings.t),
    );
    let head = format!(" t {t:.1} / {end:.1} s ");
    let tail = format!(" x{} {}", view.speed, if view.playing { "▶" } else { "⏸" });
    let bar = width.saturating_sub(head.chars().count() + tail.chars().count() + 2);
    let n = replay.rows().len().max(2) - 1;
    let filled = (replay.at() * bar).div_ceil(n).min(bar);
    Line::from(vec![
        Span::styled(head, theme.value),
        Span::styled("▕", theme.dim),
        Span::styled("█".repeat(filled), theme.highlight),
        Span::styled("░".repeat(bar - filled), theme.dim),
        Span::styled("▏", theme.dim),
        Span::styled(tail, theme.value),
    ])
}

/// A trace's readings at the cursor; with several traces, led by its robot's mark and name,
/// and shorter.
fn readings(replay: &Replay, name: Option<(&str, Span<'static>)>, theme: &Theme) -> Line<'static> {
    let row = replay.row();
    let r = &row.readings;
    let ended = replay.at() + 1 == replay.rows().len();
    let mut spans = Vec::new();
    let s = match name {
        None => {
            let mut s = format!(
                " pos ({:.1}, {:.1}) m · rho {:.3}{} · wind ({:.2}, {:.2}) m/s · {}",
                r.position.x,
                r.position.y,
                r.rho,
                if r.detected { " detected" } else { "" },
                r.wind.x,
                r.wind.y,
                row.phase.name()
            );
            if let Some(e) = row.estimate {
                s.push_str(&format!(" · est ({:.1}, {:.1})", e.x, e.y));
            }
            s
        }
        Some((file, mark)) => {
            spans.push(Span::raw(" "));
            spans.push(mark);
            format!(
                " {file} ({:.1}, {:.1}) rho {:.3} {}{}",
                r.position.x,
                r.position.y,
                r.rho,
                row.phase.name(),
                if ended {
                    format!(" · ended at {:.1} s", r.t)
                } else {
                    String::new()
                }
            )
        }
    };
    spans.push(Span::styled(s, theme.label));
    Line::from(spans)
}

/// Draws the replays (one world, the longest trace first) into `area`: the field, then the
/// timeline, each trace's readings and `hints`.
pub fn render(
    replays: &[Replay],
    view: &ReplayView,
    theme: &Theme,
    scratch: &mut FieldScratch,
    area: Rect,
    buf: &mut Buffer,
    hints: &str,
) {
    let Some(main) = replays.first() else {
        return;
    };
    let field_h = area.height.saturating_sub(status_h(replays.len()));
    let phases = phases(replays);
    let rows = main.rows();
    let others: Vec<Racer<'_>> = (replays.iter().enumerate().skip(1))
        .map(|(k, r)| Racer {
            trace: &r.rows()[..=r.at()],
            robot: r.row().readings.position,
            k: k - 1,
        })
        .collect();
    let scene = Scene {
        title: format!(
            "replay · {} · {} · seed {}",
            view.files.join(" vs "),
            view.preset,
            view.seed
        ),
        phases: &phases,
        estimate_legend: rows.iter().any(|r| r.estimate.is_some()),
        world: main.world(),
        trace: &rows[..=main.at()],
        map: None,
        estimate: main.row().estimate,
        robot: main.row().readings.position,
        others,
    };
    field(
        &scene,
        theme,
        Marker::Braille,
        scratch,
        Rect {
            height: field_h,
            ..area
        },
        buf,
        false,
    );
    let status = Rect {
        y: area.y + field_h,
        height: area.height - field_h,
        ..area
    };
    let mut lines = vec![timeline(main, view, usize::from(area.width), theme)];
    for (k, r) in replays.iter().enumerate() {
        let name = (replays.len() > 1).then(|| {
            let file = view.files.get(k).map_or("", String::as_str);
            let mark = match k {
                0 => Span::styled("●", theme.robot),
                _ => Span::styled(theme.racer_char(k - 1).to_string(), theme.racer(k - 1)),
            };
            (file, mark)
        });
        lines.push(readings(r, name, theme));
    }
    lines.push(Line::from(Span::styled(format!(" {hints}"), theme.key)));
    Paragraph::new(lines).render(status, buf);
}

/// The replay at its cursor as plain text, `width` x `height` characters, trailing spaces
/// cut (`anfis-osl replay --at T`).
pub fn replay_text(replays: &[Replay], view: &ReplayView, width: u16, height: u16) -> String {
    let area = Rect::new(0, 0, width, height);
    let mut buf = Buffer::empty(area);
    let theme = Theme::new(Colors::None);
    render(
        replays,
        view,
        &theme,
        &mut FieldScratch::default(),
        area,
        &mut buf,
        "",
    );
    super::field_text::buffer_text(&buf)
}
