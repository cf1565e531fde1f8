//! Numeric IK for any chain: Levenberg-Marquardt (damped least squares) with joint
//! limits, task masks and seeded random restarts.
use nalgebra::{Matrix3, Vector3};

use super::error::IkError;
use crate::kinematics::data::KinematicsData;
use crate::kinematics::fk::gripper_pose;
use crate::kinematics::jacobian::{JacobianFrame, compute_jacobian};
use crate::model::{JointKind, Model};
use crate::rng::{DEFAULT_SEED, SplitMix64};
use crate::spatial::{Pose, rotation_log, skew};

/// Which parts of the gripper pose the solver must match.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TaskMask {
    /// Gripper centre only (3 equations).
    Position,
    /// Gripper centre and approach axis (gripper z), free roll about it (5 equations):
    /// what a 4-DOF picking arm can do.
    PositionApproach,
    /// Position and full orientation (6 equations).
    FullPose,
}

/// A gripper pose target in world coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PoseTarget {
    /// `world_from_gripper` to reach; with [`TaskMask::PositionApproach`] only its z
    /// column (the approach) matters, with [`TaskMask::Position`] only the translation.
    pub pose: Pose,
    /// With [`TaskMask::PositionApproach`]: the half-angle (rad) of the cone about the
    /// pose's z column the approach may lie in; 0 asks for the exact approach.
    pub cone: f64,
}

impl PoseTarget {
    /// A target from a full pose.
    pub fn new(pose: Pose) -> Self {
        Self { pose, cone: 0.0 }
    }

    /// A position-and-approach target (the rotation about the approach is arbitrary).
    pub fn position_approach(position: Vector3<f64>, approach: Vector3<f64>) -> Self {
        Self::position_cone(position, approach, 0.0)
    }

    /// A position target whose approach may lie anywhere within `cone` (rad) of
    /// `axis`: the cone is searched as a cone (the residual is the angle beyond its
    /// rim), not as its axis.
    pub fn position_cone(position: Vector3<f64>, axis: Vector3<f64>, cone: f64) -> Self {
        let z = axis.normalize();
        let helper = if z.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let y = z.cross(&helper).normalize();
        let x = y.cross(&z);
        Self {
            pose: Pose::new(Matrix3::from_columns(&[x, y, z]), position),
            cone: cone.max(0.0),
        }
    }
}

/// Tuning of [`solve_numeric`]. Solver options live here, never in the model.
#[derive(Debug, Clone, PartialEq)]
pub struct IkOptions {
    /// Position residual at which the target counts as reached (m).
    pub position_tolerance: f64,
    /// Orientation residual at which the target counts as reached (rad).
    pub orientation_tolerance: f64,
    /// Iteration cap per start.
    pub max_iterations: usize,
    /// Starts: the initial guess plus `max_starts - 1` random restarts within the limits.
    pub max_starts: usize,
    /// Seed of the restart guesses.
    pub seed: u64,
    /// Initial Levenberg damping (dimensionless, scaled by the largest diagonal entry).
    pub initial_damping: f64,
    /// Weight of orientation rows against position rows (m per rad).
    pub orientation_weight: f64,
    /// A start is abandoned after this many consecutive steps that each reduce the
    /// squared residual by less than 10 % (Gauss-Newton converges much faster near a
    /// solution, so such a start is stuck in a valley or against a limit).
    pub stall_iterations: usize,
}

impl Default for IkOptions {
    fn default() -> Self {
        Self {
            position_tolerance: 1e-10,
            orientation_tolerance: 1e-9,
            max_iterations: 100,
            max_starts: 24,
            seed: DEFAULT_SEED,
            initial_damping: 1e-3,
            orientation_weight: 0.5,
            stall_iterations: 6,
        }
    }
}

/// How a successful numeric solve went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NumericIkReport {
    /// Iterations over all starts.
    pub iterations: usize,
    /// Starts used (1 when the initial guess converged).
    pub starts: usize,
    /// Final position residual (m).
    pub position_error: f64,
    /// Final orientation residual (rad; 0 for [`TaskMask::Position`]).
    pub orientation_error: f64,
}

