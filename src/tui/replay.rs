//! `anfis-osl replay TRACE.csv`: a recorded search in its world simulated again
//! (`experiment::Replay`), the field panel at the cursor's step with the path so far, a
//! timeline and the trace's readings at the cursor. Drawn the same on the screen
//! (`replay_screen.rs`) and as text (`--at T`).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::text::{Line, Span};
use ratatui::widgets::{Paragraph, Widget};

use super::render::field::{FieldScratch, Scene, render as field};
use super::theme::{Colors, Marker, Theme};
use crate::experiment::Replay;
use crate::nav::Phase;

/// What a replay shows besides its trace: names for the title, the play state.
#[derive(Debug, Clone)]
pub struct ReplayView {
    /// The trace's file, for the title.
    pub file: String,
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

/// The phases in the trace, in [`Phase::ALL`]'s order (the legend's).
pub fn phases(replay: &Replay) -> Vec<Phase> {
    let seen: Vec<Phase> = replay.rows().iter().map(|r| r.phase).collect();
    Phase::ALL
        .into_iter()
        .filter(|p| seen.contains(p))
        .collect()
}

/// Lines below the field: the timeline, the readings, the keys.
const STATUS_H: u16 = 3;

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

/// The trace's readings at the cursor.
fn readings(replay: &Replay, theme: &Theme) -> Line<'static> {
    let row = replay.row();
    let r = &row.readings;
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
    Line::from(Span::styled(s, theme.label))
}

/// Draws the replay into `area`: the field, then the timeline, readings and `hints`.
pub fn render(
    replay: &Replay,
    view: &ReplayView,
    theme: &Theme,
    scratch: &mut FieldScratch,
    area: Rect,
    buf: &mut Buffer,
    hints: &str,
) {
    let field_h = area.height.saturating_sub(STATUS_H);
    let phases = phases(replay);
    let rows = replay.rows();
    let scene = Scene {
        title: format!(
            "replay · {} · {} · seed {}",
            view.file, view.preset, view.seed
        ),
        phases: &phases,
        estimate_legend: rows.iter().any(|r| r.estimate.is_some()),
        world: replay.world(),
        trace: &rows[..=replay.at()],
        map: None,
        estimate: replay.row().estimate,
        robot: replay.row().readings.position,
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
    let lines = vec![
        timeline(replay, view, usize::from(area.width), theme),
        readings(replay, theme),
        Line::from(Span::styled(format!(" {hints}"), theme.key)),
    ];
    Paragraph::new(lines).render(status, buf);
}

/// The replay at its cursor as plain text, `width` x `height` characters, trailing spaces
/// cut (`anfis-osl replay --at T`).
pub fn replay_text(replay: &Replay, view: &ReplayView, width: u16, height: u16) -> String {
    let area = Rect::new(0, 0, width, height);
    let mut buf = Buffer::empty(area);
    let theme = Theme::new(Colors::None);
    render(
        replay,
        view,
        &theme,
        &mut FieldScratch::default(),
        area,
        &mut buf,
        "",
    );
    let mut out = String::new();
    for y in 0..height {
        let line: String = (0..width)
            .filter_map(|x| buf.cell((x, y)).map(|c| c.symbol().to_string()))
            .collect();
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}
