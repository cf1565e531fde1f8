//! Kinematic simulation over a time grid: positions, velocities, accelerations and
//! driver torques at every step, collected into [`SimulationResults`].
use nalgebra::{Matrix3, Vector3};

use super::data::{
    MechanismData, SolverOptions, get_driver_force, get_joint_reaction, get_marker_acceleration,
    get_marker_pose, get_marker_velocity, get_part_pose,
};
use super::element::{Freedom, Geometry, JointId, JointType, MarkerId, PartId};
use super::error::MbdError;
use super::forward::{Formulation, ForwardOptions, forward, recursive_tree};
use super::mechanism::{
    DEFAULT_END_TIME, DEFAULT_STEPS, LoadedMechanism, Mechanism, SimulationSettings,
};
use super::solve::assemble;
use super::stages::get_joint_rates;
use super::violations::{Tracker, Violation};
use crate::model::DisplayUnits;
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Options of [`simulate`]: the time grid, the output markers and the solver. `None`
/// takes the built-in value ([`DEFAULT_END_TIME`], [`DEFAULT_STEPS`],
/// [`Mechanism::default_outputs`]); a model file's `[simulation]` settings come as
/// [`SimulationSettings::options`] (or fill the `None`s with [`Self::or_settings`]).
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationOptions {
    /// End time (s); the run starts at 0.
    pub end: Option<f64>,
    /// Number of steps (the results hold `steps + 1` instants).
    pub steps: Option<usize>,
    /// Markers whose motion is recorded.
    pub outputs: Option<Vec<MarkerId>>,
    /// Solver settings.
    pub solver: SolverOptions,
    /// Whether to look for joint-limit and floor violations (default true).
    pub check_violations: bool,
    /// Which formulation steps the run (default: recursive where it applies).
    pub formulation: Formulation,
}

impl Default for SimulationOptions {
    fn default() -> Self {
        Self {
            end: None,
            steps: None,
            outputs: None,
            solver: SolverOptions::default(),
            check_violations: true,
            formulation: Formulation::Auto,
        }
    }
}

impl SimulationOptions {
    /// These options with every `None` (end, steps, outputs) taken from `settings`.
    pub fn or_settings(self, settings: &SimulationSettings) -> Self {
        Self {
            end: self.end.or(Some(settings.end)),
            steps: self.steps.or(Some(settings.steps)),
            outputs: self.outputs.or_else(|| Some(settings.outputs.clone())),
            ..self
        }
    }

    /// The per-instant part of these options, for [`forward`].
    pub fn forward_options(&self) -> ForwardOptions {
        ForwardOptions {
            solver: self.solver,
            formulation: self.formulation,
        }
    }
}

/// Time series of one joint (SI: rad or m, per s, per s^2; N m or N).
#[derive(Debug, Clone, PartialEq)]
pub struct JointSeries {
    /// Joint name.
    pub name: String,
    /// Joint type.
    pub kind: JointType,
    /// What `displacement` measures; `None` (fixed, spherical, universal, planar
    /// joints): the four scalar series are empty.
    pub freedom: Option<Freedom>,
    /// `[lower, upper]` range (infinite when unlimited).
    pub limits: [f64; 2],
    /// Whether a motion drives this joint.
    pub driven: bool,
    /// Displacement, continuous over turns.
    pub displacement: Vec<f64>,
    /// Its time derivative.
    pub velocity: Vec<f64>,
    /// Its second time derivative.
    pub acceleration: Vec<f64>,
    /// Driver torque (N m, revolute) or force (N, translational) that the motion applies
    /// to the part of marker i, positive along the displacement; zeros when not driven.
    pub torque: Vec<f64>,
    /// Joint reaction force on the part of marker i, world (N); motions excluded.
    pub reaction_force: Vec<V3>,
    /// Joint reaction torque on that part about marker i's origin, world (N m).
    pub reaction_torque: Vec<V3>,
}

/// Time series of one output marker (SI, world coordinates).
#[derive(Debug, Clone, PartialEq)]
pub struct MarkerSeries {
    /// Marker name.
    pub name: String,
    /// The part it is fixed on.
    pub part: String,
    /// Origin position (m).
    pub position: Vec<V3>,
    /// Origin velocity (m/s).
    pub velocity: Vec<V3>,
    /// Origin acceleration (m/s^2).
    pub acceleration: Vec<V3>,
    /// Axes: `world_from_marker` rotation.
    pub orientation: Vec<Matrix3<f64>>,
}

