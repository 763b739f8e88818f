//! Drawing: the layout of the panels and the overlays. One file per panel; each draws from the
//! app's state and never changes it. The layout is made for 80 x 24 first: the plume on the
//! left, the status panel and as many of the other panels as fit on the right (the focused one
//! always; `tab` brings the next), the message line and the command bar at the bottom; `z`
//! gives the focused panel the whole screen.

pub mod bar;
pub mod chart;
pub mod dialogs;
pub mod dots;
pub mod field;
pub mod form;
pub mod help;
pub mod messages;
pub mod mf_input;
pub mod mfs;
pub mod series;
pub mod stats;
pub mod status;
pub mod title;
pub mod training;
pub mod watch;

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::text::Line;
use ratatui::widgets::{Block, Borders, Paragraph, Widget, Wrap};

use super::app::{App, Mode, Panel};
use super::theme::{Marker, Theme};
use field::FieldScratch;

/// The smallest terminal the dashboard draws in.
pub const MIN_W: u16 = 60;
pub const MIN_H: u16 = 16;
/// Rows a panel below the status panel needs to be worth showing.
const LOWER_MIN_H: u16 = 11;
/// From this height the concentration series has its own strip under the plume.
const SERIES_STRIP_FROM_H: u16 = 40;

/// What drawing keeps between frames.
pub struct Ui {
    pub theme: Theme,
    pub marker: Marker,
    field: FieldScratch,
}

/// A panel's frame: its title (marked when focused).
pub fn block<'a>(title: String, focused: bool, theme: &Theme) -> Block<'a> {
    let (mark, style) = if focused {
        ("▸", theme.highlight)
    } else {
        ("", theme.title)
    };
    Block::default()
        .borders(Borders::ALL)
        .title(format!("{mark} {title} "))
        .title_style(style)
}

/// `lines` cut to `height` rows; when rows are hidden the last row says how many.
pub fn fit<'a>(mut lines: Vec<Line<'a>>, height: usize, theme: &Theme) -> Vec<Line<'a>> {
    if lines.len() > height && height > 0 {
        let hidden = lines.len() - height + 1;
        lines.truncate(height - 1);
        lines.push(Line::styled(
            format!("▾ {hidden} more rows (z zooms)"),
            theme.dim,
        ));
    }
    lines
}

impl Ui {
    pub fn new(theme: Theme, marker: Marker) -> Self {
        Self {
            theme,
            marker,
            field: FieldScratch::default(),
        }
    }

    pub fn draw(&mut self, frame: &mut Frame<'_>, app: &App) {
        let area = frame.area();
        self.draw_buf(app, area, frame.buffer_mut());
    }

    /// Draws one panel into `area`.
    fn panel(&mut self, p: Panel, app: &App, area: Rect, buf: &mut Buffer) {
        let t = &self.theme;
        let focused = app.view().focus() == p;
        match p {
            Panel::Field => field::render(
                &field::Scene::of_app(app),
                t,
                self.marker,
                &mut self.field,
                area,
                buf,
                focused,
            ),
            Panel::Status => status::render(app, t, area, buf, focused),
            Panel::Mfs => mfs::render(app, t, area, buf, focused),
            Panel::Training => training::render(app, t, area, buf, focused),
            Panel::Stats => stats::render(app, t, area, buf, focused),
            Panel::Series => series::render(app, t, area, buf, focused),
        }
    }

