//! The JSON summary of a run: readings at the start and end of each output marker, the
//! peak driver torques, and the violations in report form.
use nalgebra::Vector3;

use super::element::Freedom;
use super::simulate::SimulationResults;
use super::violations::Violation;

type V3 = Vector3<f64>;

/// One violation in report form (SI: `value` and `limit` in rad, m, rad/s or m/s,
/// `unit` names which; times in s). Joint limits carry `joint`, `limit` and
/// `extreme_time` (`value` is the most extreme displacement); speed violations `joint`,
/// `limit` (the `max_velocity`) and `peak_time` (`value` is the highest speed); floor
/// violations `part`, `marker` (for a marker) and `deepest_time` (`value` is the
/// greatest depth below the floor).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ViolationSummary {
    /// `"joint_limit"`, `"speed"` or `"floor"`.
    pub kind: &'static str,
    /// The joint that left its range or moved too fast.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub joint: Option<String>,
    /// The part below the floor (the marker's part for a marker).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub part: Option<String>,
    /// The marker below the floor.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub marker: Option<String>,
    /// First time of the violation.
    pub time: f64,
    /// The extreme displacement (joint limit) or the greatest depth (floor).
    pub value: f64,
    /// Unit of `value` and `limit`: `rad`, `m`, `rad/s` or `m/s` (`""` for a joint
    /// without a freedom).
    pub unit: &'static str,
    /// The limit crossed first.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub limit: Option<f64>,
    /// When the extreme displacement was reached.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub extreme_time: Option<f64>,
    /// When the highest speed was reached.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_time: Option<f64>,
    /// When the greatest depth was reached.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub deepest_time: Option<f64>,
}

impl ViolationSummary {
    /// The report form of `v`, a violation of the run `results`.
    pub fn new(v: &Violation, results: &SimulationResults) -> Self {
        match v {
            Violation::JointLimit {
                joint,
                time,
                limit,
                extreme,
                extreme_time,
            } => Self {
                kind: v.kind(),
                joint: Some(joint.clone()),
                part: None,
                marker: None,
                time: *time,
                value: *extreme,
                unit: results
                    .joint(joint)
                    .and_then(|j| j.freedom)
                    .map_or("", si_unit),
                limit: Some(*limit),
                extreme_time: Some(*extreme_time),
                peak_time: None,
                deepest_time: None,
            },
            Violation::Speed {
                joint,
                time,
                limit,
                peak,
                peak_time,
            } => Self {
                kind: v.kind(),
                joint: Some(joint.clone()),
                part: None,
                marker: None,
                time: *time,
                value: *peak,
                unit: match results.joint(joint).and_then(|j| j.freedom) {
                    Some(Freedom::Rotational) => "rad/s",
                    Some(Freedom::Translational) => "m/s",
                    None => "",
                },
                limit: Some(*limit),
                extreme_time: None,
                peak_time: Some(*peak_time),
                deepest_time: None,
            },
            Violation::Floor {
                subject,
                name,
                part,
                time,
                depth,
                deepest_time,
            } => Self {
                kind: v.kind(),
                joint: None,
                part: Some(part.clone()),
                marker: (*subject == super::FloorSubject::Marker).then(|| name.clone()),
                time: *time,
                value: *depth,
                unit: "m",
                limit: None,
                extreme_time: None,
                peak_time: None,
                deepest_time: Some(*deepest_time),
            },
        }
    }
}

/// `rad` or `m`.
fn si_unit(f: Freedom) -> &'static str {
    match f {
        Freedom::Rotational => "rad",
        Freedom::Translational => "m",
    }
}

/// One output marker at one instant (SI, world): origin position (m), velocity (m/s),
/// acceleration (m/s^2), and the orientation as fixed-axis roll-pitch-yaw (rad,
/// `R = Rz(yaw) Ry(pitch) Rx(roll)`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct MarkerReading {
    /// Position.
    pub position: [f64; 3],
    /// Velocity.
    pub velocity: [f64; 3],
    /// Acceleration.
    pub acceleration: [f64; 3],
    /// Roll, pitch, yaw.
    pub rpy: [f64; 3],
}

