//! Geometric Jacobian, manipulability and singularity measures.
use nalgebra::{DMatrix, Matrix3, Matrix6xX, Vector3};

use super::data::KinematicsData;
use super::fk::{compute_forward_kinematics, joint_axis};
use crate::model::{JointKind, Model};

/// The frame a Jacobian's rows are expressed in. In both, the reference point is the
/// gripper centre (the tool frame origin).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JacobianFrame {
    /// World axes (Pinocchio's `LOCAL_WORLD_ALIGNED`): `[v; omega] = J qdot` with `v` the
    /// velocity of the gripper centre and `omega` the angular velocity, both in world axes.
    World,
    /// Gripper axes (Pinocchio's `LOCAL`): the same twist expressed in the gripper frame.
    Gripper,
}

/// Fills `data` with the geometric Jacobian (6 x n, rows `v_x v_y v_z w_x w_y w_z`) at
/// `q`, in `frame`, and the gripper pose ([`get_gripper_pose`](super::get_gripper_pose));
/// the joint frames of `data` are left undefined (run [`compute_forward_kinematics`]
/// for them).
///
/// Column i: revolute `[z_i x (p - o_i); z_i]`, prismatic `[z_i; 0]`, where `z_i`, `o_i`
/// are joint i's axis and origin and `p` the gripper centre (Siciliano et al.,
/// *Robotics*, eq. 3.30).
pub fn compute_jacobian(model: &Model, data: &mut KinematicsData, q: &[f64], frame: JacobianFrame) {
    assert_eq!(q.len(), model.dof(), "joint vector length");
    assert_eq!(data.dof(), model.dof(), "KinematicsData size");
    if let Some((table, plan)) = model.dh().and_then(|t| t.plan.as_ref().map(|p| (t, p))) {
        data.gripper =
            super::kernel::planned_jacobian(table, plan, q, data.jacobian.as_mut_slice());
        if frame == JacobianFrame::Gripper {
            rotate_rows(&mut data.jacobian, &data.gripper.rotation.transpose());
        }
        return;
    }
    compute_forward_kinematics(model, data, q);
    let p = data.gripper.translation;
    for i in 0..model.dof() {
        let (z, o) = joint_axis(model, data, i);
        let (v, w) = match model.joints[i].kind {
            JointKind::Revolute => (z.cross(&(p - o)), z),
            JointKind::Prismatic => (z, Vector3::zeros()),
        };
        let mut col = data.jacobian.column_mut(i);
        col.fixed_rows_mut::<3>(0).copy_from(&v);
        col.fixed_rows_mut::<3>(3).copy_from(&w);
    }
    if frame == JacobianFrame::Gripper {
        rotate_rows(&mut data.jacobian, &data.gripper.rotation.transpose());
    }
}

fn rotate_rows(j: &mut Matrix6xX<f64>, r: &Matrix3<f64>) {
    for mut col in j.column_iter_mut() {
        let v = r * col.fixed_rows::<3>(0);
        let w = r * col.fixed_rows::<3>(3);
        col.fixed_rows_mut::<3>(0).copy_from(&v);
        col.fixed_rows_mut::<3>(3).copy_from(&w);
    }
}

/// The Jacobian left by the last [`compute_jacobian`].
pub fn get_jacobian(data: &KinematicsData) -> &Matrix6xX<f64> {
    &data.jacobian
}

/// Singular values of a Jacobian (or of any block of rows of one), largest first.
pub fn singular_values(j: &DMatrix<f64>) -> Vec<f64> {
    let mut s: Vec<f64> = j
        .clone()
        .svd(false, false)
        .singular_values
        .iter()
        .copied()
        .collect();
    s.sort_by(|a, b| b.total_cmp(a));
    s
}

/// Manipulability measures of a Jacobian.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Manipulability {
    /// Yoshikawa's measure: the product of the `min(m, n)` singular values, i.e.
    /// `sqrt(det(J J^T))` for m <= n and `sqrt(det(J^T J))` for a 6 x 4 arm Jacobian
    /// (whose `J J^T` is always singular). Zero at a singularity.
    pub yoshikawa: f64,
    /// `sigma_max / sigma_min` (infinite at a singularity).
    pub condition_number: f64,
    /// The smallest singular value (distance to the nearest singular Jacobian, 2-norm).
    pub sigma_min: f64,
}

impl Manipulability {
    /// Whether the configuration is singular: `sigma_min` below `threshold`
    /// (in the Jacobian's units; 1e-6 is a sensible default for metre-radian Jacobians).
    pub fn is_singular(&self, threshold: f64) -> bool {
        self.sigma_min < threshold
    }
}

/// Manipulability of `j` (any shape, e.g. the full 6 x n Jacobian or its 3 position rows).
pub fn manipulability(j: &DMatrix<f64>) -> Manipulability {
    let s = singular_values(j);
    let yoshikawa = s.iter().product();
    let sigma_min = s.last().copied().unwrap_or(0.0);
    let sigma_max = s.first().copied().unwrap_or(0.0);
    let condition_number = if sigma_min > 0.0 {
        sigma_max / sigma_min
    } else {
        f64::INFINITY
    };
    Manipulability {
        yoshikawa,
        condition_number,
        sigma_min,
    }
}
