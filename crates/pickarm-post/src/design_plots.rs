//! The front of a scenario study: every design evaluated and the non-dominated ones,
//! as a scatter over two objectives, parallel coordinates over more, or the objective
//! over the evaluations for one.
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::data_range::padded_range;
use crate::error::Result;
use crate::figure::axes::{draw_mesh, tick_label};
use crate::figure::legend::{LegendEntry, LegendKey, draw_legend, legend_height};
use crate::figure::lines::{LineStyle, draw_styled_line};
use crate::figure::render::{Plot, plot_err};
use pickarm_core::codesign::{CodesignReport, DesignRecord, labelled};

const FRONT: RGBColor = RGBColor(40, 90, 200);
const FEASIBLE: RGBColor = RGBColor(150, 150, 150);
const INFEASIBLE: RGBColor = RGBColor(220, 120, 120);
const CHOSEN: RGBColor = RGBColor(230, 130, 0);
const WRITTEN: RGBColor = RGBColor(0, 150, 70);

/// The front figure of a study report.
#[derive(Debug, Clone, PartialEq)]
pub struct FrontFigure {
    title: String,
    /// Axis names with units, one per objective.
    axes: Vec<String>,
    /// `(objective values, feasible, on the front)` per design evaluated.
    designs: Vec<(Vec<f64>, bool, bool)>,
    chosen: Option<Vec<f64>>,
    written: Option<Vec<f64>>,
    note: String,
}

fn objective_values(r: &CodesignReport, d: &DesignRecord) -> Vec<f64> {
    r.objectives
        .iter()
        .map(|o| d.metrics.get(o.metric.name()).unwrap_or(f64::NAN))
        .collect()
}

impl FrontFigure {
    /// From a report.
    pub fn new(r: &CodesignReport) -> Self {
        let axes = r
            .objectives
            .iter()
            .map(|o| {
                let sense = if o.sense == pickarm_core::codesign::Sense::Max {
                    "max"
                } else {
                    "min"
                };
                format!("{} ({sense})", labelled(o.metric.name(), o.unit))
            })
            .collect();
        let designs = r
            .designs
            .iter()
            .map(|d| (objective_values(r, d), d.feasible, d.pareto && d.feasible))
            .collect();
        let note = format!(
            "{} designs evaluated ({} infeasible), {} on the front{}",
            r.evaluations,
            r.infeasible,
            r.pareto.iter().filter(|d| d.feasible).count(),
            r.hypervolume
                .map_or(String::new(), |hv| format!(", hypervolume {hv:.4}")),
        );
        Self {
            title: format!("{}: design front on {}", r.model, r.scenario),
            axes,
            designs,
            chosen: r.chosen_design().map(|d| objective_values(r, d)),
            written: r.base.feasible.then(|| objective_values(r, &r.base)),
            note,
        }
    }

    fn legend(&self) -> Vec<LegendEntry> {
        let mut e = vec![
            LegendEntry {
                key: LegendKey::Dot(FEASIBLE),
                label: "feasible design".into(),
            },
            LegendEntry {
                key: LegendKey::Cross(INFEASIBLE),
                label: "infeasible design (finite objectives)".into(),
            },
            LegendEntry {
                key: LegendKey::Dot(FRONT),
                label: "non-dominated (the front)".into(),
            },
        ];
        if self.chosen.is_some() {
            e.push(LegendEntry {
                key: LegendKey::Ring(CHOSEN),
                label: "chosen (knee)".into(),
            });
        }
        if self.written.is_some() {
            e.push(LegendEntry {
                key: LegendKey::Ring(WRITTEN),
                label: "as written".into(),
            });
        }
        e
    }
}

impl Plot for FrontFigure {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let body = crate::pick_plots::style::titled(area, &self.title, &self.note)?;
        let legend = self.legend();
        let (_, h) = body.dim_in_pixel();
        let (plot, key) = body.split_vertically(h - legend_height(legend.len(), 3));
        match self.axes.len() {
            1 => self.draw_single(&plot)?,
            2 => self.draw_scatter(&plot)?,
            _ => self.draw_parallel(&plot)?,
        }
        draw_legend(&key, &legend, 3)
    }
}

impl FrontFigure {
    fn finite(&self) -> impl Iterator<Item = &(Vec<f64>, bool, bool)> {
        self.designs
            .iter()
            .filter(|d| d.0.iter().all(|v| v.is_finite()))
    }