struct Residual {
    r: [f64; 6],
    rows: usize,
    pos_err: f64,
    ori_err: f64,
    /// Whether the orientation rows take part (false inside an approach cone).
    orientation_active: bool,
}

impl Residual {
    fn cost(&self) -> f64 {
        self.r[..self.rows].iter().map(|x| x * x).sum()
    }
}

/// Gauss-Newton steps on `q` toward `target` (under `mask`) until the residual stops
/// falling (at most 12 steps): sharpens a closed-form answer on a geometry that is only
/// nearly of its family, or a numeric answer to the verification tolerance. With
/// `within_limits` every step is held inside the joint ranges (a joint at a limit that
/// the step would push beyond stays there and the others take the step), so an answer
/// inside the limits stays inside; without, a closed-form answer outside the range
/// stays that answer. Returns the final errors.
pub(crate) fn polish(
    model: &Model,
    data: &mut KinematicsData,
    target: &PoseTarget,
    mask: TaskMask,
    q: &mut [f64],
    within_limits: bool,
) -> (f64, f64) {
    let w = 1.0;
    let mut res = residual(&gripper_pose(model, q), target, mask, w);
    for _ in 0..12 {
        build_normal_equations(model, data, q, mask, w, &res);
        if !bounded_step(model, data, q, 1e-14, within_limits, 1e-30) {
            break;
        }
        let trial = residual(&gripper_pose(model, &data.q_trial), target, mask, w);
        if trial.cost().is_nan() || trial.cost() >= res.cost() {
            break;
        }
        q.copy_from_slice(&data.q_trial);
        res = trial;
    }
    (res.pos_err, res.ori_err)
}

fn residual(current: &Pose, target: &PoseTarget, mask: TaskMask, w: f64) -> Residual {
    let dp = current.translation - target.pose.translation;
    let mut r = [dp.x, dp.y, dp.z, 0.0, 0.0, 0.0];
    let pos_err = dp.norm();
    let (rows, ori_err, orientation_active) = match mask {
        TaskMask::Position => (3, 0.0, false),
        TaskMask::PositionApproach => {
            let a = current.rotation.column(2).into_owned();
            let axis = target.pose.rotation.column(2).into_owned();
            let goal = if target.cone > 0.0 {
                match cone_rim_toward(&axis, &a, target.cone) {
                    // Inside the cone: the approach rows are satisfied and inactive.
                    None => {
                        return Residual {
                            r,
                            rows: 6,
                            pos_err,
                            ori_err: 0.0,
                            orientation_active: false,
                        };
                    }
                    Some(t) => t,
                }
            } else {
                axis
            };
            let d = a - goal;
            r[3..6].copy_from_slice(&[w * d.x, w * d.y, w * d.z]);
            (6, 2.0 * (0.5 * d.norm()).min(1.0).asin(), true)
        }
        TaskMask::FullPose => {
            let rel = current.rotation * target.pose.rotation.transpose();
            let v = rotation_log(&rel);
            r[3..6].copy_from_slice(&[w * v.x, w * v.y, w * v.z]);
            (6, v.norm(), true)
        }
    };
    Residual {
        r,
        rows,
        pos_err,
        ori_err,
        orientation_active,
    }
}

/// The direction on the rim of the cone of half-angle `cone` about unit `axis` nearest
/// the unit vector `a`, or `None` when `a` lies inside the cone. Opposite `axis`, where
/// every rim direction is as near, the one toward a fixed perpendicular is taken.
pub(crate) fn cone_rim_toward(
    axis: &Vector3<f64>,
    a: &Vector3<f64>,
    cone: f64,
) -> Option<Vector3<f64>> {
    let c = a.dot(axis).clamp(-1.0, 1.0);
    if c >= cone.cos() {
        return None;
    }
    let side = (a - axis * c).try_normalize(1e-12).unwrap_or_else(|| {
        let helper = if axis.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        axis.cross(&helper).normalize()
    });
    Some(axis * cone.cos() + side * cone.sin())
}

