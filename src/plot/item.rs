//! The display list: what a figure is made of, in pixel coordinates (y down). [`super::svg::Svg`]
//! records these items as a figure is drawn; the SVG writer ([`super::markup`]) and the PNG
//! writer ([`super::png`]) both draw from them, so the two formats cannot drift apart.

/// One thing drawn, in drawing order; later items cover earlier ones.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Item {
    /// A filled rectangle without an outline.
    Rect {
        x: f64,
        y: f64,
        w: f64,
        h: f64,
        /// A colour (`#rrggbb`, `white`, ...).
        fill: String,
    },
    /// The black 1 px outline of a rectangle (a plot frame).
    Outline { x: f64, y: f64, w: f64, h: f64 },
    /// A straight line.
    Line {
        from: (f64, f64),
        to: (f64, f64),
        stroke: Stroke,
    },
    /// A polyline through two or more points.
    Polyline {
        points: Vec<(f64, f64)>,
        stroke: Stroke,
    },
    /// A circle, filled (or `none`) and optionally outlined.
    Circle(Circle),
    /// Text with its baseline at (x, y).
    Text {
        x: f64,
        y: f64,
        size: f64,
        anchor: Anchor,
        text: String,
        /// Rotated by -90 degrees about (x, y).
        vertical: bool,
    },
    /// Items that belong together (one trace, one series, the plume): a `<g>` in the SVG with
    /// a class and attributes that name what it holds; no effect on the raster.
    Group {
        class: &'static str,
        /// Further attributes, unescaped (the writer escapes them).
        attrs: Vec<(&'static str, String)>,
        items: Vec<Item>,
    },
    /// A legend: a translucent white box with a grey border at (x, y, w, h) and its entries
    /// drawn over it. One item rather than a group holding a rectangle because the SVG writes
    /// the box on the group's own line (`<g class="legend"><rect .../>`), as it always has.
    Legend {
        x: f64,
        y: f64,
        w: f64,
        h: f64,
        items: Vec<Item>,
    },
}

/// The legend box's fill opacity: the curves under it stay faintly visible.
pub(crate) const LEGEND_OPACITY: f64 = 0.85;

/// The legend box's border colour.
pub(crate) const LEGEND_BORDER: &str = "#888888";

/// Horizontal anchor of a text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Anchor {
    Start,
    Middle,
    End,
}

impl Anchor {
    /// The SVG `text-anchor` value.
    pub(crate) fn name(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

/// Stroke of a line: colour, width (px) and an optional dash pattern (px, SVG syntax).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Stroke {
    pub(crate) color: &'static str,
    pub(crate) width: f64,
    pub(crate) dash: Option<&'static str>,
}

impl Stroke {
    /// A solid stroke.
    pub(crate) fn solid(color: &'static str, width: f64) -> Self {
        Self {
            color,
            width,
            dash: None,
        }
    }
}

/// A circle in pixel coordinates.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Circle {
    /// Centre (px).
    pub cx: f64,
    pub cy: f64,
    /// Radius (px).
    pub r: f64,
    /// A colour or `none`.
    pub fill: String,
    /// The outline, if any: a circle's outline is plain, no joins, caps or dashes to set.
    pub stroke: Option<Stroke>,
}
