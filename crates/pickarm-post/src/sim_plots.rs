//! Time-history figures of a simulation: marker X/Y/Z curves (solid, long-dash,
//! short-dash, so they read in greyscale print as in the paper's Figs. 6 and 7), joint
//! quantities, and joint angles against their limit bands with violations marked.
use crate::error::Result;
use plotters::coord::Shift;
use plotters::prelude::*;

use super::{Plot, padded_range, plot_err};

/// Line pattern of a curve.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Dash {
    /// Continuous.
    Solid,
    /// Long dashes.
    Long,
    /// Short dashes.
    Short,
    /// Dash-dot-like (dots).
    Dotted,
}

impl Dash {
    /// The pattern for the k-th curve of a chart.
    pub fn nth(k: usize) -> Self {
        [Dash::Solid, Dash::Long, Dash::Short, Dash::Dotted][k % 4]
    }
}

/// One curve of a time chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Legend entry.
    pub name: String,
    /// `(time, value)` points.
    pub points: Vec<(f64, f64)>,
    /// Line pattern.
    pub dash: Dash,
}

/// A chart of curves against time.
#[derive(Debug, Clone, PartialEq)]
pub struct TimeChart {
    /// Title (model and quantity).
    pub title: String,
    /// Vertical axis label with unit.
    pub y_label: String,
    /// Curves.
    pub curves: Vec<Curve>,
}

const COLORS: [RGBColor; 4] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
];

fn draw_curve<
    'a,
    DB: DrawingBackend + 'a,
    CT: plotters::coord::CoordTranslate<From = (f64, f64)>,
>(
    chart: &mut ChartContext<'a, DB, CT>,
    curve: &Curve,
    color: RGBColor,
) -> Result<()> {
    let style = color.stroke_width(2);
    let pts = curve.points.iter().copied();
    let anno = match curve.dash {
        Dash::Solid => chart.draw_series(LineSeries::new(pts, style)),
        Dash::Long => chart.draw_series(DashedLineSeries::new(pts, 14, 7, style)),
        Dash::Short => chart.draw_series(DashedLineSeries::new(pts, 5, 5, style)),
        Dash::Dotted => chart.draw_series(DashedLineSeries::new(pts, 2, 4, style)),
    }
    .map_err(plot_err)?;
    // Legend sample: three segments relative to the anchor, gaps showing the pattern.
    let (seg, gap) = match curve.dash {
        Dash::Solid => (8, 0),
        Dash::Long => (7, 3),
        Dash::Short => (3, 4),
        Dash::Dotted => (1, 4),
    };
    anno.label(curve.name.as_str()).legend(move |(x, y)| {
        let piece = |k: i32| {
            PathElement::new(
                vec![(k * (seg + gap), 0), (k * (seg + gap) + seg, 0)],
                color.stroke_width(2),
            )
        };
        EmptyElement::at((x, y)) + piece(0) + piece(1) + piece(2)
    });
    Ok(())
}

impl Plot for TimeChart {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let xs = padded_range(
            self.curves
                .iter()
                .flat_map(|c| c.points.iter().map(|p| p.0)),
        );
        let ys = padded_range(
            self.curves
                .iter()
                .flat_map(|c| c.points.iter().map(|p| p.1)),
        );
        let mut chart = ChartBuilder::on(area)
            .caption(&self.title, ("sans-serif", 20))
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)
            .map_err(plot_err)?;
        chart
            .configure_mesh()
            .x_desc("time [s]")
            .y_desc(&self.y_label)
            .draw()
            .map_err(plot_err)?;
        for (k, c) in self.curves.iter().enumerate() {
            draw_curve(&mut chart, c, COLORS[k % COLORS.len()])?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK)
            .draw()
            .map_err(plot_err)?;
        Ok(())
    }
}

/// One joint's angle history with its range and the first violation of it.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitPanel {
    /// Joint name.
    pub joint: String,
    /// `(time, angle)` in display units.
    pub points: Vec<(f64, f64)>,
    /// `[lower, upper]` in display units (infinite when unlimited).
    pub limits: [f64; 2],
    /// First time the range is left, if it is.
    pub first_violation: Option<f64>,
}

/// Joint angles, one panel per joint, with the forbidden region outside the limits
/// shaded and the samples beyond them marked.
#[derive(Debug, Clone, PartialEq)]
pub struct LimitChart {
    /// Title.
    pub title: String,
    /// Unit of the angles (for the axis label).
    pub unit: String,
    /// Panels.
    pub panels: Vec<LimitPanel>,
}

