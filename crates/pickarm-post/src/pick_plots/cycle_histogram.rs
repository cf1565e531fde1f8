//! The cycle-time histogram of the picked fruit.
use plotters::coord::Shift;
use plotters::prelude::*;

use super::style::{PICKED, titled};
use crate::data_range::padded_range;
use crate::error::Result;
use crate::figure::axes::{tick_decimals, tick_label};
use crate::figure::lines::{LineStyle, draw_styled_line};
use crate::figure::render::{Plot, plot_err};
use pickarm_core::pick::PickReport;

/// Histogram of the picked fruit's cycle times with the mean marked.
#[derive(Debug, Clone, PartialEq)]
pub struct CycleHistogram {
    title: String,
    times: Vec<f64>,
    mean: Option<f64>,
}

impl CycleHistogram {
    /// From a report.
    pub fn new(r: &PickReport) -> Self {
        Self {
            title: format!("Cycle time per fruit, {}", r.scenario),
            times: r.picks.iter().filter_map(|p| p.cycle_time).collect(),
            mean: r.mean_cycle_time,
        }
    }
}

impl Plot for CycleHistogram {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let note = match self.mean {
            Some(m) => format!(
                "{} fruit picked; run time per fruit {:.2} s (dashed)",
                self.times.len(),
                m
            ),
            None => "no fruit picked".into(),
        };
        let body = titled(area, &self.title, &note)?;
        let (lo, hi) = padded_range(self.times.iter().copied().chain(self.mean));
        let lo = lo.max(0.0);
        let bins = ((self.times.len() as f64).sqrt().ceil() as usize).clamp(5, 40);
        let width = (hi - lo) / bins as f64;
        let mut counts = vec![0usize; bins];
        for t in &self.times {
            let k = (((t - lo) / width) as usize).min(bins - 1);
            counts[k] += 1;
        }
        let top = (*counts.iter().max().unwrap_or(&1)).max(1) as f64 * 1.12;
        let mut chart = ChartBuilder::on(&body)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(60)
            .build_cartesian_2d(lo..hi, 0.0..top)
            .map_err(plot_err)?;
        let xd = tick_decimals(lo, hi, 10);
        let xf = move |v: &f64| tick_label(*v, xd);
        let yf = |v: &f64| tick_label(*v, 0);
        chart
            .configure_mesh()
            .x_labels(10)
            .y_labels(6)
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .x_desc("cycle time [s]")
            .y_desc("number of fruit")
            .label_style(("sans-serif", 14))
            .axis_desc_style(("sans-serif", 15))
            .light_line_style(WHITE)
            .draw()
            .map_err(plot_err)?;
        chart
            .draw_series(counts.iter().enumerate().map(|(k, &c)| {
                let x0 = lo + k as f64 * width;
                Rectangle::new(
                    [(x0, 0.0), (x0 + width, c as f64)],
                    PICKED.mix(0.75).filled(),
                )
            }))
            .map_err(plot_err)?;
        if let Some(m) = self.mean {
            draw_styled_line(
                &mut chart,
                &[(m, 0.0), (m, top)],
                LineStyle {
                    color: BLACK,
                    dash: &[6.0, 4.0],
                    width: 2,
                },
            )?;
        }
        Ok(())
    }
}
