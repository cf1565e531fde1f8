//! Tick labels without spurious decimals, the figures' grid and axes, and equal aspect.
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::{
    BLACK, Cartesian2d, ChartContext, Color, DrawingBackend, RGBColor, TRANSPARENT,
};

use super::render::{font, plot_err, px, upx};
use crate::error::Result;
/// The fewest decimals that write every tick plotters draws for `lo..hi` with `hint`
/// labels exactly.
pub fn tick_decimals(lo: f64, hi: f64, hint: usize) -> usize {
    use plotters::coord::ranged1d::Ranged;
    let range = plotters::coord::types::RangedCoordf64::from(lo..hi);
    let ticks: Vec<f64> = range.key_points(hint.max(2));
    if ticks.len() < 2 {
        return 0;
    }
    let step = (ticks[1] - ticks[0]).abs().max(1e-300);
    (0..=10)
        .find(|&d| {
            let p = 10f64.powi(d as i32);
            ticks
                .iter()
                .all(|t| ((t * p).round() / p - t).abs() <= 1e-6 * step)
        })
        .unwrap_or(10)
}

/// A tick label: `decimals` decimals, a true minus sign, never `-0`.
pub fn tick_label(v: f64, decimals: usize) -> String {
    let s = format!("{v:.decimals$}");
    let zero = s
        .trim_start_matches('-')
        .chars()
        .all(|c| c == '0' || c == '.');
    if zero {
        s.trim_start_matches('-').to_string()
    } else if let Some(rest) = s.strip_prefix('-') {
        format!("\u{2212}{rest}")
    } else {
        s
    }
}

/// Draws the grid and axes every chart of the figures has: `nx` and `ny` tick labels of
/// [`tick_label`] with the decimals the ranges `xs` and `ys` need, a light grid, thin
/// black axes, the figures' fonts, and the axis descriptions (the x one optional).
pub fn draw_mesh<DB: DrawingBackend>(
    chart: &mut ChartContext<'_, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    (xs, ys): ((f64, f64), (f64, f64)),
    (nx, ny): (usize, usize),
    (x_desc, y_desc): (Option<&str>, &str),
) -> Result<()> {
    let (xd, yd) = (tick_decimals(xs.0, xs.1, nx), tick_decimals(ys.0, ys.1, ny));
    let xf = move |v: &f64| tick_label(*v, xd);
    let yf = move |v: &f64| tick_label(*v, yd);
    let mut mesh = chart.configure_mesh();
    mesh.x_labels(nx)
        .y_labels(ny)
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .light_line_style(TRANSPARENT)
        .bold_line_style(RGBColor(226, 226, 226).stroke_width(upx(1.0)))
        .axis_style(BLACK.stroke_width(upx(1.0)))
        .set_all_tick_mark_size(px(5.0))
        .axis_desc_style(font(14.0))
        .label_style(font(13.0))
        .y_desc(y_desc);
    if let Some(x) = x_desc {
        mesh.x_desc(x);
    }
    mesh.draw().map_err(plot_err)
}

/// A power of ten that brings values up to `max` (in magnitude) to readable tick labels
/// (1 to 1000), and its label (`10⁸`); `(1, "")` when they already are.
pub fn tick_exponent(max: f64) -> (f64, String) {
    let m = max.abs();
    if !(m.is_finite() && m > 0.0) || (0.01..10_000.0).contains(&m) {
        return (1.0, String::new());
    }
    let e = m.log10().floor() as i32;
    let sup = |c: char| match c {
        '-' => '\u{207b}',
        '0' => '\u{2070}',
        '1' => '\u{00b9}',
        '2' => '\u{00b2}',
        '3' => '\u{00b3}',
        d => char::from_u32(0x2070 + d.to_digit(10).unwrap_or(0)).unwrap_or(d),
    };
    (
        10f64.powi(e),
        format!("10{}", e.to_string().chars().map(sup).collect::<String>()),
    )
}

/// Widens one of two data ranges so that a unit spans as many pixels across as up on a
/// plotting area of `pixels` (width, height): equal aspect, centred.
pub fn equal_aspect(x: (f64, f64), y: (f64, f64), pixels: (u32, u32)) -> ((f64, f64), (f64, f64)) {
    equal_aspect_anchored(x, y, pixels, false)
}

/// [`equal_aspect`]; a widened range keeps its lower end when `anchor_low`, else it
/// stays centred.
pub fn equal_aspect_anchored(
    x: (f64, f64),
    y: (f64, f64),
    pixels: (u32, u32),
    anchor_low: bool,
) -> ((f64, f64), (f64, f64)) {
    let (w, h) = (pixels.0.max(1) as f64, pixels.1.max(1) as f64);
    let (dx, dy) = ((x.1 - x.0).max(1e-12), (y.1 - y.0).max(1e-12));
    let widen = |r: (f64, f64), want: f64| {
        if anchor_low {
            (r.0, r.0 + want)
        } else {
            let c = 0.5 * (r.0 + r.1);
            (c - want / 2.0, c + want / 2.0)
        }
    };
    if dx / w > dy / h {
        (x, widen(y, dx / w * h))
    } else {
        (widen(x, dy / h * w), y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_have_no_spurious_decimals() {
        assert_eq!(tick_decimals(0.0, 10000.0, 10), 0);
        assert_eq!(tick_decimals(0.0, 5.0, 10), 0);
        assert_eq!(tick_decimals(0.0, 4.0, 10), 1);
        assert_eq!(tick_decimals(0.0, 1.0, 5), 1);
        assert_eq!(tick_decimals(-0.02, 0.02, 5), 2);
        assert_eq!(tick_label(10000.0, 0), "10000");
        assert_eq!(tick_label(-0.0, 1), "0.0");
        assert_eq!(tick_label(-2.5, 1), "\u{2212}2.5");
    }

    #[test]
    fn equal_aspect_gives_one_scale_across_and_up() {
        let ((x0, x1), (y0, y1)) = equal_aspect((0.0, 1000.0), (0.0, 1000.0), (800, 400));
        assert!(((x1 - x0) / 800.0 - (y1 - y0) / 400.0).abs() < 1e-12);
        assert_eq!((y0, y1), (0.0, 1000.0));
        let ((x0, x1), (y0, y1)) =
            equal_aspect_anchored((0.0, 1000.0), (200.0, 300.0), (500, 500), true);
        assert!(((x1 - x0) - (y1 - y0)).abs() < 1e-9 && (x0, x1) == (0.0, 1000.0) && y0 == 200.0);
        assert_eq!(tick_exponent(1.2e8), (1e8, "10⁸".to_string()));
        assert_eq!(tick_exponent(5.0e-3).1, "10⁻³");
        assert_eq!(tick_exponent(900.0).0, 1.0);
    }
}
