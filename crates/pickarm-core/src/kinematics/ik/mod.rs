//! Inverse kinematics: every analytic solution of the waist-shoulder-elbow-wrist family
//! ([`solve_arm`]), numeric damped least squares for any chain ([`solve_numeric`]), and
//! the rules that pick one solution ([`choose_nearest`], [`choose_shortest`]).

mod analytic;
mod error;
mod numeric;
mod select;
mod solve;

pub use analytic::{
    APPROACH_PLANE_TOLERANCE, ArmGeometry, ArmSolution, ArmSolutions, Branch, ElbowBranch,
    GripperTarget, TargetOrientation, WaistBranch, solve_arm,
};
pub use error::{IkError, UnreachableKind};
pub use numeric::{IkOptions, NumericIkReport, PoseTarget, TaskMask, solve_numeric};
pub use select::{
    LimitViolation, choose_nearest, choose_shortest, default_joint_weights, limit_violations,
    normalize_into_limits,
};
pub use solve::{
    IkAnswer, IkCandidate, IkMethod, IkRequest, OrientationGoal, Selection, SolverUsed, solve_ik,
    solver_for,
};
