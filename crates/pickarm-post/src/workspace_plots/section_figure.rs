//! The workspace cross-section (the paper's Fig. 1) with the required zone, and the
//! manipulability map.
use plotters::coord::Shift;
use plotters::prelude::*;

use pickarm_core::workspace::{DexterityMap, OccupancyGrid, SectionFrame, SectionKind};

use super::map_chart::{
    BAR, Chart2d, MARGIN, X_LABELS, Y_LABELS, ZONE, map_chart, ramp, rgb, with_title,
};
use super::zone_marks::{FruitMark, ZoneMarks};
use crate::error::Result;
use crate::figure::colorbar::draw_colorbar;
use crate::figure::legend::{LegendEntry, LegendKey, draw_legend, legend_height};
use crate::figure::lines::{LineStyle, draw_styled_line};
use crate::figure::render::{Plot, SVG_UNITS_PER_PIXEL, plot_err, px, upx};
use crate::grid_runs::runs;

/// The two workspace figures of a model: the reachable cross-section with the required
/// zone, and the manipulability map with its colour bar.
pub fn section_figures<'a>(
    model: &pickarm_core::model::Model,
    section: &'a OccupancyGrid,
    dexterity: &'a DexterityMap,
    zone: Option<&pickarm_core::workspace::Zone>,
    fruit_color: Option<[u8; 3]>,
) -> (SectionFigure<'a>, SectionFigure<'a>) {
    let u = model.display_units().length;
    let frame = SectionFrame::of_model(model);
    let all_revolute = model
        .joints()
        .iter()
        .all(|j| j.kind() == pickarm_core::model::JointKind::Revolute);
    let through = match frame.kind {
        SectionKind::Revolved => "through the waist axis",
        SectionKind::Planar => "in the arm's plane",
    };
    let fig = SectionFigure {
        title: format!("{}: workspace cross-section {through}", model.name()),
        section,
        dexterity: Some(dexterity),
        zone: zone.map(|z| ZoneMarks::of(z, &frame)).unwrap_or_default(),
        fruits: Vec::new(),
        fruit_color: rgb(fruit_color.unwrap_or(pickarm_core::pick::Crop::Generic.color())),
        kind: frame.kind,
        unit: (u.from_si(), u.symbol()),
        heat: false,
        manipulability_in_length_cubed: all_revolute,
    };
    let heat = SectionFigure {
        title: format!(
            "{}: manipulability where the required approach is reachable",
            model.name()
        ),
        heat: true,
        ..fig.clone()
    };
    (fig, heat)
}

/// The section figure: reachable cells, cells reachable with the required approach,
/// the boundary, and the required zone; or (`heat`) the manipulability map. Equal
/// aspect (a unit is as long across as up), legend under the data, colour bar beside.
#[derive(Clone)]
pub struct SectionFigure<'a> {
    /// Title.
    pub title: String,
    /// Section map.
    pub section: &'a OccupancyGrid,
    /// Dexterity map (approach-reachable cells), if computed.
    pub dexterity: Option<&'a DexterityMap>,
    /// The required zone's marks.
    pub zone: ZoneMarks,
    /// Fruit of a picking run (picked and not), if any.
    pub fruits: Vec<FruitMark>,
    /// The colour of reached and picked fruit: the scenario's crop colour when the zone
    /// is a scenario's fruit, else the generic crop's (a zone file names no crop).
    pub fruit_color: RGBColor,
    /// Revolved (r from the waist axis, r >= 0) or planar section.
    pub kind: SectionKind,
    /// Display units per metre and unit symbol.
    pub unit: (f64, &'static str),
    /// Colour cells by manipulability instead (heat map).
    pub heat: bool,
    /// Manipulability is in length^3 (all joints revolute); otherwise it is shown
    /// relative to its maximum.
    pub manipulability_in_length_cubed: bool,
}

const REACHABLE: RGBColor = RGBColor(190, 215, 240);
const APPROACH: RGBColor = RGBColor(70, 130, 180);
/// A fruit reached or picked: a filled disc in the fruit colour
/// ([`SectionFigure::fruit_color`]); not reached or not picked: a dark grey cross. The
/// same language as the picking maps, the time lapse and the 3-D view.
const NOT_REACHED: RGBColor = rgb(pickarm_core::pick::NOT_REACHED_COLOR);

fn rect_path(a: f64, b: f64, c: f64, e: f64) -> Vec<(f64, f64)> {
    vec![(a, c), (b, c), (b, e), (a, e), (a, c)]
}

