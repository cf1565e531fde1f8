//! Forward kinematics of D-H chains.
use nalgebra::{Matrix3, Vector3};

use super::data::KinematicsData;
use crate::model::{Convention, Joint, JointKind, Model, Twist};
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
    // Plain scalar arithmetic on the columns: nalgebra's column views and
    // `from_columns` cost more than the arithmetic itself at this size.
    let m = pose.rotation.as_mut_slice(); // column-major: x = m[0..3], y = m[3..6], z = m[6..9]
    let t = pose.translation.as_mut_slice();
    let x = [m[0], m[1], m[2]];
    let y = [m[3], m[4], m[5]];
    let z = [m[6], m[7], m[8]];
    let rot = |u: [f64; 3], v: [f64; 3], c: f64, s: f64| {
        [
            u[0] * c + v[0] * s,
            u[1] * c + v[1] * s,
            u[2] * c + v[2] * s,
        ]
    };
    let neg = |u: [f64; 3]| [-u[0], -u[1], -u[2]];
    let twist = |u: [f64; 3], v: [f64; 3]| match joint.twist {
        // (u c + v s, v c - u s) for the twist angle, multiplications skipped at 0 / +-90.
        Twist::Zero => (u, v),
        Twist::Plus90 => (v, neg(u)),
        Twist::Minus90 => (neg(v), u),
        Twist::General => (rot(u, v, ca, sa), rot(v, u, ca, -sa)),
    };
    let (xn, yn, zn) = match convention {
        Convention::Standard => {
            let xn = rot(x, y, ct, st);
            let yp = rot(y, x, ct, -st);
            for k in 0..3 {
                t[k] += z[k] * d + xn[k] * joint.a;
            }
            let (yn, zn) = twist(yp, z);
            (xn, yn, zn)
        }
        Convention::Modified => {
            let (yp, zp) = twist(y, z);
            let xn = rot(x, yp, ct, st);
            let yn = rot(yp, x, ct, -st);
            for k in 0..3 {
                t[k] += x[k] * joint.a + zp[k] * d;
            }
            (xn, yn, zp)
        }
    };
    m[..3].copy_from_slice(&xn);
    m[3..6].copy_from_slice(&yn);
    m[6..].copy_from_slice(&zn);
}

/// `world_from_gripper` at joint values `q` (rad for revolute, m for prismatic).
/// Allocation-free; `q.len()` must equal `model.dof()` (checked in debug builds).
pub fn gripper_pose(model: &Model, q: &[f64]) -> Pose {
    debug_assert_eq!(q.len(), model.dof());
    let mut pose = model.world_from_base;
    for (joint, &qi) in model.joints.iter().zip(q) {
        apply_link(model.convention, joint, qi, &mut pose);
    }
    attach_tool(model, &pose)
}

/// `world_from_last * last_from_gripper`, as a column permutation when the tool
/// rotation is one (no multiplications).
#[inline(always)]
fn attach_tool(model: &Model, last: &Pose) -> Pose {
    match model.tool_axes {
        Some(axes) => {
            let r = &last.rotation;
            let col = |k: usize| r.column(axes[k].0) * axes[k].1;
            Pose {
                rotation: Matrix3::from_columns(&[col(0), col(1), col(2)]),
                translation: last.rotation * model.last_from_gripper.translation + last.translation,
            }
        }
        None => last.compose(&model.last_from_gripper),
    }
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
    data.gripper = attach_tool(model, &pose);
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
pub(crate) fn joint_axis(
    model: &Model,
    data: &KinematicsData,
    i: usize,
) -> (Vector3<f64>, Vector3<f64>) {
    let f = match model.convention {
        Convention::Standard => &data.frames[i],
        Convention::Modified => &data.frames[i + 1],
    };
    (f.rotation.column(2).into_owned(), f.translation)
}