impl Plot for LimitChart {
    fn draw<DB: DrawingBackend>(&self, area: &DrawingArea<DB, Shift>) -> Result<()> {
        let (title_area, body) = area.split_vertically(34);
        title_area
            .titled(&self.title, ("sans-serif", 20))
            .map_err(plot_err)?;
        let n = self.panels.len().max(1);
        let cols = if n > 2 { 2 } else { 1 };
        let rows = n.div_ceil(cols);
        let cells = body.split_evenly((rows, cols));
        for (panel, cell) in self.panels.iter().zip(cells.iter()) {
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
            let xs = padded_range(panel.points.iter().map(|p| p.0));
            let mut chart = ChartBuilder::on(cell)
                .caption(&panel.joint, ("sans-serif", 15))
                .margin(8)
                .x_label_area_size(30)
                .y_label_area_size(55)
                .build_cartesian_2d(xs.0..xs.1, ys.0..ys.1)
                .map_err(plot_err)?;
            chart
                .configure_mesh()
                .x_desc("time [s]")
                .y_desc(format!("angle [{}]", self.unit))
                .draw()
                .map_err(plot_err)?;
            let band = RGBColor(235, 120, 120).mix(0.25).filled();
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
            chart
                .draw_series(LineSeries::new(
                    panel.points.iter().copied(),
                    COLORS[0].stroke_width(2),
                ))
                .map_err(plot_err)?;
            // Beyond the limits by more than rounding (a drive that just reaches a limit,
            // like the paper's shoulder at -90 deg, is not marked).
            let tol = 1e-9 * (1.0 + lo.abs().min(hi.abs()).min(1e12));
            let outside = panel
                .points
                .iter()
                .filter(|p| p.1 < lo - tol || p.1 > hi + tol)
                .step_by(5);
            chart
                .draw_series(outside.map(|&p| Circle::new(p, 2, COLORS[1].filled())))
                .map_err(plot_err)?;
            if let Some(t) = panel.first_violation {
                chart
                    .draw_series(DashedLineSeries::new(
                        [(t, ys.0), (t, ys.1)],
                        5,
                        4,
                        BLACK.stroke_width(1),
                    ))
                    .map_err(plot_err)?;
                chart
                    .draw_series([Text::new(
                        format!("limit left at t = {t:.3} s"),
                        (t + 0.01 * (xs.1 - xs.0), ys.1 - 0.02 * (ys.1 - ys.0)),
                        ("sans-serif", 13),
                    )])
                    .map_err(plot_err)?;
            }
        }
        Ok(())
    }
}

/// Any of the simulation figures.
#[derive(Debug, Clone, PartialEq)]
pub enum SimFigure {
    /// Curves against time.
    Time(TimeChart),
    /// Joint angles against their limits.
    Limits(LimitChart),
}

