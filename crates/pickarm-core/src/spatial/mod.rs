//! Rigid transforms and the small numeric kernels kinematics is built on.
//!
//! Transforms are named `a_from_b`: `world_from_gripper.transform_point(p_gripper)`
//! gives the point in world coordinates.

mod atan;
mod pose;
mod sincos;
mod sincos4;

pub use atan::atan2;
pub use pose::{Pose, rotation_from_rpy, rotation_log, rpy_from_rotation, skew};
pub use sincos::sin_cos;
pub use sincos4::{sin_cos_x4, sin_cos4};
