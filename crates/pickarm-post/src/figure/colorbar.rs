//! Colour bars, drawn beside the data.
use plotters::coord::Shift;
use plotters::prelude::*;

use super::axes::{tick_decimals, tick_exponent, tick_label};
use super::render::{font, plot_err, px, upx};
use crate::error::Result;

/// Draws a vertical colour bar for `lo..hi` into `area`: the ramp, a frame, ticks and
/// labels on its right, and the quantity with its unit, turned, beside them. `label`
/// may hold `{scale}` where a power of ten for the ticks goes (`[{scale} mm³]`).
pub fn draw_colorbar<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    (lo, hi): (f64, f64),
    ramp: &dyn Fn(f64) -> RGBColor,
    label: &str,
    top_bottom: (u32, u32),
) -> Result<()> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let (_, h) = area.dim_in_pixel();
    let (top, bottom) = (top_bottom.0 as i32, h as i32 - top_bottom.1 as i32);
    let (x0, x1) = (px(8.0), px(26.0));
    let n = 128;
    let span = (bottom - top).max(1);
    for k in 0..n {
        let y0 = bottom - span * k / n;
        let y1 = bottom - span * (k + 1) / n;
        area.draw(&Rectangle::new(
            [(x0, y1), (x1, y0)],
            ramp((k as f64 + 0.5) / n as f64).filled(),
        ))
        .map_err(plot_err)?;
    }
    area.draw(&Rectangle::new(
        [(x0, top), (x1, bottom)],
        BLACK.stroke_width(upx(1.0)),
    ))
    .map_err(plot_err)?;
    let (lo, hi) = if hi > lo { (lo, hi) } else { (lo, lo + 1.0) };
    let (p, p_label) = tick_exponent(lo.abs().max(hi.abs()));
    let (slo, shi) = (lo / p, hi / p);
    let decimals = tick_decimals(slo, shi, 6);
    use plotters::coord::ranged1d::Ranged;
    let ticks: Vec<f64> = plotters::coord::types::RangedCoordf64::from(slo..shi).key_points(6);
    let style = TextStyle::from(font(13.0)).pos(Pos::new(HPos::Left, VPos::Center));
    let mut widest = 0;
    for t in ticks {
        let y = bottom - ((t - slo) / (shi - slo) * span as f64).round() as i32;
        area.draw(&PathElement::new(
            vec![(x1, y), (x1 + px(5.0), y)],
            BLACK.stroke_width(upx(1.0)),
        ))
        .map_err(plot_err)?;
        let text = tick_label(t, decimals);
        widest = widest.max(
            area.estimate_text_size(&text, &style)
                .map_or(0, |s| s.0 as i32),
        );
        area.draw(&Text::new(text, (x1 + px(8.0), y), style.clone()))
            .map_err(plot_err)?;
    }
    let label = if p_label.is_empty() {
        label.replace("{scale} ", "").replace("{scale}", "")
    } else {
        label.replace("{scale}", &p_label)
    };
    let desc = TextStyle::from(font(14.0).transform(FontTransform::Rotate270))
        .pos(Pos::new(HPos::Center, VPos::Center));
    area.draw(&Text::new(
        label,
        (x1 + px(8.0) + widest + px(16.0), (top + bottom) / 2),
        desc,
    ))
    .map_err(plot_err)?;
    Ok(())
}
