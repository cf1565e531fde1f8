//! Inverse kinematics: every analytic solution of the waist-shoulder-elbow-wrist family
//! ([`solve_arm`]) and of 6R arms with a spherical wrist or three parallel axes
//! ([`solve_six`], also 7R arms with one joint as the redundancy parameter), numeric
//! damped least squares for any chain ([`solve_numeric`]), and [`solve_ik`], which runs
//! the right one, verifies every solution by forward kinematics, lists every
//! configuration within the joint ranges and picks one.

mod analytic;
mod error;
mod numeric;
mod redundant;
mod select;
mod six;
mod solve;
mod subproblems;

pub use analytic::{
    APPROACH_PLANE_TOLERANCE, ArmGeometry, ArmSolution, ArmSolutions, Branch, ElbowBranch,
    FAMILY_TOLERANCE, GripperTarget, TargetOrientation, WaistBranch, arm_planes, solve_arm,
};
pub use error::{IkError, UnreachableKind};
pub use numeric::{IkOptions, NumericIkReport, PoseTarget, TaskMask, solve_numeric};
pub use redundant::RedundantJoint;
pub use select::{
    LimitViolation, choose_nearest, choose_shortest, default_joint_weights, limit_violations,
    normalize_into_limits,
};
pub use six::{
    Branch6, ElbowSide, SIX_TOLERANCE, ShoulderBranch, Singularity, SixFamily, SixGeometry,
    SixSolution, SixSolutions, WristBranch, solve_six,
};
pub use solve::{
    IkAnswer, IkCandidate, IkMethod, IkRequest, MAX_REPRESENTATIVES, OrientationGoal, Redundancy,
    Selection, SolutionBranch, SolverUsed, VERIFY_ORIENTATION, VERIFY_POSITION, solve_ik,
    solve_ik_with, solver_for,
};