impl Plot for SimFigure {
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

/// The standard figures of a run: per output marker its displacement, velocity and
/// acceleration (X solid, Y long-dash, Z short-dash); joint angles with limit bands;
/// joint speeds; driver torques. Values in the model file's units (angles in degrees).
pub fn simulation_figures(results: &pickarm_core::mbd::SimulationResults) -> Vec<NamedFigure> {
    use pickarm_core::mbd::{Freedom, Violation};
    let (ls, lsym) = (
        results.display.length.from_si(),
        results.display.length.symbol(),
    );
    let t = &results.times;
    let mut out = Vec::new();
    for m in &results.markers {
        for (what, series, unit) in [
            ("displacement", &m.position, lsym.to_string()),
            ("velocity", &m.velocity, format!("{lsym}/s")),
            ("acceleration", &m.acceleration, format!("{lsym}/s^2")),
        ] {
            let curves = ["X", "Y", "Z"]
                .iter()
                .enumerate()
                .map(|(k, axis)| Curve {
                    name: axis.to_string(),
                    points: t.iter().zip(series).map(|(&t, v)| (t, v[k] * ls)).collect(),
                    dash: Dash::nth(k),
                })
                .collect();
            out.push(NamedFigure {
                name: format!("{}_{what}", m.name),
                caption: format!(
                    "{}: {what} of marker {} (X solid, Y long dash, Z short dash)",
                    results.name, m.name
                ),
                figure: SimFigure::Time(TimeChart {
                    title: format!("{}: {} {what}", results.name, m.name),
                    y_label: format!("{what} [{unit}]"),
                    curves,
                }),
            });
        }
    }
    let scalar: Vec<_> = results
        .joints
        .iter()
        .filter(|j| !j.displacement.is_empty())
        .collect();
    let is_angle = |j: &pickarm_core::mbd::JointSeries| j.freedom == Some(Freedom::Rotational);
    let value_scale = |j: &pickarm_core::mbd::JointSeries| {
        if is_angle(j) {
            180.0 / std::f64::consts::PI
        } else {
            ls
        }
    };
    if !scalar.is_empty() {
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
                unit: if scalar.iter().all(|j| is_angle(j)) {
                    "deg".into()
                } else {
                    format!("deg | {lsym}")
                },
                panels: scalar
                    .iter()
                    .map(|j| LimitPanel {
                        joint: j.name.clone(),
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
        let joint_curves =
            |f: &dyn Fn(&pickarm_core::mbd::JointSeries) -> &Vec<f64>,
             scale: &dyn Fn(&pickarm_core::mbd::JointSeries) -> f64| {
                scalar
                    .iter()
                    .enumerate()
                    .map(|(k, j)| Curve {
                        name: j.name.clone(),
                        points: t
                            .iter()
                            .zip(f(j))
                            .map(|(&t, &v)| (t, v * scale(j)))
                            .collect(),
                        dash: Dash::nth(k),
                    })
                    .collect()
            };
        out.push(NamedFigure {
            name: "joint_speeds".into(),
            caption: format!("{}: joint speeds", results.name),
            figure: SimFigure::Time(TimeChart {
                title: format!("{}: joint speeds", results.name),
                y_label: if scalar.iter().all(|j| is_angle(j)) {
                    "speed [deg/s]".into()
                } else {
                    format!("speed [deg/s | {lsym}/s]")
                },
                curves: joint_curves(&|j| &j.velocity, &value_scale),
            }),
        });
        let driven: Vec<_> = scalar.iter().filter(|j| j.driven).collect();
        if !driven.is_empty() {
            out.push(NamedFigure {
                name: "driver_torques".into(),
                caption: format!("{}: driver torques (inverse dynamics of the prescribed motion, gravity included)", results.name),
                figure: SimFigure::Time(TimeChart {
                    title: format!("{}: driver torques", results.name),
                    y_label: if driven.iter().all(|j| is_angle(j)) { "torque [N*m]".into() } else { "torque [N*m] | force [N]".into() },
                    curves: driven
                        .iter()
                        .enumerate()
                        .map(|(k, j)| Curve {
                            name: j.name.clone(),
                            points: t.iter().zip(&j.torque).map(|(&t, &v)| (t, v)).collect(),
                            dash: Dash::nth(k),
                        })
                        .collect(),
                }),
            });
        }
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
    fn svg_holds_every_series_and_png_has_the_size() {
        let dir = std::env::temp_dir().join(format!("pickarm-simplots-{}", std::process::id()));
        let t: Vec<f64> = (0..=100).map(|k| k as f64 * 0.05).collect();
        let chart = TimeChart {
            title: "eggplant: mark_21 displacement".into(),
            y_label: "displacement [mm]".into(),
            curves: ["X", "Y", "Z"]
                .iter()
                .enumerate()
                .map(|(k, n)| Curve {
                    name: n.to_string(),
                    points: t
                        .iter()
                        .map(|&t| (t, (t + k as f64).sin() * 100.0))
                        .collect(),
                    dash: Dash::nth(k),
                })
                .collect(),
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
        ] {
            assert!(
                texts.iter().any(|t| t == needle),
                "{needle} missing from {texts:?}"
            );
        }
        // Three curves (solid, long-dash, short-dash): at least three polylines with
        // about 100 points each (dashed series are drawn as many short polylines).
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
        assert_eq!((reader.info().width, reader.info().height), (800, 500));

        let limits = LimitChart {
            title: "eggplant: joint angles".into(),
            unit: "deg".into(),
            panels: vec![LimitPanel {
                joint: "waist".into(),
                points: t.iter().map(|&t| (t, 72.0 * t)).collect(),
                limits: [-180.0, 180.0],
                first_violation: Some(2.5),
            }],
        };
        let files = crate::save_figure(&limits, &dir, "limits", (800, 500)).unwrap();
        let svg = std::fs::read_to_string(&files[0]).unwrap();
        assert!(
            svg_texts(&svg)
                .iter()
                .any(|t| t == "limit left at t = 2.500 s")
        );
        if std::env::var("PICKARM_KEEP_FIGURES").is_err() {
            let _ = std::fs::remove_dir_all(&dir);
        }
    }
}