/// Solves `gripper_pose(q) = target` (under `mask`) from `q0`, writing the solution
/// into `q_out`.
///
/// Each start runs Levenberg-Marquardt on the residual `[p - p*; w * e_R]` with the
/// geometric Jacobian (`e_R`: the approach difference `a - a*`, whose Jacobian is
/// `-[a]x J_w`, toward the cone's rim for a cone target; or the rotation vector of
/// `R R*^T`, with Jacobian `J_w` to first order), every step held inside the joint
/// limits ([`lm_start`]). A start ends when the tolerances are met, the damping
/// saturates (no descent direction), it stalls (see [`IkOptions::stall_iterations`]) or
/// the iteration cap is hit; then a seeded random configuration within the limits is
/// tried ([`random_start`]), up to `max_starts`.
///
/// Never reports success above tolerance: an unreachable target is
/// [`IkError::NotConverged`] with the best residual found (`q_out` then holds that
/// best iterate). `q0` and `model` are not modified.
pub fn solve_numeric(
    model: &Model,
    data: &mut KinematicsData,
    target: &PoseTarget,
    mask: TaskMask,
    q0: &[f64],
    options: &IkOptions,
    q_out: &mut [f64],
) -> Result<NumericIkReport, IkError> {
    super::super::joint_values::check_len(model, q0)?;
    super::super::joint_values::check_len(model, q_out)?;
    let mut rng = SplitMix64::new(options.seed);
    let mut iterations = 0;
    let mut best_cost = f64::INFINITY;
    let mut best_err = (f64::INFINITY, f64::INFINITY);
    for start in 0..options.max_starts.max(1) {
        if start == 0 {
            for ((v, &s), j) in q_out.iter_mut().zip(q0).zip(model.joints()) {
                let [lo, hi] = j.limits();
                *v = s.clamp(lo, hi);
            }
        } else {
            random_start(model, &mut rng, q_out);
        }
        let run = lm_start(model, data, target, mask, options, true, q_out);
        iterations += run.iterations;
        if run.converged {
            return Ok(NumericIkReport {
                iterations,
                starts: start + 1,
                position_error: run.position_error,
                orientation_error: run.orientation_error,
            });
        }
        if run.cost < best_cost {
            best_cost = run.cost;
            best_err = (run.position_error, run.orientation_error);
            data.q_best.copy_from_slice(q_out);
        }
    }
    q_out.copy_from_slice(&data.q_best);
    Err(IkError::NotConverged {
        iterations,
        starts: options.max_starts.max(1),
        position_error: best_err.0,
        orientation_error: best_err.1,
    })
}

/// Damping increases tried per Levenberg-Marquardt iteration before a start is ended.
const LAMBDA_TRIALS: usize = 12;

/// How one Levenberg-Marquardt start ended.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct StartOutcome {
    /// Whether both tolerances were met.
    pub converged: bool,
    /// Iterations taken.
    pub iterations: usize,
    /// Final weighted squared residual.
    pub cost: f64,
    /// Final position residual (m).
    pub position_error: f64,
    /// Final orientation residual (rad).
    pub orientation_error: f64,
}

/// One Levenberg-Marquardt start from `q` (updated in place to the last accepted
/// iterate). With `within_limits` the start is clamped into the ranges and every step
/// is bounded: joints at a limit that the step pushes outward are frozen and the step
/// re-solved for the others (an active set, so the search slides along a limit instead
/// of stalling on it); revolute joints whose range spans a full turn wrap instead.
pub(crate) fn lm_start(
    model: &Model,
    data: &mut KinematicsData,
    target: &PoseTarget,
    mask: TaskMask,
    options: &IkOptions,
    within_limits: bool,
    q: &mut [f64],
) -> StartOutcome {
    let w = options.orientation_weight;
    if within_limits {
        for (v, j) in q.iter_mut().zip(model.joints()) {
            let [lo, hi] = j.limits();
            *v = v.clamp(lo, hi);
        }
    }
    let mut res = residual(&gripper_pose(model, q), target, mask, w);
    let mut cost = res.cost();
    let mut lambda = options.initial_damping;
    let mut slow = 0;
    let mut iterations = 0;
    let met = |r: &Residual| {
        r.pos_err <= options.position_tolerance && r.ori_err <= options.orientation_tolerance
    };
    for _ in 0..options.max_iterations {
        if met(&res) {
            break;
        }
        iterations += 1;
        build_normal_equations(model, data, q, mask, w, &res);
        let mut improved = false;
        // At most LAMBDA_TRIALS damping increases per iteration: a start that cannot
        // lower its cost with twelve decades more damping sits in a minimum.
        for _ in 0..LAMBDA_TRIALS {
            if lambda >= 1e10 {
                break;
            }
            if bounded_step(model, data, q, lambda, within_limits, 1e-12) {
                let trial = residual(&gripper_pose(model, &data.q_trial), target, mask, w);
                let trial_cost = trial.cost();
                if trial_cost < cost {
                    // Stall detection: a start whose cost falls by less than 10 %
                    // per step for several steps is stuck in a valley or at a limit.
                    slow = if trial_cost > 0.9 * cost { slow + 1 } else { 0 };
                    q.copy_from_slice(&data.q_trial);
                    res = trial;
                    cost = trial_cost;
                    lambda = (lambda * 0.1).max(1e-15);
                    improved = true;
                    break;
                }
            }
            lambda *= 10.0;
        }
        if !improved || slow >= options.stall_iterations {
            break;
        }
    }
    StartOutcome {
        converged: met(&res),
        iterations,
        cost,
        position_error: res.pos_err,
        orientation_error: res.ori_err,
    }
}

