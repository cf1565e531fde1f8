//! Arms that are a closed-form family with one joint held. 7R arms: one joint as the
//! redundancy parameter. With that joint locked at a value the other six form a 6R chain
//! of a closed-form family (for the Franka Panda, locking the last joint leaves a
//! spherical shoulder, solved as a reversed spherical wrist), so every solution at that
//! value is analytic; sampling the value covers the self-motion. 5-DOF arms: the 4-DOF
//! family with a lift or a wrist roll held.
use super::arm::ArmGeometry;
use super::six::{SixFamily, SixGeometry};
use crate::model::joint::{Joint, JointKind};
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
        Err(
            "7 joints, and holding any one of them still leaves no 6R chain with a closed form"
                .into(),
        )
    }
}

/// Values of a held joint a 5-DOF arm is solved at (evenly over its range).
pub const HELD_SAMPLES: usize = 16;

/// A 5-DOF arm that is the 4-DOF waist-shoulder-elbow-wrist family with one joint held:
/// a lift under the waist, or a wrist roll about the approach. Each solution at a held
/// value is exact; sampling the value covers the arm's extra freedom (a roll about the
/// approach moves neither the gripper centre nor the approach, so one value serves).
#[derive(Debug, Clone, PartialEq)]
pub struct LockedJoint {
    /// Index of the held joint (0-based).
    pub joint: usize,
    /// Whether the joint is a roll about the approach axis through the gripper centre.
    pub free_roll: bool,
    samples: Vec<(f64, ArmGeometry)>,
}

impl LockedJoint {
    /// The joint (tried from the last to the first) whose holding leaves the 4-DOF family
    /// at every value tried; `Err` says why none does.
    pub(crate) fn classify(
        world_from_base: &Pose,
        joints: &[Joint],
        last_from_gripper: &Pose,
    ) -> Result<Self, String> {
        if joints.len() != 5 {
            return Err(format!("it has {} joints, not 5", joints.len()));
        }
        let reach: f64 = joints
            .iter()
            .map(|j| j.parent_from_joint.translation.norm())
            .sum::<f64>()
            .max(1.0);
        'joint: for k in (0..5).rev() {
            let values = sample_values(&joints[k], HELD_SAMPLES, reach);
            let probe = [
                values[0],
                values[values.len() / 2],
                values[values.len() - 1],
            ];
            for v in probe {
                let (b, j, t) = locked_chain(world_from_base, joints, last_from_gripper, k, v);
                if ArmGeometry::classify(&b, &j, &t).is_err() {
                    continue 'joint;
                }
            }
            let free_roll =
                k == joints.len() - 1 && is_approach_roll(&joints[k], last_from_gripper);
            let values = if free_roll {
                vec![0.0f64.clamp(joints[k].limits[0], joints[k].limits[1])]
            } else {
                values
            };
            let mut samples = Vec::with_capacity(values.len());
            for v in values {
                let (b, j, t) = locked_chain(world_from_base, joints, last_from_gripper, k, v);
                if let Ok(g) = ArmGeometry::classify(&b, &j, &t) {
                    samples.push((v, g));
                }
            }
            return Ok(Self {
                joint: k,
                free_roll,
                samples,
            });
        }
        Err("5 joints, and holding any one of them still leaves no 4-DOF waist-shoulder-elbow-wrist chain".into())
    }

    /// The held values and the 4-DOF geometry at each. A free roll is held at `from`'s
    /// value (kept within its range) so that it does not move needlessly.
    pub(crate) fn samples_for(&self, from: Option<f64>) -> Vec<(f64, ArmGeometry)> {
        match (self.free_roll, from, self.samples.first()) {
            (true, Some(v), Some((_, g))) if v.is_finite() => vec![(v, g.clone())],
            _ => self.samples.clone(),
        }
    }
}

/// `n` values evenly over a joint's range (a revolute joint's range within one turn
/// about 0, an unlimited prismatic joint's within the reach).
fn sample_values(joint: &Joint, n: usize, reach: f64) -> Vec<f64> {
    let [lo, hi] = joint.limits;
    let (lo, hi) = match joint.kind {
        JointKind::Revolute => (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI)),
        JointKind::Prismatic => (lo.max(-reach), hi.min(reach)),
    };
    (0..n)
        .map(|i| lo + (hi - lo) * (i as f64 + 0.5) / n as f64)
        .collect()
}

/// Whether a revolute last joint turns the gripper about its own approach axis through
/// the gripper centre (its value then moves neither).
fn is_approach_roll(joint: &Joint, last_from_gripper: &Pose) -> bool {
    if joint.kind != JointKind::Revolute {
        return false;
    }
    let a = joint.axis;
    let z = last_from_gripper.rotation.column(2).into_owned();
    let t = last_from_gripper.translation;
    a.cross(&z).norm() < 1e-12 && t.cross(&a).norm() < 1e-12 * t.norm().max(1.0)
}
