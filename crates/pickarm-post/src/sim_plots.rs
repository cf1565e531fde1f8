//! Time-history figures of a simulation: marker X/Y/Z curves, joint quantities, and
//! joint displacements against their limit bands with violations marked.
//!
//! Set for print: every curve of a figure has its own colour *and* dash pattern (they
//! read in greyscale, as the paper's Figs. 6 and 7), legends sit beside the data, each
//! vertical axis carries one unit (revolute and prismatic joints get separate panels),
//! units are written with their symbols (mm/s², N·m, °), tick labels carry the decimals
//! their step needs and no more.
use crate::error::Result;
use plotters::coord::Shift;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};

use super::figure::{
    DASH_NAMES, LegendEntry, LegendKey, LineStyle, SVG_UNITS_PER_PIXEL, draw_legend,
    draw_styled_line, font, legend_height, px, tick_decimals, tick_label, upx,
};
use super::{Plot, padded_range, plot_err};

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

const TITLE_FONT: f64 = 19.0;

/// Draws the title (and note) rows; returns the area below them.
fn title_rows<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    title: &str,
    note: Option<&str>,
) -> Result<DrawingArea<DB, Shift>> {
    let (w, _) = area.dim_in_pixel();
    let title_h = upx(32.0 + if note.is_some() { 20.0 } else { 0.0 });
    let (top, rest) = area.split_vertically(title_h);
    top.draw(&Text::new(
        title.to_string(),
        (w as i32 / 2, px(17.0)),
        TextStyle::from(font(TITLE_FONT)).pos(Pos::new(HPos::Center, VPos::Center)),
    ))
    .map_err(plot_err)?;
    if let Some(n) = note {
        top.draw(&Text::new(
            n.to_string(),
            (w as i32 / 2, px(40.0)),
            font(13.0)
                .style(FontStyle::Italic)
                .color(&RGBColor(150, 60, 0))
                .pos(Pos::new(HPos::Center, VPos::Center)),
        ))
        .map_err(plot_err)?;
    }
    Ok(rest)
}

type Chart2d<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// A chart on `cell` with ranges `xs`, `ys`, light grid, the tick labels of
/// [`tick_label`], axis descriptions and an optional caption.
fn chart_on<'a, DB: DrawingBackend + 'a>(
    cell: &DrawingArea<DB, Shift>,
    caption: Option<&str>,
    xs: (f64, f64),
    ys: (f64, f64),
    x_desc: Option<&str>,
    y_desc: &str,
) -> Result<Chart2d<'a, DB>> {
    let mut b = ChartBuilder::on(cell);
    b.margin_top(upx(8.0))
        .margin_right(upx(14.0))
        .margin_left(upx(6.0))
        .margin_bottom(upx(4.0))
        .x_label_area_size(upx(if x_desc.is_some() { 44.0 } else { 26.0 }))
        .y_label_area_size(upx(74.0));
    if let Some(c) = caption {
        b.caption(c, font(15.0));
    }
    let mut chart = b
        .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)
        .map_err(plot_err)?;
    // About one y label per 34 pixels of plot height, at most 9.
    let (_, h) = cell.dim_in_pixel();
    let ny = ((h as f64 / super::figure::scale() - 70.0) / 34.0).clamp(3.0, 9.0) as usize;
    let (xd, yd) = (tick_decimals(xs.0, xs.1, 10), tick_decimals(ys.0, ys.1, ny));
    let xf = move |v: &f64| tick_label(*v, xd);
    let yf = move |v: &f64| tick_label(*v, yd);
    let mut mesh = chart.configure_mesh();
    mesh.x_labels(10)
        .y_labels(ny)
        .x_label_formatter(&xf)
        .y_label_formatter(&yf)
        .light_line_style(TRANSPARENT)
        .bold_line_style(RGBColor(226, 226, 226).stroke_width(upx(1.0)))
        .axis_style(BLACK.stroke_width(upx(1.0)))
        .set_all_tick_mark_size(px(5.0))
        .axis_desc_style(font(14.0))
        .label_style(font(13.0))
        .y_desc(y_desc);
    if let Some(x) = x_desc {
        mesh.x_desc(x);
    }
    mesh.draw().map_err(plot_err)?;
    Ok(chart)
}