/// Everything a kinematic run produced, for tables, plots, animation and reports.
///
/// Index `k` of every series is the instant `times[k]`. Parts are the moving parts in
/// model order (ground excluded); `part_poses[k][p]` is `world_from_part` of part `p` at
/// step `k`, with the part frame at the centre of mass and world axes at the declared
/// positions, so the shape `part_geometry[p]` (declared world coordinates) is drawn at
/// step k by [`SimulationResults::part_shape`].
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationResults {
    /// Model name.
    pub name: String,
    /// Instants (s), `steps + 1` of them from 0 to the end time.
    pub times: Vec<f64>,
    /// Every joint, in model order.
    pub joints: Vec<JointSeries>,
    /// The output markers.
    pub markers: Vec<MarkerSeries>,
    /// Moving part names.
    pub part_names: Vec<String>,
    /// Moving part shapes at the declared positions.
    pub part_geometry: Vec<Option<Geometry>>,
    /// `world_from_part` at the declared positions.
    pub part_declared: Vec<Pose>,
    /// `world_from_part` per step per moving part.
    pub part_poses: Vec<Vec<Pose>>,
    /// Joint-limit and floor-clearance violations, by first time.
    pub violations: Vec<Violation>,
    /// Warnings of the run: redundant equations dropped, parts without mass (the load
    /// warnings are the loader's: [`LoadedMechanism::warnings`](super::LoadedMechanism)).
    pub warnings: Vec<String>,
    /// The floor height (m), if the model has a floor.
    pub floor: Option<f64>,
    /// Units of the model file, for printing.
    pub display: DisplayUnits,
}

impl SimulationResults {
    /// Number of steps (instants minus one).
    pub fn steps(&self) -> usize {
        self.times.len().saturating_sub(1)
    }

    /// The rigid displacement of moving part `p` from its declared pose at step `k`
    /// (maps declared world coordinates to world coordinates at step k).
    pub fn part_displacement(&self, k: usize, p: usize) -> Pose {
        self.part_poses[k][p].compose(&self.part_declared[p].inverse())
    }

    /// The shape of moving part `p` at step `k`, in world coordinates.
    pub fn part_shape(&self, k: usize, p: usize) -> Option<Geometry> {
        self.part_geometry[p]
            .as_ref()
            .map(|g| g.transformed(&self.part_displacement(k, p)))
    }

    /// The series of the joint called `name`.
    pub fn joint(&self, name: &str) -> Option<&JointSeries> {
        self.joints.iter().find(|j| j.name == name)
    }

    /// The series of the output marker called `name`.
    pub fn marker(&self, name: &str) -> Option<&MarkerSeries> {
        self.markers.iter().find(|m| m.name == name)
    }
}

/// Checks simulation options against a mechanism: `(end, steps)`.
pub(crate) fn grid(options: &SimulationOptions) -> Result<(f64, usize), MbdError> {
    let end = options.end.unwrap_or(DEFAULT_END_TIME);
    let steps = options.steps.unwrap_or(DEFAULT_STEPS);
    if !(end.is_finite() && end > 0.0) {
        return Err(MbdError::Options(format!(
            "end time must be a positive number of seconds, got {end}"
        )));
    }
    if end > crate::limits::MAX_END_TIME {
        return Err(MbdError::Options(crate::limits::exceeded(
            "the end time",
            format!("{end:e} s"),
            format!("{:e} s", crate::limits::MAX_END_TIME),
        )));
    }
    if steps == 0 || steps > crate::limits::MAX_STEPS {
        return Err(MbdError::Options(format!(
            "steps must be 1 to {}, got {steps}",
            crate::limits::MAX_STEPS
        )));
    }
    Ok((end, steps))
}

/// The output markers of a run, checked against the mechanism.
fn outputs(mech: &Mechanism, options: &SimulationOptions) -> Result<Vec<MarkerId>, MbdError> {
    let outputs = options
        .outputs
        .clone()
        .unwrap_or_else(|| mech.default_outputs());
    if let Some(m) = outputs.iter().find(|m| m.0 >= mech.markers.len()) {
        return Err(MbdError::Options(format!(
            "output marker {} does not exist (the mechanism has {} markers)",
            m.0,
            mech.markers.len()
        )));
    }
    Ok(outputs)
}

