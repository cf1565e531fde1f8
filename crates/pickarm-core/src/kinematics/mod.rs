//! Forward kinematics, Jacobians, manipulability and inverse kinematics.
//!
//! Functions follow the compute / get pattern of Pinocchio: `compute_*` fills a
//! [`KinematicsData`] for one configuration, `get_*` only reads what the last compute
//! left there. Hot paths ([`gripper_pose`], [`compute_forward_kinematics`],
//! [`compute_jacobian`], [`ik::solve_arm`], [`ik::solve_numeric`]) do not allocate.

mod angles;
mod batch;
mod data;
mod fk;
mod fk_text;
pub mod ik;
mod ik_text;
mod jacobian;
mod joint_values;
mod kernel;
mod report;

pub use angles::wrap_angle;
pub use batch::{BatchError, fk_batch, gripper_positions_batch};
pub use data::KinematicsData;
pub(crate) use fk::joint_axis;
pub use fk::{
    FkReport, FrameReport, PoseReport, compute_forward_kinematics, fk_report, get_frame,
    get_gripper_pose, gripper_pose,
};
pub use ik::describe_ik_error;
pub use jacobian::{
    JacobianFrame, Manipulability, compute_jacobian, get_jacobian, manipulability, singular_values,
};
pub use joint_values::{joint_value_problem, joint_value_warnings};
pub use report::{
    BranchReport, IkReport, IkSolutionReport, IkStatus, LimitViolationReport, ik_report,
};
