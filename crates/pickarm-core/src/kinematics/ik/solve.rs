//! One entry point over every solver: all solutions of a target, each verified by
//! forward kinematics, listed once per distinct configuration within the joint ranges,
//! checked against the limits, and the one a selection rule picks.
use nalgebra::{Matrix3, Vector3};
use serde::Serialize;

use super::analytic::{Branch, GripperTarget, TargetOrientation, solve_arm};
use super::error::IkError;
use super::numeric::{IkOptions, PoseTarget, TaskMask, polish, pose_error, solve_numeric};
use super::redundant::locked_chain;
use super::select::{LimitViolation, default_joint_weights, limit_violations};
use super::six::{Branch6, Singularity, SixGeometry, solve_six};
use crate::kinematics::KinematicsData;
use crate::model::{JointKind, Model};
use crate::spatial::Pose;

/// What the gripper's orientation must be at the target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OrientationGoal {
    /// Any orientation (numeric solver, position only).
    Free,
    /// Approach direction (gripper z) in world coordinates.
    Approach(Vector3<f64>),
    /// Approach pitch above the horizontal, pointing away from the waist axis (rad).
    Pitch(f64),
    /// Full gripper orientation (`world_from_gripper` rotation).
    Rotation(Matrix3<f64>),
}

/// Which solver to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum IkMethod {
    /// Analytic when a closed form applies to the model and the goal, else numeric.
    #[default]
    Auto,
    /// Closed form only (error if none applies).
    Analytic,
    /// Damped least squares only.
    Numeric,
}

/// How to pick one solution among several.
#[derive(Debug, Clone, PartialEq)]
pub enum Selection {
    /// Least weighted joint travel `sum w_i |q_i - from_i|`; `None` weights are
    /// [`default_joint_weights`].
    Nearest(Option<Vec<f64>>),
    /// Least time at the joint speed limits, all joints starting and stopping together:
    /// `max_i |q_i - from_i| / v_i`; the value is the speed used for joints without a
    /// limit (rad/s or m/s). Ties go to the smaller total travel.
    Shortest(f64),
}

impl Default for Selection {
    fn default() -> Self {
        Self::Nearest(None)
    }
}

/// How a 7-DOF arm's redundancy is resolved.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Redundancy {
    /// The redundant joint held at this value (rad).
    Fixed(f64),
    /// The redundant joint sampled at this many values evenly over its range (within
    /// [-pi, pi] when unlimited).
    Sampled(usize),
}

impl Default for Redundancy {
    fn default() -> Self {
        Self::Sampled(16)
    }
}

/// A full inverse-kinematics request.
#[derive(Debug, Clone, PartialEq)]
pub struct IkRequest {
    /// Gripper centre, world coordinates (m).
    pub position: Vector3<f64>,
    /// Orientation goal.
    pub orientation: OrientationGoal,
    /// Current configuration: the start of the motion for selection and the initial
    /// guess of the numeric solver.
    pub from: Vec<f64>,
    /// Solver.
    pub method: IkMethod,
    /// Selection rule.
    pub selection: Selection,
    /// Numeric solver options.
    pub options: IkOptions,
    /// 7-DOF arms: the redundancy parameter.
    pub redundancy: Redundancy,
}

/// Which branch of a closed form a solution comes from.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(untagged)]
pub enum SolutionBranch {
    /// 4-DOF: waist front/back, elbow up/down.
    Arm4(Branch),
    /// 6-DOF (and 7-DOF at a redundancy value): shoulder, elbow, wrist.
    Arm6(Branch6),
}

impl SolutionBranch {
    /// `waist front, elbow up` / `shoulder front, elbow up, wrist no flip`.
    pub fn describe(&self) -> String {
        let name = |v: &dyn erased::Named| v.name();
        match self {
            Self::Arm4(b) => format!("waist {}, elbow {}", name(&b.waist), name(&b.elbow)),
            Self::Arm6(b) => format!(
                "shoulder {}, elbow {}, wrist {}",
                name(&b.shoulder),
                name(&b.elbow),
                name(&b.wrist)
            ),
        }
    }
}

