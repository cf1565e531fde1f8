//! Driving a mechanism with a planned joint trajectory.
use std::sync::Arc;

use super::build::rebuild;
use super::element::{Freedom, Motion, MotionType};
use super::error::MbdError;
use super::function::{MotionFunction, TimeFunction};
use super::mechanism::Mechanism;
use crate::model::JointKind;
use crate::traj::Trajectory;

/// One joint of a trajectory as a function of time: value, velocity, acceleration
/// (before 0 the start is held, after the end the goal).
#[derive(Debug, Clone)]
struct TrajectoryJoint {
    traj: Arc<Trajectory>,
    joint: usize,
}

impl TimeFunction for TrajectoryJoint {
    fn eval(&self, time: f64) -> Result<[f64; 3], String> {
        self.traj
            .sample_joint(time, self.joint)
            .ok_or_else(|| format!("the trajectory has no joint {}", self.joint + 1))
    }
}

/// The mechanism driven by `traj`: for every joint of the mechanism's robot (in the
/// robot's order, which is the trajectory's), the mechanism joint of the same name
/// loses any motion it had and gets a displacement motion that follows the trajectory
/// joint (its exact value, first and second derivative: the piecewise-cubic Ruckig
/// profile). Other motions are kept. Simulated over `[0, traj.duration()]`
/// ([`SimulationOptions::end`](super::SimulationOptions::end); the mechanism carries no
/// run settings), [`simulate`](super::simulate) gives the driver torques and the
/// joint-limit and floor violations of the trajectory.
///
/// Errors ([`MbdError::Options`]): the mechanism has no robot, the trajectory has a
/// different number of joints, a robot joint has no mechanism joint of that name, or
/// the joint types differ (revolute / translational).
pub fn with_trajectory(mech: &Mechanism, traj: &Trajectory) -> Result<Mechanism, MbdError> {
    let bad = |m: String| MbdError::Options(format!("cannot drive the mechanism: {m}"));
    let Some(robot) = mech.robot() else {
        return Err(bad(
            "it has no robot (no joint order for the trajectory)".into()
        ));
    };
    if robot.dof() != traj.dof() {
        return Err(bad(format!(
            "the trajectory has {} joint(s), the robot {}",
            traj.dof(),
            robot.dof()
        )));
    }
    let shared = Arc::new(traj.clone());
    let mut out = mech.clone();
    for (k, rj) in robot.joints().iter().enumerate() {
        let Some(jid) = mech.joint_id(rj.name()) else {
            return Err(bad(format!(
                "it has no joint named `{}` (robot joint {})",
                rj.name(),
                k + 1
            )));
        };
        let want = match rj.kind() {
            JointKind::Revolute => Freedom::Rotational,
            JointKind::Prismatic => Freedom::Translational,
        };
        let joint = mech.joint(jid);
        if joint.freedom != Some(want) {
            return Err(bad(format!(
                "joint `{}` is {} in the mechanism but {} in the robot",
                rj.name(),
                joint.kind.name(),
                rj.kind().name()
            )));
        }
        let name = out
            .motions
            .iter()
            .find(|m| m.joint == jid)
            .map_or_else(|| format!("{}_motion", rj.name()), |m| m.name.clone());
        out.motions.retain(|m| m.joint != jid);
        out.motions.push(Motion {
            name,
            joint: jid,
            kind: MotionType::Displacement,
            freedom: want,
            function: MotionFunction::new(
                format!(
                    "trajectory joint {} ({}, {:.6} s)",
                    k + 1,
                    rj.name(),
                    traj.duration()
                ),
                1.0,
                Arc::new(TrajectoryJoint {
                    traj: Arc::clone(&shared),
                    joint: k,
                }),
            ),
            initial: None,
            initial_velocity: 0.0,
        });
    }
    Ok(rebuild(out))
}
