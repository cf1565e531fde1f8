//! The objective over the two main design variables.
use plotters::coord::Shift;
use plotters::prelude::*;

use pickarm_core::design::ObjectiveMap;

use super::map_chart::{
    BAR, Chart2d, MARGIN, X_LABELS, Y_LABELS, ZONE, map_chart, ramp, with_title,
};
use crate::error::Result;
use crate::figure::colorbar::draw_colorbar;
use crate::figure::legend::{LegendEntry, LegendKey, draw_legend, legend_height};
use crate::figure::render::{Plot, SVG_UNITS_PER_PIXEL, plot_err, px, upx};

/// The objective over the two main design variables: feasible cells coloured by the
/// objective (colour bar beside, naming the objective and its unit), infeasible ones
/// grey, optimum and rounded design marked, the legend under the data.
pub struct ObjectiveFigure<'a> {
    /// Title.
    pub title: String,
    /// The map.
    pub map: &'a ObjectiveMap,
    /// Optimum `(x, y)`.
    pub optimum: (f64, f64),
    /// Rounded design `(x, y)`.
    pub rounded: Option<(f64, f64)>,
    /// Length unit symbol.
    pub unit: &'static str,
    /// Colour-bar label (`objective: paper's eq. 1 [{scale} mm²]`).
    pub value_label: String,
}

impl<'a> ObjectiveFigure<'a> {
    /// The figure of `report`, a run of `study`, in the model's length unit.
    pub fn for_study(
        study: &pickarm_core::design::Study,
        report: &'a pickarm_core::design::OptimizationReport,
        title: String,
    ) -> Self {
        let unit = study.base.display_units().length.symbol();
        let point = |x: &[f64]| (x[0], x.get(1).copied().unwrap_or(0.5));
        ObjectiveFigure {
            title,
            map: &report.map,
            optimum: point(&report.optimum.x),
            rounded: report.rounded.as_ref().map(|r| point(&r.x)),
            unit,
            value_label: objective_label(&study.objective, unit),
        }
    }
}

/// The colour-bar label of a study's objective: its terms and, when they share one,
/// their unit (`length_unit` is the model's).
pub fn objective_label(objective: &pickarm_core::design::Objective, length_unit: &str) -> String {
    use pickarm_core::design::ObjectiveTerm;
    let power = |t: ObjectiveTerm| match t {
        ObjectiveTerm::Paper | ObjectiveTerm::Area => "²",
        ObjectiveTerm::Volume => "³",
        ObjectiveTerm::Reach => "",
    };
    let name = |t: ObjectiveTerm| match t {
        ObjectiveTerm::Paper => "paper's eq. 1",
        ObjectiveTerm::Area => "section area",
        ObjectiveTerm::Volume => "volume",
        ObjectiveTerm::Reach => "reach",
    };
    match objective.terms.as_slice() {
        [(t, w)] if *w == 1.0 => format!(
            "objective: {} [{{scale}} {length_unit}{}]",
            name(*t),
            power(*t)
        ),
        terms => {
            let units: Vec<&str> = terms.iter().map(|(t, _)| power(*t)).collect();
            let sum = terms
                .iter()
                .map(|(t, w)| format!("{w}·{}", t.name()))
                .collect::<Vec<_>>()
                .join(" + ");
            if units.windows(2).all(|u| u[0] == u[1]) && !units.is_empty() {
                format!("objective {sum} [{{scale}} {length_unit}{}]", units[0])
            } else {
                format!("objective {sum} (mixed units)")
            }
        }
    }
}

impl ObjectiveFigure<'_> {
    /// A figure size `width` pixels wide whose plotting area has the map's aspect
    /// (height between half and 1.4 times the width).
    pub fn size_for_width(&self, width: u32) -> (u32, u32) {
        let m = self.map;
        let span = |v: &[f64]| {
            if v.len() > 1 {
                (v[v.len() - 1] - v[0]) * v.len() as f64 / (v.len() - 1) as f64
            } else {
                1.0
            }
        };
        let ratio = if m.ys.is_empty() {
            0.5
        } else {
            (span(&m.ys) / span(&m.xs)).clamp(0.33, 3.0)
        };
        let plot_w = (width as f64 - BAR - MARGIN.1 - MARGIN.2 - Y_LABELS).max(50.0);
        let chrome = 34.0 + (2.0 * 22.0 + 8.0) + MARGIN.0 + MARGIN.3 + X_LABELS;
        let h = (plot_w * ratio + chrome).clamp(0.5 * width as f64, 1.4 * width as f64);
        (width, h.round() as u32)
    }
}

impl Plot for ObjectiveFigure<'_> {
    fn units_per_pixel(&self) -> u32 {
        SVG_UNITS_PER_PIXEL
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        draw_objective(self, area)
    }
}

/// Grey of the infeasible cells.
const INFEASIBLE: RGBColor = RGBColor(200, 200, 200);

/// The cells of an objective map: their half sizes and the data ranges they cover (a
/// map over one variable is one row over `0..1`).
struct MapCells {
    half: (f64, f64),
    xs: (f64, f64),
    ys: (f64, f64),
}

impl MapCells {
    fn of(m: &ObjectiveMap) -> Self {
        let (nx, ny) = (m.xs.len(), m.ys.len().max(1));
        let half = |v: &[f64]| {
            if v.len() > 1 {
                0.5 * (v[1] - v[0])
            } else {
                0.5
            }
        };
        let (hx, hy) = (half(&m.xs), if m.ys.is_empty() { 0.5 } else { half(&m.ys) });
        let xs = (m.xs[0] - hx, m.xs[nx - 1] + hx);
        let ys = if m.ys.is_empty() {
            (0.0, 1.0)
        } else {
            (m.ys[0] - hy, m.ys[ny - 1] + hy)
        };
        Self {
            half: (hx, hy),
            xs,
            ys,
        }
    }
}