mod erased {
    //! The lower-case names the branch enums serialise to.
    use super::super::analytic::{ElbowBranch, WaistBranch};
    use super::super::six::{ElbowSide, ShoulderBranch, WristBranch};
    pub trait Named {
        fn name(&self) -> &'static str;
    }
    impl Named for WaistBranch {
        fn name(&self) -> &'static str {
            match self {
                WaistBranch::Front => "front",
                WaistBranch::Back => "back",
            }
        }
    }
    impl Named for ElbowBranch {
        fn name(&self) -> &'static str {
            match self {
                ElbowBranch::Up => "up",
                ElbowBranch::Down => "down",
            }
        }
    }
    impl Named for ShoulderBranch {
        fn name(&self) -> &'static str {
            match self {
                ShoulderBranch::Front => "front",
                ShoulderBranch::Back => "back",
            }
        }
    }
    impl Named for ElbowSide {
        fn name(&self) -> &'static str {
            match self {
                ElbowSide::Up => "up",
                ElbowSide::Down => "down",
            }
        }
    }
    impl Named for WristBranch {
        fn name(&self) -> &'static str {
            match self {
                WristBranch::NoFlip => "no flip",
                WristBranch::Flip => "flip",
            }
        }
    }
}

/// One solution, verified by forward kinematics and checked against the joint limits.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IkCandidate {
    /// Joint values (rad / m).
    pub joints: Vec<f64>,
    /// The closed-form branch (`None` for a numeric solution).
    pub branch: Option<SolutionBranch>,
    /// Whether every joint is inside its range.
    pub within_limits: bool,
    /// The joints outside their range, with the excess.
    pub violations: Vec<LimitViolation>,
    /// A singular configuration: the solution is one of a family.
    pub singular: Option<Singularity>,
    /// 7-DOF: the redundant joint's value this solution was found at.
    pub redundant: Option<f64>,
    /// Gripper position error of the solution by forward kinematics (m).
    pub position_error: f64,
    /// Gripper orientation error (rad; the approach axis only for approach goals).
    pub orientation_error: f64,
}

/// The solver actually used.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum SolverUsed {
    /// Closed form.
    Analytic,
    /// Damped least squares.
    Numeric,
}

/// Every solution found and the chosen one.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct IkAnswer {
    /// Which solver ran.
    pub solver: SolverUsed,
    /// All solutions: analytic, every configuration within the ranges (q and q + 2 pi
    /// both, where a range allows); numeric, the one found.
    pub solutions: Vec<IkCandidate>,
    /// Index into `solutions` of the chosen one; `None` when none is within the limits.
    pub chosen: Option<usize>,
    /// Why the numeric solver was used for an `Auto` request, or other remarks.
    pub note: Option<String>,
}

/// Accepted forward-kinematics errors of a returned solution.
pub const VERIFY_POSITION: f64 = 1e-10;
/// Accepted orientation error (rad).
pub const VERIFY_ORIENTATION: f64 = 1e-9;

/// At most this many configurations are listed per analytic solution when joint ranges
/// exceed a turn; beyond it only the representative nearest `from` is kept per joint.
pub const MAX_REPRESENTATIVES: usize = 256;

/// Solves `request` on `model`: all solutions, each verified by FK, their limit checks,
/// the chosen one. Errors are the solvers' (unreachable, approach out of plane, not
/// converged, ...).
pub fn solve_ik(model: &Model, request: &IkRequest) -> Result<IkAnswer, IkError> {
    let mut data = KinematicsData::new(model);
    solve_ik_with(model, &mut data, request)
}

