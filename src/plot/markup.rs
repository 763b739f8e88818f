//! The SVG writer: a figure's display list as SVG text. Every number is written with a fixed
//! number of decimals, so the same drawing gives the same bytes; text uses
//! `font-family="sans-serif"`, so no font is embedded or needed to write the file.

use std::fmt::{self, Display, Formatter, Write};

use super::item::{Item, LEGEND_BORDER, LEGEND_OPACITY, Stroke};

/// The whole SVG document of a `width` x `height` pixel canvas with `items` drawn on it.
pub(crate) fn document(width: f64, height: f64, items: &[Item]) -> String {
    Document {
        width,
        height,
        items,
    }
    .to_string()
}

struct Document<'a> {
    width: f64,
    height: f64,
    items: &'a [Item],
}

impl Display for Document<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let (w, h) = (self.width, self.height);
        writeln!(f, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>")?;
        writeln!(
            f,
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.0} {h:.0}\">"
        )?;
        items(f, self.items)?;
        writeln!(f, "</svg>")
    }
}

/// One element per line, groups' contents between their own lines.
fn items(f: &mut Formatter<'_>, list: &[Item]) -> fmt::Result {
    for item in list {
        match item {
            Item::Rect { x, y, w, h, fill } => writeln!(
                f,
                "<rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" fill=\"{fill}\"/>"
            )?,
            Item::Outline { x, y, w, h } => writeln!(
                f,
                "<rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" fill=\"none\" stroke=\"black\" stroke-width=\"1.00\"/>"
            )?,
            Item::Line { from, to, stroke } => writeln!(
                f,
                "<line x1=\"{:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" {}/>",
                from.0,
                from.1,
                to.0,
                to.1,
                StrokeAttrs(stroke)
            )?,
            Item::Polyline { points, stroke } => {
                f.write_str("<polyline points=\"")?;
                for (k, (x, y)) in points.iter().enumerate() {
                    if k > 0 {
                        f.write_char(' ')?;
                    }
                    write!(f, "{x:.1},{y:.1}")?;
                }
                writeln!(f, "\" {}/>", StrokeAttrs(stroke))?;
            }
            Item::Circle(c) => {
                write!(
                    f,
                    "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"{:.1}\" fill=\"{}\"",
                    c.cx, c.cy, c.r, c.fill
                )?;
                if let Some(s) = &c.stroke {
                    write!(f, " stroke=\"{}\" stroke-width=\"{:.2}\"", s.color, s.width)?;
                }
                writeln!(f, "/>")?;
            }
            Item::Text {
                x,
                y,
                size,
                anchor,
                text,
                vertical,
            } => {
                write!(
                    f,
                    "<text x=\"{x:.1}\" y=\"{y:.1}\" font-family=\"sans-serif\" font-size=\"{size:.1}\" text-anchor=\"{}\"",
                    anchor.name()
                )?;
                if *vertical {
                    write!(f, " transform=\"rotate(-90 {x:.1} {y:.1})\"")?;
                }
                writeln!(f, ">{}</text>", escape(text))?;
            }
            Item::Group {
                class,
                attrs,
                items: inner,
            } => {
                write!(f, "<g class=\"{class}\"")?;
                for (k, v) in attrs {
                    write!(f, " {k}=\"{}\"", escape(v))?;
                }
                writeln!(f, ">")?;
                items(f, inner)?;
                writeln!(f, "</g>")?;
            }
            Item::Legend {
                x,
                y,
                w,
                h,
                items: inner,
            } => {
                writeln!(
                    f,
                    "<g class=\"legend\"><rect x=\"{x:.1}\" y=\"{y:.1}\" width=\"{w:.1}\" height=\"{h:.1}\" fill=\"white\" fill-opacity=\"{LEGEND_OPACITY:.2}\" stroke=\"{LEGEND_BORDER}\"/>"
                )?;
                items(f, inner)?;
                writeln!(f, "</g>")?;
            }
        }
    }
    Ok(())
}

/// The attributes of a stroked line (no fill).
struct StrokeAttrs<'a>(&'a Stroke);

impl Display for StrokeAttrs<'_> {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let s = self.0;
        write!(
            f,
            "fill=\"none\" stroke=\"{}\" stroke-width=\"{:.2}\" stroke-linejoin=\"round\" stroke-linecap=\"round\"",
            s.color, s.width
        )?;
        if let Some(d) = s.dash {
            write!(f, " stroke-dasharray=\"{d}\"")?;
        }
        Ok(())
    }
}

/// Escapes text for XML character data and attribute values; control characters other than
/// tab become spaces (XML 1.0 cannot hold them).
pub(crate) fn escape(s: &str) -> String {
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
