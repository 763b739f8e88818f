//! A tiny SVG writer: a canvas of fixed pixel size, plot frames that map data coordinates to
//! pixels, axes with "nice" ticks and labels, polylines, rectangles, markers, text and legends.
//! Every number is written with a fixed number of decimals, so the same drawing gives the same
//! bytes. Text uses `font-family="sans-serif"`: no font is embedded or required to write.
//! Each drawing call is also kept as an [`Item`] so [`super::png`] can rasterise the same figure.

use std::fmt::Write;

/// An SVG document being drawn.
#[derive(Debug, Clone)]
pub struct Svg {
    width: f64,
    height: f64,
    body: String,
    items: Vec<Item>,
}

/// One drawing call, in pixel coordinates, for raster output.
#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    Rect {
        x: f64,
        y: f64,
        w: f64,
        h: f64,
        /// A colour or "none".
        fill: String,
        stroke: Option<String>,
        opacity: f64,
    },
    Line {
        from: (f64, f64),
        to: (f64, f64),
        stroke: Stroke,
    },
    Polyline {
        points: Vec<(f64, f64)>,
        stroke: Stroke,
    },
    Circle {
        cx: f64,
        cy: f64,
        r: f64,
        fill: String,
        stroke: Option<Stroke>,
    },
    Text {
        x: f64,
        y: f64,
        size: f64,
        anchor: Anchor,
        text: String,
        /// Rotated by -90 degrees about (x, y).
        vertical: bool,
    },
}

/// Escapes text for XML character data and attribute values.
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 && c != '\t' => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// Horizontal anchor of a text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Anchor {
    Start,
    Middle,
    End,
}

impl Anchor {
    fn name(self) -> &'static str {
        match self {
            Anchor::Start => "start",
            Anchor::Middle => "middle",
            Anchor::End => "end",
        }
    }
}

/// Stroke of a line: colour, width (px) and an optional dash pattern (px).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    pub color: &'static str,
    pub width: f64,
    pub dash: Option<&'static str>,
}

impl Stroke {
    pub fn solid(color: &'static str, width: f64) -> Self {
        Self {
            color,
            width,
            dash: None,
        }
    }

    fn attrs(&self) -> String {
        let mut s = format!(
            "fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2}\" stroke-linejoin=\"round\" stroke-linecap=\"round\"",
            self.color, self.width
        );
        if let Some(d) = self.dash {
            let _ = write!(s, " stroke-dasharray=\"{d}\"");
        }
        s
    }
}

impl Svg {
    pub fn new(width: f64, height: f64) -> Self {
        let mut svg = Self {
            width,
            height,
            body: String::new(),
            items: Vec::new(),
        };
        svg.rect(0.0, 0.0, width, height, "white", None);
        svg
    }

    pub fn width(&self) -> f64 {
        self.width
    }

    pub fn height(&self) -> f64 {
        self.height
    }

    /// The drawing calls so far.
    pub fn items(&self) -> &[Item] {
        &self.items
    }

    /// Raw markup appended as is (the caller escapes it).
    pub fn raw(&mut self, markup: &str) {
        self.body.push_str(markup);
        self.body.push('\n');
    }

