//! Inverse kinematics of sample targets: gripper poses of seeded random configurations
//! inside the joint limits (so every target is reachable by construction), above the
//! floor, each solved back by the one verdict [`solve_ik`].
use crate::kinematics::gripper_pose;
use crate::kinematics::ik::{IkAnswer, IkError, IkRequest, OrientationGoal, solve_ik};
use crate::model::Model;
use crate::rng::SplitMix64;
use crate::spatial::Pose;

/// One sample target and what inverse kinematics made of it.
#[derive(Debug, Clone)]
pub struct IkSample {
    /// The configuration the target was made from (rad or m per joint).
    pub q: Vec<f64>,
    /// `world_from_gripper` at `q`: the target.
    pub pose: Pose,
    /// The request solved (the target's position and its approach or full rotation).
    pub request: IkRequest,
    /// The answer of [`solve_ik`] (every distinct configuration, the chosen one).
    pub answer: Result<IkAnswer, IkError>,
}

/// Whether the targets of `model` are full poses: arms of six joints and more control
/// the gripper's full orientation (each configuration of the closed form once); others
/// hold the approach only.
pub fn full_pose_targets(model: &Model) -> bool {
    model.dof() >= 6
}

/// `count` sample targets of `model` (seeded by `seed`), each at least 5 % of the reach
/// bound above `floor` (the world's z = 0 plane without one: pickarm's world frame is
/// on the floor under the arm); at most `200 * count` configurations are tried, so an
/// arm that cannot lift the gripper above the floor gets fewer targets.
pub fn ik_samples(model: &Model, count: usize, seed: u64, floor: Option<f64>) -> Vec<IkSample> {
    let joints = model.joints();
    let full_pose = full_pose_targets(model);
    let mut rng = SplitMix64::new(seed ^ 0x1c5a_3b1e);
    let floor = floor.unwrap_or(0.0);
    let mut samples = Vec::new();
    for _ in 0..200 * count.max(1) {
        if samples.len() >= count {
            break;
        }
        let q: Vec<f64> = joints
            .iter()
            .map(|j| {
                let [lo, hi] = j.limits();
                let (lo, hi) = (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI));
                rng.uniform(lo, hi)
            })
            .collect();
        let pose = gripper_pose(model, &q);
        // A fruit above the floor, with clearance for the gripper.
        if pose.translation.z < floor + 0.05 * model.reach_bound() {
            continue;
        }
        let orientation = if full_pose {
            OrientationGoal::Rotation(pose.rotation)
        } else {
            OrientationGoal::Approach(pose.rotation.column(2).into_owned())
        };
        let request = IkRequest::new(model, pose.translation, orientation);
        let answer = solve_ik(model, &request);
        samples.push(IkSample {
            q,
            pose,
            request,
            answer,
        });
    }
    samples
}
