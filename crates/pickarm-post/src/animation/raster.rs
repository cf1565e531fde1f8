//! The software rasteriser: a canvas of palette indices with a z-buffer, lines,
//! discs, depth-tested triangles and a 5 x 7 pixel font for the time stamp.
use super::palette::{BACKGROUND, INK};

pub(super) struct Canvas {
    pub(super) w: usize,
    pub(super) h: usize,
    pub(super) pixels: Vec<u8>,
    pub(super) depth: Vec<f32>,
}

impl Canvas {
    pub(super) fn clear(&mut self) {
        self.pixels.fill(BACKGROUND);
        self.depth.fill(f32::INFINITY);
    }

    fn put(&mut self, x: i64, y: i64, c: u8) {
        if x >= 0 && y >= 0 && (x as usize) < self.w && (y as usize) < self.h {
            self.pixels[y as usize * self.w + x as usize] = c;
        }
    }

    pub(super) fn line(&mut self, a: (f64, f64), b: (f64, f64), c: u8) {
        let steps = (b.0 - a.0).abs().max((b.1 - a.1).abs()).ceil().max(1.0) as usize;
        if steps > 4 * (self.w + self.h) {
            return;
        }
        for k in 0..=steps {
            let t = k as f64 / steps as f64;
            self.put(
                (a.0 + (b.0 - a.0) * t).round() as i64,
                (a.1 + (b.1 - a.1) * t).round() as i64,
                c,
            );
        }
    }

    pub(super) fn disc(&mut self, x: f64, y: f64, r: f64, c: u8) {
        let ri = r.ceil() as i64;
        for dy in -ri..=ri {
            for dx in -ri..=ri {
                if (dx * dx + dy * dy) as f64 <= r * r {
                    self.put(x.round() as i64 + dx, y.round() as i64 + dy, c);
                }
            }
        }
    }

    /// Fills a triangle with depth test; depth interpolated as 1/z (perspective-correct).
    pub(super) fn triangle(&mut self, p: [(f64, f64, f64); 3], c: u8) {
        let min_x = p
            .iter()
            .map(|v| v.0)
            .fold(f64::INFINITY, f64::min)
            .floor()
            .max(0.0) as usize;
        let max_x = p
            .iter()
            .map(|v| v.0)
            .fold(f64::NEG_INFINITY, f64::max)
            .ceil()
            .min(self.w as f64 - 1.0);
        let min_y = p
            .iter()
            .map(|v| v.1)
            .fold(f64::INFINITY, f64::min)
            .floor()
            .max(0.0) as usize;
        let max_y = p
            .iter()
            .map(|v| v.1)
            .fold(f64::NEG_INFINITY, f64::max)
            .ceil()
            .min(self.h as f64 - 1.0);
        if max_x < 0.0 || max_y < 0.0 {
            return;
        }
        let area = (p[1].0 - p[0].0) * (p[2].1 - p[0].1) - (p[2].0 - p[0].0) * (p[1].1 - p[0].1);
        if area.abs() < 1e-12 {
            return;
        }
        let inv = [1.0 / p[0].2, 1.0 / p[1].2, 1.0 / p[2].2];
        for y in min_y..=max_y as usize {
            for x in min_x..=max_x as usize {
                let (px, py) = (x as f64 + 0.5, y as f64 + 0.5);
                let e = |a: usize, b: usize| {
                    (p[b].0 - p[a].0) * (py - p[a].1) - (px - p[a].0) * (p[b].1 - p[a].1)
                };
                let (w0, w1, w2) = (e(1, 2) / area, e(2, 0) / area, e(0, 1) / area);
                if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                    continue;
                }
                let z = (1.0 / (w0 * inv[0] + w1 * inv[1] + w2 * inv[2])) as f32;
                let i = y * self.w + x;
                if z < self.depth[i] {
                    self.depth[i] = z;
                    self.pixels[i] = c;
                }
            }
        }
    }
}

/// A 5 x 7 bitmap font for the time stamp ("t = 1.24 s").
fn glyph(ch: char) -> [u8; 7] {
    match ch {
        '0' => [0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E],
        '1' => [0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E],
        '2' => [0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F],
        '3' => [0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E],
        '4' => [0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02],
        '5' => [0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E],
        '6' => [0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E],
        '7' => [0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08],
        '8' => [0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E],
        '9' => [0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C],
        '.' => [0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C],
        '=' => [0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00],
        '-' => [0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00],
        't' => [0x08, 0x08, 0x1C, 0x08, 0x08, 0x09, 0x06],
        's' => [0x00, 0x00, 0x0E, 0x10, 0x0E, 0x01, 0x1E],
        _ => [0; 7],
    }
}

pub(super) fn text(canvas: &mut Canvas, s: &str, x0: i64, y0: i64, scale: i64) {
    for (k, ch) in s.chars().enumerate() {
        let g = glyph(ch);
        for (row, bits) in g.iter().enumerate() {
            for col in 0..5 {
                if bits & (0x10 >> col) != 0 {
                    for dy in 0..scale {
                        for dx in 0..scale {
                            canvas.put(
                                x0 + (k as i64 * 6 + col) * scale + dx,
                                y0 + row as i64 * scale + dy,
                                INK,
                            );
                        }
                    }
                }
            }
        }
    }
}