    pub fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, fill: &str, stroke: Option<&str>) {
        self.items.push(Item::Rect {
            x,
            y,
            w,
            h,
            fill: fill.to_string(),
            stroke: stroke.map(str::to_string),
            opacity: 1.0,
        });
        let stroke = stroke.map_or(String::new(), |s| format!(" stroke=\"{s}\""));
        let _ = writeln!(
            self.body,
            "<rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" fill=\"{fill}\"{stroke}/>"
        );
    }

    pub fn line(&mut self, x1: f64, y1: f64, x2: f64, y2: f64, stroke: Stroke) {
        self.items.push(Item::Line {
            from: (x1, y1),
            to: (x2, y2),
            stroke,
        });
        let _ = writeln!(
            self.body,
            "<line x1=\"{x1:.1}\" y1=\"{y1:.1}\" x2=\"{x2:.1}\" y2=\"{y2:.1}\" {}/>",
            stroke.attrs()
        );
    }

    /// A polyline through pixel points; nothing is drawn for fewer than two points.
    pub fn polyline(&mut self, points: &[(f64, f64)], stroke: Stroke) {
        if points.len() < 2 {
            return;
        }
        self.items.push(Item::Polyline {
            points: points.to_vec(),
            stroke,
        });
        let mut pts = String::with_capacity(points.len() * 12);
        for (k, (x, y)) in points.iter().enumerate() {
            if k > 0 {
                pts.push(' ');
            }
            let _ = write!(pts, "{x:.1},{y:.1}");
        }
        let _ = writeln!(self.body, "<polyline points=\"{pts}\" {}/>", stroke.attrs());
    }

    pub fn circle(&mut self, cx: f64, cy: f64, r: f64, fill: &str, stroke: Option<Stroke>) {
        self.items.push(Item::Circle {
            cx,
            cy,
            r,
            fill: fill.to_string(),
            stroke,
        });
        let stroke = stroke.map_or(String::new(), |s| {
            format!(" stroke=\"{}\" stroke-width=\"{:.2}\"", s.color, s.width)
        });
        let _ = writeln!(
            self.body,
            "<circle cx=\"{cx:.1}\" cy=\"{cy:.1}\" r=\"{r:.1}\" fill=\"{fill}\"{stroke}/>"
        );
    }

    /// Text at (x, y) (the baseline), `size` px.
    pub fn text(&mut self, x: f64, y: f64, size: f64, anchor: Anchor, text: &str) {
        self.items.push(Item::Text {
            x,
            y,
            size,
            anchor,
            text: text.to_string(),
            vertical: false,
        });
        let _ = writeln!(
            self.body,
            "<text x=\"{x:.1}\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"{size:.1}\" text-anchor=\"{}\">{}</text>",
            anchor.name(),
            escape(text)
        );
    }

    /// Text rotated by -90 degrees about (x, y): a y-axis label.
    pub fn text_vertical(&mut self, x: f64, y: f64, size: f64, text: &str) {
        self.items.push(Item::Text {
            x,
            y,
            size,
            anchor: Anchor::Middle,
            text: text.to_string(),
            vertical: true,
        });
        let _ = writeln!(
            self.body,
            "<text x=\"{x:.1}\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"{size:.1}\" text-anchor=\"middle\" transform=\"rotate(-90 {x:.1} {y:.1})\">{}</text>",
            escape(text)
        );
    }

    /// The finished document.
    pub fn finish(&self) -> String {
        format!(
            "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\">\n{}</svg>\n",
            self.body,
            w = self.width,
            h = self.height
        )
    }
}

/// A plot frame: a pixel rectangle showing the data rectangle [x0, x1] x [y0, y1], y up.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    /// Pixel rectangle: left, top, width, height.
    pub left: f64,
    pub top: f64,
    pub width: f64,
    pub height: f64,
    pub x0: f64,
    pub x1: f64,
    pub y0: f64,
    pub y1: f64,
}

impl Frame {
    /// Pixel x of data x.
    pub fn px(&self, x: f64) -> f64 {
        self.left + (x - self.x0) / (self.x1 - self.x0) * self.width
    }
    /// Pixel y of data y (y grows upwards in data, downwards in pixels).
    pub fn py(&self, y: f64) -> f64 {
        self.top + (self.y1 - y) / (self.y1 - self.y0) * self.height
    }
    pub fn point(&self, x: f64, y: f64) -> (f64, f64) {
        (self.px(x), self.py(y))
    }

    /// Draws the frame's border, ticks with their values and the axis labels.
    pub fn axes(&self, svg: &mut Svg, x_label: &str, y_label: &str) {
        let axis = Stroke::solid("black", 1.0);
        let bottom = self.top + self.height;
        for t in nice_ticks(self.x0, self.x1, 6) {
            let x = self.px(t);
            svg.line(x, bottom, x, bottom + 4.0, axis);
            svg.text(x, bottom + 16.0, 11.0, Anchor::Middle, &tick_label(t));
        }
        svg.text(
            self.left + self.width / 2.0,
            bottom + 34.0,
            12.0,
            Anchor::Middle,
            x_label,
        );
        self.y_axis(svg, y_label);
    }

    /// Draws the border, the y ticks with their values and the y label (no x ticks).
    pub fn y_axis(&self, svg: &mut Svg, y_label: &str) {
        let axis = Stroke::solid("black", 1.0);
        for t in nice_ticks(self.y0, self.y1, 6) {
            let y = self.py(t);
            svg.line(self.left - 4.0, y, self.left, y, axis);
            svg.text(self.left - 6.0, y + 4.0, 11.0, Anchor::End, &tick_label(t));
        }
        svg.rect_outline(self.left, self.top, self.width, self.height);
        svg.text_vertical(
            self.left - 42.0,
            self.top + self.height / 2.0,
            12.0,
            y_label,
        );
    }