/// Width of the legend column for these labels.
fn legend_width<DB: DrawingBackend>(area: &DrawingArea<DB, Shift>, labels: &[&str]) -> u32 {
    let style = TextStyle::from(font(14.0));
    let widest = labels
        .iter()
        .map(|l| {
            area.estimate_text_size(l, &style)
                .map_or(upx(8.0) * l.len() as u32, |s| s.0)
        })
        .max()
        .unwrap_or(0);
    (widest + upx(56.0)).clamp(upx(90.0), upx(260.0))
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

/// The time range of the samples, unpadded (a time axis starts and ends with the run).
fn padded_time(values: impl Iterator<Item = f64>) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for v in values.filter(|v| v.is_finite()) {
        lo = lo.min(v);
        hi = hi.max(v);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    if hi > lo {
        (lo, hi)
    } else {
        (lo - 0.5, hi + 0.5)
    }
}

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

impl Plot for LimitChart {
    fn units_per_pixel(&self) -> u32 {
        SVG_UNITS_PER_PIXEL
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let body = title_rows(area, &self.title, None)?;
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
                key: LegendKey::Line(LineStyle {
                    color: BLACK,
                    dash: &[5.0, 4.0],
                    width: 1,
                }),
                label: "first exit from the range".into(),
            });
        }
        let columns = entries.len().min(4);
        let (_, h) = body.dim_in_pixel();
        let (grid, legend) =
            body.split_vertically(h.saturating_sub(legend_height(entries.len(), columns)));
        let n = self.panels.len().max(1);
        let cols = if n > 2 { 2 } else { 1 };
        let rows = n.div_ceil(cols);
        let cells = grid.split_evenly((rows, cols));
        for (k, (panel, cell)) in self.panels.iter().zip(cells.iter()).enumerate() {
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
            // The lowest panel of its column carries the time axis's name.
            let bottom_row = k + cols >= n;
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
                draw_styled_line(
                    &mut chart,
                    &[(t, ys.0), (t, ys.1)],
                    LineStyle {
                        color: BLACK,
                        dash: &[5.0, 4.0],
                        width: 1,
                    },
                )?;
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
        }
        let (lw, _) = legend.dim_in_pixel();
        let (_, legend) = legend.split_horizontally(lw / 12);
        draw_legend(&legend, &entries, columns)
    }
}

/// Any of the simulation figures.
#[derive(Debug, Clone, PartialEq)]
pub enum SimFigure {
    /// Curves against time.
    Time(TimeChart),
    /// Joint displacements against their limits.
    Limits(LimitChart),
}

impl SimFigure {
    /// The figure's size in pixels at `width`: taller with more panels.
    pub fn size(&self, width: u32) -> (u32, u32) {
        let h = match self {
            Self::Time(c) => 560 + 240 * c.panels.len().saturating_sub(1) as u32,
            Self::Limits(c) => {
                let n = c.panels.len().max(1);
                let rows = n.div_ceil(if n > 2 { 2 } else { 1 }) as u32;
                (100 + 230 * rows).max(560)
            }
        };
        (width, h)
    }
}

impl Plot for SimFigure {
    fn units_per_pixel(&self) -> u32 {
        SVG_UNITS_PER_PIXEL
    }

    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        match self {
            Self::Time(c) => c.draw(area),
            Self::Limits(c) => c.draw(area),
        }
    }
}

/// A figure with its file stem and caption.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedFigure {
    /// File stem (`marker_displacement`).
    pub name: String,
    /// Caption for reports.
    pub caption: String,
    /// The figure.
    pub figure: SimFigure,
}

/// Options of [`simulation_figures`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct SimFigureOptions {
    /// A caveat on the torque figure (made-up default masses, an added payload), shown
    /// under its title and in its caption.
    pub torque_note: Option<String>,
}

/// A unit's symbol as printed in figures (`deg` is `°`).
pub fn unit_symbol(s: &str) -> String {
    match s {
        "deg" => "°".into(),
        other => other.into(),
    }
}

