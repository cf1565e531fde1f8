//! What the workspace and design maps share: the colour ramp, the title row and the
//! equal-aspect chart with its margins.
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use crate::error::Result;
use crate::figure::axes::{draw_mesh, equal_aspect_anchored};
use crate::figure::render::{font, plot_err, px, upx};

/// A colour ramp from dark blue through green to yellow (viridis-like), `t` in [0, 1].
pub fn ramp(t: f64) -> RGBColor {
    let stops = [
        (68.0, 1.0, 84.0),
        (59.0, 82.0, 139.0),
        (33.0, 145.0, 140.0),
        (94.0, 201.0, 98.0),
        (253.0, 231.0, 37.0),
    ];
    let t = t.clamp(0.0, 1.0) * (stops.len() - 1) as f64;
    let i = (t.floor() as usize).min(stops.len() - 2);
    let f = t - i as f64;
    let (a, b) = (stops[i], stops[i + 1]);
    let mix = |x: f64, y: f64| (x + (y - x) * f).round() as u8;
    RGBColor(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// The red of the required zone, and of the optimum on the objective map.
pub(super) const ZONE: RGBColor = RGBColor(215, 25, 28);

pub(super) const fn rgb(c: [u8; 3]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// Title row; returns the area under it.
pub(super) fn with_title<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let (w, _) = area.dim_in_pixel();
    let (top, rest) = area.split_vertically(upx(34.0));
    top.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, px(18.0)),
        TextStyle::from(font(19.0)).pos(Pos::new(HPos::Center, VPos::Center)),
    ))
    .map_err(plot_err)?;
    Ok(rest)
}

pub(super) type Chart2d<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

// Pixels around the plotting area: margins top, right, left, bottom; label areas.
pub(super) const MARGIN: (f64, f64, f64, f64) = (10.0, 16.0, 8.0, 4.0);
pub(super) const X_LABELS: f64 = 46.0;
pub(super) const Y_LABELS: f64 = 74.0;
/// Width of the colour-bar column (pixels).
pub(super) const BAR: f64 = 110.0;

/// An equal-aspect chart of `xs` x `ys` (widened as needed) on `cell`, with the figures'
/// mesh and tick labels.
pub(super) fn map_chart<'a, DB: DrawingBackend + 'a>(
    cell: &DrawingArea<DB, Shift>,
    xs: (f64, f64),
    ys: (f64, f64),
    equal: bool,
    x_desc: &str,
    y_desc: &str,
) -> Result<Chart2d<'a, DB>> {
    let (w, h) = cell.dim_in_pixel();
    let pw = w.saturating_sub(upx(MARGIN.1) + upx(MARGIN.2) + upx(Y_LABELS));
    let ph = h.saturating_sub(upx(MARGIN.0) + upx(MARGIN.3) + upx(X_LABELS));
    let (xs, ys) = if equal {
        equal_aspect_anchored(xs, ys, (pw, ph), true)
    } else {
        (xs, ys)
    };
    let mut chart = ChartBuilder::on(cell)
        .margin_top(upx(MARGIN.0))
        .margin_right(upx(MARGIN.1))
        .margin_left(upx(MARGIN.2))
        .margin_bottom(upx(MARGIN.3))
        .x_label_area_size(upx(X_LABELS))
        .y_label_area_size(upx(Y_LABELS))
        .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)
        .map_err(plot_err)?;
    // As many ticks per pixel up as across, so equal aspect gets equal tick steps.
    let (nx, ny) = (
        9usize,
        ((9.0 * ph as f64 / pw.max(1) as f64).round() as usize).clamp(3, 24),
    );
    draw_mesh(&mut chart, (xs, ys), (nx, ny), (Some(x_desc), y_desc))?;
    Ok(chart)
}
