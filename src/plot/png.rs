//! The PNG writer: a figure's display list ([`super::item`]) rasterised with tiny-skia (pure
//! Rust) at a fixed pixel density, text drawn with the embedded 8x8 bitmap font of `font8x8`
//! (ASCII; no system font). The layout is the SVG's, drawn from the same items; the bitmap
//! text is plainer than a sans-serif face.

use font8x8::UnicodeFonts;
use tiny_skia::{
    FillRule, LineCap, LineJoin, Paint, PathBuilder, Pixmap, Rect, StrokeDash, Transform,
};

use super::item::{Anchor, Item, LEGEND_BORDER, LEGEND_OPACITY, Stroke};
use super::svg::Svg;
use super::{PlotError, Result};

/// Output pixels per SVG pixel.
pub(crate) const SCALE: f32 = 2.0;

/// Bitmap-font dots per text pixel of font size: 8 dots span 0.6 em, close to the advance of a
/// sans-serif face, so the SVG's layout fits.
const DOT_PER_EM: f64 = 0.6 / 8.0;

/// Parses the colours the figures use: `#rrggbb`, black, white; `None` for "none".
fn color(name: &str) -> Option<(u8, u8, u8)> {
    match name {
        "none" => None,
        "black" => Some((0, 0, 0)),
        "white" => Some((255, 255, 255)),
        hex => {
            let h = hex.strip_prefix('#').filter(|h| h.len() == 6)?;
            let byte = |k: usize| u8::from_str_radix(h.get(k..k + 2)?, 16).ok();
            Some((byte(0)?, byte(2)?, byte(4)?))
        }
    }
}

fn paint(rgb: (u8, u8, u8), opacity: f64, anti_alias: bool) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(
        rgb.0,
        rgb.1,
        rgb.2,
        (opacity.clamp(0.0, 1.0) * 255.0).round() as u8,
    );
    p.anti_alias = anti_alias;
    p
}

fn skia_stroke(s: &Stroke) -> tiny_skia::Stroke {
    let dash = s.dash.and_then(|d| {
        let v: Vec<f32> = d
            .split_whitespace()
            .filter_map(|t| t.parse::<f32>().ok())
            .collect();
        StrokeDash::new(v, 0.0)
    });
    tiny_skia::Stroke {
        width: s.width as f32,
        line_cap: LineCap::Round,
        line_join: LineJoin::Round,
        dash,
        ..tiny_skia::Stroke::default()
    }
}

/// Rasterises the figure at `scale` output pixels per SVG pixel, on white.
fn raster(svg: &Svg, scale: f32) -> Result<Pixmap> {
    let (w, h) = (
        (svg.width() as f32 * scale).ceil() as u32,
        (svg.height() as f32 * scale).ceil() as u32,
    );
    let mut pixmap = Pixmap::new(w, h).ok_or(PlotError::Canvas {
        width: w,
        height: h,
    })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    draw_items(
        &mut pixmap,
        svg.items(),
        Transform::from_scale(scale, scale),
    );
    Ok(pixmap)
}

/// Rasterises the figure and encodes it as PNG.
pub(crate) fn render(svg: &Svg) -> Result<Vec<u8>> {
    raster(svg, SCALE)?
        .encode_png()
        .map_err(|e| PlotError::Encode(Box::new(e)))
}

/// The figure as an RGB image, the PNG's pixels: (width, height, the pixels row by row from
/// the top, 3 bytes each). The background is opaque white, so no pixel is transparent.
pub fn rgb(svg: &Svg) -> Result<(usize, usize, Vec<u8>)> {
    let pixmap = raster(svg, SCALE)?;
    let (w, h) = (pixmap.width() as usize, pixmap.height() as usize);
    let mut out = Vec::with_capacity(w * h * 3);
    for p in pixmap.pixels() {
        let c = p.demultiply();
        out.extend_from_slice(&[c.red(), c.green(), c.blue()]);
    }
    Ok((w, h, out))
}

