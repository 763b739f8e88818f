//! A small braille dot grid (2 x 4 dots per cell) for the curves of the membership-function
//! and training panels: set dots in pixel coordinates, then write the cells into a buffer.

use ratatui::buffer::Buffer;
use ratatui::layout::Rect;
use ratatui::style::Style;

/// Bit of the braille dot at (column dx in 0..2, row dy in 0..4) within a cell.
pub const fn braille_bit(dx: usize, dy: usize) -> u8 {
    const BITS: [[u8; 2]; 4] = [[0x01, 0x08], [0x02, 0x10], [0x04, 0x20], [0x40, 0x80]];
    BITS[dy][dx]
}

pub struct Dots {
    /// Cells across and down.
    pub w: usize,
    pub h: usize,
    bits: Vec<u8>,
    styles: Vec<Style>,
}

impl Dots {
    pub fn new(w: usize, h: usize) -> Self {
        Self {
            w,
            h,
            bits: vec![0; w * h],
            styles: vec![Style::new(); w * h],
        }
    }
    /// Dots across (2 per cell) and down (4 per cell).
    pub fn px_w(&self) -> usize {
        self.w * 2
    }
    pub fn px_h(&self) -> usize {
        self.h * 4
    }

    /// Sets the dot at pixel (x, y), y = 0 at the top; out-of-range dots are ignored.
    pub fn set(&mut self, x: usize, y: usize, style: Style) {
        if x >= self.px_w() || y >= self.px_h() {
            return;
        }
        let c = (y / 4) * self.w + x / 2;
        self.bits[c] |= braille_bit(x % 2, y % 4);
        self.styles[c] = style;
    }

    /// Plots `f` over the pixel columns: value 0..=1 maps to bottom..top, and consecutive
    /// columns are joined so steep parts stay connected.
    pub fn plot(&mut self, f: impl Fn(f64) -> Option<f64>, style: Style) {
        self.plot_stroke(f, style, |_| true);
    }

    /// As [`Dots::plot`], drawing only the pixel columns `on` accepts (a dotted or dashed
    /// stroke, so curves tell apart without colour); columns are joined only where both are
    /// drawn.
    pub fn plot_stroke(
        &mut self,
        f: impl Fn(f64) -> Option<f64>,
        style: Style,
        on: impl Fn(usize) -> bool,
    ) {
        let (pw, ph) = (self.px_w(), self.px_h());
        if pw == 0 || ph == 0 {
            return;
        }
        let to_row = |v: f64| ((1.0 - v.clamp(0.0, 1.0)) * (ph - 1) as f64).round() as usize;
        let mut prev: Option<usize> = None;
        for x in 0..pw {
            let t = if pw > 1 {
                x as f64 / (pw - 1) as f64
            } else {
                0.0
            };
            let Some(v) = f(t).filter(|v| v.is_finite() && on(x)) else {
                prev = None;
                continue;
            };
            let row = to_row(v);
            let (a, b) = match prev {
                Some(p) => (p.min(row), p.max(row)),
                None => (row, row),
            };
            for y in a..=b {
                self.set(x, y, style);
            }
            prev = Some(row);
        }
    }

    /// Writes the non-empty cells into `buf` at `area`'s top-left.
    pub fn write(&self, area: Rect, buf: &mut Buffer) {
        for j in 0..self.h.min(area.height as usize) {
            for i in 0..self.w.min(area.width as usize) {
                let c = j * self.w + i;
                if self.bits[c] == 0 {
                    continue;
                }
                let ch = char::from_u32(0x2800 + self.bits[c] as u32).unwrap_or(' ');
                if let Some(cell) = buf.cell_mut((area.x + i as u16, area.y + j as u16)) {
                    cell.set_char(ch).set_style(self.styles[c]);
                }
            }
        }
    }
}