/// [`solve_ik`] with the caller's scratch (no allocation for the numeric solver's
/// buffers; a binding calling in a loop reuses one `data`).
pub fn solve_ik_with(
    model: &Model,
    data: &mut KinematicsData,
    request: &IkRequest,
) -> Result<IkAnswer, IkError> {
    super::super::check_len(model, &request.from)?;
    if !request.position.iter().all(|v| v.is_finite()) {
        return Err(IkError::BadTarget {
            reason: "the target position is not finite".into(),
        });
    }
    let plan = plan(model, request)?;
    let (mask, target) = numeric_target(request)?;
    let mut raw: Vec<Raw> = Vec::new();
    let mut numeric_note = None;
    match &plan {
        Plan::Arm4 => {
            let geo = model.arm.as_ref().expect("planned");
            let goal = match request.orientation {
                OrientationGoal::Approach(a) => TargetOrientation::Approach(a),
                OrientationGoal::Pitch(p) => TargetOrientation::Pitch(p),
                _ => unreachable!("planned for approach goals"),
            };
            let sols = solve_arm(
                geo,
                &GripperTarget {
                    position: request.position,
                    orientation: goal,
                },
            )?;
            raw.extend(sols.as_slice().iter().map(|s| Raw {
                joints: s.joints.to_vec(),
                branch: Some(SolutionBranch::Arm4(s.branch)),
                singular: None,
                redundant: None,
                exact: geo.is_exact(),
            }));
        }
        Plan::Six => {
            let geo = model.six.as_ref().expect("planned");
            push_six(geo, &target.pose, None, &mut raw);
            if raw.is_empty() {
                return Err(IkError::NoRealSolution {
                    family: geo.family().describe().into(),
                });
            }
        }
        Plan::Seven(k) => {
            let values = redundancy_values(model, *k, request.redundancy, request.from[*k]);
            for v in values {
                let (b, j, t) = locked_chain(
                    &model.world_from_base,
                    &model.joints,
                    &model.last_from_gripper,
                    *k,
                    v,
                );
                if let Ok(geo) = SixGeometry::classify(&b, &j, &t) {
                    push_six(&geo, &target.pose, Some((*k, v)), &mut raw);
                }
            }
            if raw.is_empty() {
                if let Redundancy::Fixed(v) = request.redundancy {
                    return Err(IkError::NoRealSolution {
                        family: format!(
                            "7R with joint `{}` held at {v} rad",
                            model.joints[*k].name()
                        ),
                    });
                }
                // No sampled value of the redundant joint reaches: the target may still
                // be reachable in between; the numeric solver decides.
                let mut q = vec![0.0; model.dof()];
                solve_numeric(
                    model,
                    data,
                    &target,
                    mask,
                    &request.from,
                    &request.options,
                    &mut q,
                )?;
                raw.push(Raw {
                    joints: q,
                    branch: None,
                    singular: None,
                    redundant: None,
                    exact: true,
                });
                numeric_note = Some(format!(
                    "numeric IK: no analytic solution at the sampled values of `{}`",
                    model.joints[*k].name()
                ));
            }
        }
        Plan::Numeric(_) => {
            let mut q = vec![0.0; model.dof()];
            solve_numeric(
                model,
                data,
                &target,
                mask,
                &request.from,
                &request.options,
                &mut q,
            )?;
            raw.push(Raw {
                joints: q,
                branch: None,
                singular: None,
                redundant: None,
                exact: true,
            });
        }
    }
    let solver = match (&plan, &numeric_note) {
        (Plan::Numeric(_), _) | (_, Some(_)) => SolverUsed::Numeric,
        _ => SolverUsed::Analytic,
    };
    let note = match plan {
        Plan::Numeric(reason) => reason,
        _ => numeric_note,
    };
    let mut solutions = Vec::new();
    let mut rejected = 0usize;
    for r in raw {
        match verified(model, data, request, &target, mask, r) {
            Some(c) => expand(model, c, &request.from, &mut solutions),
            None => rejected += 1,
        }
    }
    dedupe(&mut solutions);
    if solutions.is_empty() {
        return Err(IkError::VerificationFailed {
            candidates: rejected,
        });
    }
    let chosen = choose(model, &solutions, request);
    Ok(IkAnswer {
        solver,
        solutions,
        chosen,
        note,
    })
}