fn grow(range: &mut (f64, f64), v: f64) {
    if v.is_finite() {
        range.0 = range.0.min(v);
        range.1 = range.1.max(v);
    }
}

impl SectionFigure<'_> {
    /// The data extent in display units: the occupied cells, the zone and the fruit,
    /// padded (and the waist axis, r = 0, for a revolved section).
    fn extent(&self) -> ((f64, f64), (f64, f64)) {
        let (s, _) = self.unit;
        let g = self.section;
        let mut xs = (f64::INFINITY, f64::NEG_INFINITY);
        let mut ys = xs;
        for iz in 0..g.z.cells {
            for ir in 0..g.r.cells {
                if g.get(ir, iz) {
                    grow(&mut xs, (g.r.min + g.r.cell * ir as f64) * s);
                    grow(&mut xs, (g.r.min + g.r.cell * (ir + 1) as f64) * s);
                    grow(&mut ys, (g.z.min + g.z.cell * iz as f64) * s);
                    grow(&mut ys, (g.z.min + g.z.cell * (iz + 1) as f64) * s);
                }
            }
        }
        for [a, b, c, e] in self.zone.rectangle.iter().chain(&self.zone.swept_box) {
            for (x, y) in [(a, c), (b, e)] {
                grow(&mut xs, x * s);
                grow(&mut ys, y * s);
            }
        }
        for &(r, z) in &self.zone.points {
            grow(&mut xs, r * s);
            grow(&mut ys, z * s);
        }
        for f in &self.fruits {
            grow(&mut xs, f.r * s);
            grow(&mut ys, f.z * s);
        }
        if !xs.0.is_finite() {
            xs = (g.r.min * s, g.r.max() * s);
            ys = (g.z.min * s, g.z.max() * s);
        }
        if self.kind == SectionKind::Revolved {
            xs.0 = xs.0.min(0.0); // show the waist axis
        }
        let pad = 0.04 * (xs.1 - xs.0).max(ys.1 - ys.0).max(1e-9);
        let (xs, ys) = ((xs.0 - pad, xs.1 + pad), (ys.0 - pad, ys.1 + pad));
        (xs, ys)
    }

    /// A figure size `width` pixels wide whose plotting area has the data's aspect
    /// (height between half and 1.4 times the width).
    pub fn size_for_width(&self, width: u32) -> (u32, u32) {
        let ((x0, x1), (y0, y1)) = self.extent();
        let bar = if self.heat { BAR } else { 0.0 };
        let plot_w = (width as f64 - bar - MARGIN.1 - MARGIN.2 - Y_LABELS).max(50.0);
        let plot_h = plot_w * (y1 - y0) / (x1 - x0).max(1e-12);
        let entries = 2
            + usize::from(self.dexterity.is_some() && !self.heat)
            + usize::from(self.zone.rectangle.is_some())
            + usize::from(self.zone.swept_box.is_some())
            + usize::from(!self.zone.points.is_empty())
            + usize::from(!self.zone.missed.is_empty());
        let chrome =
            34.0 + (entries.div_ceil(2) as f64 * 22.0 + 8.0) + MARGIN.0 + MARGIN.3 + X_LABELS;
        let h = (plot_h + chrome).clamp(0.5 * width as f64, 1.4 * width as f64);
        (width, h.round() as u32)
    }
}

impl Plot for SectionFigure<'_> {
    fn units_per_pixel(&self) -> u32 {
        SVG_UNITS_PER_PIXEL
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let sym = self.unit.1;
        let body = with_title(area, &self.title)?;
        // Legend entries first: they decide the legend's height.
        let entries = self.legend_entries();
        let columns = 2;
        let (bw, bh) = body.dim_in_pixel();
        let (main, legend) =
            body.split_vertically(bh.saturating_sub(legend_height(entries.len(), columns)));
        let (plot_cell, bar_cell) = if self.heat {
            let (a, b) = main.split_horizontally(bw.saturating_sub(upx(BAR)));
            (a, Some(b))
        } else {
            (main, None)
        };
        let (xs, ys) = self.extent();
        let x_desc = match self.kind {
            SectionKind::Revolved => format!("r, distance from the waist axis [{sym}]"),
            SectionKind::Planar => format!("r, along the section plane [{sym}]"),
        };
        let mut chart = map_chart(
            &plot_cell,
            xs,
            ys,
            true,
            &x_desc,
            &format!("z, height [{sym}]"),
        )?;
        let max = self
            .dexterity
            .map_or(0.0, |d| d.max_manipulability())
            .max(1e-300);
        if self.heat {
            if let Some(d) = self.dexterity {
                self.draw_manipulability_cells(&mut chart, d, max)?;
            }
        } else {
            self.draw_reachable_cells(&mut chart)?;
        }
        self.draw_zone(&mut chart)?;
        self.draw_fruits(&mut chart)?;
        if let Some(bar) = bar_cell {
            self.draw_manipulability_bar(&bar, max)?;
        }
        let (lw, _) = legend.dim_in_pixel();
        let (_, legend) = legend.split_horizontally(upx(MARGIN.2 + Y_LABELS).min(lw / 4));
        draw_legend(&legend, &entries, columns)
    }
}

