//! Colours and field symbols: a 16-colour default theme (safe over SSH and in any terminal) and
//! a monochrome one for `NO_COLOR` / `--no-color`, where shapes and letters carry the meaning.

use crate::nav::Phase;
use ratatui::style::{Color, Modifier, Style};

/// How the plume field is drawn (`--marker`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Marker {
    /// 2 x 4 dots per cell: the finest picture; needs a font with braille.
    #[default]
    Braille,
    /// 1 x 2 pixels per cell (upper half block with foreground and background colours).
    HalfBlock,
    /// One shade character per cell (░▒▓█): works with any font.
    Block,
}

/// A marker name that is none of braille, halfblock, block.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown marker `{0}` (choose from: braille, halfblock, block)")]
pub struct UnknownMarker(pub String);

impl std::str::FromStr for Marker {
    type Err = UnknownMarker;
    fn from_str(s: &str) -> Result<Self, UnknownMarker> {
        match s {
            "braille" => Ok(Marker::Braille),
            "halfblock" => Ok(Marker::HalfBlock),
            "block" => Ok(Marker::Block),
            _ => Err(UnknownMarker(s.to_string())),
        }
    }
}

/// Intensity levels of the plume picture (0 = nothing).
pub const LEVELS: usize = 6;

#[derive(Debug, Clone)]
pub struct Theme {
    pub color: bool,
    /// Plume colours by level 1..LEVELS (index 0 unused).
    pub plume: [Color; LEVELS + 1],
    pub wind: Style,
    pub source: Style,
    pub robot: Style,
    pub estimate: Style,
    pub map: [Color; 4],
    pub axis: Style,
    pub title: Style,
    pub label: Style,
    pub value: Style,
    pub good: Style,
    pub bad: Style,
    pub key: Style,
    pub dim: Style,
    pub highlight: Style,
    pub train: Style,
    pub check: Style,
}

impl Theme {
    /// The 16-colour theme, or the monochrome one when `color` is false.
    pub fn new(color: bool) -> Self {
        if color {
            Self {
                color,
                plume: [
                    Color::Reset,
                    Color::Blue,
                    Color::Cyan,
                    Color::Green,
                    Color::Yellow,
                    Color::LightRed,
                    Color::White,
                ],
                wind: Style::new().fg(Color::DarkGray),
                source: Style::new()
                    .fg(Color::LightMagenta)
                    .add_modifier(Modifier::BOLD),
                robot: Style::new().fg(Color::White).add_modifier(Modifier::BOLD),
                estimate: Style::new().fg(Color::LightMagenta),
                map: [
                    Color::Reset,
                    Color::DarkGray,
                    Color::Magenta,
                    Color::LightMagenta,
                ],
                axis: Style::new().fg(Color::Gray),
                title: Style::new()
                    .fg(Color::LightCyan)
                    .add_modifier(Modifier::BOLD),
                label: Style::new().fg(Color::Gray),
                value: Style::new().fg(Color::White),
                good: Style::new().fg(Color::LightGreen),
                bad: Style::new().fg(Color::LightRed),
                key: Style::new().fg(Color::Black).bg(Color::Gray),
                dim: Style::new().fg(Color::DarkGray),
                highlight: Style::new().fg(Color::Black).bg(Color::Cyan),
                train: Style::new().fg(Color::LightCyan),
                check: Style::new().fg(Color::LightYellow),
            }
        } else {
            let plain = Style::new();
            Self {
                color,
                plume: [Color::Reset; LEVELS + 1],
                wind: plain,
                source: plain.add_modifier(Modifier::BOLD),
                robot: plain.add_modifier(Modifier::BOLD),
                estimate: plain,
                map: [Color::Reset; 4],
                axis: plain,
                title: plain.add_modifier(Modifier::BOLD),
                label: plain,
                value: plain,
                good: plain.add_modifier(Modifier::BOLD),
                bad: plain.add_modifier(Modifier::BOLD),
                key: plain.add_modifier(Modifier::REVERSED),
                dim: plain,
                highlight: plain.add_modifier(Modifier::REVERSED),
                train: plain,
                check: plain,
            }
        }
    }

    /// Colour of the path in a phase.
    pub fn phase(&self, phase: Phase) -> Style {
        if !self.color {
            return Style::new();
        }
        Style::new().fg(match phase {
            Phase::Zigzag => Color::LightYellow,
            Phase::Surge => Color::LightGreen,
            Phase::Cast => Color::LightRed,
            Phase::Bayes => Color::LightMagenta,
            Phase::Anfis => Color::LightCyan,
            Phase::Infotaxis => Color::LightBlue,
            Phase::Declared => Color::White,
        })
    }

    /// The path's character in a phase: a dot in colour, the phase's initial without it.
    pub fn phase_char(&self, phase: Phase) -> char {
        if self.color {
            '•'
        } else {
            match phase {
                Phase::Zigzag => 'z',
                Phase::Surge => 's',
                Phase::Cast => 'c',
                Phase::Bayes => 'b',
                Phase::Anfis => 'a',
                Phase::Infotaxis => 'i',
                Phase::Declared => 'd',
            }
        }
    }
}

/// Whether colour is wanted: not with `--no-color`, nor when `NO_COLOR` is set and not empty.
pub fn color_wanted(no_color_flag: bool) -> bool {
    !no_color_flag && std::env::var_os("NO_COLOR").is_none_or(|v| v.is_empty())
}