/// A solver's answer before verification.
struct Raw {
    joints: Vec<f64>,
    branch: Option<SolutionBranch>,
    singular: Option<Singularity>,
    redundant: Option<f64>,
    exact: bool,
}

enum Plan {
    Arm4,
    Six,
    Seven(usize),
    Numeric(Option<String>),
}

fn plan(model: &Model, request: &IkRequest) -> Result<Plan, IkError> {
    let approach_goal = matches!(
        request.orientation,
        OrientationGoal::Approach(_) | OrientationGoal::Pitch(_)
    );
    let pose_goal = matches!(request.orientation, OrientationGoal::Rotation(_));
    let analytic = if model.arm.is_some() && approach_goal {
        Some(Plan::Arm4)
    } else if model.six.is_some() && pose_goal {
        Some(Plan::Six)
    } else if let (Some(r), true) = (&model.redundant, pose_goal) {
        Some(Plan::Seven(r.joint))
    } else {
        None
    };
    let why_not = || {
        if !model.analytic_reason().is_empty() {
            model.analytic_reason().to_string()
        } else if model.arm.is_some() {
            "the 4-DOF closed form needs an approach direction or a pitch".into()
        } else {
            "the 6-DOF closed forms need a full pose (--rpy)".into()
        }
    };
    match (request.method, analytic) {
        (IkMethod::Numeric, _) => Ok(Plan::Numeric(None)),
        (_, Some(p)) => Ok(p),
        (IkMethod::Analytic, None) => Err(IkError::NotInFamily { reason: why_not() }),
        (IkMethod::Auto, None) => Ok(Plan::Numeric(Some(format!("numeric IK: {}", why_not())))),
    }
}

/// The solver [`solve_ik`] uses for `request` on `model` (also when it then fails).
pub fn solver_for(model: &Model, request: &IkRequest) -> SolverUsed {
    match plan(model, request) {
        Ok(Plan::Numeric(_)) | Err(_) => SolverUsed::Numeric,
        Ok(_) => SolverUsed::Analytic,
    }
}

fn push_six(geo: &SixGeometry, target: &Pose, locked: Option<(usize, f64)>, out: &mut Vec<Raw>) {
    let sols = solve_six(geo, target);
    for s in sols.as_slice() {
        let mut joints = s.joints.to_vec();
        if let Some((k, v)) = locked {
            joints.insert(k, v);
        }
        out.push(Raw {
            joints,
            branch: Some(SolutionBranch::Arm6(s.branch)),
            singular: s.singular,
            redundant: locked.map(|(_, v)| v),
            exact: geo.is_exact(),
        });
    }
}

/// The values of the redundant joint to solve at: the fixed one, or the start
/// configuration's value followed by `n` evenly spaced over the range.
fn redundancy_values(model: &Model, k: usize, r: Redundancy, start: f64) -> Vec<f64> {
    match r {
        Redundancy::Fixed(v) => vec![v],
        Redundancy::Sampled(n) => {
            let [lo, hi] = model.joints[k].limits();
            let (lo, hi) = (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI));
            // Front ends refuse 0 and more than the limit; the library keeps its
            // caller's stack and time bounded the same way.
            let n = n.clamp(1, crate::limits::MAX_REDUNDANT_SAMPLES);
            std::iter::once(start)
                .chain((0..n).map(|i| lo + (hi - lo) * (i as f64 + 0.5) / n as f64))
                .collect()
        }
    }
}