/// Runs a kinematic simulation from t = 0 to the end time: assembles, then at every
/// step runs [`forward`] (positions, velocities, accelerations and forces by inverse
/// dynamics), records every joint, the output markers and the part poses, and looks for
/// joint-limit and floor violations (first crossings found by root-finding between
/// steps). The grid and the output markers are the options' (see
/// [`SimulationOptions`]). Needs 0 degrees of freedom ([`MbdError::NotKinematic`]
/// otherwise).
pub fn simulate(
    mech: &Mechanism,
    options: &SimulationOptions,
) -> Result<SimulationResults, MbdError> {
    let (end, steps) = grid(options)?;
    let outputs = outputs(mech, options)?;
    let opts = &options.solver;
    let forward_options = options.forward_options();
    let n = steps + 1;
    // What the run keeps per step: each free joint's value, speed, acceleration and
    // torque, every joint's reaction (6), each output marker's position, velocity,
    // acceleration and orientation (13), each part's pose (12).
    let per_step = mech.joints.iter().filter(|j| j.freedom.is_some()).count() * 4
        + mech.joints.len() * 6
        + outputs.len() * 13
        + (mech.parts.len() - 1) * 12
        + 1;
    let values = n as u64 * per_step as u64;
    if values > crate::limits::MAX_RESULT_VALUES {
        return Err(MbdError::Options(crate::limits::exceeded(
            &format!("the number of values {n} steps of this mechanism keep ({per_step} a step)"),
            values,
            crate::limits::MAX_RESULT_VALUES,
        )));
    }
    let mut data = MechanismData::new(mech);
    let assembly = assemble(mech, &mut data, opts)?;
    if assembly.dof > 0 {
        return Err(MbdError::NotKinematic { dof: assembly.dof });
    }
    let mut warnings: Vec<String> = Vec::new();
    for &k in &assembly.redundant {
        warnings.push(format!(
            "redundant equation dropped: {}",
            mech.equation_name(k)
        ));
    }
    let massless: Vec<&str> = mech.parts[1..]
        .iter()
        .filter(|p| p.mass.is_none())
        .map(|p| p.name.as_str())
        .collect();
    if !massless.is_empty() {
        warnings.push(format!(
            "parts without mass (their inertia is left out of the torques): {}",
            massless.join(", ")
        ));
    }

    let mut joints: Vec<JointSeries> = mech
        .joints
        .iter()
        .enumerate()
        .map(|(k, j)| {
            let cap = if j.freedom.is_some() { n } else { 0 };
            JointSeries {
                name: j.name.clone(),
                kind: j.kind,
                freedom: j.freedom,
                limits: j.limits,
                driven: mech.motion_of(JointId(k)).is_some(),
                displacement: Vec::with_capacity(cap),
                velocity: Vec::with_capacity(cap),
                acceleration: Vec::with_capacity(cap),
                torque: Vec::with_capacity(cap),
                reaction_force: Vec::with_capacity(n),
                reaction_torque: Vec::with_capacity(n),
            }
        })
        .collect();
    let mut markers: Vec<MarkerSeries> = outputs
        .iter()
        .map(|&m| MarkerSeries {
            name: mech.markers[m.0].name.clone(),
            part: mech.parts[mech.markers[m.0].part.0].name.clone(),
            position: Vec::with_capacity(n),
            velocity: Vec::with_capacity(n),
            acceleration: Vec::with_capacity(n),
            orientation: Vec::with_capacity(n),
        })
        .collect();
    let np = mech.parts.len() - 1;
    let mut part_poses: Vec<Vec<Pose>> = (0..n).map(|_| Vec::with_capacity(np)).collect();
    let mut times = Vec::with_capacity(n);
    let motion_of: Vec<Option<usize>> = (0..mech.joints.len())
        .map(|k| mech.motion_of(JointId(k)).map(|m| m.0))
        .collect();
    let mut tracker = options.check_violations.then(|| Tracker::new(mech, &data));

    // An open chain with every joint driven needs no solving: the recursive solver.
    let recursive = recursive_tree(mech, options.formulation)?.is_some();
    for (k, poses) in part_poses.iter_mut().enumerate() {
        let t = if k == steps {
            end
        } else {
            end * k as f64 / steps as f64
        };
        if k > 0 {
            if let Some(tr) = tracker.as_mut() {
                tr.snapshot(&data);
            }
        }
        forward(mech, &mut data, t, &forward_options)?;
        times.push(t);
        for (j, s) in joints.iter_mut().enumerate() {
            let id = JointId(j);
            if s.freedom.is_some() {
                // A driven joint of the recursive solver moves as its drive says.
                let (v, a) = match (recursive, motion_of[j]) {
                    (true, Some(m)) => (data.drive[m][1], data.drive[m][2]),
                    _ => get_joint_rates(mech, &data, id).unwrap_or((0.0, 0.0)),
                };
                s.displacement.push(data.disp[j]);
                s.velocity.push(v);
                s.acceleration.push(a);
                s.torque.push(
                    motion_of[j].map_or(0.0, |m| get_driver_force(mech, &data, super::MotionId(m))),
                );
            }
            let (f, tq) = get_joint_reaction(mech, &data, id);
            s.reaction_force.push(f);
            s.reaction_torque.push(tq);
        }
        for (s, &m) in markers.iter_mut().zip(&outputs) {
            let pose = get_marker_pose(mech, &data, m);
            s.position.push(pose.translation);
            s.orientation.push(pose.rotation);
            s.velocity.push(get_marker_velocity(mech, &data, m));
            s.acceleration.push(get_marker_acceleration(mech, &data, m));
        }
        for p in 1..=np {
            poses.push(get_part_pose(&data, PartId(p)));
        }
        if let Some(tr) = tracker.as_mut() {
            tr.check(mech, &data, k, opts)?;
        }
    }
    let violations = tracker.map_or_else(Vec::new, |tr| tr.finish(mech));
    Ok(SimulationResults {
        name: mech.name.clone(),
        times,
        joints,
        markers,
        part_names: mech.parts[1..].iter().map(|p| p.name.clone()).collect(),
        part_geometry: mech.parts[1..].iter().map(|p| p.geometry.clone()).collect(),
        part_declared: mech.parts[1..].iter().map(|p| p.declared_pose()).collect(),
        part_poses,
        violations,
        warnings,
        floor: mech.floor,
        display: mech.display,
    })
}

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

