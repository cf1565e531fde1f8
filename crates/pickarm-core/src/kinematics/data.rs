use nalgebra::Matrix6xX;

use crate::model::Model;
use crate::spatial::Pose;

/// Scratch and results of the kinematics algorithms for one [`Model`]: preallocated
/// once with [`KinematicsData::new`], reused by every call so hot loops do not allocate.
/// Each thread evaluating the same model needs its own `KinematicsData`.
#[derive(Debug, Clone)]
pub struct KinematicsData {
    /// `world_from_frame[i]`, i = 0..=n: frame 0 is the base frame, frame i follows row i.
    pub(crate) frames: Vec<Pose>,
    /// `world_from_gripper`.
    pub(crate) gripper: Pose,
    /// Geometric Jacobian, 6 x n, rows (v; omega).
    pub(crate) jacobian: Matrix6xX<f64>,
    /// `(sin, cos)` of every link's D-H angle.
    pub(crate) sin_cos: Vec<(f64, f64)>,
    // Numeric-IK scratch.
    pub(crate) task_jacobian: Matrix6xX<f64>,
    pub(crate) q_trial: Vec<f64>,
    pub(crate) q_best: Vec<f64>,
    pub(crate) step: Vec<f64>,
    pub(crate) normal: Vec<f64>,
    pub(crate) rhs: Vec<f64>,
    /// The normal equations with the joints frozen at their limits removed.
    pub(crate) normal_work: Vec<f64>,
    pub(crate) rhs_work: Vec<f64>,
}

impl KinematicsData {
    /// Buffers sized for `model`.
    pub fn new(model: &Model) -> Self {
        let n = model.dof();
        Self {
            frames: vec![Pose::IDENTITY; n + 1],
            gripper: Pose::IDENTITY,
            jacobian: Matrix6xX::zeros(n),
            sin_cos: vec![(0.0, 1.0); n],
            task_jacobian: Matrix6xX::zeros(n),
            q_trial: vec![0.0; n],
            q_best: vec![0.0; n],
            step: vec![0.0; n],
            normal: vec![0.0; n * n],
            rhs: vec![0.0; n],
            normal_work: vec![0.0; n * n],
            rhs_work: vec![0.0; n],
        }
    }

    /// Number of joints these buffers were sized for.
    pub fn dof(&self) -> usize {
        self.frames.len() - 1
    }
}
