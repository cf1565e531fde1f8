//! Can the arm pick this fruit from this platform stop, and how: every verified IK
//! solution at the grasp with the wanted approach (or one within the tolerance cone),
//! within the joint limits, collision-free at the grasp and along the straight approach
//! from the pre-grasp point. The ways that work are kept ([`GraspOption`]); the sequencer
//! picks among them the fastest from where the arm is. When none works, the reason of the
//! candidate that got furthest is returned ([`Unpicked`]).
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use super::PickTask;
use super::collision::World;
use super::line::{LineError, LineMotion, follow_line};
use super::scenario::ApproachDirection;
use crate::kinematics::ik::{
    IkError, IkMethod, IkOptions, IkRequest, OrientationGoal, Redundancy, Selection, arm_planes,
    solve_ik_with,
};
use crate::kinematics::{KinematicsData, gripper_pose, wrap_angle};
use crate::model::Model;

type V3 = Vector3<f64>;

/// At most this many ways to pick one fruit are kept for the sequencer.
pub const MAX_OPTIONS: usize = 4;

/// Gripper rolls about the approach tried for arms that control the full orientation
/// (every 90 deg).
pub const ROLLS: usize = 4;

/// One way to pick a fruit.
#[derive(Debug, Clone)]
pub struct GraspOption {
    /// Joint values at the grasp (SI), verified by forward kinematics.
    pub grasp: Vec<f64>,
    /// Joint values at the pre-grasp point (the start of the approach).
    pub pre_grasp: Vec<f64>,
    /// The straight approach, pre-grasp to grasp (the retreat is it reversed).
    pub approach: LineMotion,
    /// The closed-form branch, described (`None` for a numeric solution).
    pub branch: Option<String>,
    /// The approach used (world, unit) and its angle from the wanted one (rad).
    pub approach_direction: V3,
    /// Angle between the approach used and the wanted one (rad).
    pub deviation: f64,
}

/// Why a fruit is not picked.
#[derive(Debug, Clone, PartialEq)]
pub enum Unpicked {
    /// No IK solution reaches the grasp point.
    OutOfReach(String),
    /// The grasp is reachable but not with the approach (outside the tolerance cone), or
    /// the straight approach cannot be followed.
    ApproachImpossible(String),
    /// Every solution has a joint outside its range.
    OutsideLimits(String),
    /// Every solution within the limits touches an obstacle (the first one named).
    Collision {
        /// What was hit.
        with: String,
        /// Where (at the grasp, on the approach, on the move ...).
        during: String,
    },
    /// A platform is configured and the fruit is out of reach from every stop.
    NotCovered,
}

impl Unpicked {
    /// The reason, as reported: `out of reach`, `approach impossible`, `outside the joint
    /// limits`, `collision with ...`, `not covered by any platform stop`.
    pub fn reason(&self) -> String {
        match self {
            Self::OutOfReach(_) => "out of reach".into(),
            Self::ApproachImpossible(_) => "approach impossible".into(),
            Self::OutsideLimits(_) => "outside the joint limits".into(),
            Self::Collision { with, .. } => format!("collision with {with}"),
            Self::NotCovered => "not covered by any platform stop".into(),
        }
    }
    /// One sentence of detail.
    pub fn detail(&self) -> String {
        match self {
            Self::OutOfReach(d) | Self::ApproachImpossible(d) | Self::OutsideLimits(d) => d.clone(),
            Self::Collision { with, during } => format!("the arm touches {with} {during}"),
            Self::NotCovered => "out of reach from every platform stop".into(),
        }
    }
    /// How far the check got (a later stage explains more): reach < approach < limits <
    /// collision.
    pub(crate) fn stage(&self) -> u8 {
        match self {
            Self::NotCovered => 0,
            Self::OutOfReach(_) => 1,
            Self::ApproachImpossible(_) => 2,
            Self::OutsideLimits(_) => 3,
            Self::Collision { .. } => 4,
        }
    }
}

/// The fruit as seen from one platform stop.
pub(crate) struct GraspQuery<'a> {
    /// Fruit centre, robot world (m).
    pub position: V3,
    /// The fruit's own approach (CSV), robot world.
    pub approach: Option<V3>,
    /// Plant the fruit grows on (its stem may touch the gripper end).
    pub plant: Option<usize>,
    /// Obstacles at this stop.
    pub world: &'a World,
}

/// The wanted approach: the fruit's own, the scenario's fixed one, or radial (horizontal,
/// away from the vertical axis through the robot base).
fn wanted_approach(task: &PickTask, q: &GraspQuery) -> Result<V3, Unpicked> {
    if let Some(a) = q.approach {
        return Ok(a);
    }
    match task.scenario.approach {
        ApproachDirection::Fixed(a) => Ok(a),
        ApproachDirection::Radial => {
            let base = task.model.world_from_base.translation;
            let h = V3::new(q.position.x - base.x, q.position.y - base.y, 0.0);
            if h.norm() < 1e-9 {
                return Err(Unpicked::ApproachImpossible(
                    "the fruit is on the base's vertical axis: no radial direction".into(),
                ));
            }
            Ok(h.normalize())
        }
    }
}