/// Checks a raw answer by forward kinematics; a closed form on a geometry that is only
/// nearly of its family (or a near-singular answer) is polished by Newton steps on the
/// true model first. `None` when it still misses the target.
fn verified(
    model: &Model,
    data: &mut KinematicsData,
    request: &IkRequest,
    target: &PoseTarget,
    mask: TaskMask,
    mut r: Raw,
) -> Option<IkCandidate> {
    // A pitch goal fixes the approach's elevation; its horizontal direction is the arm
    // plane's, which differs between branches when the plane is offset from the waist.
    let target = match request.orientation {
        OrientationGoal::Pitch(psi) => {
            let a = crate::kinematics::gripper_pose(model, &r.joints)
                .rotation
                .column(2)
                .into_owned();
            let h = Vector3::new(a.x, a.y, 0.0);
            let want = if psi.cos().abs() <= 1e-12 {
                // Straight up or down: no horizontal direction to take.
                Vector3::z() * psi.sin().signum()
            } else if h.norm() < 1e-12 {
                return None;
            } else {
                h.normalize() * psi.cos() + Vector3::z() * psi.sin()
            };
            PoseTarget::position_approach(request.position, want)
        }
        _ => *target,
    };
    let target = &target;
    let (mut pe, mut oe) = pose_error(model, &r.joints, target, mask);
    let tight = 1e-13 * model.reach_bound().max(1.0);
    if !r.exact || pe > tight || oe > 1e-12 {
        // Newton steps on the true model, without joint limits (a closed-form answer
        // outside the range stays that answer); keep the better of the two.
        let mut q = r.joints.clone();
        let (p2, o2) = polish(model, data, target, mask, &mut q);
        if p2 + o2 < pe + oe {
            r.joints = q;
            pe = p2;
            oe = o2;
        }
    }
    if !(pe <= VERIFY_POSITION && oe <= VERIFY_ORIENTATION) {
        return None;
    }
    Some(IkCandidate {
        joints: r.joints,
        branch: r.branch,
        within_limits: false,
        violations: Vec::new(),
        singular: r.singular,
        redundant: r.redundant,
        position_error: pe,
        orientation_error: oe,
    })
}

/// Every configuration of `c` within the joint ranges: a revolute value and, where the
/// range exceeds a turn, its whole-turn shifts inside the range; a solution with a joint that no shift brings into its
/// range is listed once (that joint nearest its range, the others nearest `from`). Then
/// the limit check.
fn expand(model: &Model, c: IkCandidate, from: &[f64], out: &mut Vec<IkCandidate>) {
    use std::f64::consts::TAU;
    let per_joint: Vec<Vec<f64>> = model
        .joints
        .iter()
        .zip(&c.joints)
        .zip(from)
        .map(|((j, &q), &f)| {
            let [lo, hi] = j.limits();
            if j.kind() == JointKind::Prismatic || !(lo.is_finite() && hi.is_finite()) {
                // Unlimited revolute joints: the value nearest the start.
                return vec![if j.kind() == JointKind::Revolute {
                    crate::kinematics::wrap_angle(q - f) + f
                } else {
                    q
                }];
            }
            if hi - lo <= TAU + 1e-9 {
                // At most one turn: one representative (the one nearest 0).
                return vec![super::select::normalize_into_limits(q, [lo, hi], 0.0)];
            }
            let base = super::select::normalize_into_limits(q, [lo, hi], lo);
            if !(base >= lo && base <= hi) {
                return vec![base];
            }
            let mut v = Vec::new();
            let mut x = base;
            while x <= hi + 1e-12 && v.len() < 64 {
                v.push(x.min(hi));
                x += TAU;
            }
            v
        })
        .collect();
    let total: usize = per_joint.iter().map(Vec::len).product();
    // A configuration outside the limits anyway is listed once, not once per turn.
    let outside = model
        .joints
        .iter()
        .zip(&per_joint)
        .any(|(j, v)| !j.within_limits(v[0]));
    let per_joint: Vec<Vec<f64>> = if total > MAX_REPRESENTATIVES || outside {
        per_joint
            .into_iter()
            .zip(from)
            .map(|(v, &f)| {
                let best = v
                    .iter()
                    .copied()
                    .min_by(|a, b| (a - f).abs().total_cmp(&(b - f).abs()))
                    .expect("at least one value");
                vec![best]
            })
            .collect()
    } else {
        per_joint
    };
    let n = per_joint.len();
    let mut idx = vec![0usize; n];
    loop {
        let joints: Vec<f64> = (0..n).map(|k| per_joint[k][idx[k]]).collect();
        let violations = limit_violations(model, &joints);
        out.push(IkCandidate {
            within_limits: violations.is_empty(),
            violations,
            joints,
            ..c.clone()
        });
        let mut k = 0;
        while k < n {
            idx[k] += 1;
            if idx[k] < per_joint[k].len() {
                break;
            }
            idx[k] = 0;
            k += 1;
        }
        if k == n {
            break;
        }
    }
}