/// Every output marker at one instant of a run.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct Reading {
    /// The instant (s).
    pub time: f64,
    /// The model's length unit, a display hint (the numbers are SI).
    pub length_unit: &'static str,
    /// The model's angle unit, a display hint (the numbers are SI).
    pub angle_unit: &'static str,
    /// By marker name.
    pub markers: std::collections::BTreeMap<String, MarkerReading>,
}

impl Reading {
    /// The output markers of `results` at step `k` (panics past the last step).
    pub fn at(results: &SimulationResults, k: usize) -> Self {
        let v = |x: &V3| [x.x, x.y, x.z];
        Self {
            time: results.times[k],
            length_unit: results.display.length.symbol(),
            angle_unit: results.display.angle.symbol(),
            markers: results
                .markers
                .iter()
                .map(|m| {
                    (
                        m.name.clone(),
                        MarkerReading {
                            position: v(&m.position[k]),
                            velocity: v(&m.velocity[k]),
                            acceleration: v(&m.acceleration[k]),
                            rpy: crate::spatial::rpy_from_rotation(&m.orientation[k]),
                        },
                    )
                })
                .collect(),
        }
    }
}

/// The largest driver torque (N m) or force (N) of one driven joint over a run.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PeakDriver {
    /// The driven joint.
    pub joint: String,
    /// The signed value of largest magnitude.
    pub value: f64,
    /// `N m` (rotational) or `N` (translational).
    pub unit: &'static str,
    /// When it occurs first (s).
    pub time: f64,
}

/// The summary of a run that `pickarm simulate --json` prints (with the path of the
/// results table added): the violations, the output markers at the start and the end,
/// the peak driver torques and the warnings (the loader's, then the run's). SI
/// throughout.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SimulationSummary {
    /// Model name.
    pub model: String,
    /// Number of steps.
    pub steps: usize,
    /// The last instant (s).
    pub end_time: Option<f64>,
    /// Joint-limit and floor violations, by first time.
    pub violations: Vec<ViolationSummary>,
    /// The output markers at t = 0.
    pub start: Reading,
    /// The output markers at the end time.
    pub end: Reading,
    /// Per driven joint with a freedom, the peak driver torque or force.
    pub peak_drivers: Vec<PeakDriver>,
    /// Load warnings, then the run's ([`SimulationResults::warnings`]).
    pub warnings: Vec<String>,
}

impl SimulationSummary {
    /// The summary of `results`; `load_warnings` are the loader's
    /// ([`LoadedMechanism::warnings`](super::LoadedMechanism), empty if none).
    pub fn new(results: &SimulationResults, load_warnings: &[String]) -> Self {
        let peak_drivers = results
            .joints
            .iter()
            .filter(|j| j.driven && !j.torque.is_empty())
            .map(|j| {
                let (k, value) = j.torque.iter().enumerate().fold((0, 0.0f64), |b, (k, t)| {
                    if t.abs() > b.1.abs() { (k, *t) } else { b }
                });
                PeakDriver {
                    joint: j.name.clone(),
                    value,
                    unit: if j.freedom == Some(Freedom::Translational) {
                        "N"
                    } else {
                        "N m"
                    },
                    time: results.times[k],
                }
            })
            .collect();
        Self {
            model: results.name.clone(),
            steps: results.steps(),
            end_time: results.times.last().copied(),
            violations: results
                .violations
                .iter()
                .map(|v| ViolationSummary::new(v, results))
                .collect(),
            start: Reading::at(results, 0),
            end: Reading::at(results, results.steps()),
            peak_drivers,
            warnings: load_warnings
                .iter()
                .chain(&results.warnings)
                .cloned()
                .collect(),
        }
    }
}