impl SimulationSettings {
    /// Simulation options with this grid and these outputs, every other option at its
    /// default.
    pub fn options(&self) -> SimulationOptions {
        SimulationOptions {
            end: Some(self.end),
            steps: Some(self.steps),
            outputs: Some(self.outputs.clone()),
            ..Default::default()
        }
    }
}

impl LoadedMechanism {
    /// [`SimulationSettings::options`] of the file's settings.
    pub fn simulation_options(&self) -> SimulationOptions {
        self.settings.options()
    }
}

#[cfg(test)]
mod report_tests {
    use super::*;
    use crate::mbd::{ForwardOptions, LoadedMechanism, MotionId, forward};
    use crate::model::UrdfOptions;
    use std::f64::consts::{PI, TAU};

    const PENDULUM: &str = r#"name = "pendulum"
[units]
length = "m"
angle = "deg"
[mechanism]
gravity = [0, 0, -9.80665]
[[mechanism.parts]]
name = "rod"
mass = 2
cm = [0, 0, -0.5]
inertia = [0.18, 0.2, 0.05, 0, 0, 0]
[[mechanism.markers]]
name = "pivot_rod"
part = "rod"
rpy = [-90, 0, 0]
[[mechanism.markers]]
name = "pivot_ground"
part = "ground"
rpy = [-90, 0, 0]
[[mechanism.joints]]
name = "pivot"
type = "revolute"
i = "pivot_rod"
j = "pivot_ground"
[[mechanism.motions]]
joint = "pivot"
function = "30d*sin(360d*time)"
[simulation]
end = 1
steps = 100
outputs = ["pivot_rod"]
"#;

