//! Line styles that never repeat within a figure, and dashed lines laid out in pixels.
use plotters::coord::Shift;
use plotters::prelude::*;

use super::render::{plot_err, scale, upx};
use crate::error::Result;

/// Line colours (Okabe-Ito, colour-blind safe; yellow darkened to read on white).
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),   // blue
    RGBColor(213, 94, 0),    // vermillion
    RGBColor(0, 158, 115),   // bluish green
    RGBColor(204, 121, 167), // reddish purple
    RGBColor(230, 159, 0),   // orange
    RGBColor(86, 180, 233),  // sky blue
    RGBColor(0, 0, 0),       // black
    RGBColor(160, 140, 0),   // dark yellow
];

/// Dash patterns (on, off, on, off, ... in pixels; empty = solid), one per curve of a
/// figure: solid, long dash, short dash, dotted, dash-dot, dash-dot-dot, long-short,
/// dot-dot-long.
pub const DASHES: [&[f64]; 8] = [
    &[],
    &[14.0, 6.0],
    &[5.0, 4.0],
    &[1.5, 3.5],
    &[12.0, 4.0, 2.0, 4.0],
    &[12.0, 4.0, 2.0, 4.0, 2.0, 4.0],
    &[16.0, 4.0, 6.0, 4.0],
    &[2.0, 3.0, 2.0, 3.0, 9.0, 5.0],
];

/// The names of [`DASHES`], for captions.
pub const DASH_NAMES: [&str; 8] = [
    "solid",
    "long dash",
    "short dash",
    "dotted",
    "dash-dot",
    "dash-dot-dot",
    "long-short dash",
    "dot-dot-dash",
];

/// The line style of the k-th curve of a figure: colour and dash both differ for the
/// first eight curves (the next eight are drawn thicker).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LineStyle {
    /// Colour.
    pub color: RGBColor,
    /// Dash pattern.
    pub dash: &'static [f64],
    /// Stroke width (pixels).
    pub width: u32,
}

impl LineStyle {
    /// The style of curve `k` of a figure.
    pub fn nth(k: usize) -> Self {
        Self {
            color: PALETTE[k % PALETTE.len()],
            dash: DASHES[k % DASHES.len()],
            width: 2 + (k / DASHES.len()) as u32,
        }
    }
}

/// Splits a polyline given in pixels into the "on" pieces of a dash pattern, as
/// parameters `(segment index, fraction)` at both ends of each piece.
fn dash_pieces(px: &[(f64, f64)], dash: &[f64]) -> Vec<Vec<(usize, f64)>> {
    if px.len() < 2 {
        return Vec::new();
    }
    if dash.is_empty() {
        return vec![(0..px.len()).map(|i| (i, 0.0)).collect()];
    }
    let period: f64 = dash.iter().sum();
    let mut pieces = Vec::new();
    let mut current: Vec<(usize, f64)> = vec![(0, 0.0)];
    let (mut k, mut left) = (0usize, dash[0]); // pattern index, length left in it
    for i in 0..px.len() - 1 {
        let (a, b) = (px[i], px[i + 1]);
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        if !(len.is_finite() && period > 0.0) {
            continue;
        }
        let mut at = 0.0;
        while len - at > left {
            at += left;
            let f = at / len;
            if k % 2 == 0 {
                current.push((i, f));
                pieces.push(std::mem::take(&mut current));
            } else {
                current = vec![(i, f)];
            }
            k = (k + 1) % dash.len();
            left = dash[k];
        }
        left -= len - at;
        if k % 2 == 0 {
            current.push((i + 1, 0.0));
        }
    }
    if k % 2 == 0 && current.len() >= 2 {
        pieces.push(current);
    }
    pieces
}

/// The dash pattern of `style` in drawing units.
fn scaled_dash(dash: &[f64]) -> Vec<f64> {
    dash.iter().map(|d| d * scale()).collect()
}

/// Draws `points` (data coordinates) with `style` on a 2-D chart. The dashes are laid
/// out in pixels, so the pattern looks the same at any data scale.
pub fn draw_styled_line<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<
        'a,
        DB,
        Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
    >,
    points: &[(f64, f64)],
    style: LineStyle,
) -> Result<()> {
    let pts: Vec<(f64, f64)> = points
        .iter()
        .copied()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .collect();
    let px: Vec<(f64, f64)> = pts
        .iter()
        .map(|p| {
            let (x, y) = chart.backend_coord(p);
            (x as f64, y as f64)
        })
        .collect();
    let at = |(i, f): (usize, f64)| {
        if i + 1 >= pts.len() {
            pts[pts.len() - 1]
        } else {
            let (a, b) = (pts[i], pts[i + 1]);
            (a.0 + f * (b.0 - a.0), a.1 + f * (b.1 - a.1))
        }
    };
    let stroke = style.color.stroke_width(upx(style.width as f64));
    for piece in dash_pieces(&px, &scaled_dash(style.dash)) {
        let line: Vec<(f64, f64)> = piece.into_iter().map(at).collect();
        chart
            .draw_series(std::iter::once(PathElement::new(line, stroke)))
            .map_err(plot_err)?;
    }
    Ok(())
}

/// Draws a polyline in drawing units with a dash pattern in pixels.
pub(super) fn dashed_path<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    pts: &[(i32, i32)],
    dash: &[f64],
    style: ShapeStyle,
) -> Result<()> {
    let px: Vec<(f64, f64)> = pts.iter().map(|p| (p.0 as f64, p.1 as f64)).collect();
    let last = px.len().saturating_sub(1);
    for piece in dash_pieces(&px, &scaled_dash(dash)) {
        let line: Vec<(i32, i32)> = piece
            .into_iter()
            .map(|(i, f)| {
                let (a, b) = (px[i.min(last)], px[(i + 1).min(last)]);
                (
                    (a.0 + f * (b.0 - a.0)).round() as i32,
                    (a.1 + f * (b.1 - a.1)).round() as i32,
                )
            })
            .collect();
        area.draw(&PathElement::new(line, style))
            .map_err(plot_err)?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dashes_split_a_line_into_the_pattern() {
        let px = [(0.0, 0.0), (100.0, 0.0)];
        let pieces = dash_pieces(&px, &[14.0, 6.0]);
        assert_eq!(pieces.len(), 5);
        assert!((pieces[0][1].1 - 0.14).abs() < 1e-12 && (pieces[1][0].1 - 0.20).abs() < 1e-12);
        assert_eq!(dash_pieces(&px, &[]).len(), 1);
        // Eight figures' worth of curves: colour and pattern both distinct.
        for a in 0..8 {
            for b in 0..a {
                let (sa, sb) = (LineStyle::nth(a), LineStyle::nth(b));
                assert!(sa.color != sb.color && sa.dash != sb.dash);
            }
        }
    }
}
