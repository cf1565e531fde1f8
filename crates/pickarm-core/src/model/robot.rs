use super::units::DisplayUnits;
use crate::spatial::Pose;

/// Which Denavit-Hartenberg convention the rows follow.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Convention {
    /// Standard (distal) D-H: `A_i = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`; joint i
    /// moves about / along `z_{i-1}` (the seed paper's eq. 3).
    Standard,
    /// Modified (proximal, Craig) D-H: `A_i = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)`,
    /// with row i holding `a_{i-1}, alpha_{i-1}, d_i, theta_i`; joint i moves about `z_i`.
    Modified,
}

impl Convention {
    /// The name used in model files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Standard => "standard",
            Self::Modified => "modified",
        }
    }
}

/// Revolute or prismatic.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// Rotation about the joint axis; the joint value is added to theta.
    Revolute,
    /// Translation along the joint axis; the joint value is added to d.
    Prismatic,
}

impl JointKind {
    /// The name used in model files.
    pub fn name(self) -> &'static str {
        match self {
            Self::Revolute => "revolute",
            Self::Prismatic => "prismatic",
        }
    }
}

/// One joint and its D-H row, in SI units (m, rad). Read-only after compile.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    pub(crate) name: String,
    pub(crate) kind: JointKind,
    pub(crate) a: f64,
    pub(crate) alpha: f64,
    pub(crate) d: f64,
    pub(crate) theta: f64,
    pub(crate) limits: [f64; 2],
    pub(crate) max_velocity: Option<f64>,
    pub(crate) cos_alpha: f64,
    pub(crate) sin_alpha: f64,
    pub(crate) twist: Twist,
}

/// The twist angle classified once at compile so forward kinematics can skip the
/// multiplications of the common 0 and +-90 deg cases.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Twist {
    Zero,
    Plus90,
    Minus90,
    General,
}

impl Twist {
    pub(crate) fn classify(cos_alpha: f64, sin_alpha: f64) -> Self {
        match (cos_alpha, sin_alpha) {
            (1.0, 0.0) => Self::Zero,
            (0.0, 1.0) => Self::Plus90,
            (0.0, -1.0) => Self::Minus90,
            _ => Self::General,
        }
    }
}

impl Joint {
    /// The joint's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// Revolute or prismatic.
    pub fn kind(&self) -> JointKind {
        self.kind
    }
    /// Link length a (m).
    pub fn a(&self) -> f64 {
        self.a
    }
    /// Link twist alpha (rad).
    pub fn alpha(&self) -> f64 {
        self.alpha
    }
    /// Link offset d (m).
    pub fn d(&self) -> f64 {
        self.d
    }
    /// Joint offset theta (rad): the D-H angle is `q + theta` for a revolute joint.
    pub fn theta(&self) -> f64 {
        self.theta
    }
    /// `[lower, upper]` joint range in rad or m; infinite when the file gave none.
    pub fn limits(&self) -> [f64; 2] {
        self.limits
    }
    /// Speed limit (rad/s or m/s), if the file gave one.
    pub fn max_velocity(&self) -> Option<f64> {
        self.max_velocity
    }
    /// Whether `q` is inside the joint range (inclusive).
    pub fn within_limits(&self, q: f64) -> bool {
        q >= self.limits[0] && q <= self.limits[1]
    }
    /// How far `q` is outside the range (0 inside; signed: negative below the lower limit).
    pub fn limit_excess(&self, q: f64) -> f64 {
        if q < self.limits[0] {
            q - self.limits[0]
        } else if q > self.limits[1] {
            q - self.limits[1]
        } else {
            0.0
        }
    }
    /// `(cos alpha, sin alpha)`, precomputed.
    #[inline]
    pub(crate) fn cs_alpha(&self) -> (f64, f64) {
        (self.cos_alpha, self.sin_alpha)
    }
}

/// A compiled serial-arm model, SI units, immutable (`Send + Sync`, no interior
/// mutability). Mutable state and scratch live in
/// [`KinematicsData`](crate::kinematics::KinematicsData).
#[derive(Debug, Clone, PartialEq)]
pub struct Model {
    pub(crate) name: String,
    pub(crate) convention: Convention,
    pub(crate) world_from_base: Pose,
    pub(crate) last_from_gripper: Pose,
    /// `Some` when the tool rotation is a signed permutation of axes (e.g. the seed
    /// paper's Rot(y, 90 deg)): gripper column k = sign_k * last-frame column index_k.
    pub(crate) tool_axes: Option<[(usize, f64); 3]>,
    pub(crate) joints: Vec<Joint>,
    pub(crate) display: DisplayUnits,
}

impl Model {
    /// The model's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// D-H convention of the rows.
    pub fn convention(&self) -> Convention {
        self.convention
    }
    /// World -> frame 0 (the robot's `base`).
    pub fn world_from_base(&self) -> &Pose {
        &self.world_from_base
    }
    /// Last D-H frame -> gripper (the robot's `tool`).
    pub fn last_from_gripper(&self) -> &Pose {
        &self.last_from_gripper
    }
    /// Joints, base first.
    pub fn joints(&self) -> &[Joint] {
        &self.joints
    }
    /// Number of joints (degrees of freedom of the chain).
    pub fn dof(&self) -> usize {
        self.joints.len()
    }
    /// The units the model file was written in (for printing only).
    pub fn display_units(&self) -> DisplayUnits {
        self.display
    }
    /// Index of the joint called `name`.
    pub fn joint_index(&self, name: &str) -> Option<usize> {
        self.joints.iter().position(|j| j.name == name)
    }
    /// An upper bound of the distance from the first joint axis origin to the gripper
    /// centre: the sum of every fixed offset, plus the prismatic travel (m).
    pub fn reach_bound(&self) -> f64 {
        let tool = self.last_from_gripper.translation.norm();
        self.joints
            .iter()
            .map(|j| {
                let travel = match j.kind {
                    JointKind::Prismatic => j.limits[0].abs().max(j.limits[1].abs()),
                    JointKind::Revolute => 0.0,
                };
                (j.a * j.a + (j.d.abs() + travel).powi(2)).sqrt()
            })
            .sum::<f64>()
            + tool
    }
    /// A joint vector with every joint at 0 (the assembled pose of the D-H table).
    pub fn zero_configuration(&self) -> Vec<f64> {
        vec![0.0; self.joints.len()]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn model_is_send_and_sync() {
        fn check<T: Send + Sync>() {}
        check::<Model>();
    }
}
