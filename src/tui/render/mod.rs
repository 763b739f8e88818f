//! Drawing: the layout of the panels and the overlays. One file per panel; each draws from the
//! app's state and never changes it.

pub mod bar;
pub mod dots;
pub mod field;
pub mod form;
pub mod help;
pub mod mfs;
pub mod status;
pub mod training;

use ratatui::Frame;
use ratatui::buffer::Buffer;
use ratatui::layout::{Constraint, Layout, Rect};
use ratatui::widgets::{Paragraph, Widget, Wrap};

use super::app::{App, Mode};
use super::model::{self, MfView};
use super::theme::{Marker, Theme};
use field::FieldScratch;

/// The smallest terminal the dashboard draws in.
pub const MIN_W: u16 = 60;
pub const MIN_H: u16 = 16;

/// What drawing keeps between frames.
pub struct Ui {
    pub theme: Theme,
    pub marker: Marker,
    field: FieldScratch,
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
        let [main, bar_area] =
            Layout::vertical([Constraint::Min(1), Constraint::Length(1)]).areas(area);
        let side_w = (area.width * 7 / 20).clamp(32, 60);
        let [field_area, side] =
            Layout::horizontal([Constraint::Min(10), Constraint::Length(side_w)]).areas(main);
        let status_h = 16.min(side.height.saturating_sub(6)).max(8);
        let [status_area, rest] =
            Layout::vertical([Constraint::Length(status_h), Constraint::Min(0)]).areas(side);
        let [mfs_area, train_area] =
            Layout::vertical([Constraint::Percentage(55), Constraint::Percentage(45)]).areas(rest);

        let t = &self.theme;
        field::render(app, t, self.marker, &mut self.field, field_area, buf);
        status::render(app, t, status_area, buf);
        let view: Option<MfView> = app
            .model
            .as_ref()
            .map(|m| model::mf_view(m, app.episode.last().map(|(r, _)| r)));
        mfs::render(view.as_ref(), &mfs_note(), t, mfs_area, buf);
        training::render(app.training.as_ref(), &train_note(), t, train_area, buf);
        bar::render(app, t, bar_area, buf);
        match &app.mode {
            Mode::Normal => {}
            Mode::Help => help::render(&app.keymap, t, area, buf),
            Mode::Form(f) => form::render_form(f, t, area, buf),
            Mode::Prompt(p) => form::render_prompt(p, t, area, buf),
        }
    }
}

fn mfs_note() -> String {
    "no model loaded: l loads one, t trains one".into()
}

fn train_note() -> String {
    "no training yet: t starts one".into()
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