    fn draw_scatter<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let (x0, x1) = padded_range(self.finite().map(|d| d.0[0]));
        let (y0, y1) = padded_range(self.finite().map(|d| d.0[1]));
        let mut chart = ChartBuilder::on(area)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(plot_err)?;
        draw_mesh(
            &mut chart,
            ((x0, x1), (y0, y1)),
            (10, 8),
            (Some(self.axes[0].as_str()), self.axes[1].as_str()),
        )?;
        let at = |d: &Vec<f64>| (d[0], d[1]);
        chart
            .draw_series(
                self.finite()
                    .filter(|d| !d.1)
                    .map(|d| Cross::new(at(&d.0), 4, INFEASIBLE.stroke_width(1))),
            )
            .map_err(plot_err)?;
        chart
            .draw_series(
                self.finite()
                    .filter(|d| d.1 && !d.2)
                    .map(|d| Circle::new(at(&d.0), 3, FEASIBLE.mix(0.8).filled())),
            )
            .map_err(plot_err)?;
        let mut front: Vec<(f64, f64)> = self.finite().filter(|d| d.2).map(|d| at(&d.0)).collect();
        front.sort_by(|a, b| a.0.total_cmp(&b.0));
        draw_styled_line(
            &mut chart,
            &front,
            LineStyle {
                color: FRONT,
                dash: &[],
                width: 2,
            },
        )?;
        chart
            .draw_series(front.iter().map(|&p| Circle::new(p, 5, FRONT.filled())))
            .map_err(plot_err)?;
        for (point, color) in [(&self.written, WRITTEN), (&self.chosen, CHOSEN)] {
            if let Some(p) = point {
                chart
                    .draw_series(std::iter::once(Circle::new(
                        at(p),
                        9,
                        color.stroke_width(3),
                    )))
                    .map_err(plot_err)?;
            }
        }
        Ok(())
    }

    fn draw_single<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let points: Vec<(f64, f64, bool)> = self
            .designs
            .iter()
            .enumerate()
            .filter(|(_, d)| d.0[0].is_finite())
            .map(|(i, d)| (i as f64, d.0[0], d.1))
            .collect();
        let (x0, x1) = (0.0, (self.designs.len().max(2) - 1) as f64);
        let (y0, y1) = padded_range(points.iter().map(|p| p.1));
        let mut chart = ChartBuilder::on(area)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(70)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(plot_err)?;
        draw_mesh(
            &mut chart,
            ((x0, x1), (y0, y1)),
            (10, 8),
            (Some("design (evaluation order)"), self.axes[0].as_str()),
        )?;
        chart
            .draw_series(points.iter().map(|&(x, y, ok)| {
                Circle::new((x, y), 3, if ok { FEASIBLE } else { INFEASIBLE }.filled())
            }))
            .map_err(plot_err)?;
        if let Some(c) = &self.chosen {
            draw_styled_line(
                &mut chart,
                &[(x0, c[0]), (x1, c[0])],
                LineStyle {
                    color: CHOSEN,
                    dash: &[6.0, 4.0],
                    width: 2,
                },
            )?;
        }
        Ok(())
    }

    /// Parallel coordinates: each objective scaled to its range over the designs.
    fn draw_parallel<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let n = self.axes.len();
        let ranges: Vec<(f64, f64)> = (0..n)
            .map(|k| padded_range(self.finite().map(|d| d.0[k])))
            .collect();
        let mut chart = ChartBuilder::on(area)
            .margin(14)
            .x_label_area_size(44)
            .y_label_area_size(40)
            .build_cartesian_2d(-0.2..(n as f64 - 0.8), 0.0..1.0)
            .map_err(plot_err)?;
        let names = self.axes.clone();
        let xf = move |v: &f64| {
            let k = v.round();
            if (v - k).abs() < 1e-9 && k >= 0.0 && (k as usize) < names.len() {
                names[k as usize].clone()
            } else {
                String::new()
            }
        };
        let yf = |v: &f64| tick_label(*v, 1);
        chart
            .configure_mesh()
            .x_labels(n)
            .x_label_formatter(&xf)
            .y_label_formatter(&yf)
            .y_desc("scaled to the designs' range")
            .label_style(("sans-serif", 13))
            .light_line_style(WHITE)
            .draw()
            .map_err(plot_err)?;
        let line = |d: &Vec<f64>| -> Vec<(f64, f64)> {
            d.iter()
                .enumerate()
                .map(|(k, v)| {
                    let (lo, hi) = ranges[k];
                    (k as f64, if hi > lo { (v - lo) / (hi - lo) } else { 0.5 })
                })
                .collect()
        };
        for d in self.finite().filter(|d| !d.2) {
            let color = if d.1 { FEASIBLE } else { INFEASIBLE };
            chart
                .draw_series(std::iter::once(PathElement::new(
                    line(&d.0),
                    color.mix(0.35).stroke_width(1),
                )))
                .map_err(plot_err)?;
        }
        for d in self.finite().filter(|d| d.2) {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    line(&d.0),
                    FRONT.stroke_width(2),
                )))
                .map_err(plot_err)?;
        }
        if let Some(c) = &self.chosen {
            chart
                .draw_series(std::iter::once(PathElement::new(
                    line(c),
                    CHOSEN.stroke_width(3),
                )))
                .map_err(plot_err)?;
        }
        Ok(())
    }
}

