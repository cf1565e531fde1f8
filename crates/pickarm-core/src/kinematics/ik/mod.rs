//! Inverse kinematics: every analytic solution of the waist-shoulder-elbow-wrist family
//! ([`solve_arm`], also 5-DOF arms that are that family with one joint held) and of 6R
//! arms with a spherical wrist or three parallel axes ([`solve_six`], also 7R arms with
//! one joint as the redundancy parameter), numeric damped least squares for any chain
//! ([`solve_numeric`]), and [`solve_ik`]: the one reachability decision every command
//! shares, with every solution behind it verified by forward kinematics, each distinct
//! configuration listed once, checked against the limits, and one chosen.

mod analytic;
mod answer;
mod arguments;
mod closed;
mod collect;
mod configurations;
mod error;
mod goal;
mod numeric;
mod request;
mod search;
mod select;
mod six;
mod solve;
mod subproblems;

pub use crate::model::family::{
    ArmGeometry, FAMILY_TOLERANCE, HELD_SAMPLES, LockedJoint, RedundantJoint, SIX_TOLERANCE,
    SixFamily, SixGeometry,
};
pub use analytic::{
    APPROACH_PLANE_TOLERANCE, ArmSolution, ArmSolutions, Branch, ElbowBranch, GripperTarget,
    TargetOrientation, WaistBranch, arm_planes, solve_arm,
};
pub use answer::{IkAnswer, IkCandidate, SolutionBranch, SolverUsed};
pub use arguments::{IkArgumentError, OrientationKind, SelectionRule};
pub use closed::{ANY_PITCH_STEP, CONE_RINGS, PITCH_STEP, ROLLS};
pub use configurations::MAX_TURN_COPIES;
pub use error::{IkError, UnreachableKind, Unreached, describe_ik_error};
pub use goal::{VERIFY_ORIENTATION, VERIFY_POSITION};
pub use numeric::{IkOptions, NumericIkReport, PoseTarget, TaskMask, solve_numeric};
pub use request::{
    IkMethod, IkRequest, IkSearch, MAX_NUMERIC_SOLUTIONS, OrientationGoal, Redundancy, Selection,
};
pub use select::{
    LimitViolation, choose_nearest, choose_shortest, default_joint_weights, limit_violations,
    normalize_into_limits,
};
pub use six::{
    Branch6, ElbowSide, ShoulderBranch, Singularity, SixSolution, SixSolutions, WristBranch,
    solve_six,
};
pub use solve::{reaches, solve_ik, solve_ik_with, solver_for};
