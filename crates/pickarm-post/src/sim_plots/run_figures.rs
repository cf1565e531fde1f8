//! The standard figures of a simulation run, with their file stems and captions.
use plotters::coord::Shift;
use plotters::prelude::*;

use pickarm_core::mbd::{Freedom, JointSeries, SimulationResults, Violation};

use super::limit_chart::{LimitChart, LimitPanel};
use super::time_chart::{Curve, TimeChart, TimePanel};
use crate::error::Result;
use crate::figure::lines::{DASH_NAMES, LineStyle};
use crate::figure::render::{Plot, SVG_UNITS_PER_PIXEL};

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
    results: &SimulationResults,
    options: &SimFigureOptions,
) -> Vec<NamedFigure> {
    let mut out = marker_figures(results);
    let scalar: Vec<&JointSeries> = results
        .joints
        .iter()
        .filter(|j| !j.displacement.is_empty())
        .collect();
    if scalar.is_empty() {
        return out;
    }
    let units = JointUnits::of(results);
    out.push(joint_limits_figure(results, &scalar, &units));
    out.push(joint_speeds_figure(results, &scalar, &units));
    let driven: Vec<&JointSeries> = scalar.iter().copied().filter(|j| j.driven).collect();
    if !driven.is_empty() {
        out.push(driver_torques_figure(results, &driven, options));
    }
    out
}

/// Per output marker its displacement, velocity and acceleration in world axes.
fn marker_figures(results: &SimulationResults) -> Vec<NamedFigure> {
    let (ls, lsym) = (
        results.display.length.from_si(),
        results.display.length.symbol(),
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
    out
}

/// The display factors and symbols of joint values: angles in the model's angle unit,
/// translations in its length unit.
struct JointUnits {
    length: f64,
    length_symbol: &'static str,
    angle: f64,
    angle_symbol: String,
}

impl JointUnits {
    fn of(results: &SimulationResults) -> Self {
        Self {
            length: results.display.length.from_si(),
            length_symbol: results.display.length.symbol(),
            angle: results.display.angle.from_si(),
            angle_symbol: unit_symbol(results.display.angle.symbol()),
        }
    }

    /// The display factor of `j`'s values.
    fn scale(&self, j: &JointSeries) -> f64 {
        if is_angle(j) { self.angle } else { self.length }
    }
}

/// Whether a joint's values are angles (every freedom but a translation).
fn is_angle(j: &JointSeries) -> bool {
    j.freedom != Some(Freedom::Translational)
}

/// The first time the joint `name` left its range, if it did.
fn first_violation(results: &SimulationResults, name: &str) -> Option<f64> {
    results.violations.iter().find_map(|v| match v {
        Violation::JointLimit { joint, time, .. } if joint == name => Some(*time),
        _ => None,
    })
}

/// Joint displacements with their ranges, one panel per joint.
fn joint_limits_figure(
    results: &SimulationResults,
    scalar: &[&JointSeries],
    units: &JointUnits,
) -> NamedFigure {
    let t = &results.times;
    NamedFigure {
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
                        format!("angle [{}]", units.angle_symbol)
                    } else {
                        format!("displacement [{}]", units.length_symbol)
                    },
                    points: t
                        .iter()
                        .zip(&j.displacement)
                        .map(|(&t, &v)| (t, v * units.scale(j)))
                        .collect(),
                    limits: j.limits.map(|l| l * units.scale(j)),
                    first_violation: first_violation(results, &j.name),
                })
                .collect(),
        }),
    }
}

/// Joint speeds: angular and linear in separate panels.
fn joint_speeds_figure(
    results: &SimulationResults,
    scalar: &[&JointSeries],
    units: &JointUnits,
) -> NamedFigure {
    NamedFigure {
        name: "joint_speeds".into(),
        caption: format!(
            "{}: joint speeds ({})",
            results.name,
            style_caption(&angle_first_names(scalar))
        ),
        figure: SimFigure::Time(TimeChart {
            title: format!("{}: joint speeds", results.name),
            note: None,
            panels: joint_panels(
                &results.times,
                scalar,
                &|j| &j.velocity,
                &|j| units.scale(j),
                &|angle| {
                    if angle {
                        format!("speed [{}]", per_s(&units.angle_symbol, 1))
                    } else {
                        format!("speed [{}]", per_s(units.length_symbol, 1))
                    }
                },
            ),
        }),
    }
}

/// Driver torques (revolute) and forces (prismatic) of the driven joints, with the
/// options' caveat under the title and in the caption.
fn driver_torques_figure(
    results: &SimulationResults,
    driven: &[&JointSeries],
    options: &SimFigureOptions,
) -> NamedFigure {
    let mut caption = format!(
        "{}: driver torques and forces (inverse dynamics of the prescribed motion, gravity included; {})",
        results.name,
        style_caption(&angle_first_names(driven))
    );
    if let Some(n) = &options.torque_note {
        caption.push_str(&format!(". {n}"));
    }
    NamedFigure {
        name: "driver_torques".into(),
        caption,
        figure: SimFigure::Time(TimeChart {
            title: format!("{}: driver torques", results.name),
            note: options.torque_note.clone(),
            panels: joint_panels(&results.times, driven, &|j| &j.torque, &|_| 1.0, &|angle| {
                if angle {
                    "torque [N·m]".into()
                } else {
                    "force [N]".into()
                }
            }),
        }),
    }
}

/// Joint quantities: one panel per freedom (angles first), curve styles numbered
/// across the figure.
fn joint_panels(
    t: &[f64],
    joints: &[&JointSeries],
    f: &dyn Fn(&JointSeries) -> &Vec<f64>,
    scale: &dyn Fn(&JointSeries) -> f64,
    label: &dyn Fn(bool) -> String,
) -> Vec<TimePanel> {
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
}

/// The joints' names in the order of [`joint_panels`]: angles first.
fn angle_first_names(joints: &[&JointSeries]) -> Vec<String> {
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
}
