//! Joint displacements against their limit bands, with violations marked.
use plotters::coord::Shift;
use plotters::prelude::*;

use super::time_axes::{chart_on, padded_time, title_rows};
use crate::data_range::padded_range;
use crate::error::Result;
use crate::figure::legend::{LegendEntry, LegendKey, draw_legend, legend_height};
use crate::figure::lines::{LineStyle, draw_styled_line};
use crate::figure::render::{Plot, SVG_UNITS_PER_PIXEL, plot_err, px};

/// One joint's displacement history with its range and the first violation of it.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitPanel {
    /// Joint name.
    pub joint: String,
    /// Quantity and unit of the vertical axis (`angle [°]`, `displacement [mm]`).
    pub y_label: String,
    /// `(time, value)` in display units.
    pub points: Vec<(f64, f64)>,
    /// `[lower, upper]` in display units (infinite when unlimited).
    pub limits: [f64; 2],
    /// First time the range is left, if it is.
    pub first_violation: Option<f64>,
}

/// Joint displacements, one panel per joint (each in its own unit), with the forbidden
/// region outside the limits shaded and the samples beyond them marked; the legend
/// under the panels.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitChart {
    /// Title.
    pub title: String,
    /// Panels.
    pub panels: Vec<LimitPanel>,
}

const BAND: RGBColor = RGBColor(235, 120, 120);
const BEYOND: RGBColor = RGBColor(200, 30, 30);
/// The vertical line at a joint's first exit from its range.
const FIRST_EXIT: LineStyle = LineStyle {
    color: BLACK,
    dash: &[5.0, 4.0],
    width: 1,
};

impl Plot for LimitChart {
    fn units_per_pixel(&self) -> u32 {
        SVG_UNITS_PER_PIXEL
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let body = title_rows(area, &self.title, None)?;
        let entries = self.legend_entries();
        let columns = entries.len().min(4);
        let (_, h) = body.dim_in_pixel();
        let (grid, legend) =
            body.split_vertically(h.saturating_sub(legend_height(entries.len(), columns)));
        let n = self.panels.len().max(1);
        let cols = if n > 2 { 2 } else { 1 };
        let rows = n.div_ceil(cols);
        let cells = grid.split_evenly((rows, cols));
        for (k, (panel, cell)) in self.panels.iter().zip(cells.iter()).enumerate() {
            // The lowest panel of its column carries the time axis's name.
            draw_limit_panel(cell, panel, k + cols >= n)?;
        }
        let (lw, _) = legend.dim_in_pixel();
        let (_, legend) = legend.split_horizontally(lw / 12);
        draw_legend(&legend, &entries, columns)
    }
}

impl LimitChart {
    /// The displacement line, and the band and violation marks when some panel has them.
    fn legend_entries(&self) -> Vec<LegendEntry> {
        let mut entries = vec![LegendEntry {
            key: LegendKey::Line(LineStyle::nth(0)),
            label: "joint displacement".into(),
        }];
        if self
            .panels
            .iter()
            .any(|p| p.limits.iter().any(|l| l.is_finite()))
        {
            entries.push(LegendEntry {
                key: LegendKey::Fill(BAND, 0.3),
                label: "outside the joint range".into(),
            });
        }
        if self.panels.iter().any(|p| p.first_violation.is_some()) {
            entries.push(LegendEntry {
                key: LegendKey::Dot(BEYOND),
                label: "beyond the limit".into(),
            });
            entries.push(LegendEntry {
                key: LegendKey::Line(FIRST_EXIT),
                label: "first exit from the range".into(),
            });
        }
        entries
    }
}

/// One joint's panel: the region outside its limits shaded, the first exit, the
/// displacement, and every fifth sample beyond the limits marked.
fn draw_limit_panel<DB: DrawingBackend>(
    cell: &DrawingArea<DB, Shift>,
    panel: &LimitPanel,
    bottom_row: bool,
) -> Result<()> {
    let finite: Vec<f64> = panel
        .limits
        .iter()
        .copied()
        .filter(|v| v.is_finite())
        .collect();
    let ys = padded_range(
        panel
            .points
            .iter()
            .map(|p| p.1)
            .chain(finite.iter().copied()),
    );
    let xs = padded_time(panel.points.iter().map(|p| p.0));
    let caption = match panel.first_violation {
        Some(t) => format!("{}: limit left at t = {t:.3} s", panel.joint),
        None => panel.joint.clone(),
    };
    let mut chart = chart_on(
        cell,
        Some(&caption),
        xs,
        ys,
        bottom_row.then_some("time [s]"),
        &panel.y_label,
    )?;
    let band = BAND.mix(0.3).filled();
    let [lo, hi] = panel.limits;
    if hi.is_finite() && hi < ys.1 {
        chart
            .draw_series([Rectangle::new([(xs.0, hi), (xs.1, ys.1)], band)])
            .map_err(plot_err)?;
    }
    if lo.is_finite() && lo > ys.0 {
        chart
            .draw_series([Rectangle::new([(xs.0, ys.0), (xs.1, lo)], band)])
            .map_err(plot_err)?;
    }
    if let Some(t) = panel.first_violation {
        draw_styled_line(&mut chart, &[(t, ys.0), (t, ys.1)], FIRST_EXIT)?;
    }
    draw_styled_line(&mut chart, &panel.points, LineStyle::nth(0))?;
    // Beyond the limits by more than rounding (a drive that just reaches a limit,
    // like the paper's shoulder at -90 deg, is not marked).
    let tol = 1e-9 * (1.0 + lo.abs().min(hi.abs()).min(1e12));
    let outside = panel
        .points
        .iter()
        .filter(|p| p.1 < lo - tol || p.1 > hi + tol)
        .step_by(5);
    chart
        .draw_series(outside.map(|&p| Circle::new(p, px(2.0), BEYOND.filled())))
        .map_err(plot_err)?;
    Ok(())
}