    #[test]
    fn loading_keeps_the_run_settings_out_of_the_mechanism() {
        let loaded = LoadedMechanism::parse(PENDULUM, "p.toml").unwrap();
        let rod = loaded.mechanism.marker_id("pivot_rod").unwrap();
        assert_eq!(
            loaded.settings,
            SimulationSettings {
                end: 1.0,
                steps: 100,
                outputs: vec![rod]
            }
        );
        // Without the settings a run takes the built-in grid and every marker off ground.
        let res = simulate(&loaded.mechanism, &SimulationOptions::default()).unwrap();
        assert_eq!((res.steps(), *res.times.last().unwrap()), (500, 5.0));
        assert_eq!(loaded.mechanism.default_outputs(), vec![rod]);
        // With them, the file's grid; an explicit value wins over the file.
        let res = simulate(&loaded.mechanism, &loaded.simulation_options()).unwrap();
        assert_eq!((res.steps(), *res.times.last().unwrap()), (100, 1.0));
        let o = SimulationOptions {
            steps: Some(10),
            ..Default::default()
        }
        .or_settings(&loaded.settings);
        assert_eq!((o.end, o.steps), (Some(1.0), Some(10)));
        // A generated mechanism reports its gripper; its default sweep spans the run.
        let puma = LoadedMechanism::load("puma560", &UrdfOptions::default()).unwrap();
        let g = puma.mechanism.marker_id("gripper").unwrap();
        assert_eq!(puma.settings.outputs, vec![g]);
        let mut short = puma.clone();
        short.settings.end = 2.0;
        let (driven, note) = short.with_default_drive();
        assert!(note.unwrap().contains("over 2 s"));
        let res = simulate(&driven.mechanism, &driven.simulation_options()).unwrap();
        // A rest-to-rest cosine move of 45 deg (or 90 % of the room) over the 2 s run:
        // at rest at the end, halfway at 1 s.
        let s = &res.joints[0];
        assert!(s.velocity[500].abs() < 1e-12);
        let amp = s.displacement[500];
        assert!((s.displacement[250] - amp / 2.0).abs() < 1e-12, "{amp}");
        assert!(amp.abs() <= PI / 4.0 + 1e-12 && amp.abs() > 0.1);
    }

    #[test]
    fn forward_gives_the_pendulum_torque_by_both_formulations() {
        let mech = LoadedMechanism::parse(PENDULUM, "p.toml")
            .unwrap()
            .mechanism;
        assert!(mech.is_recursive());
        let (m, l, g) = (2.0, 0.5, 9.80665);
        let amp = 30f64.to_radians();
        for formulation in [Formulation::Auto, Formulation::Cartesian] {
            let opts = ForwardOptions {
                formulation,
                ..Default::default()
            };
            let mut data = MechanismData::new(&mech);
            for t in [0.3, 0.35, 0.35, 0.8] {
                forward(&mech, &mut data, t, &opts).unwrap();
                // M = m g l sin(theta) + (I_cm + m l^2) theta'' for theta = A sin(2 pi t).
                let theta = amp * (TAU * t).sin();
                let theta_dd = -amp * TAU * TAU * (TAU * t).sin();
                let expected = m * g * l * theta.sin() + (0.2 + m * l * l) * theta_dd;
                let got = get_driver_force(&mech, &data, MotionId(0));
                assert!(
                    (got - expected).abs() < 1e-9,
                    "{formulation:?} t = {t}: {got} vs {expected}"
                );
                // The centre of mass on its circle of radius l below the pivot, turned
                // about the joint's z, world +y (marker rpy -90 deg about x).
                let p = get_part_pose(&data, PartId(1)).translation;
                let want = V3::new(-l * theta.sin(), 0.0, -l * theta.cos());
                assert!((p - want).norm() < 1e-10, "{p} vs {want}");
                assert_eq!(data.time(), t);
            }
        }
        // Sizes are checked; the recursive solver is refused where it does not apply.
        let other = LoadedMechanism::load("eggplant", &Default::default()).unwrap();
        let mut wrong = MechanismData::new(&other.mechanism);
        assert!(forward(&mech, &mut wrong, 0.1, &ForwardOptions::default()).is_err());
        let velocity = PENDULUM.replace(
            "function = \"30d*sin(360d*time)\"",
            "type = \"velocity\"\ninitial = 0\nfunction = \"30d*360d*cos(360d*time)\"",
        );
        let vmech = LoadedMechanism::parse(&velocity, "v.toml")
            .unwrap()
            .mechanism;
        assert!(!vmech.is_recursive());
        let recursive = ForwardOptions {
            formulation: Formulation::Recursive,
            ..Default::default()
        };
        let mut data = MechanismData::new(&vmech);
        assert!(forward(&vmech, &mut data, 0.1, &recursive).is_err());
        forward(&vmech, &mut data, 0.1, &ForwardOptions::default()).unwrap();
        let theta = get_joint_rates(&vmech, &data, JointId(0)).unwrap();
        assert!(
            (theta.0 - amp * TAU * (TAU * 0.1f64).cos()).abs() < 1e-8,
            "{theta:?}"
        );
    }