/// Draws the items in order; groups are drawn as their contents.
fn draw_items(pixmap: &mut Pixmap, items: &[Item], t: Transform) {
    for item in items {
        match item {
            Item::Rect { x, y, w, h, fill } => {
                if let (Some(r), Some(rgb)) = (rect(*x, *y, *w, *h), color(fill)) {
                    // Background cells tile exactly: no anti-aliasing, so no seams.
                    pixmap.fill_rect(r, &paint(rgb, 1.0, false), t, None);
                }
            }
            Item::Outline { x, y, w, h } => {
                if let Some(r) = rect(*x, *y, *w, *h) {
                    outline(pixmap, r, (0, 0, 0), t);
                }
            }
            Item::Line { from, to, stroke } => {
                polyline(pixmap, &[*from, *to], stroke, t);
            }
            Item::Polyline { points, stroke } => polyline(pixmap, points, stroke, t),
            Item::Circle(c) => {
                let Some(path) = PathBuilder::from_circle(c.cx as f32, c.cy as f32, c.r as f32)
                else {
                    continue;
                };
                if let Some(rgb) = color(&c.fill) {
                    pixmap.fill_path(&path, &paint(rgb, 1.0, true), FillRule::Winding, t, None);
                }
                if let Some(s) = &c.stroke
                    && let Some(rgb) = color(s.color)
                {
                    pixmap.stroke_path(&path, &paint(rgb, 1.0, true), &skia_stroke(s), t, None);
                }
            }
            Item::Text {
                x,
                y,
                size,
                anchor,
                text,
                vertical,
            } => draw_text(pixmap, *x, *y, *size, *anchor, text, *vertical),
            Item::Group { items, .. } => draw_items(pixmap, items, t),
            Item::Legend { x, y, w, h, items } => {
                if let Some(r) = rect(*x, *y, *w, *h) {
                    pixmap.fill_rect(r, &paint((255, 255, 255), LEGEND_OPACITY, false), t, None);
                    if let Some(rgb) = color(LEGEND_BORDER) {
                        outline(pixmap, r, rgb, t);
                    }
                }
                draw_items(pixmap, items, t);
            }
        }
    }
}

/// A pixel rectangle; `None` when empty (nothing to draw).
fn rect(x: f64, y: f64, w: f64, h: f64) -> Option<Rect> {
    Rect::from_xywh(x as f32, y as f32, w as f32, h as f32)
}

/// A 1 px outline of `r` (rectangles' outlines are 1 px in the SVG: its default or written).
fn outline(pixmap: &mut Pixmap, r: Rect, rgb: (u8, u8, u8), t: Transform) {
    let path = PathBuilder::from_rect(r);
    let s = skia_stroke(&Stroke::solid("black", 1.0));
    pixmap.stroke_path(&path, &paint(rgb, 1.0, true), &s, t, None);
}

fn polyline(pixmap: &mut Pixmap, points: &[(f64, f64)], stroke: &Stroke, t: Transform) {
    let Some(rgb) = color(stroke.color) else {
        return;
    };
    let mut pb = PathBuilder::new();
    for (k, &(x, y)) in points.iter().enumerate() {
        if k == 0 {
            pb.move_to(x as f32, y as f32);
        } else {
            pb.line_to(x as f32, y as f32);
        }
    }
    if let Some(path) = pb.finish() {
        pixmap.stroke_path(&path, &paint(rgb, 1.0, true), &skia_stroke(stroke), t, None);
    }
}

/// Draws `text` with its baseline at (x, y) (SVG pixels), each lit font dot a small square.
fn draw_text(
    pixmap: &mut Pixmap,
    x: f64,
    y: f64,
    size: f64,
    anchor: Anchor,
    text: &str,
    vertical: bool,
) {
    let dot = size * DOT_PER_EM;
    let n = text.chars().count() as f64;
    let width = n * 8.0 * dot;
    let u0 = match anchor {
        Anchor::Start => 0.0,
        Anchor::Middle => -width / 2.0,
        Anchor::End => -width,
    };
    let mut pb = PathBuilder::new();
    for (k, c) in text.chars().enumerate() {
        let glyph = font8x8::BASIC_FONTS
            .get(c)
            .or_else(|| font8x8::LATIN_FONTS.get(c))
            .unwrap_or([0; 8]);
        for (row, bits) in glyph.iter().enumerate() {
            for col in 0..8 {
                if bits & (1 << col) == 0 {
                    continue;
                }
                // (u, v): along the text and down from the baseline (rows 0-6 above it).
                let u = u0 + (k as f64 * 8.0 + col as f64) * dot;
                let v = (row as f64 - 7.0) * dot;
                let (px, py) = if vertical {
                    (x + v, y - u - dot)
                } else {
                    (x + u, y + v)
                };
                if let Some(r) = Rect::from_xywh(px as f32, py as f32, dot as f32, dot as f32) {
                    pb.push_rect(r);
                }
            }
        }
    }
    if let Some(path) = pb.finish() {
        let t = Transform::from_scale(SCALE, SCALE);
        pixmap.fill_path(
            &path,
            &paint((0, 0, 0), 1.0, true),
            FillRule::Winding,
            t,
            None,
        );
    }
}