    /// Draws the whole dashboard into `buf` over `area`.
    pub fn draw_buf(&mut self, app: &App, area: Rect, buf: &mut Buffer) {
        if area.width < MIN_W || area.height < MIN_H {
            let msg = format!(
                "terminal too small: {} x {}, the dashboard needs at least {MIN_W} x {MIN_H} (q quits)",
                area.width, area.height
            );
            Paragraph::new(msg)
                .wrap(Wrap { trim: true })
                .render(area, buf);
            return;
        }
        let t = &self.theme;
        if let Mode::Watch(v) = &app.mode {
            watch::render(v, t, area, buf, "q or esc: back to the dashboard");
            return;
        }
        if let Mode::Replay(p) = &app.mode {
            let hints = "←/→ step  pgup/pgdn 10 s  home/end  space play  +/-  q back";
            crate::tui::replay::render(&p.replays, &p.view, t, &mut self.field, area, buf, hints);
            return;
        }
        let msg_h = messages::rows(app, area.width);
        let [main, msg_area, bar_area] = Layout::vertical([
            Constraint::Min(1),
            Constraint::Length(msg_h),
            Constraint::Length(1),
        ])
        .areas(area);
        messages::render_line(app, t, msg_area, buf);
        bar::render(app, t, bar_area, buf);
        if app.view().zoomed() {
            self.panel(app.view().focus(), app, main, buf);
        } else {
            self.panels(app, main, buf);
        }
        let t = &self.theme;
        match &app.mode {
            Mode::Normal | Mode::Watch(_) | Mode::Replay(_) => {}
            Mode::Help { scroll } => help::render(app, *scroll, t, area, buf),
            Mode::Log { scroll } => messages::render_log(app, *scroll, t, area, buf),
            Mode::Form(f) => form::render_form(f, t, area, buf),
            Mode::Prompt(p) => dialogs::render_prompt(p, t, area, buf),
            Mode::TrainSetup(s) => dialogs::render_setup(s, t, area, buf),
            Mode::CancelTrain => dialogs::render_cancel(app, t, area, buf),
            Mode::QuitSave => dialogs::render_quit(app, t, area, buf),
        }
    }

    /// The plume (with the concentration strip when tall), the status panel, and the lower
    /// panels that fit, the focused one among them.
    fn panels(&mut self, app: &App, main: Rect, buf: &mut Buffer) {
        let side_w = (main.width * 7 / 20).clamp(32, 60);
        let [left, side] =
            Layout::horizontal([Constraint::Min(10), Constraint::Length(side_w)]).areas(main);
        let strip = main.height >= SERIES_STRIP_FROM_H;
        if strip {
            let [field_area, series_area] =
                Layout::vertical([Constraint::Min(10), Constraint::Length(9)]).areas(left);
            self.panel(Panel::Field, app, field_area, buf);
            self.panel(Panel::Series, app, series_area, buf);
        } else {
            self.panel(Panel::Field, app, left, buf);
        }
        let status_h = status::height(app, side.height);
        let [status_area, rest] =
            Layout::vertical([Constraint::Length(status_h), Constraint::Min(0)]).areas(side);
        self.panel(Panel::Status, app, status_area, buf);
        let lower: Vec<Panel> = [Panel::Mfs, Panel::Training, Panel::Stats, Panel::Series]
            .into_iter()
            .filter(|p| !(strip && *p == Panel::Series))
            .collect();
        let k = ((rest.height / LOWER_MIN_H) as usize).clamp(1, lower.len());
        let at = lower
            .iter()
            .position(|p| *p == app.view().lower())
            .unwrap_or(0);
        let start = at.min(lower.len() - k);
        let shown = &lower[start..start + k];
        let areas = Layout::vertical(shown.iter().map(|_| Constraint::Fill(1))).split(rest);
        for (p, a) in shown.iter().zip(areas.iter()) {
            self.panel(*p, app, *a, buf);
        }
        if k < lower.len() {
            // Says which panels tab brings, on the last panel's bottom border.
            let names: Vec<&str> = lower
                .iter()
                .filter(|p| !shown.contains(p))
                .map(|p| p.name())
                .collect();
            let hint = format!(" tab: {} ", names.join(", "));
            let y = rest.y + rest.height.saturating_sub(1);
            let x = rest.x + 1;
            buf.set_stringn(
                x,
                y,
                hint,
                rest.width.saturating_sub(2) as usize,
                self.theme.dim,
            );
        }
    }
}

/// A rectangle of at most `w` x `h` centred in `area`.
pub fn centered(area: Rect, w: u16, h: u16) -> Rect {
    let w = w.min(area.width);
    let h = h.min(area.height);
    Rect {
        x: area.x + (area.width - w) / 2,
        y: area.y + (area.height - h) / 2,
        width: w,
        height: h,
    }
}
