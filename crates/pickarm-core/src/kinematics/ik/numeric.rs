//! Numeric IK for any chain: Levenberg-Marquardt (damped least squares) with joint
//! limits, task masks and seeded random restarts.
use nalgebra::{Matrix3, Vector3};

use super::error::IkError;
use crate::kinematics::data::KinematicsData;
use crate::kinematics::{JacobianFrame, compute_jacobian, gripper_pose};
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
}

impl PoseTarget {
    /// A target from a full pose.
    pub fn new(pose: Pose) -> Self {
        Self { pose }
    }

    /// A position-and-approach target (the rotation about the approach is arbitrary).
    pub fn position_approach(position: Vector3<f64>, approach: Vector3<f64>) -> Self {
        let z = approach.normalize();
        let helper = if z.x.abs() < 0.9 {
            Vector3::x()
        } else {
            Vector3::y()
        };
        let y = z.cross(&helper).normalize();
        let x = y.cross(&z);
        Self {
            pose: Pose::new(Matrix3::from_columns(&[x, y, z]), position),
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
            max_starts: 50,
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
}

impl Residual {
    fn cost(&self) -> f64 {
        self.r[..self.rows].iter().map(|x| x * x).sum()
    }
}

/// Position (m) and orientation (rad) errors of the gripper at `q` against `target`
/// under `mask`: the check every returned IK solution passes.
pub(crate) fn pose_error(
    model: &Model,
    q: &[f64],
    target: &PoseTarget,
    mask: TaskMask,
) -> (f64, f64) {
    let r = residual(&gripper_pose(model, q), &target.pose, mask, 1.0);
    (r.pos_err, r.ori_err)
}

/// Gauss-Newton steps on `q` toward `target` (under `mask`), without joint limits, until
/// the residual stops falling (at most 12 steps): sharpens a closed-form answer on a
/// geometry that is only nearly of its family. Returns the final errors.
pub(crate) fn polish(
    model: &Model,
    data: &mut KinematicsData,
    target: &PoseTarget,
    mask: TaskMask,
    q: &mut [f64],
) -> (f64, f64) {
    let n = model.dof();
    let w = 1.0;
    let mut res = residual(&gripper_pose(model, q), &target.pose, mask, w);
    for _ in 0..12 {
        build_normal_equations(model, data, q, mask, w, &res);
        let max_diag = (0..n)
            .map(|i| data.normal[i * n + i])
            .fold(0.0, f64::max)
            .max(1e-30);
        if !damped_solve(n, &data.normal, 1e-14 * max_diag, &data.rhs, &mut data.step) {
            break;
        }
        for ((t, &qi), &d) in data.q_trial.iter_mut().zip(q.iter()).zip(&data.step) {
            *t = qi + d;
        }
        let trial = residual(&gripper_pose(model, &data.q_trial), &target.pose, mask, w);
        if trial.cost().is_nan() || trial.cost() >= res.cost() {
            break;
        }
        q.copy_from_slice(&data.q_trial);
        res = trial;
    }
    (res.pos_err, res.ori_err)
}

fn residual(current: &Pose, target: &Pose, mask: TaskMask, w: f64) -> Residual {
    let dp = current.translation - target.translation;
    let mut r = [dp.x, dp.y, dp.z, 0.0, 0.0, 0.0];
    let pos_err = dp.norm();
    let (rows, ori_err) = match mask {
        TaskMask::Position => (3, 0.0),
        TaskMask::PositionApproach => {
            let d = current.rotation.column(2) - target.rotation.column(2);
            r[3..6].copy_from_slice(&[w * d.x, w * d.y, w * d.z]);
            (6, 2.0 * (0.5 * d.norm()).min(1.0).asin())
        }
        TaskMask::FullPose => {
            let rel = current.rotation * target.rotation.transpose();
            let v = rotation_log(&rel);
            r[3..6].copy_from_slice(&[w * v.x, w * v.y, w * v.z]);
            (6, v.norm())
        }
    };
    Residual {
        r,
        rows,
        pos_err,
        ori_err,
    }
}

/// Solves `gripper_pose(q) = target` (under `mask`) from `q0`, writing the solution
/// into `q_out`.
///
/// Each start runs Levenberg-Marquardt on the residual `[p - p*; w * e_R]` with the
/// geometric Jacobian (`e_R`: the approach difference `a - a*`, whose Jacobian is
/// `-[a]x J_w`, or the rotation vector of `R R*^T`, with Jacobian `J_w` to first order),
/// clamping every step into the joint limits. A start ends when the tolerances are met,
/// the damping saturates (no descent direction) or the iteration cap is hit; then a
/// seeded random configuration within the limits is tried, up to `max_starts`. A start
/// also ends when it stalls (see [`IkOptions::stall_iterations`]).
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
    super::super::check_len(model, q0)?;
    super::super::check_len(model, q_out)?;
    let n = model.dof();
    let w = options.orientation_weight;
    let mut rng = SplitMix64::new(options.seed);
    let mut iterations = 0;
    let mut best_cost = f64::INFINITY;
    let mut best_err = (f64::INFINITY, f64::INFINITY);
    let reach = model.reach_bound().max(1.0);

    for start in 0..options.max_starts.max(1) {
        // Start configuration, clamped into the limits.
        for (i, j) in model.joints().iter().enumerate() {
            let [lo, hi] = j.limits();
            let value = if start == 0 {
                q0[i]
            } else {
                let (lo, hi) = match j.kind() {
                    JointKind::Revolute => {
                        (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI))
                    }
                    JointKind::Prismatic => (lo.max(-reach), hi.min(reach)),
                };
                rng.uniform(lo, hi)
            };
            q_out[i] = value.clamp(lo, hi);
        }
        let mut res = residual(&gripper_pose(model, q_out), &target.pose, mask, w);
        let mut cost = res.cost();
        let mut lambda = options.initial_damping;
        let mut slow = 0;
        for _ in 0..options.max_iterations {
            if res.pos_err <= options.position_tolerance
                && res.ori_err <= options.orientation_tolerance
            {
                return Ok(NumericIkReport {
                    iterations,
                    starts: start + 1,
                    position_error: res.pos_err,
                    orientation_error: res.ori_err,
                });
            }
            iterations += 1;
            build_normal_equations(model, data, q_out, mask, w, &res);
            let max_diag = (0..n)
                .map(|i| data.normal[i * n + i])
                .fold(0.0, f64::max)
                .max(1e-12);
            let mut improved = false;
            while lambda < 1e10 {
                let ok = damped_solve(
                    n,
                    &data.normal,
                    lambda * max_diag,
                    &data.rhs,
                    &mut data.step,
                );
                if ok {
                    for (i, j) in model.joints().iter().enumerate() {
                        let [lo, hi] = j.limits();
                        data.q_trial[i] = project_into_limits(j, q_out[i] + data.step[i], lo, hi);
                    }
                    let trial =
                        residual(&gripper_pose(model, &data.q_trial), &target.pose, mask, w);
                    let trial_cost = trial.cost();
                    if trial_cost < cost {
                        // Stall detection: a start whose cost falls by less than 10 %
                        // per step for several steps is stuck in a valley or at a limit.
                        slow = if trial_cost > 0.9 * cost { slow + 1 } else { 0 };
                        q_out.copy_from_slice(&data.q_trial);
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
        if res.pos_err <= options.position_tolerance && res.ori_err <= options.orientation_tolerance
        {
            return Ok(NumericIkReport {
                iterations,
                starts: start + 1,
                position_error: res.pos_err,
                orientation_error: res.ori_err,
            });
        }
        if cost < best_cost {
            best_cost = cost;
            best_err = (res.pos_err, res.ori_err);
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

/// Fills `data.normal = K^T K` (n x n, row-major) and `data.rhs = -K^T r` for the task
/// Jacobian K of `mask` at `q`.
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
    let rows = res.rows;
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
