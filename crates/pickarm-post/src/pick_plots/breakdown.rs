//! The time breakdown of a picking run by segment kind.
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::style::titled;
use crate::error::Result;
use crate::figure::axes::{tick_decimals, tick_label};
use crate::figure::lines::PALETTE;
use crate::figure::render::{Plot, plot_err};
use pickarm_core::pick::{PickReport, SegmentKind};

/// Seconds per segment kind over the run, as horizontal bars with their share.
#[derive(Debug, Clone, PartialEq)]
pub struct Breakdown {
    title: String,
    note: String,
    rows: Vec<(SegmentKind, f64)>,
    total: f64,
}

impl Breakdown {
    /// From a report.
    pub fn new(r: &PickReport) -> Self {
        let mut rows: Vec<(SegmentKind, f64)> = r.breakdown.iter().map(|(k, v)| (*k, *v)).collect();
        rows.sort_by(|a, b| b.1.total_cmp(&a.1));
        Self {
            title: format!("Where the time goes, {}", r.scenario),
            note: format!(
                "{} of {} fruit in {:.1} s ({:.0} fruit per hour)",
                r.picked, r.fruits, r.total_time, r.fruit_per_hour
            ),
            rows,
            total: r.total_time,
        }
    }
}

impl Plot for Breakdown {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let body = titled(area, &self.title, &self.note)?;
        let n = self.rows.len().max(1);
        let top = self.rows.iter().map(|r| r.1).fold(0.0, f64::max).max(1e-9) * 1.25;
        let names: Vec<&str> = self.rows.iter().map(|r| r.0.name()).collect();
        let mut chart = ChartBuilder::on(&body)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(90)
            .build_cartesian_2d(0.0..top, 0.0..n as f64)
            .map_err(plot_err)?;
        let xd = tick_decimals(0.0, top, 8);
        let xf = move |v: &f64| tick_label(*v, xd);
        let yf = |v: &f64| {
            let k = v.floor() as usize;
            if (v - v.floor() - 0.5).abs() < 1e-9 && k < names.len() {
                names[n - 1 - k].to_string()
            } else {
                String::new()
            }
        };
        chart
            .configure_mesh()
            .x_labels(8)
            .y_labels(2 * n + 1)
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .x_desc("time over the run [s]")
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .disable_y_mesh()
            .light_line_style(WHITE)
            .draw()
            .map_err(plot_err)?;
        for (k, (kind, secs)) in self.rows.iter().enumerate() {
            let y = (n - 1 - k) as f64;
            let color = PALETTE[*kind as usize % PALETTE.len()];
            chart
                .draw_series([Rectangle::new(
                    [(0.0, y + 0.15), (*secs, y + 0.85)],
                    color.mix(0.8).filled(),
                )])
                .map_err(plot_err)?;
            let share = if self.total > 0.0 {
                100.0 * secs / self.total
            } else {
                0.0
            };
            chart
                .draw_series([Text::new(
                    format!("{secs:.1} s ({share:.1} %)"),
                    (*secs + top * 0.01, y + 0.5),
                    TextStyle::from(("sans-serif", 13).into_font())
                        .pos(Pos::new(HPos::Left, VPos::Center)),
                )])
                .map_err(plot_err)?;
        }
        Ok(())
    }
}
