//! The field panel as plain text: the character picture the dashboard draws (braille plume,
//! wind arrows, the path by phase letter, the source and the robot), without colour, for
//! showing a world outside the dashboard (the Python environment's `"ansi"` rendering).

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;

use super::render::field::{FieldScratch, Scene, render};
use super::theme::{Colors, Marker, Theme};

/// `scene` drawn as the field panel in `width` x `height` characters, one line per row,
/// trailing spaces cut.
pub fn field_text(scene: &Scene<'_>, width: u16, height: u16) -> String {
    let area = Rect::new(0, 0, width, height);
    let mut buf = Buffer::empty(area);
    let theme = Theme::new(Colors::None);
    let mut scratch = FieldScratch::default();
    render(
        scene,
        &theme,
        Marker::Braille,
        &mut scratch,
        area,
        &mut buf,
        false,
    );
    buffer_text(&buf)
}

/// A drawn buffer's characters, one line per row, trailing spaces cut.
pub(crate) fn buffer_text(buf: &Buffer) -> String {
    let (width, height) = (buf.area.width, buf.area.height);
    let mut out = String::with_capacity(usize::from(width + 1) * usize::from(height));
    for y in 0..height {
        let line: String = (0..width)
            .filter_map(|x| buf.cell((x, y)).map(|c| c.symbol().to_string()))
            .collect();
        out.push_str(line.trim_end());
        out.push('\n');
    }
    out
}
