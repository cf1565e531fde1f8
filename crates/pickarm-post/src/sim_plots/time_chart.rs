//! Curves against time in panels over a shared time axis.
use plotters::coord::Shift;
use plotters::prelude::*;

use super::time_axes::{chart_on, legend_width, padded_time, title_rows};
use crate::data_range::padded_range;
use crate::error::Result;
use crate::figure::legend::{LegendEntry, LegendKey, draw_legend, legend_height};
use crate::figure::lines::{LineStyle, draw_styled_line};
use crate::figure::render::{Plot, SVG_UNITS_PER_PIXEL, upx};

/// One curve of a time chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Legend entry.
    pub name: String,
    /// `(time, value)` points.
    pub points: Vec<(f64, f64)>,
    /// Line style (unique within the figure: [`LineStyle::nth`] of the curve's index).
    pub style: LineStyle,
}

/// One panel of a time chart: curves of one quantity in one unit.
#[derive(Debug, Clone, PartialEq)]
pub struct TimePanel {
    /// Vertical axis label with unit (`speed [°/s]`).
    pub y_label: String,
    /// Curves.
    pub curves: Vec<Curve>,
}

/// Curves against time, in one or more panels stacked over a shared time axis, with
/// the legend to the right of the data.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeChart {
    /// Title (model and quantity).
    pub title: String,
    /// A note under the title (a caveat), if any.
    pub note: Option<String>,
    /// Panels, top to bottom.
    pub panels: Vec<TimePanel>,
}

impl Plot for TimeChart {
    fn units_per_pixel(&self) -> u32 {
        SVG_UNITS_PER_PIXEL
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let body = title_rows(area, &self.title, self.note.as_deref())?;
        let curves: Vec<&Curve> = self.panels.iter().flat_map(|p| p.curves.iter()).collect();
        let labels: Vec<&str> = curves.iter().map(|c| c.name.as_str()).collect();
        let (w, _) = body.dim_in_pixel();
        let lw = legend_width(&body, &labels);
        let (plots, legend) = body.split_horizontally(w.saturating_sub(lw));
        let xs = padded_time(curves.iter().flat_map(|c| c.points.iter().map(|p| p.0)));
        let n = self.panels.len().max(1);
        let cells = plots.split_evenly((n, 1));
        for (k, (panel, cell)) in self.panels.iter().zip(cells.iter()).enumerate() {
            let ys = padded_range(
                panel
                    .curves
                    .iter()
                    .flat_map(|c| c.points.iter().map(|p| p.1)),
            );
            let last = k + 1 == n;
            let mut chart = chart_on(
                cell,
                None,
                xs,
                ys,
                last.then_some("time [s]"),
                &panel.y_label,
            )?;
            for c in &panel.curves {
                draw_styled_line(&mut chart, &c.points, c.style)?;
            }
        }
        let entries: Vec<LegendEntry> = curves
            .iter()
            .map(|c| LegendEntry {
                key: LegendKey::Line(c.style),
                label: c.name.clone(),
            })
            .collect();
        let (_, lh) = legend.dim_in_pixel();
        let top = upx(14.0).min(lh.saturating_sub(legend_height(entries.len(), 1)));
        let (_, legend) = legend.split_vertically(top);
        draw_legend(&legend, &entries, 1)
    }
}
