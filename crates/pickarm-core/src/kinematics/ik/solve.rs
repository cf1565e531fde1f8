//! One entry point over both solvers: every solution of a target, each checked
//! against the limits, and the one a selection rule picks.
use nalgebra::{Matrix3, Vector3};

use super::analytic::{ArmGeometry, Branch, GripperTarget, TargetOrientation, solve_arm};
use super::error::IkError;
use super::numeric::{IkOptions, PoseTarget, TaskMask, solve_numeric};
use super::select::{
    LimitViolation, choose_nearest, choose_shortest, default_joint_weights, limit_violations,
};
use crate::kinematics::KinematicsData;
use crate::model::Model;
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
    /// Full gripper orientation (`world_from_gripper` rotation; numeric solver).
    Rotation(Matrix3<f64>),
}

/// Which solver to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum IkMethod {
    /// Analytic when the model is in the waist-shoulder-elbow-wrist family and the goal
    /// is an approach or pitch, else numeric.
    #[default]
    Auto,
    /// Closed form only (error if the model is not in the family).
    Analytic,
    /// Damped least squares only.
    Numeric,
}

/// How to pick one solution among several.
#[derive(Debug, Clone, PartialEq)]
pub enum Selection {
    /// Least weighted joint travel from the start configuration ([`choose_nearest`]);
    /// `None` weights are [`default_joint_weights`].
    Nearest(Option<Vec<f64>>),
    /// Least time at the joint speed limits ([`choose_shortest`]); the value is the
    /// speed used for joints without a limit (rad/s or m/s).
    Shortest(f64),
}

impl Default for Selection {
    fn default() -> Self {
        Self::Nearest(None)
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
}

/// One solution, checked against the joint limits.
#[derive(Debug, Clone, PartialEq)]
pub struct IkCandidate {
    /// Joint values (rad / m).
    pub joints: Vec<f64>,
    /// The closed-form branch (None for a numeric solution).
    pub branch: Option<Branch>,
    /// Whether every joint is inside its range.
    pub within_limits: bool,
    /// The joints outside their range, with the excess.
    pub violations: Vec<LimitViolation>,
}

/// The solver actually used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SolverUsed {
    /// Closed form.
    Analytic,
    /// Damped least squares.
    Numeric,
}

/// Every solution found and the chosen one.
#[derive(Debug, Clone, PartialEq)]
pub struct IkAnswer {
    /// Which solver ran.
    pub solver: SolverUsed,
    /// All solutions (analytic: up to 4; numeric: 1).
    pub solutions: Vec<IkCandidate>,
    /// Index into `solutions` of the chosen one; `None` when none is within the limits.
    pub chosen: Option<usize>,
}

/// Solves `request` on `model`: all solutions, their limit checks, the chosen one.
/// Errors are the solvers' (unreachable, approach out of plane, not converged, ...).
pub fn solve_ik(model: &Model, request: &IkRequest) -> Result<IkAnswer, IkError> {
    super::super::check_len(model, &request.from)?;
    let analytic_goal = match request.orientation {
        OrientationGoal::Approach(a) => Some(TargetOrientation::Approach(a)),
        OrientationGoal::Pitch(p) => Some(TargetOrientation::Pitch(p)),
        _ => None,
    };
    if request.method == IkMethod::Analytic {
        if analytic_goal.is_none() {
            return Err(IkError::NotInFamily {
                reason: "the closed form needs an approach direction or a pitch".into(),
            });
        }
        ArmGeometry::from_model(model)?;
    }
    let use_analytic = solver_for(model, request) == SolverUsed::Analytic;

    let (solver, mut joint_sets, branches) = if use_analytic {
        let geo = ArmGeometry::from_model(model)?;
        let target = GripperTarget {
            position: request.position,
            orientation: analytic_goal.unwrap(),
        };
        let sols = solve_arm(&geo, &target)?;
        let sets: Vec<Vec<f64>> = sols.as_slice().iter().map(|s| s.joints.to_vec()).collect();
        let branches: Vec<Option<Branch>> =
            sols.as_slice().iter().map(|s| Some(s.branch)).collect();
        (SolverUsed::Analytic, sets, branches)
    } else {
        let (target, mask) = numeric_target(request)?;
        let mut data = KinematicsData::new(model);
        let mut q = vec![0.0; model.dof()];
        solve_numeric(
            model,
            &mut data,
            &target,
            mask,
            &request.from,
            &request.options,
            &mut q,
        )?;
        (SolverUsed::Numeric, vec![q], vec![None])
    };

    let chosen = match &request.selection {
        Selection::Nearest(w) => {
            let weights = w.clone().unwrap_or_else(|| default_joint_weights(model));
            choose_nearest(model, &mut joint_sets, &request.from, &weights)
        }
        Selection::Shortest(speed) => {
            choose_shortest(model, &mut joint_sets, &request.from, *speed)
        }
    };
    let solutions = joint_sets
        .into_iter()
        .zip(branches)
        .map(|(joints, branch)| {
            let violations = limit_violations(model, &joints);
            IkCandidate {
                within_limits: violations.is_empty(),
                violations,
                joints,
                branch,
            }
        })
        .collect();
    Ok(IkAnswer {
        solver,
        solutions,
        chosen,
    })
}

/// The solver [`solve_ik`] uses for `request` on `model` (also when it then fails):
/// the closed form for [`IkMethod::Analytic`], and for [`IkMethod::Auto`] when the model
/// is in the waist-shoulder-elbow-wrist family and the goal is an approach or a pitch.
pub fn solver_for(model: &Model, request: &IkRequest) -> SolverUsed {
    let closed_form_goal = matches!(
        request.orientation,
        OrientationGoal::Approach(_) | OrientationGoal::Pitch(_)
    );
    match request.method {
        IkMethod::Analytic => SolverUsed::Analytic,
        IkMethod::Numeric => SolverUsed::Numeric,
        IkMethod::Auto if closed_form_goal && ArmGeometry::from_model(model).is_ok() => {
            SolverUsed::Analytic
        }
        IkMethod::Auto => SolverUsed::Numeric,
    }
}

fn numeric_target(request: &IkRequest) -> Result<(PoseTarget, TaskMask), IkError> {
    let p = request.position;
    Ok(match request.orientation {
        OrientationGoal::Free => (
            PoseTarget::new(Pose::from_translation(p)),
            TaskMask::Position,
        ),
        OrientationGoal::Approach(a) => {
            if a.norm().is_nan() || a.norm() <= 0.0 {
                return Err(IkError::ZeroApproach);
            }
            (
                PoseTarget::position_approach(p, a),
                TaskMask::PositionApproach,
            )
        }
        OrientationGoal::Pitch(psi) => {
            let h = Vector3::new(p.x, p.y, 0.0);
            if h.norm() < 1e-12 {
                return Err(IkError::PitchOnAxis);
            }
            let a = h.normalize() * psi.cos() + Vector3::z() * psi.sin();
            (
                PoseTarget::position_approach(p, a),
                TaskMask::PositionApproach,
            )
        }
        OrientationGoal::Rotation(r) => (PoseTarget::new(Pose::new(r, p)), TaskMask::FullPose),
    })
}
