//! What the time-history figures share: the title rows, a chart over time with the
//! figures' grid and tick labels, the legend column's width and the time range.
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use crate::error::Result;
use crate::figure::axes::draw_mesh;
use crate::figure::render::{font, plot_err, px, scale, upx};

const TITLE_FONT: f64 = 19.0;

/// Draws the title (and note) rows; returns the area below them.
pub(super) fn title_rows<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    note: Option<&str>,
) -> Result<DrawingArea<DB, Shift>> {
    let (w, _) = area.dim_in_pixel();
    let title_h = upx(32.0 + if note.is_some() { 20.0 } else { 0.0 });
    let (top, rest) = area.split_vertically(title_h);
    top.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, px(17.0)),
        TextStyle::from(font(TITLE_FONT)).pos(Pos::new(HPos::Center, VPos::Center)),
    ))
    .map_err(plot_err)?;
    if let Some(n) = note {
        top.draw(&Text::new(
            n.to_string(),
            (w as i32 / 2, px(40.0)),
            font(13.0)
                .style(FontStyle::Italic)
                .color(&RGBColor(150, 60, 0))
                .pos(Pos::new(HPos::Center, VPos::Center)),
        ))
        .map_err(plot_err)?;
    }
    Ok(rest)
}

pub(super) type Chart2d<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// A chart on `cell` with ranges `xs`, `ys`, the figures' grid, tick labels and axis
/// descriptions ([`draw_mesh`]) and an optional caption.
pub(super) fn chart_on<'a, DB: DrawingBackend + 'a>(
    cell: &DrawingArea<DB, Shift>,
    caption: Option<&str>,
    xs: (f64, f64),
    ys: (f64, f64),
    x_desc: Option<&str>,
    y_desc: &str,
) -> Result<Chart2d<'a, DB>> {
    let mut b = ChartBuilder::on(cell);
    b.margin_top(upx(8.0))
        .margin_right(upx(14.0))
        .margin_left(upx(6.0))
        .margin_bottom(upx(4.0))
        .x_label_area_size(upx(if x_desc.is_some() { 44.0 } else { 26.0 }))
        .y_label_area_size(upx(74.0));
    if let Some(c) = caption {
        b.caption(c, font(15.0));
    }
    let mut chart = b
        .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)
        .map_err(plot_err)?;
    // About one y label per 34 pixels of plot height, at most 9.
    let (_, h) = cell.dim_in_pixel();
    let ny = ((h as f64 / scale() - 70.0) / 34.0).clamp(3.0, 9.0) as usize;
    draw_mesh(&mut chart, (xs, ys), (10, ny), (x_desc, y_desc))?;
    Ok(chart)
}

/// Width of the legend column for these labels.
pub(super) fn legend_width<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    labels: &[&str],
) -> u32 {
    let style = TextStyle::from(font(14.0));
    let widest = labels
        .iter()
        .map(|l| {
            area.estimate_text_size(l, &style)
                .map_or(upx(8.0) * l.len() as u32, |s| s.0)
        })
        .max()
        .unwrap_or(0);
    (widest + upx(56.0)).clamp(upx(90.0), upx(260.0))
}

/// The time range of the samples, unpadded (a time axis starts and ends with the run).
pub(super) fn padded_time(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    if hi > lo {
        (lo, hi)
    } else {
        (lo - 0.5, hi + 0.5)
    }
}
