//! [`fk_agreement`]: how far apart two models' gripper poses are, the proof that a
//! conversion is exact.
use serde::Serialize;

use crate::kinematics::gripper_pose;
use crate::model::{JointKind, Model};
use crate::rng::SplitMix64;

/// How far apart two models' gripper poses are over random configurations.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct FkAgreement {
    /// Configurations compared (the zero configuration first).
    pub samples: usize,
    /// Largest gripper position difference (m).
    pub max_position_error: f64,
    /// Largest rotation-matrix entry difference.
    pub max_rotation_error: f64,
}

/// Compares the gripper poses of `a` and `b` (same joint count) at the zero
/// configuration and `samples - 1` seeded random ones within the joint limits
/// (unlimited joints in [-pi, pi], unlimited prismatic in [-1, 1] m).
pub fn fk_agreement(a: &Model, b: &Model, samples: usize, seed: u64) -> FkAgreement {
    assert_eq!(a.dof(), b.dof(), "models of equal joint count");
    let mut rng = SplitMix64::new(seed);
    let mut out = FkAgreement {
        samples: samples.max(1),
        max_position_error: 0.0,
        max_rotation_error: 0.0,
    };
    let mut q = vec![0.0; a.dof()];
    for s in 0..out.samples {
        if s > 0 {
            for (qi, j) in q.iter_mut().zip(a.joints()) {
                let [lo, hi] = j.limits();
                let (lo, hi) = match j.kind() {
                    JointKind::Revolute => {
                        (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI))
                    }
                    JointKind::Prismatic => (lo.max(-1.0), hi.min(1.0)),
                };
                *qi = rng.uniform(lo, hi);
            }
        }
        let (pa, pb) = (gripper_pose(a, &q), gripper_pose(b, &q));
        out.max_position_error = out
            .max_position_error
            .max((pa.translation - pb.translation).norm());
        out.max_rotation_error = out
            .max_rotation_error
            .max((pa.rotation - pb.rotation).abs().max());
    }
    out
}
