//! Kinematic simulation over a time grid: positions, velocities, accelerations and
//! driver torques at every step, collected into [`SimulationResults`].
use nalgebra::{Matrix3, Vector3};

use super::data::{
    MechanismData, SolverOptions, get_driver_force, get_joint_reaction, get_marker_acceleration,
    get_marker_pose, get_marker_velocity, get_part_pose,
};
use super::element::{Freedom, JointId, JointType, MarkerId, MotionId, PartId};
use super::error::MbdError;
use super::forward::{Formulation, ForwardOptions, forward, recursive_tree};
use super::mechanism::{
    DEFAULT_END_TIME, DEFAULT_STEPS, LoadedMechanism, Mechanism, SimulationSettings,
};
use super::solve::{Assembly, assemble};
use super::stages::get_joint_rates;
use super::tracker::Tracker;
use super::violations::Violation;
use crate::model::DisplayUnits;
use crate::shape::Shape;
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

    /// Checks the time grid against [`limits`](crate::limits): the end time positive and
    /// at most `MAX_END_TIME`, the steps 1 to `MAX_STEPS` (the defaults where `None`).
    /// [`simulate`] checks it too; a front end calls it to refuse bad values before
    /// loading anything.
    pub fn validate(&self) -> Result<(), MbdError> {
        grid(self).map(|_| ())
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
    pub part_geometry: Vec<Option<Shape>>,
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
    pub fn part_shape(&self, k: usize, p: usize) -> Option<Shape> {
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
            "end: must be positive (seconds), got {end}"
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
            "steps: must be 1 to {}, got {steps}",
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
    check_result_size(mech, &outputs, n)?;
    let mut data = MechanismData::new(mech);
    let assembly = assemble(mech, &mut data, opts)?;
    if assembly.dof > 0 {
        return Err(MbdError::NotKinematic { dof: assembly.dof });
    }
    let warnings = assembly_warnings(mech, &assembly);
    let mut joints = joint_series(mech, n);
    let mut markers = marker_series(mech, &outputs, n);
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
        record_joints(mech, &data, recursive, &motion_of, &mut joints);
        record_markers(mech, &data, &outputs, &mut markers);
        poses.extend((1..=np).map(|p| get_part_pose(&data, PartId(p))));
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

/// Refuses a run whose results would exceed [`MAX_RESULT_VALUES`](crate::limits::MAX_RESULT_VALUES).
/// What the run keeps per step: each free joint's value, speed, acceleration and torque,
/// every joint's reaction (6), each output marker's position, velocity, acceleration and
/// orientation (13), each part's pose (12).
fn check_result_size(mech: &Mechanism, outputs: &[MarkerId], n: usize) -> Result<(), MbdError> {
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
    Ok(())
}

/// The run's warnings from assembly: redundant equations dropped, parts without mass.
fn assembly_warnings(mech: &Mechanism, assembly: &Assembly) -> Vec<String> {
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
    warnings
}

/// Empty series of every joint, sized for `n` steps.
fn joint_series(mech: &Mechanism, n: usize) -> Vec<JointSeries> {
    mech.joints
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
        .collect()
}

/// Empty series of the output markers, sized for `n` steps.
fn marker_series(mech: &Mechanism, outputs: &[MarkerId], n: usize) -> Vec<MarkerSeries> {
    outputs
        .iter()
        .map(|&m| MarkerSeries {
            name: mech.markers[m.0].name.clone(),
            part: mech.parts[mech.markers[m.0].part.0].name.clone(),
            position: Vec::with_capacity(n),
            velocity: Vec::with_capacity(n),
            acceleration: Vec::with_capacity(n),
            orientation: Vec::with_capacity(n),
        })
        .collect()
}

/// One step of every joint: value, speed, acceleration and driver torque of the free
/// ones, the reaction of all. A driven joint of the recursive solver moves as its drive
/// says.
#[inline]
fn record_joints(
    mech: &Mechanism,
    data: &MechanismData,
    recursive: bool,
    motion_of: &[Option<usize>],
    joints: &mut [JointSeries],
) {
    for (j, s) in joints.iter_mut().enumerate() {
        let id = JointId(j);
        if s.freedom.is_some() {
            let (v, a) = match (recursive, motion_of[j]) {
                (true, Some(m)) => (data.drive[m][1], data.drive[m][2]),
                _ => get_joint_rates(mech, data, id).unwrap_or((0.0, 0.0)),
            };
            s.displacement.push(data.disp[j]);
            s.velocity.push(v);
            s.acceleration.push(a);
            s.torque
                .push(motion_of[j].map_or(0.0, |m| get_driver_force(mech, data, MotionId(m))));
        }
        let (f, tq) = get_joint_reaction(mech, data, id);
        s.reaction_force.push(f);
        s.reaction_torque.push(tq);
    }
}

/// One step of every output marker: position, orientation, velocity, acceleration.
#[inline]
fn record_markers(
    mech: &Mechanism,
    data: &MechanismData,
    outputs: &[MarkerId],
    markers: &mut [MarkerSeries],
) {
    for (s, &m) in markers.iter_mut().zip(outputs) {
        let pose = get_marker_pose(mech, data, m);
        s.position.push(pose.translation);
        s.orientation.push(pose.rotation);
        s.velocity.push(get_marker_velocity(mech, data, m));
        s.acceleration.push(get_marker_acceleration(mech, data, m));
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
mod report_tests;
