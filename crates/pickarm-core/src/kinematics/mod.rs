//! Forward kinematics, Jacobians, manipulability and inverse kinematics.
//!
//! Functions follow the compute / get pattern of Pinocchio: `compute_*` fills a
//! [`KinematicsData`] for one configuration, `get_*` only reads what the last compute
//! left there. Hot paths ([`gripper_pose`], [`compute_forward_kinematics`],
//! [`compute_jacobian`], [`ik::solve_arm`], [`ik::solve_numeric`]) do not allocate.

mod batch;
mod data;
mod fk;
pub mod ik;
mod jacobian;
mod kernel;

pub use batch::{BatchError, fk_batch, gripper_positions_batch};
pub use data::KinematicsData;
pub(crate) use fk::joint_axis;
pub use fk::{compute_forward_kinematics, get_frame, get_gripper_pose, gripper_pose};
pub use jacobian::{
    JacobianFrame, Manipulability, compute_jacobian, get_jacobian, manipulability, singular_values,
};
pub(crate) use kernel::DhPlan;

/// Wraps an angle into `[-pi, pi]` (either end for odd multiples of pi), without a
/// libm call: subtracts the nearest whole number of turns. Exact to rounding for
/// |x| < 2^40 rad; non-finite input gives NaN.
#[inline]
pub fn wrap_angle(x: f64) -> f64 {
    use std::f64::consts::TAU;
    const TOINT: f64 = 1.5 / f64::EPSILON;
    let turns = (x * (1.0 / TAU) + TOINT) - TOINT;
    x - turns * TAU
}

/// Checks that a joint vector has one value per joint.
pub(crate) fn check_len(model: &crate::model::Model, q: &[f64]) -> Result<(), ik::IkError> {
    if q.len() != model.dof() {
        return Err(ik::IkError::WrongJointCount {
            expected: model.dof(),
            got: q.len(),
        });
    }
    Ok(())
}
