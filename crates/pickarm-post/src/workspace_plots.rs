//! Workspace and design figures: the computed Fig. 1 (section with the required zone),
//! the manipulability heat map, the objective over two design variables; point-cloud
//! exports.
use crate::error::Result;
use nalgebra::Vector3;
use pickarm_core::design::ObjectiveMap;
use pickarm_core::workspace::{DexterityMap, OccupancyGrid};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::{Plot, plot_err};

/// Horizontal runs of cells `(r0, r1, z0, z1, value)` of a grid, in display units.
/// Fills the occupied cells of `grid` (scaled by `s`) in one colour, with a legend entry.
fn draw_occupied<'a, DB: DrawingBackend + 'a>(
    chart: &mut ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>,
    grid: &OccupancyGrid,
    s: f64,
    color: RGBColor,
    label: &str,
) -> Result<()> {
    let cells = runs(grid, s, |ir, iz| grid.get(ir, iz).then_some(0.0));
    chart
        .draw_series(
            cells
                .iter()
                .map(|&(a, b, c, e, _)| Rectangle::new([(a, c), (b, e)], color.filled())),
        )
        .map_err(plot_err)?
        .label(label)
        .legend(move |(x, y)| Rectangle::new([(x, y - 5), (x + 16, y + 5)], color.filled()));
    Ok(())
}

fn runs(
    grid: &OccupancyGrid,
    scale: f64,
    value: impl Fn(usize, usize) -> Option<f64>,
) -> Vec<(f64, f64, f64, f64, f64)> {
    let mut out = Vec::new();
    for iz in 0..grid.z.cells {
        let (z0, z1) = (
            grid.z.min + grid.z.cell * iz as f64,
            grid.z.min + grid.z.cell * (iz + 1) as f64,
        );
        let mut ir = 0;
        while ir < grid.r.cells {
            match value(ir, iz) {
                None => ir += 1,
                Some(v) => {
                    let start = ir;
                    while ir + 1 < grid.r.cells && value(ir + 1, iz) == Some(v) {
                        ir += 1;
                    }
                    let r0 = grid.r.min + grid.r.cell * start as f64;
                    let r1 = grid.r.min + grid.r.cell * (ir + 1) as f64;
                    out.push((r0 * scale, r1 * scale, z0 * scale, z1 * scale, v));
                    ir += 1;
                }
            }
        }
    }
    out
}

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

/// The section rectangle of a zone, `[r_min, r_max, z_min, z_max]` (m), to draw over a
/// section figure; `None` for zones that are not a section rectangle.
pub fn zone_rectangle(zone: &pickarm_core::workspace::Zone) -> Option<[f64; 4]> {
    match zone.shape {
        pickarm_core::workspace::ZoneShape::Rectangle { r, z } => Some([r[0], r[1], z[0], z[1]]),
        _ => None,
    }
}

/// The two workspace figures of a model: the reachable cross-section with the required
/// zone (the paper's Fig. 1, computed), and the manipulability heat map.
pub fn section_figures<'a>(
    model: &pickarm_core::model::Model,
    section: &'a OccupancyGrid,
    dexterity: &'a DexterityMap,
    zone: Option<&pickarm_core::workspace::Zone>,
) -> (SectionFigure<'a>, SectionFigure<'a>) {
    let u = model.display_units().length;
    let fig = SectionFigure {
        title: format!(
            "{}: workspace cross-section through the waist axis",
            model.name()
        ),
        section,
        dexterity: Some(dexterity),
        zone: zone.and_then(zone_rectangle),
        unit: (u.from_si(), u.symbol()),
        heat: false,
    };
    let heat = SectionFigure {
        title: format!(
            "{}: manipulability with the required approach (max {:.3e} m^3)",
            model.name(),
            dexterity.max_manipulability()
        ),
        heat: true,
        ..fig.clone()
    };
    (fig, heat)
}

