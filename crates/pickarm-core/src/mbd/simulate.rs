//! Kinematic simulation over a time grid: positions, velocities, accelerations and
//! driver torques at every step, collected into [`SimulationResults`].
use nalgebra::{Matrix3, Vector3};

use super::data::{
    MechanismData, SolverOptions, get_driver_force, get_joint_reaction, get_marker_acceleration,
    get_marker_pose, get_marker_velocity, get_part_pose,
};
use super::error::MbdError;
use super::mechanism::{Freedom, Geometry, JointId, JointType, MarkerId, Mechanism, PartId};
use super::solve::{assemble, solve_position};
use super::stages::{get_joint_rates, solve_acceleration, solve_forces, solve_velocity};
use super::violations::{Tracker, Violation};
use crate::model::DisplayUnits;
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Options of [`simulate`]; `None` takes the model file's `[simulation]` value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SimulationOptions {
    /// End time (s); the run starts at 0.
    pub end: Option<f64>,
    /// Number of steps (the results hold `steps + 1` instants).
    pub steps: Option<usize>,
    /// Solver settings.
    pub solver: SolverOptions,
    /// Whether to look for joint-limit and floor violations (default true).
    pub check_violations: bool,
    /// Which formulation steps the run (default: recursive where it applies).
    pub formulation: Formulation,
}

/// How a kinematic run is solved at each step.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Formulation {
    /// The recursive (joint-coordinate) solver for open chains with every joint driven
    /// by a displacement motion, else the Cartesian one.
    #[default]
    Auto,
    /// Absolute coordinates with Newton-Raphson on the constraint equations (any
    /// mechanism with 0 degrees of freedom: closed loops, velocity motions).
    Cartesian,
    /// The recursive solver (an error when the mechanism does not allow it).
    Recursive,
}

impl Default for SimulationOptions {
    fn default() -> Self {
        Self {
            end: None,
            steps: None,
            solver: SolverOptions::default(),
            check_violations: true,
            formulation: Formulation::Auto,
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
    /// Redundant equations dropped, parts without mass, load warnings.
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
pub(crate) fn grid(
    mech: &Mechanism,
    options: &SimulationOptions,
) -> Result<(f64, usize), MbdError> {
    let end = options.end.unwrap_or(mech.simulation.end);
    let steps = options.steps.unwrap_or(mech.simulation.steps);
    if !(end.is_finite() && end > 0.0) {
        return Err(MbdError::Options(format!(
            "end time must be a positive number of seconds, got {end}"
        )));
    }
    if steps == 0 || steps > 100_000_000 {
        return Err(MbdError::Options(format!(
            "steps must be 1 to 100000000, got {steps}"
        )));
    }
    Ok((end, steps))
}

/// Runs a kinematic simulation from t = 0 to the end time: assembles, then at every
/// step solves positions, velocities, accelerations and forces (inverse dynamics),
/// records every joint, the output markers and the part poses, and looks for
/// joint-limit and floor violations (first crossings found by root-finding between
/// steps). Needs 0 degrees of freedom ([`MbdError::NotKinematic`] otherwise).
pub fn simulate(
    mech: &Mechanism,
    options: &SimulationOptions,
) -> Result<SimulationResults, MbdError> {
    let (end, steps) = grid(mech, options)?;
    let opts = &options.solver;
    let n = steps + 1;
    let mut data = MechanismData::new(mech);
    let assembly = assemble(mech, &mut data, opts)?;
    if assembly.dof > 0 {
        return Err(MbdError::NotKinematic { dof: assembly.dof });
    }
    let mut warnings: Vec<String> = mech.warnings.clone();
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
    let outputs: &[MarkerId] = &mech.simulation.outputs;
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
    let tree = match options.formulation {
        Formulation::Cartesian => None,
        Formulation::Auto | Formulation::Recursive => super::recursive::Tree::of(mech),
    };
    if options.formulation == Formulation::Recursive && tree.is_none() {
        return Err(MbdError::Options(
            "the recursive solver needs an open chain with every joint driven by a displacement motion".into(),
        ));
    }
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
        match &tree {
            Some(tree) => super::recursive::solve_tree(mech, tree, &mut data, t)?,
            None => {
                if k > 0 {
                    solve_position(mech, &mut data, t, opts)?;
                }
                solve_velocity(mech, &mut data)?;
                solve_acceleration(mech, &mut data)?;
                solve_forces(mech, &mut data)?;
            }
        }
        times.push(t);
        for (j, s) in joints.iter_mut().enumerate() {
            let id = JointId(j);
            if s.freedom.is_some() {
                // A driven joint of the recursive solver moves as its drive says.
                let (v, a) = match (&tree, motion_of[j]) {
                    (Some(_), Some(m)) => (data.drive[m][1], data.drive[m][2]),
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
        for (s, &m) in markers.iter_mut().zip(outputs) {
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
