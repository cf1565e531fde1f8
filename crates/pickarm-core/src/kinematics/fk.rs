//! Forward kinematics of D-H chains.
use nalgebra::{Matrix3, Vector3};

use super::data::KinematicsData;
use crate::model::{Convention, Joint, JointKind, Model};
use crate::spatial::{Pose, sin_cos};

/// Applies one D-H row to `pose` in place (`pose = pose * A_i(q)`), column by column:
/// cheaper than forming `A_i` and multiplying 4 x 4 matrices.
///
/// Standard (seed paper eq. 3): `A = Rz(theta) Tz(d) Tx(a) Rx(alpha)`.
/// Modified (Craig): `A = Rx(alpha) Tx(a) Rz(theta) Tz(d)`.
#[inline(always)]
pub(crate) fn apply_link(convention: Convention, joint: &Joint, q: f64, pose: &mut Pose) {
    let (theta, d) = match joint.kind {
        JointKind::Revolute => (joint.theta + q, joint.d),
        JointKind::Prismatic => (joint.theta, joint.d + q),
    };
    let (st, ct) = sin_cos(theta);
    let (ca, sa) = joint.cs_alpha();
    let r = &pose.rotation;
    let x = r.column(0).into_owned();
    let y = r.column(1).into_owned();
    let z = r.column(2).into_owned();
    match convention {
        Convention::Standard => {
            let xn = x * ct + y * st;
            let yp = y * ct - x * st;
            pose.translation += z * d + xn * joint.a;
            let yn = yp * ca + z * sa;
            let zn = z * ca - yp * sa;
            pose.rotation = Matrix3::from_columns(&[xn, yn, zn]);
        }
        Convention::Modified => {
            let yp = y * ca + z * sa;
            let zp = z * ca - y * sa;
            pose.translation += x * joint.a;
            let xn = x * ct + yp * st;
            let yn = yp * ct - x * st;
            pose.translation += zp * d;
            pose.rotation = Matrix3::from_columns(&[xn, yn, zp]);
        }
    }
}

/// `world_from_gripper` at joint values `q` (rad for revolute, m for prismatic).
/// Allocation-free; `q.len()` must equal `model.dof()` (checked in debug builds).
pub fn gripper_pose(model: &Model, q: &[f64]) -> Pose {
    debug_assert_eq!(q.len(), model.dof());
    let mut pose = model.world_from_base;
    for (joint, &qi) in model.joints.iter().zip(q) {
        apply_link(model.convention, joint, qi, &mut pose);
    }
    pose.compose(&model.last_from_gripper)
}

/// Fills `data` with every joint frame and the gripper pose at `q`.
///
/// Frame 0 is the base (`world_from_base`); frame i is the frame after D-H row i.
/// Panics if `q.len() != model.dof()` or `data` was made for another model size.
pub fn compute_forward_kinematics(model: &Model, data: &mut KinematicsData, q: &[f64]) {
    assert_eq!(q.len(), model.dof(), "joint vector length");
    assert_eq!(data.dof(), model.dof(), "KinematicsData size");
    let mut pose = model.world_from_base;
    data.frames[0] = pose;
    for (i, (joint, &qi)) in model.joints.iter().zip(q).enumerate() {
        apply_link(model.convention, joint, qi, &mut pose);
        data.frames[i + 1] = pose;
    }
    data.gripper = pose.compose(&model.last_from_gripper);
}

/// `world_from_frame_i` left by the last [`compute_forward_kinematics`] (or
/// [`compute_jacobian`](super::compute_jacobian)); i = 0 is the base frame.
pub fn get_frame(data: &KinematicsData, i: usize) -> &Pose {
    &data.frames[i]
}

/// `world_from_gripper` left by the last [`compute_forward_kinematics`].
pub fn get_gripper_pose(data: &KinematicsData) -> &Pose {
    &data.gripper
}

/// The axis of joint `i` and a point on it, in world coordinates, from frames filled
/// by [`compute_forward_kinematics`]: `z_{i-1}` (standard D-H) or `z_i` (modified).
#[inline]
pub(crate) fn joint_axis(model: &Model, data: &KinematicsData, i: usize) -> (Vector3<f64>, Vector3<f64>) {
    let f = match model.convention {
        Convention::Standard => &data.frames[i],
        Convention::Modified => &data.frames[i + 1],
    };
    (f.rotation.column(2).into_owned(), f.translation)
}
