//! [`Svg`], a figure being drawn: a canvas of fixed pixel size and the display list of what is
//! drawn on it. The figure modules draw through its calls; [`Svg::finish`] writes the SVG
//! text and [`super::encode`] either format from the same list.

use super::item::{Anchor, Circle, Item, Stroke};

/// A figure: its size in pixels and everything drawn on it, in order. Made by the figure
/// modules' `draw` functions; turned into bytes by [`super::encode`] or
/// [`super::write_figure`], or into SVG text by [`Svg::finish`].
#[derive(Debug, Clone, PartialEq)]
pub struct Svg {
    width: f64,
    height: f64,
    items: Vec<Item>,
}

impl Svg {
    /// A white canvas of `width` x `height` pixels.
    pub(crate) fn new(width: f64, height: f64) -> Self {
        let mut svg = Self {
            width,
            height,
            items: Vec::new(),
        };
        svg.rect(0.0, 0.0, width, height, "white");
        svg
    }

    /// Width in pixels.
    pub fn width(&self) -> f64 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> f64 {
        self.height
    }

    /// The display list drawn so far.
    pub(crate) fn items(&self) -> &[Item] {
        &self.items
    }

    /// The SVG document of the figure: every number with a fixed number of decimals, so the
    /// same drawing gives the same bytes.
    pub fn finish(&self) -> String {
        super::markup::document(self.width, self.height, &self.items)
    }

    /// A filled rectangle.
    pub(crate) fn rect(&mut self, x: f64, y: f64, w: f64, h: f64, fill: &str) {
        self.items.push(Item::Rect {
            x,
            y,
            w,
            h,
            fill: fill.to_string(),
        });
    }

    /// A black rectangle outline.
    pub(crate) fn rect_outline(&mut self, x: f64, y: f64, w: f64, h: f64) {
        self.items.push(Item::Outline { x, y, w, h });
    }

    /// A straight line.
    pub(crate) fn line(&mut self, x1: f64, y1: f64, x2: f64, y2: f64, stroke: Stroke) {
        self.items.push(Item::Line {
            from: (x1, y1),
            to: (x2, y2),
            stroke,
        });
    }

    /// A polyline through pixel points; nothing is drawn for fewer than two points.
    pub(crate) fn polyline(&mut self, points: &[(f64, f64)], stroke: Stroke) {
        if points.len() < 2 {
            return;
        }
        self.items.push(Item::Polyline {
            points: points.to_vec(),
            stroke,
        });
    }

    /// A circle; `fill` may be `none`.
    pub(crate) fn circle(&mut self, cx: f64, cy: f64, r: f64, fill: &str, stroke: Option<Stroke>) {
        self.items.push(Item::Circle(Circle {
            cx,
            cy,
            r,
            fill: fill.to_string(),
            stroke,
        }));
    }

    /// Text at (x, y) (the baseline), `size` px.
    pub(crate) fn text(&mut self, x: f64, y: f64, size: f64, anchor: Anchor, text: &str) {
        self.items.push(Item::Text {
            x,
            y,
            size,
            anchor,
            text: text.to_string(),
            vertical: false,
        });
    }

    /// Text rotated by -90 degrees about (x, y), centred there: a y-axis label.
    pub(crate) fn text_vertical(&mut self, x: f64, y: f64, size: f64, text: &str) {
        self.items.push(Item::Text {
            x,
            y,
            size,
            anchor: Anchor::Middle,
            text: text.to_string(),
            vertical: true,
        });
    }

    /// Draws `draw`'s items as one group of `class` with the given attributes.
    pub(crate) fn group(
        &mut self,
        class: &'static str,
        attrs: &[(&'static str, &str)],
        draw: impl FnOnce(&mut Svg),
    ) {
        let items = self.collect(draw);
        self.items.push(Item::Group {
            class,
            attrs: attrs.iter().map(|&(k, v)| (k, v.to_string())).collect(),
            items,
        });
    }

    /// Draws a legend box at (x, y, w, h) with `draw`'s items (its entries) over it.
    pub(crate) fn legend_box(
        &mut self,
        x: f64,
        y: f64,
        w: f64,
        h: f64,
        draw: impl FnOnce(&mut Svg),
    ) {
        let items = self.collect(draw);
        self.items.push(Item::Legend { x, y, w, h, items });
    }

    /// The items `draw` adds, taken out of the list (to be nested in a group).
    fn collect(&mut self, draw: impl FnOnce(&mut Svg)) -> Vec<Item> {
        let outer = std::mem::take(&mut self.items);
        draw(self);
        std::mem::replace(&mut self.items, outer)
    }
}