    /// Horizontal grid lines at the y ticks.
    pub fn y_grid(&self, svg: &mut Svg) {
        let grid = Stroke::solid("#dddddd", 0.5);
        for t in nice_ticks(self.y0, self.y1, 6) {
            let y = self.py(t);
            svg.line(self.left, y, self.left + self.width, y, grid);
        }
    }
}

impl Svg {
    /// A black rectangle outline.
    pub fn rect_outline(&mut self, x: f64, y: f64, w: f64, h: f64) {
        self.items.push(Item::Rect {
            x,
            y,
            w,
            h,
            fill: "none".to_string(),
            stroke: Some("black".to_string()),
            opacity: 1.0,
        });
        let _ = writeln!(
            self.body,
            "<rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" fill=\"none\" stroke=\"black\" stroke-width=\"1.00\"/>"
        );
    }
}

/// What a legend entry shows beside its text.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Swatch {
    Line(Stroke),
    Box(&'static str),
    Dot(&'static str),
    /// An open circle outlined in the colour.
    Ring(&'static str),
}

/// Draws a legend box with its top-left corner at (x, y); returns its height (px).
pub fn legend(svg: &mut Svg, x: f64, y: f64, entries: &[(Swatch, String)]) -> f64 {
    if entries.is_empty() {
        return 0.0;
    }
    let row = 16.0;
    let longest = entries
        .iter()
        .map(|(_, t)| t.chars().count())
        .max()
        .unwrap_or(0);
    let w = 34.0 + 6.5 * longest as f64;
    let h = row * entries.len() as f64 + 8.0;
    svg.raw(&format!(
        "<g class=\"legend\"><rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" fill=\"white\" fill-opacity=\"0.85\" stroke=\"#888888\"/>"
    ));
    svg.items.push(Item::Rect {
        x,
        y,
        w,
        h,
        fill: "white".to_string(),
        stroke: Some("#888888".to_string()),
        opacity: 0.85,
    });
    for (k, (swatch, text)) in entries.iter().enumerate() {
        let cy = y + 4.0 + row * (k as f64 + 0.5);
        match *swatch {
            Swatch::Line(s) => svg.line(x + 6.0, cy, x + 24.0, cy, s),
            Swatch::Box(fill) => svg.rect(x + 8.0, cy - 5.0, 14.0, 10.0, fill, None),
            Swatch::Dot(fill) => svg.circle(x + 15.0, cy, 4.0, fill, None),
            Swatch::Ring(color) => {
                svg.circle(x + 15.0, cy, 4.0, "white", Some(Stroke::solid(color, 1.2)))
            }
        }
        svg.text(x + 30.0, cy + 4.0, 11.0, Anchor::Start, text);
    }
    svg.raw("</g>");
    h
}

/// About `target` round tick values covering [lo, hi] (steps of 1, 2 or 5 x 10^k).
pub fn nice_ticks(lo: f64, hi: f64, target: usize) -> Vec<f64> {
    if !(lo.is_finite() && hi.is_finite()) || hi <= lo || target == 0 {
        return Vec::new();
    }
    let raw = (hi - lo) / target as f64;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let first = (lo / step - 1e-9).ceil() as i64;
    let last = (hi / step + 1e-9).floor() as i64;
    (first..=last).map(|k| k as f64 * step).collect()
}

/// A tick value without trailing zeros ("0.25", "10", "-40").
pub fn tick_label(v: f64) -> String {
    let v = if v.abs() < 1e-12 { 0.0 } else { v };
    let s = format!("{v:.6}");
    let s = s.trim_end_matches('0').trim_end_matches('.');
    s.to_string()
}

/// A rough upper bound that makes a nice axis: the smallest 1, 1.2, 1.5, 2, 2.5, 3, 4, 5, 6 or
/// 8 x 10^k >= v.
pub fn nice_ceil(v: f64) -> f64 {
    if !(v.is_finite() && v > 0.0) {
        return 1.0;
    }
    let mag = 10f64.powf(v.log10().floor());
    [1.0, 1.2, 1.5, 2.0, 2.5, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= v * (1.0 - 1e-12))
        .unwrap_or(10.0 * mag)
}

/// A palette of distinguishable colours for series (cycled).
pub const SERIES: [&str; 8] = [
    "#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#17becf", "#8c564b", "#e377c2",
];