fn draw_objective<DB: DrawingBackend>(
    fig: &ObjectiveFigure,
    area: &DrawingArea<DB, Shift>,
) -> Result<()> {
    let m = fig.map;
    if m.xs.is_empty() {
        return Ok(());
    }
    let cells = MapCells::of(m);
    let ((x0, x1), (y0, y1)) = (cells.xs, cells.ys);
    let body = with_title(area, &fig.title)?;
    let entries = objective_legend(fig);
    let (bw, bh) = body.dim_in_pixel();
    let (main, legend) = body.split_vertically(bh.saturating_sub(legend_height(entries.len(), 2)));
    let (plot_cell, bar) = main.split_horizontally(bw.saturating_sub(upx(BAR)));
    // Both axes are lengths in the same unit: equal aspect, unless the ranges differ so
    // much that the map would be a sliver.
    let ratio = (x1 - x0) / (y1 - y0);
    let equal = !m.ys.is_empty() && (0.33..=3.0).contains(&ratio);
    let mut chart = map_chart(
        &plot_cell,
        (x0, x1),
        (y0, y1),
        equal,
        &format!("{} [{}]", m.x_name, fig.unit),
        &m.y_name
            .as_ref()
            .map_or("-".to_string(), |n| format!("{n} [{}]", fig.unit)),
    )?;
    let (lo, hi) = feasible_range(m);
    draw_objective_cells(&mut chart, m, &cells, (lo, hi))?;
    draw_design_marks(&mut chart, fig)?;
    draw_colorbar(
        &bar,
        (lo, if hi > lo { hi } else { lo + 1.0 }),
        &ramp,
        &fig.value_label,
        (upx(MARGIN.0), upx(MARGIN.3 + X_LABELS)),
    )?;
    let (lw, _) = legend.dim_in_pixel();
    let (_, legend) = legend.split_horizontally(upx(MARGIN.2 + Y_LABELS).min(lw / 4));
    draw_legend(&legend, &entries, 2)
}

/// Infeasible cells, the optimum and (if any) the rounded design.
fn objective_legend(fig: &ObjectiveFigure) -> Vec<LegendEntry> {
    let mut entries = vec![
        LegendEntry {
            key: LegendKey::Fill(INFEASIBLE, 1.0),
            label: "infeasible (coverage below the requirement)".into(),
        },
        LegendEntry {
            key: LegendKey::Dot(ZONE),
            label: "optimum".into(),
        },
    ];
    if fig.rounded.is_some() {
        entries.push(LegendEntry {
            key: LegendKey::Ring(BLACK),
            label: "rounded design".into(),
        });
    }
    entries
}

/// The objective's range over the feasible cells (`0..1` when none is feasible): the
/// colour ramp's ends.
fn feasible_range(m: &ObjectiveMap) -> (f64, f64) {
    let feasible: Vec<f64> = m
        .values
        .iter()
        .filter(|e| e.feasible)
        .map(|e| e.objective)
        .collect();
    let (lo, hi) = feasible
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &v| {
            (a.min(v), b.max(v))
        });
    if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) }
}

/// One rectangle per map cell: feasible ones coloured by the objective over `lo..hi`,
/// the others grey.
fn draw_objective_cells<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart2d<'a, DB>,
    m: &ObjectiveMap,
    cells: &MapCells,
    (lo, hi): (f64, f64),
) -> Result<()> {
    let nx = m.xs.len();
    let (hx, hy) = cells.half;
    chart
        .draw_series(m.values.iter().enumerate().map(|(i, e)| {
            let (ix, iy) = (i % nx, i / nx);
            let (cx, cy) = (m.xs[ix], if m.ys.is_empty() { 0.5 } else { m.ys[iy] });
            let color = if e.feasible {
                ramp(if hi > lo {
                    (e.objective - lo) / (hi - lo)
                } else {
                    0.0
                })
            } else {
                INFEASIBLE
            };
            Rectangle::new([(cx - hx, cy - hy), (cx + hx, cy + hy)], color.filled())
        }))
        .map_err(plot_err)?;
    Ok(())
}

/// The optimum (a red disc on a white halo) and the rounded design (a black ring on a
/// white halo).
fn draw_design_marks<'a, DB: DrawingBackend + 'a>(
    chart: &mut Chart2d<'a, DB>,
    fig: &ObjectiveFigure,
) -> Result<()> {
    chart
        .draw_series(std::iter::once(Circle::new(
            fig.optimum,
            px(7.0),
            WHITE.stroke_width(upx(5.0)),
        )))
        .map_err(plot_err)?;
    chart
        .draw_series(std::iter::once(Circle::new(
            fig.optimum,
            px(6.0),
            ZONE.filled(),
        )))
        .map_err(plot_err)?;
    if let Some(r) = fig.rounded {
        chart
            .draw_series(std::iter::once(Circle::new(
                r,
                px(8.0),
                WHITE.stroke_width(upx(4.0)),
            )))
            .map_err(plot_err)?;
        chart
            .draw_series(std::iter::once(Circle::new(
                r,
                px(8.0),
                BLACK.stroke_width(upx(2.0)),
            )))
            .map_err(plot_err)?;
    }
    Ok(())
}
