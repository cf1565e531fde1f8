//! Legends, drawn in their own area outside the data.
use plotters::coord::Shift;
use plotters::prelude::*;

use super::lines::{LineStyle, dashed_path};
use super::render::{font, plot_err, px, upx};
use crate::error::Result;

/// How a legend entry is drawn.
#[derive(Debug, Clone, PartialEq)]
pub enum LegendKey {
    /// A line sample.
    Line(LineStyle),
    /// A filled box (colour, opacity).
    Fill(RGBColor, f64),
    /// An outlined box (colour, width in pixels, dash pattern).
    Outline(RGBColor, u32, &'static [f64]),
    /// A filled dot.
    Dot(RGBColor),
    /// A cross.
    Cross(RGBColor),
    /// A ring.
    Ring(RGBColor),
}

/// One legend entry.
#[derive(Debug, Clone, PartialEq)]
pub struct LegendEntry {
    /// How it is drawn.
    pub key: LegendKey,
    /// Label.
    pub label: String,
}

fn draw_key<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    key: &LegendKey,
    (x, y): (i32, i32),
    w: i32,
) -> Result<()> {
    let h = px(6.0);
    match key {
        LegendKey::Line(style) => {
            dashed_path(
                area,
                &[(x, y), (x + w, y)],
                style.dash,
                style.color.stroke_width(upx(style.width as f64)),
            )?;
        }
        LegendKey::Fill(c, alpha) => {
            area.draw(&Rectangle::new(
                [(x, y - h), (x + w, y + h)],
                c.mix(*alpha).filled(),
            ))
            .map_err(plot_err)?;
            area.draw(&Rectangle::new(
                [(x, y - h), (x + w, y + h)],
                c.stroke_width(upx(1.0)),
            ))
            .map_err(plot_err)?;
        }
        LegendKey::Outline(c, width, dash) => {
            let pts = [
                (x, y - h),
                (x + w, y - h),
                (x + w, y + h),
                (x, y + h),
                (x, y - h),
            ];
            dashed_path(area, &pts, dash, c.stroke_width(upx(*width as f64)))?;
        }
        LegendKey::Dot(c) => {
            area.draw(&Circle::new((x + w / 2, y), px(4.0), c.filled()))
                .map_err(plot_err)?;
        }
        LegendKey::Cross(c) => {
            area.draw(&Cross::new(
                (x + w / 2, y),
                px(6.0),
                c.stroke_width(upx(3.0)),
            ))
            .map_err(plot_err)?;
        }
        LegendKey::Ring(c) => {
            area.draw(&Circle::new(
                (x + w / 2, y),
                px(6.0),
                c.stroke_width(upx(2.0)),
            ))
            .map_err(plot_err)?;
        }
    }
    Ok(())
}

/// Height of one legend row (pixels).
const LEGEND_ROW: f64 = 22.0;

/// Draws a legend into its own area (outside the data): entries in rows of `columns`
/// (one per line from the top with `columns == 1`).
pub fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[LegendEntry],
    columns: usize,
) -> Result<()> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let (w, _) = area.dim_in_pixel();
    let columns = columns.max(1);
    let col_w = w as i32 / columns as i32;
    let style = TextStyle::from(font(14.0)).pos(Pos::new(HPos::Left, VPos::Center));
    for (k, e) in entries.iter().enumerate() {
        let (row, col) = (k / columns, k % columns);
        let (x, y) = (
            col as i32 * col_w + px(6.0),
            px(row as f64 * LEGEND_ROW + 14.0),
        );
        draw_key(area, &e.key, (x, y), px(28.0))?;
        area.draw(&Text::new(
            e.label.clone(),
            (x + px(36.0), y),
            style.clone(),
        ))
        .map_err(plot_err)?;
    }
    Ok(())
}

/// The height in drawing units of a legend of `n` entries in `columns` columns.
pub fn legend_height(n: usize, columns: usize) -> u32 {
    upx(n.div_ceil(columns.max(1)) as f64 * LEGEND_ROW + 8.0)
}
