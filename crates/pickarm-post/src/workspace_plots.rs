//! Workspace and design figures: the computed section (the paper's Fig. 1) with the
//! required zone, the manipulability map, the objective over two design variables;
//! point-cloud exports. Spatial maps have equal aspect, colour maps a colour bar with
//! the quantity and unit, legends sit under the data.
use crate::error::Result;
use nalgebra::Vector3;
use pickarm_core::design::ObjectiveMap;
use pickarm_core::workspace::{DexterityMap, OccupancyGrid, SectionFrame, SectionKind};
use plotters::coord::Shift;
use plotters::coord::types::RangedCoordf64;
use plotters::prelude::*;

use super::figure::{
    LegendEntry, LegendKey, LineStyle, SVG_UNITS_PER_PIXEL, draw_colorbar, draw_legend,
    draw_styled_line, equal_aspect_anchored, font, legend_height, px, tick_decimals, tick_label,
    upx,
};
use super::{Plot, plot_err};

/// Horizontal runs of equal cells `(r0, r1, z0, z1, value)` of a grid, in display units.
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

/// The `(r, z)` extent `[r_min, r_max, z_min, z_max]` (m) that a world box covers in
/// the section: swept about the waist axis (revolved) or projected on the plane.
pub fn box_in_section(frame: &SectionFrame, min: &Vector3<f64>, max: &Vector3<f64>) -> [f64; 4] {
    let corners = (0..4).map(|k| {
        Vector3::new(
            if k & 1 == 0 { min.x } else { max.x },
            if k & 2 == 0 { min.y } else { max.y },
            0.0,
        )
    });
    match frame.kind {
        SectionKind::Revolved => {
            let (ox, oy) = (frame.origin.x, frame.origin.y);
            let far = corners
                .map(|c| (c.x - ox).hypot(c.y - oy))
                .fold(0.0f64, f64::max);
            let near = (ox.clamp(min.x, max.x) - ox).hypot(oy.clamp(min.y, max.y) - oy);
            [near, far, min.z, max.z]
        }
        SectionKind::Planar => {
            let rs: Vec<f64> = corners.map(|c| frame.project(&c).0).collect();
            let lo = rs.iter().copied().fold(f64::INFINITY, f64::min);
            let hi = rs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            [lo, hi, min.z, max.z]
        }
    }
}

/// What a zone puts on a section figure, in section coordinates (m).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ZoneMarks {
    /// The zone rectangle `[r0, r1, z0, z1]`, if the zone is one.
    pub rectangle: Option<[f64; 4]>,
    /// A box zone swept into the section `[r0, r1, z0, z1]`.
    pub swept_box: Option<[f64; 4]>,
    /// Listed zone points `(r, z)`.
    pub points: Vec<(f64, f64)>,
    /// Listed zone points not reached with the required approach `(r, z)` (a subset
    /// of `points`, drawn apart).
    pub missed: Vec<(f64, f64)>,
}

impl ZoneMarks {
    /// Marks the listed points at these world positions as not covered.
    pub fn set_missed(&mut self, frame: &SectionFrame, missed: &[Vector3<f64>]) {
        self.missed = missed
            .iter()
            .map(|p| {
                let (r, z, _) = frame.project(p);
                (r, z)
            })
            .collect();
    }

    /// The marks of `zone` in `frame`'s section.
    pub fn of(zone: &pickarm_core::workspace::Zone, frame: &SectionFrame) -> Self {
        use pickarm_core::workspace::ZoneShape;
        match &zone.shape {
            ZoneShape::Rectangle { r, z } => Self {
                rectangle: Some([r[0], r[1], z[0], z[1]]),
                ..Self::default()
            },
            ZoneShape::Box { min, max } => Self {
                swept_box: Some(box_in_section(frame, min, max)),
                ..Self::default()
            },
            ZoneShape::Points(points) => Self {
                points: points
                    .iter()
                    .map(|p| {
                        let (r, z, _) = frame.project(&p.position);
                        (r, z)
                    })
                    .collect(),
                ..Self::default()
            },
        }
    }
}

/// A fruit of a picking run on a section figure: `(r, z)` (m) and whether it was
/// picked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FruitMark {
    /// Distance along the section (m).
    pub r: f64,
    /// Height (m).
    pub z: f64,
    /// Picked or not.
    pub picked: bool,
}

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
const ZONE: RGBColor = RGBColor(215, 25, 28);
/// A fruit reached or picked: a filled disc in the fruit colour
/// ([`SectionFigure::fruit_color`]); not reached or not picked: a dark grey cross. The
/// same language as the picking maps, the time lapse and the 3-D view.
const NOT_REACHED: RGBColor = rgb(pickarm_core::pick::NOT_REACHED_COLOR);

const fn rgb(c: [u8; 3]) -> RGBColor {
    RGBColor(c[0], c[1], c[2])
}

/// Title row; returns the area under it.
fn with_title<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
) -> Result<DrawingArea<DB, Shift>> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let (w, _) = area.dim_in_pixel();
    let (top, rest) = area.split_vertically(upx(34.0));
    top.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, px(18.0)),
        TextStyle::from(font(19.0)).pos(Pos::new(HPos::Center, VPos::Center)),
    ))
    .map_err(plot_err)?;
    Ok(rest)
}

type Chart2d<'a, DB> = ChartContext<'a, DB, Cartesian2d<RangedCoordf64, RangedCoordf64>>;