/// A gripper rotation with z along `a` and x as close to straight down as `a` allows,
/// turned by `roll` about `a`.
fn rotation_along(a: &V3, roll: f64) -> Matrix3<f64> {
    let down = -V3::z();
    let mut x = down - a * a.dot(&down);
    if x.norm() < 1e-6 {
        x = V3::x() - a * a.x;
    }
    let x = Rotation3::from_axis_angle(&Unit::new_normalize(*a), roll) * x.normalize();
    Matrix3::from_columns(&[x, a.cross(&x), *a])
}

/// Approach directions to try: the wanted one, or for a 4-DOF arm its projections into
/// the arm planes through the fruit that lie within the tolerance cone; for arms with a
/// full orientation and a tolerance, also six directions on the cone's rim.
fn approach_candidates(task: &PickTask, p: &V3, a: &V3) -> Result<Vec<(V3, f64)>, Unpicked> {
    let tol = task.scenario.approach_tolerance;
    let model = &task.model;
    if let Some(geo) = model.arm_geometry() {
        let Some(planes) = arm_planes(geo, p) else {
            return Ok(vec![(*a, 0.0)]);
        };
        let mut out: Vec<(V3, f64)> = Vec::new();
        let mut least = f64::INFINITY;
        for (_, n) in planes {
            let off = a.dot(&n);
            let dev = off.abs().clamp(0.0, 1.0).asin();
            least = least.min(dev);
            let proj = a - n * off;
            if dev <= tol.max(1e-9) && proj.norm() > 1e-9 {
                let d = proj.normalize();
                if !out.iter().any(|(e, _)| (e - d).norm() < 1e-12) {
                    out.push((d, dev));
                }
            }
        }
        if out.is_empty() {
            return Err(Unpicked::ApproachImpossible(format!(
                "the approach leaves the arm's plane by {:.1} deg (tolerance {:.1} deg)",
                least.to_degrees(),
                tol.to_degrees()
            )));
        }
        out.sort_by(|x, y| x.1.total_cmp(&y.1));
        return Ok(out);
    }
    let mut out = vec![(*a, 0.0)];
    if tol > 0.0 && model.dof() >= 6 {
        let r0 = rotation_along(a, 0.0);
        for k in 0..6 {
            let phi = k as f64 * std::f64::consts::TAU / 6.0;
            let tilt = r0 * V3::new(phi.cos() * tol.sin(), phi.sin() * tol.sin(), tol.cos());
            out.push((tilt.normalize(), tol));
        }
    }
    Ok(out)
}

/// IK requests for one approach direction: the approach itself (4-DOF closed form,
/// numeric for other arms below 6 joints), or full rotations at [`ROLLS`] rolls.
fn requests(model: &Model, p: &V3, a: &V3, home: &[f64]) -> Vec<IkRequest> {
    let base = IkRequest {
        position: *p,
        orientation: OrientationGoal::Approach(*a),
        from: home.to_vec(),
        method: IkMethod::Auto,
        selection: Selection::Nearest(None),
        options: IkOptions {
            max_starts: 8,
            ..IkOptions::default()
        },
        redundancy: Redundancy::Sampled(8),
    };
    if model.dof() < 6 {
        return vec![base];
    }
    (0..ROLLS)
        .map(|k| IkRequest {
            orientation: OrientationGoal::Rotation(rotation_along(
                a,
                k as f64 * std::f64::consts::TAU / ROLLS as f64,
            )),
            ..base.clone()
        })
        .collect()
}