impl SectionFigure<'_> {
    /// The legend: the cell colours of the figure's kind, then the zone's and the
    /// fruit's marks that the figure draws.
    fn legend_entries(&self) -> Vec<LegendEntry> {
        let mut entries = Vec::new();
        if !self.heat {
            entries.push(LegendEntry {
                key: LegendKey::Fill(REACHABLE, 1.0),
                label: "reachable (any approach)".into(),
            });
            if self.dexterity.is_some() {
                entries.push(LegendEntry {
                    key: LegendKey::Fill(APPROACH, 1.0),
                    label: "reachable with the required approach".into(),
                });
            }
            entries.push(LegendEntry {
                key: LegendKey::Fill(BLACK, 1.0),
                label: "boundary of the reachable section".into(),
            });
        } else {
            entries.push(LegendEntry {
                key: LegendKey::Fill(RGBColor(235, 235, 235), 1.0),
                label: "reachable, but not with the required approach".into(),
            });
        }
        if self.zone.rectangle.is_some() {
            entries.push(LegendEntry {
                key: LegendKey::Outline(ZONE, 3, &[]),
                label: "required zone".into(),
            });
        }
        if self.zone.swept_box.is_some() {
            entries.push(LegendEntry {
                key: LegendKey::Outline(ZONE, 2, &[8.0, 4.0]),
                label: "required zone (box, swept into the section)".into(),
            });
        }
        if self.zone.points.len() > self.zone.missed.len() {
            entries.push(LegendEntry {
                key: LegendKey::Dot(self.fruit_color),
                label: "required fruit, reached with the approach".into(),
            });
        }
        if !self.zone.missed.is_empty() {
            entries.push(LegendEntry {
                key: LegendKey::Cross(NOT_REACHED),
                label: "required fruit, not reached with the approach".into(),
            });
        }
        if self.fruits.iter().any(|f| f.picked) {
            entries.push(LegendEntry {
                key: LegendKey::Dot(self.fruit_color),
                label: "picked fruit".into(),
            });
        }
        if self.fruits.iter().any(|f| !f.picked) {
            entries.push(LegendEntry {
                key: LegendKey::Cross(NOT_REACHED),
                label: "fruit not picked".into(),
            });
        }
        entries
    }

    /// The heat map: grey where reachable but not with the approach, else coloured by
    /// manipulability over its maximum `max` (in 64 levels, so equal cells merge into runs).
    fn draw_manipulability_cells<'a, DB: DrawingBackend + 'a>(
        &self,
        chart: &mut Chart2d<'a, DB>,
        d: &DexterityMap,
        max: f64,
    ) -> Result<()> {
        let (s, g) = (self.unit.0, self.section);
        let cells = runs(g, s, |ir, iz| g.get(ir, iz).then_some(0.0));
        chart
            .draw_series(cells.iter().map(|&(a, b, c, e, _)| {
                Rectangle::new([(a, c), (b, e)], RGBColor(235, 235, 235).filled())
            }))
            .map_err(plot_err)?;
        let nr = d.approach.r.cells;
        let levels = 64.0;
        let cells = runs(&d.approach, s, |ir, iz| {
            d.approach
                .get(ir, iz)
                .then(|| (d.manipulability[iz * nr + ir] / max * levels).round() / levels)
        });
        chart
            .draw_series(
                cells
                    .iter()
                    .map(|&(a, b, c, e, v)| Rectangle::new([(a, c), (b, e)], ramp(v).filled())),
            )
            .map_err(plot_err)?;
        Ok(())
    }

    /// The reachable cells, those reachable with the required approach over them, and
    /// the boundary cells in black.
    fn draw_reachable_cells<'a, DB: DrawingBackend + 'a>(
        &self,
        chart: &mut Chart2d<'a, DB>,
    ) -> Result<()> {
        let (s, g) = (self.unit.0, self.section);
        let cells = runs(g, s, |ir, iz| g.get(ir, iz).then_some(0.0));
        chart
            .draw_series(
                cells
                    .iter()
                    .map(|&(a, b, c, e, _)| Rectangle::new([(a, c), (b, e)], REACHABLE.filled())),
            )
            .map_err(plot_err)?;
        if let Some(d) = self.dexterity {
            let cells = runs(&d.approach, s, |ir, iz| {
                d.approach.get(ir, iz).then_some(0.0)
            });
            chart
                .draw_series(
                    cells.iter().map(|&(a, b, c, e, _)| {
                        Rectangle::new([(a, c), (b, e)], APPROACH.filled())
                    }),
                )
                .map_err(plot_err)?;
        }
        let boundary = g.boundary_cells();
        let (dr, dz) = (g.r.cell * s, g.z.cell * s);
        chart
            .draw_series(boundary.iter().map(|&(ir, iz)| {
                let (a, c) = (g.r.min * s + dr * ir as f64, g.z.min * s + dz * iz as f64);
                Rectangle::new([(a, c), (a + dr, c + dz)], BLACK.filled())
            }))
            .map_err(plot_err)?;
        Ok(())
    }

    /// The required zone: its rectangle, its swept box, its listed points (reached ones
    /// as discs, missed ones as crosses).
    fn draw_zone<'a, DB: DrawingBackend + 'a>(&self, chart: &mut Chart2d<'a, DB>) -> Result<()> {
        let s = self.unit.0;
        if let Some([a, b, c, e]) = self.zone.rectangle {
            draw_styled_line(
                chart,
                &rect_path(a * s, b * s, c * s, e * s),
                LineStyle {
                    color: ZONE,
                    dash: &[],
                    width: 3,
                },
            )?;
        }
        if let Some([a, b, c, e]) = self.zone.swept_box {
            draw_styled_line(
                chart,
                &rect_path(a * s, b * s, c * s, e * s),
                LineStyle {
                    color: ZONE,
                    dash: &[8.0, 4.0],
                    width: 2,
                },
            )?;
        }
        chart
            .draw_series(
                self.zone
                    .points
                    .iter()
                    .filter(|p| !self.zone.missed.contains(p))
                    .map(|&(r, z)| Circle::new((r * s, z * s), px(4.0), self.fruit_color.filled())),
            )
            .map_err(plot_err)?;
        chart
            .draw_series(self.zone.missed.iter().map(|&(r, z)| {
                Cross::new((r * s, z * s), px(4.0), NOT_REACHED.stroke_width(upx(2.0)))
            }))
            .map_err(plot_err)?;
        Ok(())
    }

    /// The picking run's fruit: picked ones as discs, the others as crosses.
    fn draw_fruits<'a, DB: DrawingBackend + 'a>(&self, chart: &mut Chart2d<'a, DB>) -> Result<()> {
        let s = self.unit.0;
        chart
            .draw_series(
                self.fruits
                    .iter()
                    .filter(|f| f.picked)
                    .map(|f| Circle::new((f.r * s, f.z * s), px(5.0), self.fruit_color.filled())),
            )
            .map_err(plot_err)?;
        chart
            .draw_series(self.fruits.iter().filter(|f| !f.picked).map(|f| {
                Cross::new(
                    (f.r * s, f.z * s),
                    px(5.0),
                    NOT_REACHED.stroke_width(upx(2.0)),
                )
            }))
            .map_err(plot_err)?;
        Ok(())
    }

    /// The heat map's colour bar: manipulability in length³ when every joint is
    /// revolute, else relative to its maximum `max`.
    fn draw_manipulability_bar<DB: DrawingBackend>(
        &self,
        bar: &DrawingArea<DB, Shift>,
        max: f64,
    ) -> Result<()> {
        let (s, sym) = self.unit;
        let (bar_scale, bar_label) = if self.manipulability_in_length_cubed {
            (s * s * s, format!("manipulability [{{scale}} {sym}³]"))
        } else {
            (1.0 / max, "manipulability / its maximum".to_string())
        };
        let top = upx(MARGIN.0);
        let bottom = upx(MARGIN.3 + X_LABELS);
        draw_colorbar(
            bar,
            (0.0, max * bar_scale),
            &ramp,
            &bar_label,
            (top, bottom),
        )
    }
}