/// The section figure: reachable cells, cells reachable with the required approach,
/// the boundary, and the required zone rectangle.
#[derive(Clone)]
pub struct SectionFigure<'a> {
    /// Title.
    pub title: String,
    /// Section map.
    pub section: &'a OccupancyGrid,
    /// Dexterity map (approach-reachable cells), if computed.
    pub dexterity: Option<&'a DexterityMap>,
    /// Required zone rectangle `[r0, r1, z0, z1]` (m), if any.
    pub zone: Option<[f64; 4]>,
    /// Display units per metre and unit symbol.
    pub unit: (f64, &'static str),
    /// Colour cells by manipulability instead (heat map).
    pub heat: bool,
}

impl Plot for SectionFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let (s, sym) = self.unit;
        let g = self.section;
        let (r0, r1) = (g.r.min * s, g.r.max() * s);
        let (z0, z1) = (g.z.min * s, g.z.max() * s);
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(r0..r1, z0..z1)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc(format!("r, distance from the waist axis ({sym})"))
            .y_desc(format!("z, height ({sym})"))
            .draw()
            .map_err(plot_err)?;
        if self.heat {
            if let Some(d) = self.dexterity {
                let max = d.max_manipulability().max(1e-300);
                let nr = d.approach.r.cells;
                let levels = 32.0;
                let cells = runs(&d.approach, s, |ir, iz| {
                    d.approach
                        .get(ir, iz)
                        .then(|| (d.manipulability[iz * nr + ir] / max * levels).round() / levels)
                });
                chart
                    .draw_series(
                        cells.iter().map(|&(a, b, c, e, v)| {
                            Rectangle::new([(a, c), (b, e)], ramp(v).filled())
                        }),
                    )
                    .map_err(plot_err)?;
            }
        } else {
            draw_occupied(
                &mut chart,
                g,
                s,
                RGBColor(190, 215, 240),
                "reachable (any approach)",
            )?;
            if let Some(d) = self.dexterity {
                let label = "reachable with the required approach";
                draw_occupied(&mut chart, &d.approach, s, RGBColor(70, 130, 180), label)?;
            }
            let boundary = g.boundary_cells();
            let (dr, dz) = (g.r.cell * s, g.z.cell * s);
            chart
                .draw_series(boundary.iter().map(|&(ir, iz)| {
                    let (a, c) = (g.r.min * s + dr * ir as f64, g.z.min * s + dz * iz as f64);
                    Rectangle::new([(a, c), (a + dr, c + dz)], BLACK.filled())
                }))
                .map_err(plot_err)?;
        }
        if let Some([a, b, c, e]) = self.zone {
            let pts = vec![
                (a * s, c * s),
                (b * s, c * s),
                (b * s, e * s),
                (a * s, e * s),
                (a * s, c * s),
            ];
            chart
                .draw_series(std::iter::once(PathElement::new(pts, RED.stroke_width(3))))
                .map_err(plot_err)?
                .label("required zone")
                .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], RED.stroke_width(3)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(plot_err)?;
        Ok(())
    }
}

/// The objective over the two main design variables: feasible cells coloured by the
/// objective, infeasible ones grey, optimum and rounded design marked.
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
}