/// Every way to pick the fruit at this stop, best first (least approach deviation, then
/// least move time from home), at most [`MAX_OPTIONS`]; or why there is none.
pub(crate) fn grasp_options(
    task: &PickTask,
    data: &mut KinematicsData,
    q: &GraspQuery,
) -> Result<Vec<GraspOption>, Unpicked> {
    let model = &task.model;
    let base = model.world_from_base.translation;
    if (q.position - base).norm() > model.reach_bound() + 1e-9 {
        return Err(Unpicked::OutOfReach(format!(
            "{:.3} m from the base, beyond the arm's longest reach of {:.3} m",
            (q.position - base).norm(),
            model.reach_bound()
        )));
    }
    let wanted = wanted_approach(task, q)?;
    let directions = approach_candidates(task, &q.position, &wanted)?;
    let mut worst: Option<Unpicked> = None;
    let mut note = |u: Unpicked| {
        if worst.as_ref().is_none_or(|w| u.stage() > w.stage()) {
            worst = Some(u);
        }
    };
    // Solutions within limits: (joints, branch, direction, deviation).
    let mut found: Vec<(Vec<f64>, Option<String>, V3, f64)> = Vec::new();
    for (a, dev) in &directions {
        for request in requests(model, &q.position, a, &task.home) {
            match solve_ik_with(model, data, &request) {
                Ok(answer) => {
                    let mut outside = Vec::new();
                    for s in &answer.solutions {
                        if !s.within_limits {
                            outside.extend(
                                s.violations
                                    .iter()
                                    .map(|v| model.joints()[v.joint].name().to_string()),
                            );
                            continue;
                        }
                        let joints = nearest_turns(model, &s.joints, &task.home);
                        if found.iter().any(|(j, ..)| same_configuration(j, &joints)) {
                            continue;
                        }
                        found.push((joints, s.branch.map(|b| b.describe()), *a, *dev));
                    }
                    if !outside.is_empty() {
                        outside.sort();
                        outside.dedup();
                        note(Unpicked::OutsideLimits(format!(
                            "every solution has a joint outside its range ({})",
                            outside.join(", ")
                        )));
                    }
                }
                Err(e) => note(ik_failure(&e)),
            }
        }
    }
    found.sort_by(|x, y| {
        x.3.total_cmp(&y.3).then_with(|| {
            let tx = super::order::move_time(&task.home, &x.0, &task.limits);
            let ty = super::order::move_time(&task.home, &y.0, &task.limits);
            tx.total_cmp(&ty)
        })
    });
    let mut options = Vec::new();
    for (grasp, branch, a, dev) in found {
        if let Some(hit) = q.world.check(model, data, &grasp, q.plant.as_slice()) {
            note(Unpicked::Collision {
                with: hit.to_string(),
                during: "at the grasp".into(),
            });
            continue;
        }
        match approach_line(task, data, q, &grasp, &a) {
            Ok(approach) => {
                let pre_grasp = approach.joints[0].clone();
                options.push(GraspOption {
                    grasp,
                    pre_grasp,
                    approach,
                    branch,
                    approach_direction: a,
                    deviation: dev,
                });
                if options.len() == MAX_OPTIONS {
                    break;
                }
            }
            Err(u) => note(u),
        }
    }
    if options.is_empty() {
        return Err(worst.unwrap_or_else(|| Unpicked::OutOfReach("no IK solution".into())));
    }
    Ok(options)
}

/// The straight approach to `grasp` along `a`, followed backwards from the grasp (so it
/// ends exactly at the verified grasp solution) and reversed, checked for collisions at
/// every point.
fn approach_line(
    task: &PickTask,
    data: &mut KinematicsData,
    q: &GraspQuery,
    grasp: &[f64],
    a: &V3,
) -> Result<LineMotion, Unpicked> {
    let s = &task.scenario;
    let model = &task.model;
    let start = q.position - a * s.pre_grasp;
    let rotation = gripper_pose(model, grasp).rotation;
    let back = follow_line(
        model,
        data,
        grasp,
        &q.position,
        &start,
        &rotation,
        &task.limits,
        s.approach_speed,
        s.approach_acceleration,
    )
    .map_err(|e| {
        let mm = |at: f64| at * s.pre_grasp * 1e3;
        Unpicked::ApproachImpossible(match e {
            LineError::Unreachable { at } => {
                format!("the straight approach leaves the workspace {:.0} mm before the fruit", mm(at))
            }
            LineError::Jump { at, step } => format!(
                "the straight approach needs a joint jump of {:.1} deg {:.0} mm before the fruit (a singularity or a joint limit)",
                step.to_degrees(),
                mm(at)
            ),
        })
    })?;
    for (k, joints) in back.joints.iter().enumerate() {
        if !model
            .joints()
            .iter()
            .zip(joints)
            .all(|(j, &v)| j.within_limits(v))
        {
            return Err(Unpicked::ApproachImpossible(format!(
                "the straight approach leaves the joint ranges {:.0} mm before the fruit",
                k as f64 * s.pre_grasp * 1e3 / (back.joints.len() - 1).max(1) as f64
            )));
        }
        if let Some(hit) = q.world.check(model, data, joints, q.plant.as_slice()) {
            return Err(Unpicked::Collision {
                with: hit.to_string(),
                during: "on the approach".into(),
            });
        }
    }
    Ok(back.reversed())
}

/// A failed IK as a reason.
fn ik_failure(e: &IkError) -> Unpicked {
    match e {
        IkError::ApproachOutOfPlane { .. } | IkError::PitchOnAxis | IkError::ZeroApproach => {
            Unpicked::ApproachImpossible(e.to_string())
        }
        _ => Unpicked::OutOfReach(e.to_string()),
    }
}

/// Each unlimited or multi-turn revolute joint moved by whole turns as near `home` as
/// its range allows (a picking arm never winds up needlessly).
fn nearest_turns(model: &Model, q: &[f64], home: &[f64]) -> Vec<f64> {
    use crate::model::JointKind;
    model
        .joints()
        .iter()
        .zip(q.iter().zip(home))
        .map(|(j, (&v, &h))| {
            if j.kind() != JointKind::Revolute {
                return v;
            }
            let near = h + wrap_angle(v - h);
            if j.within_limits(near) { near } else { v }
        })
        .collect()
}

/// Equal up to whole turns of every joint.
fn same_configuration(a: &[f64], b: &[f64]) -> bool {
    a.iter().zip(b).all(|(x, y)| wrap_angle(x - y).abs() < 1e-9)
}