// Pixels around the plotting area: margins top, right, left, bottom; label areas.
const MARGIN: (f64, f64, f64, f64) = (10.0, 16.0, 8.0, 4.0);
const X_LABELS: f64 = 46.0;
const Y_LABELS: f64 = 74.0;
/// Width of the colour-bar column (pixels).
const BAR: f64 = 110.0;

/// An equal-aspect chart of `xs` x `ys` (widened as needed) on `cell`, with the figures'
/// mesh and tick labels.
fn map_chart<'a, DB: DrawingBackend + 'a>(
    cell: &DrawingArea<DB, Shift>,
    xs: (f64, f64),
    ys: (f64, f64),
    equal: bool,
    x_desc: &str,
    y_desc: &str,
) -> Result<Chart2d<'a, DB>> {
    let (w, h) = cell.dim_in_pixel();
    let pw = w.saturating_sub(upx(MARGIN.1) + upx(MARGIN.2) + upx(Y_LABELS));
    let ph = h.saturating_sub(upx(MARGIN.0) + upx(MARGIN.3) + upx(X_LABELS));
    let (xs, ys) = if equal {
        equal_aspect_anchored(xs, ys, (pw, ph), true)
    } else {
        (xs, ys)
    };
    let mut chart = ChartBuilder::on(cell)
        .margin_top(upx(MARGIN.0))
        .margin_right(upx(MARGIN.1))
        .margin_left(upx(MARGIN.2))
        .margin_bottom(upx(MARGIN.3))
        .x_label_area_size(upx(X_LABELS))
        .y_label_area_size(upx(Y_LABELS))
        .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)
        .map_err(plot_err)?;
    // As many ticks per pixel up as across, so equal aspect gets equal tick steps.
    let (nx, ny) = (
        9usize,
        ((9.0 * ph as f64 / pw.max(1) as f64).round() as usize).clamp(3, 24),
    );
    let (xd, yd) = (tick_decimals(xs.0, xs.1, nx), tick_decimals(ys.0, ys.1, ny));
    let xf = move |v: &f64| tick_label(*v, xd);
    let yf = move |v: &f64| tick_label(*v, yd);
    chart
        .configure_mesh()
        .x_labels(nx)
        .y_labels(ny)
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .light_line_style(TRANSPARENT)
        .bold_line_style(RGBColor(226, 226, 226).stroke_width(upx(1.0)))
        .axis_style(BLACK.stroke_width(upx(1.0)))
        .set_all_tick_mark_size(px(5.0))
        .axis_desc_style(font(14.0))
        .label_style(font(13.0))
        .x_desc(x_desc)
        .y_desc(y_desc)
        .draw()
        .map_err(plot_err)?;
    Ok(chart)
}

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
        let (s, sym) = self.unit;
        let g = self.section;
        let body = with_title(area, &self.title)?;
        // Legend entries first: they decide the legend's height.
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
        let (bar_scale, bar_label) = if self.manipulability_in_length_cubed {
            (s * s * s, format!("manipulability [{{scale}} {sym}³]"))
        } else {
            (1.0 / max, "manipulability / its maximum".to_string())
        };
        if self.heat {
            if let Some(d) = self.dexterity {
                // Grey: reachable, not with the approach; colour: manipulability.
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
                        cells.iter().map(|&(a, b, c, e, v)| {
                            Rectangle::new([(a, c), (b, e)], ramp(v).filled())
                        }),
                    )
                    .map_err(plot_err)?;
            }
        } else {
            let cells = runs(g, s, |ir, iz| g.get(ir, iz).then_some(0.0));
            chart
                .draw_series(
                    cells.iter().map(|&(a, b, c, e, _)| {
                        Rectangle::new([(a, c), (b, e)], REACHABLE.filled())
                    }),
                )
                .map_err(plot_err)?;
            if let Some(d) = self.dexterity {
                let cells = runs(&d.approach, s, |ir, iz| {
                    d.approach.get(ir, iz).then_some(0.0)
                });
                chart
                    .draw_series(cells.iter().map(|&(a, b, c, e, _)| {
                        Rectangle::new([(a, c), (b, e)], APPROACH.filled())
                    }))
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
        }
        if let Some([a, b, c, e]) = self.zone.rectangle {
            draw_styled_line(
                &mut chart,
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
                &mut chart,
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
        if let Some(bar) = bar_cell {
            let top = upx(MARGIN.0);
            let bottom = upx(MARGIN.3 + X_LABELS);
            draw_colorbar(
                &bar,
                (0.0, max * bar_scale),
                &ramp,
                &bar_label,
                (top, bottom),
            )?;
        }
        let (lw, _) = legend.dim_in_pixel();
        let (_, legend) = legend.split_horizontally(upx(MARGIN.2 + Y_LABELS).min(lw / 4));
        draw_legend(&legend, &entries, columns)
    }
}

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

fn draw_objective<DB: DrawingBackend>(
    fig: &ObjectiveFigure,
    area: &DrawingArea<DB, Shift>,
) -> Result<()> {
    let m = fig.map;
    if m.xs.is_empty() {
        return Ok(());
    }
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
    let body = with_title(area, &fig.title)?;
    let grey = RGBColor(200, 200, 200);
    let mut entries = vec![
        LegendEntry {
            key: LegendKey::Fill(grey, 1.0),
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
    let (lo, hi) = if lo.is_finite() { (lo, hi) } else { (0.0, 1.0) };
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
                grey
            };
            Rectangle::new([(cx - hx, cy - hy), (cx + hx, cy + hy)], color.filled())
        }))
        .map_err(plot_err)?;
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