/// A seeded random configuration within the limits (revolute joints within
/// `[-pi, pi]` of their range, prismatic ones within the reach bound): the restart
/// guesses of [`solve_numeric`] and of the reachability search.
pub(crate) fn random_start(model: &Model, rng: &mut SplitMix64, q: &mut [f64]) {
    let reach = model.reach_bound().max(1.0);
    for (v, j) in q.iter_mut().zip(model.joints()) {
        let [lo, hi] = j.limits();
        let (a, b) = match j.kind() {
            JointKind::Revolute => (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI)),
            JointKind::Prismatic => (lo.max(-reach), hi.min(reach)),
        };
        *v = rng.uniform(a, b).clamp(lo, hi);
    }
}

/// Keeps a joint value inside its range after a step: revolute joints whose range spans
/// a full turn wrap around (crossing the +-180 deg seam is a legal move there); all
/// others are clamped to the limit they crossed.
#[inline]
fn project_into_limits(joint: &crate::model::Joint, q: f64, lo: f64, hi: f64) -> f64 {
    if joint.kind() == JointKind::Revolute
        && hi - lo >= std::f64::consts::TAU - 1e-12
        && !(lo..=hi).contains(&q)
    {
        super::select::normalize_into_limits(q, [lo, hi], q)
    } else {
        q.clamp(lo, hi)
    }
}

/// A damped Gauss-Newton step from `q` into `data.q_trial` on the normal equations
/// [`build_normal_equations`] left in `data`: solves `(K^T K + lambda * max_diag * I) dq
/// = -K^T r` (`max_diag` at least `floor`). With `within_limits`, joints sitting on a
/// limit that the step would push beyond are frozen one at a time and the step
/// re-solved for the others, then the trial is projected into the ranges. False when
/// the damped system is not positive definite.
fn bounded_step(
    model: &Model,
    data: &mut KinematicsData,
    q: &[f64],
    lambda: f64,
    within_limits: bool,
    floor: f64,
) -> bool {
    let n = model.dof();
    let max_diag = (0..n)
        .map(|i| data.normal[i * n + i])
        .fold(0.0, f64::max)
        .max(floor);
    let mut frozen: u64 = 0;
    loop {
        let (normal, rhs): (&[f64], &[f64]) = if frozen == 0 {
            (&data.normal, &data.rhs)
        } else {
            data.normal_work.copy_from_slice(&data.normal);
            data.rhs_work.copy_from_slice(&data.rhs);
            for i in (0..n).filter(|&i| frozen >> i & 1 == 1) {
                for k in 0..n {
                    data.normal_work[i * n + k] = 0.0;
                    data.normal_work[k * n + i] = 0.0;
                }
                data.normal_work[i * n + i] = max_diag;
                data.rhs_work[i] = 0.0;
            }
            (&data.normal_work, &data.rhs_work)
        };
        if !damped_solve(n, normal, lambda * max_diag, rhs, &mut data.step) {
            return false;
        }
        if !within_limits || n > 64 {
            break;
        }
        // The joint on a limit pushed furthest beyond it, if any: freeze it and re-solve.
        let mut worst: Option<(usize, f64)> = None;
        for (i, j) in model.joints().iter().enumerate() {
            if frozen >> i & 1 == 1 {
                continue;
            }
            let [lo, hi] = j.limits();
            let d = data.step[i];
            let wraps = j.kind() == JointKind::Revolute && hi - lo >= std::f64::consts::TAU - 1e-12;
            let outward = !wraps && ((q[i] <= lo && d < 0.0) || (q[i] >= hi && d > 0.0));
            if outward && worst.is_none_or(|(_, m)| d.abs() > m) {
                worst = Some((i, d.abs()));
            }
        }
        match worst {
            Some((i, _)) => frozen |= 1 << i,
            None => break,
        }
    }
    for (i, j) in model.joints().iter().enumerate() {
        let v = q[i] + data.step[i];
        data.q_trial[i] = if within_limits {
            let [lo, hi] = j.limits();
            project_into_limits(j, v, lo, hi)
        } else {
            v
        };
    }
    true
}

