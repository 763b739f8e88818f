//! What the screen shows of the dashboard: the focused panel (and the last focused of those
//! below the status panel), whether it is zoomed, whether the map is drawn, and how far the
//! help or the log drawn last can scroll, and where the statistics table is scrolled to.
//! Changed only through its methods.

use std::cell::Cell;

/// A panel of the screen; the focused one is shown in the right column and zoomed by `z`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Panel {
    Field,
    Status,
    Mfs,
    Training,
    Stats,
    Series,
}

impl Panel {
    /// The order `tab` visits them in.
    pub const CYCLE: [Panel; 6] = [
        Panel::Mfs,
        Panel::Training,
        Panel::Stats,
        Panel::Series,
        Panel::Field,
        Panel::Status,
    ];
    /// The panels that take turns below the status panel.
    pub fn is_lower(self) -> bool {
        matches!(
            self,
            Panel::Mfs | Panel::Training | Panel::Stats | Panel::Series
        )
    }
    /// Its short name in hints.
    pub fn name(self) -> &'static str {
        match self {
            Panel::Field => "plume",
            Panel::Status => "status",
            Panel::Mfs => "MFs",
            Panel::Training => "train",
            Panel::Stats => "stats",
            Panel::Series => "rho(t)",
        }
    }
}

/// The panels' state.
#[derive(Debug)]
pub struct View {
    focus: Panel,
    lower: Panel,
    zoom: bool,
    show_map: bool,
    /// Drawing sets it, keys clamp to it.
    scroll_max: Cell<usize>,
    /// The statistics table's first row shown.
    stats_scroll: usize,
    /// How far the statistics table drawn last can scroll, and its rows shown (a page).
    stats_limits: Cell<(usize, usize)>,
}

impl Default for View {
    fn default() -> Self {
        Self {
            focus: Panel::Mfs,
            lower: Panel::Mfs,
            zoom: false,
            show_map: true,
            scroll_max: Cell::new(0),
            stats_scroll: 0,
            stats_limits: Cell::new((0, 0)),
        }
    }
}

impl View {
    /// The focused panel.
    pub fn focus(&self) -> Panel {
        self.focus
    }
    /// The last focused of the panels below the status panel.
    pub fn lower(&self) -> Panel {
        self.lower
    }
    /// Whether the focused panel fills the screen.
    pub fn zoomed(&self) -> bool {
        self.zoom
    }
    /// Whether the plume panel draws the map.
    pub fn show_map(&self) -> bool {
        self.show_map
    }
    /// How far the help or the log drawn last can scroll.
    pub fn scroll_max(&self) -> usize {
        self.scroll_max.get()
    }

    /// Focuses `p` (the lower panels remember the last one focused).
    pub fn focus_on(&mut self, p: Panel) {
        self.focus = p;
        if p.is_lower() {
            self.lower = p;
        }
    }
    /// Zooms the focused panel, or stops zooming.
    pub fn set_zoom(&mut self, zoom: bool) {
        self.zoom = zoom;
    }
    /// Shows or hides the map; whether it is shown now.
    pub fn toggle_map(&mut self) -> bool {
        self.show_map = !self.show_map;
        self.show_map
    }
    /// What drawing found the scroll limit to be (drawing holds the app shared).
    pub fn set_scroll_max(&self, max: usize) {
        self.scroll_max.set(max);
    }
    /// The statistics table's first row shown.
    pub fn stats_scroll(&self) -> usize {
        self.stats_scroll
    }
    /// The statistics table's rows shown when drawn last (what a page scrolls).
    pub fn stats_page(&self) -> usize {
        self.stats_limits.get().1
    }
    /// What drawing found the statistics table's scroll limit and page to be.
    pub fn set_stats_limits(&self, max: usize, page: usize) {
        self.stats_limits.set((max, page));
    }
    /// Scrolls the statistics table by `rows` (negative: up), within what was drawn last.
    pub fn scroll_stats(&mut self, rows: isize) {
        let max = self.stats_limits.get().0;
        let at = self.stats_scroll.min(max) as isize + rows;
        self.stats_scroll = at.clamp(0, max as isize) as usize;
    }
}