impl Plot for ObjectiveFigure<'_> {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let m = self.map;
        let (nx, ny) = (m.xs.len(), m.ys.len().max(1));
        let half = |v: &[f64]| {
            if v.len() > 1 {
                0.5 * (v[1] - v[0])
            } else {
                0.5
            }
        };
        let (hx, hy) = (half(&m.xs), if m.ys.is_empty() { 0.5 } else { half(&m.ys) });
        let (x0, x1) = (m.xs[0] - hx, m.xs[nx - 1] + hx);
        let (y0, y1) = if m.ys.is_empty() {
            (0.0, 1.0)
        } else {
            (m.ys[0] - hy, m.ys[ny - 1] + hy)
        };
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(60)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc(format!("{} ({})", m.x_name, self.unit))
            .y_desc(
                m.y_name
                    .as_ref()
                    .map_or("-".to_string(), |n| format!("{n} ({})", self.unit)),
            )
            .draw()
            .map_err(plot_err)?;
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
                    RGBColor(200, 200, 200)
                };
                Rectangle::new([(cx - hx, cy - hy), (cx + hx, cy + hy)], color.filled())
            }))
            .map_err(plot_err)?;
        chart
            .draw_series(std::iter::once(Rectangle::new(
                [(x0, y0), (x0, y0)],
                RGBColor(200, 200, 200).filled(),
            )))
            .map_err(plot_err)?
            .label("infeasible (coverage below the requirement)")
            .legend(|(x, y)| {
                Rectangle::new(
                    [(x, y - 5), (x + 16, y + 5)],
                    RGBColor(200, 200, 200).filled(),
                )
            });
        chart
            .draw_series(std::iter::once(Cross::new(
                self.optimum,
                9,
                RED.stroke_width(3),
            )))
            .map_err(plot_err)?
            .label("optimum")
            .legend(|(x, y)| Cross::new((x + 8, y), 6, RED.stroke_width(3)));
        if let Some(r) = self.rounded {
            chart
                .draw_series(std::iter::once(Circle::new(r, 8, WHITE.stroke_width(3))))
                .map_err(plot_err)?
                .label("rounded design")
                .legend(|(x, y)| Circle::new((x + 8, y), 6, BLACK.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(plot_err)?;
        Ok(())
    }
}

/// A point cloud as CSV (`x,y,z` in the given scale).
pub fn cloud_csv(points: &[Vector3<f64>], scale: f64) -> Vec<u8> {
    let mut s = String::from("x,y,z\n");
    for p in points {
        s.push_str(&format!(
            "{:.4},{:.4},{:.4}\n",
            p.x * scale,
            p.y * scale,
            p.z * scale
        ));
    }
    s.into_bytes()
}

/// A point cloud as ASCII PLY.
pub fn cloud_ply(points: &[Vector3<f64>], scale: f64) -> Vec<u8> {
    let mut s = format!(
        "ply\nformat ascii 1.0\ncomment pickarm workspace point cloud (gripper centres)\nelement vertex {}\nproperty float x\nproperty float y\nproperty float z\nend_header\n",
        points.len()
    );
    for p in points {
        s.push_str(&format!(
            "{:.4} {:.4} {:.4}\n",
            p.x * scale,
            p.y * scale,
            p.z * scale
        ));
    }
    s.into_bytes()
}

/// One line on a part of a zone that is not covered: the reason, the number of check
/// points and their extent (`r`/`z` for a section rectangle, else `x`/`y`/`z`), in the
/// model's length unit (`ls` units per metre).
pub fn uncovered_text(
    u: &pickarm_core::workspace::UncoveredPart,
    rectangle: bool,
    ls: f64,
    lsym: &str,
) -> String {
    let prec = length_decimals(ls);
    let range = if rectangle {
        format!(
            "r {:.prec$}..{:.prec$}, z {:.prec$}..{:.prec$} {lsym}",
            u.min.x * ls,
            u.max.x * ls,
            u.min.y * ls,
            u.max.y * ls
        )
    } else {
        format!(
            "x {:.prec$}..{:.prec$}, y {:.prec$}..{:.prec$}, z {:.prec$}..{:.prec$} {lsym}",
            u.min.x * ls,
            u.max.x * ls,
            u.min.y * ls,
            u.max.y * ls,
            u.min.z * ls,
            u.max.z * ls
        )
    };
    format!(
        "unreachable ({}): {} points, {range}",
        u.reason.name(),
        u.count
    )
}

/// Decimals that show lengths to 0.1 mm in a unit of `ls` units per metre (1 for mm,
/// 4 for m).
pub fn length_decimals(ls: f64) -> usize {
    (4.0 - ls.log10()).round().clamp(0.0, 6.0) as usize
}