/// Fills `data.normal = K^T K` (n x n, row-major) and `data.rhs = -K^T r` for the task
/// Jacobian K of `mask` at `q` (the orientation rows left out when they are inactive:
/// an approach inside its cone).
fn build_normal_equations(
    model: &Model,
    data: &mut KinematicsData,
    q: &[f64],
    mask: TaskMask,
    w: f64,
    res: &Residual,
) {
    let n = model.dof();
    compute_jacobian(model, data, q, JacobianFrame::World);
    let k = &mut data.task_jacobian;
    k.copy_from(&data.jacobian);
    match mask {
        TaskMask::Position => {}
        TaskMask::PositionApproach => {
            let a = data.gripper.rotation.column(2).into_owned();
            let m = -skew(&a) * w;
            for mut col in k.column_iter_mut() {
                let jw: Vector3<f64> = col.fixed_rows::<3>(3).into_owned();
                col.fixed_rows_mut::<3>(3).copy_from(&(m * jw));
            }
        }
        TaskMask::FullPose => {
            for mut col in k.column_iter_mut() {
                let jw: Vector3<f64> = col.fixed_rows::<3>(3) * w;
                col.fixed_rows_mut::<3>(3).copy_from(&jw);
            }
        }
    }
    let rows = if res.orientation_active { res.rows } else { 3 };
    for i in 0..n {
        for j in i..n {
            let mut s = 0.0;
            for r in 0..rows {
                s += k[(r, i)] * k[(r, j)];
            }
            data.normal[i * n + j] = s;
            data.normal[j * n + i] = s;
        }
        let mut g = 0.0;
        for r in 0..rows {
            g += k[(r, i)] * res.r[r];
        }
        data.rhs[i] = -g;
    }
}

/// Solves `(A + mu I) x = b` for symmetric positive semi-definite `A` (n x n,
/// row-major) by an in-place Cholesky factorisation on the stack for n <= 12 (else a
/// heap buffer). Returns false if the damped matrix is not positive definite.
fn damped_solve(n: usize, a: &[f64], mu: f64, b: &[f64], x: &mut [f64]) -> bool {
    let mut stack = [0.0f64; 144];
    let mut heap = Vec::new();
    let l: &mut [f64] = if n <= 12 {
        &mut stack[..n * n]
    } else {
        heap.resize(n * n, 0.0);
        &mut heap
    };
    for i in 0..n {
        for j in 0..=i {
            let mut s = a[i * n + j] + if i == j { mu } else { 0.0 };
            for k in 0..j {
                s -= l[i * n + k] * l[j * n + k];
            }
            if i == j {
                if s.is_nan() || s <= 0.0 {
                    return false;
                }
                l[i * n + i] = s.sqrt();
            } else {
                l[i * n + j] = s / l[j * n + j];
            }
        }
    }
    // Forward then backward substitution.
    for i in 0..n {
        let mut s = b[i];
        for k in 0..i {
            s -= l[i * n + k] * x[k];
        }
        x[i] = s / l[i * n + i];
    }
    for i in (0..n).rev() {
        let mut s = x[i];
        for k in i + 1..n {
            s -= l[k * n + i] * x[k];
        }
        x[i] = s / l[i * n + i];
    }
    true
}