    #[test]
    fn forward_is_what_simulate_records() {
        let loaded = LoadedMechanism::load("eggplant", &Default::default()).unwrap();
        let mech = &loaded.mechanism;
        let options = SimulationOptions {
            steps: Some(50),
            ..loaded.simulation_options()
        };
        let res = simulate(mech, &options).unwrap();
        let mut data = MechanismData::new(mech);
        let opts = options.forward_options();
        for k in [0, 17, 50] {
            forward(mech, &mut data, res.times[k], &opts).unwrap();
            for (j, s) in res.joints.iter().enumerate() {
                let Some(m) = mech.motion_of(JointId(j)) else {
                    continue;
                };
                assert_eq!(get_driver_force(mech, &data, m), s.torque[k]);
            }
            let mark = mech.marker_id("mark_21").unwrap();
            assert_eq!(
                get_marker_pose(mech, &data, mark).translation,
                res.marker("mark_21").unwrap().position[k]
            );
        }
    }

    #[test]
    fn simulation_summary_of_the_paper_run_by_hand() {
        let loaded = LoadedMechanism::load("eggplant", &Default::default()).unwrap();
        let options = SimulationOptions {
            steps: Some(100),
            ..loaded.simulation_options()
        };
        let res = simulate(&loaded.mechanism, &options).unwrap();
        let load_warnings = vec!["a load warning".to_string()];
        let s = SimulationSummary::new(&res, &load_warnings);
        assert_eq!(
            (s.model.as_str(), s.steps, s.end_time),
            ("eggplant", 100, Some(5.0))
        );
        // The end effector's centre of mass: 350 + 350 + 90 mm out, 340 mm up (SI).
        let m0 = &s.start.markers["mark_21"];
        assert!((m0.position[0] - 0.79).abs() < 1e-12 && (m0.position[2] - 0.34).abs() < 1e-12);
        assert_eq!((s.start.length_unit, s.start.angle_unit), ("mm", "deg"));
        assert_eq!(s.end.time, 5.0);
        // Waist 180d sin(75d t - 90d) + 180d: past 180 deg at 75 t = 90 (t = 1.2 s), its
        // extreme 360 deg at 75 t - 90 = 90 (t = 2.4 s).
        let waist = s
            .violations
            .iter()
            .find(|v| v.kind == "joint_limit" && v.joint.as_deref() == Some("waist"))
            .unwrap();
        assert_eq!((waist.kind, waist.unit), ("joint_limit", "rad"));
        assert!((waist.time - 1.2).abs() < 1e-6);
        assert!((waist.value - TAU).abs() < 1e-9 && (waist.limit.unwrap() - PI).abs() < 1e-12);
        assert!((waist.extreme_time.unwrap() - 2.4).abs() < 1e-9);
        // Wrist 80d sin(145d t - 90d) + 80d: past 120 deg at 145 t - 90 = 30.
        let wrist = s
            .violations
            .iter()
            .find(|v| v.kind == "joint_limit" && v.joint.as_deref() == Some("wrist"))
            .unwrap();
        assert!((wrist.time - 120.0 / 145.0).abs() < 1e-6);
        // Its extreme: at most the drive's 160 deg, at least the largest recorded value.
        let recorded = res.joint("wrist").unwrap().displacement.iter().copied();
        assert!(wrist.value <= 160f64.to_radians() + 1e-9);
        assert!(wrist.value >= recorded.fold(f64::MIN, f64::max) - 1e-12);
        let floor = s.violations.iter().find(|v| v.kind == "floor").unwrap();
        assert_eq!((floor.unit, floor.limit), ("m", None));
        assert!(
            floor.value > 0.0 && floor.value < 1.0,
            "depth in m: {}",
            floor.value
        );
        assert_eq!(s.peak_drivers.len(), 4);
        assert!(s.peak_drivers.iter().all(|p| p.unit == "N m"));
        assert_eq!(s.warnings[0], "a load warning");
        assert_eq!(s.warnings.len(), 1 + res.warnings.len());
        let v = serde_json::to_value(&s).unwrap();
        let all = v["violations"].as_array().unwrap();
        let joint = all.iter().find(|x| x["kind"] == "joint_limit").unwrap();
        assert!(joint.get("deepest_time").is_none() && joint.get("marker").is_none());
        let floor = all.iter().find(|x| x["kind"] == "floor").unwrap();
        assert!(floor.get("limit").is_none() && floor.get("joint").is_none());
        assert!(v["start"]["markers"]["mark_21"]["rpy"].is_array());
    }
}
