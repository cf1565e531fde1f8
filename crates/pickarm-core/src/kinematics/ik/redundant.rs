//! 7R arms: one joint as the redundancy parameter. With that joint locked at a value the
//! other six form a 6R chain of a closed-form family (for the Franka Panda, locking the
//! last joint leaves a spherical shoulder, solved as a reversed spherical wrist), so every
//! solution at that value is analytic; sampling the value covers the self-motion.
use super::six::{SixFamily, SixGeometry};
use crate::model::Joint;
use crate::spatial::Pose;

/// The joint of a 7R arm whose value parameterises its analytic solutions.
#[derive(Debug, Clone, PartialEq)]
pub struct RedundantJoint {
    /// Index of the joint (0-based).
    pub joint: usize,
    /// The family of the remaining 6R chain (the same at every value of the joint).
    pub family: SixFamily,
}

/// The 6R chain left when joint `k` is held at `value`: `(world_from_base, joints,
/// last_from_gripper)`, the locked joint's motion folded into the next placement (or
/// the tool, or the base).
pub(crate) fn locked_chain(
    world_from_base: &Pose,
    joints: &[Joint],
    last_from_gripper: &Pose,
    k: usize,
    value: f64,
) -> (Pose, Vec<Joint>, Pose) {
    let fixed = joints[k]
        .parent_from_joint
        .compose(&joints[k].motion(value));
    let mut rest: Vec<Joint> = joints.to_vec();
    rest.remove(k);
    let mut base = *world_from_base;
    let mut tool = *last_from_gripper;
    if k == 0 {
        base = base.compose(&fixed);
    } else if k == joints.len() - 1 {
        tool = fixed.compose(&tool);
    } else {
        rest[k].parent_from_joint = fixed.compose(&rest[k].parent_from_joint);
    }
    (base, rest, tool)
}

impl RedundantJoint {
    /// The joint (tried from the last to the first) whose locking leaves a 6R chain of
    /// one closed-form family at several values; `Err` says why none does.
    pub(crate) fn classify(
        world_from_base: &Pose,
        joints: &[Joint],
        last_from_gripper: &Pose,
    ) -> Result<Self, String> {
        if joints.len() != 7 {
            return Err(format!("it has {} joints, not 7", joints.len()));
        }
        'joint: for k in (0..7).rev() {
            let mut family = None;
            for value in [0.0, 0.7, -1.3, 2.1] {
                let (b, j, t) = locked_chain(world_from_base, joints, last_from_gripper, k, value);
                match SixGeometry::classify(&b, &j, &t) {
                    Ok(g) if family.is_none_or(|f| f == g.family()) => family = Some(g.family()),
                    _ => continue 'joint,
                }
            }
            return Ok(Self {
                joint: k,
                family: family.expect("classified"),
            });
        }
        Err("7 joints, and holding any one of them still leaves no 6R chain with a closed form; numeric IK is used".into())
    }
}