/// How each variable relates to the first objective: one panel per variable, every
/// feasible design evaluated (grey) and the front (blue), the chosen design ringed.
#[derive(Debug, Clone, PartialEq)]
pub struct VariableEffects {
    title: String,
    objective: String,
    /// `(name with unit, values per design)`, designs in `designs` order.
    variables: Vec<(String, Vec<f64>)>,
    /// `(first objective, feasible, on the front)` per design.
    designs: Vec<(f64, bool, bool)>,
    chosen: Option<(Vec<f64>, f64)>,
}

impl VariableEffects {
    /// From a report (variables SI).
    pub fn new(r: &CodesignReport) -> Self {
        let first = r.objectives[0].metric.name();
        let variables = r
            .variables
            .iter()
            .map(|v| {
                let label = labelled(&v.name, v.unit);
                let values = r
                    .designs
                    .iter()
                    .map(|d| d.variables.get(&v.name).unwrap_or(f64::NAN))
                    .collect();
                (label, values)
            })
            .collect();
        let designs = r
            .designs
            .iter()
            .map(|d| {
                (
                    d.metrics.get(first).unwrap_or(f64::NAN),
                    d.feasible,
                    d.pareto && d.feasible,
                )
            })
            .collect();
        let chosen = r.chosen_design().map(|d| {
            (
                r.variables
                    .iter()
                    .map(|v| d.variables.get(&v.name).unwrap_or(f64::NAN))
                    .collect(),
                d.metrics.get(first).unwrap_or(f64::NAN),
            )
        });
        let o = &r.objectives[0];
        Self {
            title: format!("{}: each variable against {}", r.model, first),
            objective: labelled(first, o.unit),
            variables,
            designs,
            chosen,
        }
    }

    /// Width and height for panels in rows of three.
    pub fn size(&self) -> (u32, u32) {
        let rows = self.variables.len().div_ceil(3).max(1) as u32;
        (1050, 80 + 300 * rows)
    }
}

impl Plot for VariableEffects {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let note = "feasible designs grey, the front blue, the chosen design ringed";
        let body = crate::pick_plots::style::titled(area, &self.title, note)?;
        let n = self.variables.len();
        let rows = n.div_ceil(3).max(1);
        let panels = body.split_evenly((rows, 3));
        let (y0, y1) = padded_range(
            self.designs
                .iter()
                .filter(|d| d.1 && d.0.is_finite())
                .map(|d| d.0),
        );
        for (k, (label, values)) in self.variables.iter().enumerate() {
            let panel = &panels[k];
            let (x0, x1) = padded_range(values.iter().copied().filter(|v| v.is_finite()));
            let mut chart = ChartBuilder::on(panel)
                .margin(10)
                .x_label_area_size(40)
                .y_label_area_size(60)
                .build_cartesian_2d(x0..x1, y0..y1)
                .map_err(plot_err)?;
            draw_mesh(
                &mut chart,
                ((x0, x1), (y0, y1)),
                (5, 5),
                (Some(label.as_str()), self.objective.as_str()),
            )?;
            let points = |front: bool| {
                values
                    .iter()
                    .zip(&self.designs)
                    .filter(move |(x, d)| d.1 && d.2 == front && x.is_finite() && d.0.is_finite())
                    .map(|(x, d)| (*x, d.0))
            };
            chart
                .draw_series(points(false).map(|p| Circle::new(p, 2, FEASIBLE.mix(0.6).filled())))
                .map_err(plot_err)?;
            chart
                .draw_series(points(true).map(|p| Circle::new(p, 4, FRONT.filled())))
                .map_err(plot_err)?;
            if let Some((x, y)) = &self.chosen {
                chart
                    .draw_series(std::iter::once(Circle::new(
                        (x[k], *y),
                        8,
                        CHOSEN.stroke_width(2),
                    )))
                    .map_err(plot_err)?;
            }
        }
        Ok(())
    }
}