/// Removes solutions whose joints agree with an earlier one to 1e-9 (branches that
/// coincide at the workspace boundary or at a singularity).
fn dedupe(solutions: &mut Vec<IkCandidate>) {
    let mut kept: Vec<IkCandidate> = Vec::with_capacity(solutions.len());
    for s in solutions.drain(..) {
        let same = kept.iter().any(|k| {
            k.joints
                .iter()
                .zip(&s.joints)
                .all(|(a, b)| (a - b).abs() < 1e-9)
        });
        if !same {
            kept.push(s);
        }
    }
    *solutions = kept;
}

fn choose(model: &Model, solutions: &[IkCandidate], request: &IkRequest) -> Option<usize> {
    let from = &request.from;
    let travel = |q: &[f64]| -> f64 { q.iter().zip(from).map(|(a, b)| (a - b).abs()).sum() };
    let key = |q: &[f64]| -> (f64, f64) {
        match &request.selection {
            Selection::Nearest(w) => {
                let weights = w.clone().unwrap_or_else(|| default_joint_weights(model));
                let c = q
                    .iter()
                    .zip(from)
                    .zip(&weights)
                    .map(|((a, b), w)| w * (a - b).abs())
                    .sum();
                (c, travel(q))
            }
            Selection::Shortest(speed) => {
                let t = model
                    .joints()
                    .iter()
                    .zip(q.iter().zip(from))
                    .map(|(j, (a, b))| (a - b).abs() / j.max_velocity().unwrap_or(*speed))
                    .fold(0.0, f64::max);
                (t, travel(q))
            }
        }
    };
    let mut best: Option<(usize, (f64, f64))> = None;
    for (i, s) in solutions.iter().enumerate() {
        if !s.within_limits {
            continue;
        }
        let k = key(&s.joints);
        let better = match &best {
            None => true,
            Some((_, b)) => {
                if (k.0 - b.0).abs() > 1e-12 * b.0.abs().max(1.0) {
                    k.0 < b.0
                } else {
                    k.1 < b.1
                }
            }
        };
        if better {
            best = Some((i, k));
        }
    }
    best.map(|(i, _)| i)
}

fn numeric_target(request: &IkRequest) -> Result<(TaskMask, PoseTarget), IkError> {
    let p = request.position;
    Ok(match request.orientation {
        OrientationGoal::Free => (
            TaskMask::Position,
            PoseTarget::new(Pose::from_translation(p)),
        ),
        OrientationGoal::Approach(a) => {
            let Some(a) = crate::spatial::unit_direction(&a) else {
                return Err(IkError::ZeroApproach);
            };
            (
                TaskMask::PositionApproach,
                PoseTarget::position_approach(p, a),
            )
        }
        OrientationGoal::Pitch(psi) => {
            let h = Vector3::new(p.x, p.y, 0.0);
            let a = if psi.cos().abs() <= 1e-12 {
                // Straight up or down: defined on the waist axis too.
                Vector3::z() * psi.sin().signum()
            } else if h.norm() < 1e-12 {
                return Err(IkError::PitchOnAxis);
            } else {
                h.normalize() * psi.cos() + Vector3::z() * psi.sin()
            };
            (
                TaskMask::PositionApproach,
                PoseTarget::position_approach(p, a),
            )
        }
        OrientationGoal::Rotation(r) => {
            if !r.iter().all(|v| v.is_finite()) {
                return Err(IkError::BadTarget {
                    reason: "the target rotation is not finite".into(),
                });
            }
            (TaskMask::FullPose, PoseTarget::new(Pose::new(r, p)))
        }
    })
}
