//! The last step shared by every model format: the forward-kinematics kernel and the
//! closed-form classification of a chain.
use super::body::Body;
use super::dh::{Convention, DhTable, dh_from_chain};
use super::robot::{Joint, Kernel, Model, ModelFormat};
use super::units::DisplayUnits;
use crate::kinematics::ik::{ArmGeometry, LockedJoint, RedundantJoint, SixGeometry};
use crate::spatial::Pose;

/// Everything a [`Model`] is compiled from, whatever the file format.
pub(crate) struct ModelParts {
    pub name: String,
    pub format: ModelFormat,
    pub world_from_base: Pose,
    pub joints: Vec<Joint>,
    pub last_from_gripper: Pose,
    pub bodies: Vec<Body>,
    pub base_link: String,
    pub tip_link: String,
    pub dh_given: Option<DhTable>,
    pub display: DisplayUnits,
}

/// Finishes a model: the forward-kinematics kernel (the given D-H rows, else rows
/// converted from the chain, else the chain itself) and the closed-form classification.
pub(crate) fn assemble_model(p: ModelParts) -> Model {
    let kernel = match &p.dh_given {
        Some(t) => Kernel::Dh(t.clone()),
        None => match dh_from_chain(
            &p.world_from_base,
            &p.joints,
            &p.last_from_gripper,
            Convention::Standard,
            false,
        ) {
            Ok(c) => Kernel::Dh(c.table),
            Err(_) => Kernel::Chain,
        },
    };
    let mut locked = None;
    let (arm, six, redundant, arm_reason) = match p.joints.len() {
        4 => match ArmGeometry::classify(&p.world_from_base, &p.joints, &p.last_from_gripper) {
            Ok(g) => (Some(g), None, None, String::new()),
            Err(reason) => (None, None, None, reason),
        },
        5 => match LockedJoint::classify(&p.world_from_base, &p.joints, &p.last_from_gripper) {
            Ok(l) => {
                locked = Some(l);
                (None, None, None, String::new())
            }
            Err(reason) => (None, None, None, reason),
        },
        6 => match SixGeometry::classify(&p.world_from_base, &p.joints, &p.last_from_gripper) {
            Ok(g) => (None, Some(g), None, String::new()),
            Err(reason) => (None, None, None, reason),
        },
        7 => match RedundantJoint::classify(&p.world_from_base, &p.joints, &p.last_from_gripper) {
            Ok(r) => (None, None, Some(r), String::new()),
            Err(reason) => (None, None, None, reason),
        },
        n => (
            None,
            None,
            None,
            format!("it has {n} joints; the closed forms are for 4- to 7-joint arms"),
        ),
    };
    Model {
        name: p.name,
        format: p.format,
        world_from_base: p.world_from_base,
        joints: p.joints,
        last_from_gripper: p.last_from_gripper,
        bodies: p.bodies,
        base_link: p.base_link,
        tip_link: p.tip_link,
        kernel,
        dh_given: p.dh_given,
        arm,
        six,
        redundant,
        locked,
        arm_reason,
        display: p.display,
    }
}
