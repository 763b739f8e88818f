//! Colours and field symbols: a 16-colour theme (the ANSI colours every terminal has, written
//! as 16-colour codes by `backend.rs`), a 256-colour one with a finer plume ramp for terminals
//! that say they have 256 colours (`TERM=*-256color`, `COLORTERM`), and a monochrome one for
//! `NO_COLOR` / `--no-color`, where shapes and letters carry the meaning.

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

/// The colours the terminal gets.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Colors {
    /// None at all (`NO_COLOR`, `--no-color`).
    None,
    /// The 16 ANSI colours.
    #[default]
    Ansi16,
    /// The 256-colour palette.
    Ansi256,
}

/// `--colors` values that are none of 16, 256, none.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
#[error("unknown colour depth `{0}` (choose from: 16, 256, none)")]
pub struct UnknownColors(pub String);

impl std::str::FromStr for Colors {
    type Err = UnknownColors;
    fn from_str(s: &str) -> Result<Self, UnknownColors> {
        match s {
            "16" => Ok(Colors::Ansi16),
            "256" => Ok(Colors::Ansi256),
            "none" => Ok(Colors::None),
            _ => Err(UnknownColors(s.to_string())),
        }
    }
}

impl Colors {
    /// What the terminal is taken to have: none with `--no-color` or a non-empty `NO_COLOR`,
    /// else `forced` (`--colors`), else 256 when `COLORTERM` is set or `TERM` names a
    /// 256-colour terminal, else 16.
    pub fn detect(no_color_flag: bool, forced: Option<Colors>) -> Colors {
        let var = |k: &str| std::env::var(k).unwrap_or_default();
        if no_color_flag || !var("NO_COLOR").is_empty() {
            Colors::None
        } else if let Some(c) = forced {
            c
        } else if !var("COLORTERM").is_empty() || var("TERM").contains("256color") {
            Colors::Ansi256
        } else {
            Colors::Ansi16
        }
    }
}

/// Styles of every element of the screen.
#[derive(Debug, Clone)]
pub struct Theme {
    /// Any colour at all.
    pub color: bool,
    pub colors: Colors,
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
    /// One style per membership function of an input, in order (the MF panel): six of the
    /// 16 colours, none of them the reading marker's.
    pub mf: [Style; 6],
}

impl Theme {
    /// The theme for `colors`.
    pub fn new(colors: Colors) -> Self {
        let mut t = Self::named(colors != Colors::None);
        t.colors = colors;
        if colors == Colors::Ansi256 {
            // A ramp from deep blue through green and yellow to orange and white.
            t.plume = [
                Color::Reset,
                Color::Indexed(26),
                Color::Indexed(31),
                Color::Indexed(71),
                Color::Indexed(178),
                Color::Indexed(208),
                Color::Indexed(231),
            ];
            t.map = [
                Color::Reset,
                Color::Indexed(236),
                Color::Indexed(90),
                Color::Indexed(163),
            ];
        }
        t
    }

    /// The 16-colour theme, or the monochrome one when `color` is false.
    fn named(color: bool) -> Self {
        if color {
            Self {
                color,
                colors: Colors::Ansi16,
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
                mf: [
                    Color::LightCyan,
                    Color::LightYellow,
                    Color::LightGreen,
                    Color::LightMagenta,
                    Color::LightBlue,
                    Color::LightRed,
                ]
                .map(|c| Style::new().fg(c)),
            }
        } else {
            let plain = Style::new();
            Self {
                color,
                colors: Colors::None,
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
                mf: [plain; 6],
            }
        }
    }

    /// The colour of the `k`-th other robot of a replay of several traces, and of its path:
    /// the MF panel's colours in turn, bold (plain without colour).
    pub fn racer(&self, k: usize) -> Style {
        self.mf[(k + 1) % self.mf.len()].add_modifier(Modifier::BOLD)
    }

    /// That robot's mark: `●` in its colour, its number (2, 3, ...) without colour.
    pub fn racer_char(&self, k: usize) -> char {
        if self.color {
            '●'
        } else {
            char::from_digit((k as u32 + 2).min(9), 10).unwrap_or('+')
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