/// `value [unit]` with the squared-second and product symbols.
fn per_s(unit: &str, power: u32) -> String {
    match power {
        0 => unit.to_string(),
        1 => format!("{unit}/s"),
        2 => format!("{unit}/s²"),
        _ => format!("{unit}/s^{power}"),
    }
}

fn style_caption(names: &[String]) -> String {
    names
        .iter()
        .enumerate()
        .map(|(k, n)| format!("{n} {}", DASH_NAMES[k % DASH_NAMES.len()]))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The standard figures of a run: per output marker its displacement, velocity and
/// acceleration (X, Y, Z); joint displacements with limit bands (one panel per joint);
/// joint speeds and driver torques, revolute and prismatic joints in separate panels.
/// Values in the model file's units (angles in its angle unit).
pub fn simulation_figures(
    results: &pickarm_core::mbd::SimulationResults,
    options: &SimFigureOptions,
) -> Vec<NamedFigure> {
    use pickarm_core::mbd::{Freedom, JointSeries, Violation};
    let (ls, lsym) = (
        results.display.length.from_si(),
        results.display.length.symbol(),
    );
    let (asc, asym) = (
        results.display.angle.from_si(),
        unit_symbol(results.display.angle.symbol()),
    );
    let t = &results.times;
    let mut out = Vec::new();
    let axes = ["X", "Y", "Z"].map(String::from);
    for m in &results.markers {
        for (what, series, power) in [
            ("displacement", &m.position, 0),
            ("velocity", &m.velocity, 1),
            ("acceleration", &m.acceleration, 2),
        ] {
            let curves = axes
                .iter()
                .enumerate()
                .map(|(k, axis)| Curve {
                    name: axis.clone(),
                    points: t.iter().zip(series).map(|(&t, v)| (t, v[k] * ls)).collect(),
                    style: LineStyle::nth(k),
                })
                .collect();
            out.push(NamedFigure {
                name: format!("{}_{what}", m.name),
                caption: format!(
                    "{}: {what} of marker {} in world axes ({})",
                    results.name,
                    m.name,
                    style_caption(&axes)
                ),
                figure: SimFigure::Time(TimeChart {
                    title: format!("{}: {} {what}", results.name, m.name),
                    note: None,
                    panels: vec![TimePanel {
                        y_label: format!("{what} [{}]", per_s(lsym, power)),
                        curves,
                    }],
                }),
            });
        }
    }
    let scalar: Vec<&JointSeries> = results
        .joints
        .iter()
        .filter(|j| !j.displacement.is_empty())
        .collect();
    let is_angle = |j: &JointSeries| j.freedom != Some(Freedom::Translational);
    let value_scale = |j: &JointSeries| if is_angle(j) { asc } else { ls };
    if scalar.is_empty() {
        return out;
    }
    let first_violation = |name: &str| {
        results.violations.iter().find_map(|v| match v {
            Violation::JointLimit { joint, time, .. } if joint == name => Some(*time),
            _ => None,
        })
    };
    out.push(NamedFigure {
        name: "joint_angles".into(),
        caption: format!(
            "{}: joint displacements with their ranges (shaded: outside the limits)",
            results.name
        ),
        figure: SimFigure::Limits(LimitChart {
            title: format!("{}: joint displacements and limits", results.name),
            panels: scalar
                .iter()
                .map(|j| LimitPanel {
                    joint: j.name.clone(),
                    y_label: if is_angle(j) {
                        format!("angle [{asym}]")
                    } else {
                        format!("displacement [{lsym}]")
                    },
                    points: t
                        .iter()
                        .zip(&j.displacement)
                        .map(|(&t, &v)| (t, v * value_scale(j)))
                        .collect(),
                    limits: j.limits.map(|l| l * value_scale(j)),
                    first_violation: first_violation(&j.name),
                })
                .collect(),
        }),
    });
    // Joint quantities: one panel per freedom, curve styles numbered across the figure.
    let panels = |joints: &[&JointSeries],
                  f: &dyn Fn(&JointSeries) -> &Vec<f64>,
                  scale: &dyn Fn(&JointSeries) -> f64,
                  label: &dyn Fn(bool) -> String| {
        let mut k = 0;
        let mut panels = Vec::new();
        for angle in [true, false] {
            let curves: Vec<Curve> = joints
                .iter()
                .filter(|j| is_angle(j) == angle)
                .map(|j| {
                    let c = Curve {
                        name: j.name.clone(),
                        points: t
                            .iter()
                            .zip(f(j))
                            .map(|(&t, &v)| (t, v * scale(j)))
                            .collect(),
                        style: LineStyle::nth(k),
                    };
                    k += 1;
                    c
                })
                .collect();
            if !curves.is_empty() {
                panels.push(TimePanel {
                    y_label: label(angle),
                    curves,
                });
            }
        }
        panels
    };
    let names = |joints: &[&JointSeries]| {
        let mut v: Vec<String> = joints
            .iter()
            .filter(|j| is_angle(j))
            .map(|j| j.name.clone())
            .collect();
        v.extend(
            joints
                .iter()
                .filter(|j| !is_angle(j))
                .map(|j| j.name.clone()),
        );
        v
    };
    out.push(NamedFigure {
        name: "joint_speeds".into(),
        caption: format!(
            "{}: joint speeds ({})",
            results.name,
            style_caption(&names(&scalar))
        ),
        figure: SimFigure::Time(TimeChart {
            title: format!("{}: joint speeds", results.name),
            note: None,
            panels: panels(&scalar, &|j| &j.velocity, &value_scale, &|angle| {
                if angle {
                    format!("speed [{}]", per_s(&asym, 1))
                } else {
                    format!("speed [{}]", per_s(lsym, 1))
                }
            }),
        }),
    });
    let driven: Vec<&JointSeries> = scalar.iter().copied().filter(|j| j.driven).collect();
    if !driven.is_empty() {
        let mut caption = format!(
            "{}: driver torques and forces (inverse dynamics of the prescribed motion, gravity included; {})",
            results.name,
            style_caption(&names(&driven))
        );
        if let Some(n) = &options.torque_note {
            caption.push_str(&format!(". {n}"));
        }
        out.push(NamedFigure {
            name: "driver_torques".into(),
            caption,
            figure: SimFigure::Time(TimeChart {
                title: format!("{}: driver torques", results.name),
                note: options.torque_note.clone(),
                panels: panels(&driven, &|j| &j.torque, &|_| 1.0, &|angle| {
                    if angle {
                        "torque [N·m]".into()
                    } else {
                        "force [N]".into()
                    }
                }),
            }),
        });
    }
    out
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// Every `<text>` content of an SVG document, trimmed (the document must parse as XML).
    pub(crate) fn svg_texts(svg: &str) -> Vec<String> {
        let doc = roxmltree::Document::parse(svg).expect("SVG parses as XML");
        doc.descendants()
            .filter(|n| n.has_tag_name("text"))
            .map(|n| n.text().unwrap_or("").trim().to_string())
            .collect()
    }

    #[test]
    fn svg_holds_every_series_and_png_has_twice_the_size() {
        let dir = std::env::temp_dir().join(format!("pickarm-simplots-{}", std::process::id()));
        let t: Vec<f64> = (0..=100).map(|k| k as f64 * 0.05).collect();
        let chart = TimeChart {
            title: "eggplant: mark_21 displacement".into(),
            note: None,
            panels: vec![TimePanel {
                y_label: "displacement [mm]".into(),
                curves: ["X", "Y", "Z"]
                    .iter()
                    .enumerate()
                    .map(|(k, n)| Curve {
                        name: n.to_string(),
                        points: t
                            .iter()
                            .map(|&t| (t, (t + k as f64).sin() * 10000.0))
                            .collect(),
                        style: LineStyle::nth(k),
                    })
                    .collect(),
            }],
        };
        let files = crate::save_figure(&chart, &dir, "disp", (800, 500)).unwrap();
        let svg = std::fs::read_to_string(&files[0]).unwrap();
        let texts = svg_texts(&svg);
        for needle in [
            "eggplant: mark_21 displacement",
            "X",
            "Y",
            "Z",
            "time [s]",
            "displacement [mm]",
            "10000",
        ] {
            assert!(
                texts.iter().any(|t| t == needle),
                "{needle} missing from {texts:?}"
            );
        }
        // No spurious decimals on the ticks.
        assert!(!texts.iter().any(|t| t.ends_with(".0")), "{texts:?}");
        // Three curves: many polyline points (dashed series are many short polylines).
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let polyline_points: usize = doc
            .descendants()
            .filter(|n| n.has_tag_name("polyline"))
            .map(|n| {
                n.attribute("points")
                    .unwrap_or("")
                    .split_whitespace()
                    .count()
            })
            .sum();
        assert!(polyline_points >= 3 * 50, "{polyline_points}");
        let png = std::fs::read(&files[1]).unwrap();
        let decoder = png::Decoder::new(std::io::Cursor::new(png));
        let reader = decoder.read_info().unwrap();
        assert_eq!((reader.info().width, reader.info().height), (1600, 1000));

        let limits = LimitChart {
            title: "eggplant: joint angles".into(),
            panels: vec![LimitPanel {
                joint: "waist".into(),
                y_label: "angle [°]".into(),
                points: t.iter().map(|&t| (t, 72.0 * t)).collect(),
                limits: [-180.0, 180.0],
                first_violation: Some(2.5),
            }],
        };
        let files = crate::save_figure(&limits, &dir, "limits", (800, 500)).unwrap();
        let svg = std::fs::read_to_string(&files[0]).unwrap();
        let texts = svg_texts(&svg);
        assert!(
            texts
                .iter()
                .any(|t| t == "waist: limit left at t = 2.500 s"),
            "{texts:?}"
        );
        assert!(texts.iter().any(|t| t == "angle [°]"));
        if std::env::var("PICKARM_KEEP_FIGURES").is_err() {
            let _ = std::fs::remove_dir_all(&dir);
        }
    }

    /// A 3-DOF arm with a prismatic lift: speeds and torques get one panel per unit,
    /// and no two curves of a figure share a style.
    #[test]
    fn prismatic_and_revolute_joints_get_separate_panels() {
        let mech = pickarm_core::mbd::load_mechanism("eggplant").unwrap();
        let opts = pickarm_core::mbd::SimulationOptions {
            steps: Some(20),
            ..Default::default()
        };
        let mut results = pickarm_core::mbd::simulate(&mech, &opts).unwrap();
        results.joints[2].freedom = Some(pickarm_core::mbd::Freedom::Translational);
        let figs = simulation_figures(&results, &SimFigureOptions::default());
        let speeds = figs.iter().find(|f| f.name == "joint_speeds").unwrap();
        let SimFigure::Time(c) = &speeds.figure else {
            panic!()
        };
        assert_eq!(c.panels.len(), 2);
        assert_eq!(c.panels[0].y_label, "speed [°/s]");
        assert_eq!(c.panels[1].y_label, "speed [mm/s]");
        let styles: Vec<LineStyle> = c
            .panels
            .iter()
            .flat_map(|p| p.curves.iter().map(|c| c.style))
            .collect();
        for (a, sa) in styles.iter().enumerate() {
            for sb in &styles[..a] {
                assert!(sa.color != sb.color && sa.dash != sb.dash);
            }
        }
        let torques = figs.iter().find(|f| f.name == "driver_torques").unwrap();
        let SimFigure::Time(c) = &torques.figure else {
            panic!()
        };
        assert_eq!(
            c.panels
                .iter()
                .map(|p| p.y_label.as_str())
                .collect::<Vec<_>>(),
            ["torque [N·m]", "force [N]"]
        );
        let acc = figs
            .iter()
            .find(|f| f.name == "mark_21_acceleration")
            .unwrap();
        let SimFigure::Time(c) = &acc.figure else {
            panic!()
        };
        assert_eq!(c.panels[0].y_label, "acceleration [mm/s²]");
    }
}
