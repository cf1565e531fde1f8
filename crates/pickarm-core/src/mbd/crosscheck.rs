//! The seed paper's central claim, automated: the multibody solution of a D-H robot's
//! mechanism against the robot's D-H forward kinematics at every step.
use super::data::{MechanismData, get_marker_pose};
use super::error::MbdError;
use super::mechanism::{Freedom, MarkerId, Mechanism, PartId};
use super::simulate::{SimulationOptions, grid};
use super::solve::{assemble, solve_position};
use super::stages::{solve_acceleration, solve_velocity};
use crate::kinematics::{KinematicsData, compute_forward_kinematics, get_frame};
use crate::model::JointKind;
use crate::spatial::{Pose, rotation_log};

/// What [`crosscheck`] found. Lengths in m, angles in rad.
#[derive(Debug, Clone, PartialEq)]
pub struct CrosscheckReport {
    /// Steps compared (instants minus one).
    pub steps: usize,
    /// Markers compared (every marker on a part moved by a D-H joint).
    pub compared: Vec<String>,
    /// Largest distance between a marker's multibody position and its D-H position.
    pub max_position_error: f64,
    /// When and for which marker.
    pub max_position_at: (f64, String),
    /// Largest rotation angle between a marker's multibody and D-H orientation.
    pub max_orientation_error: f64,
    /// When and for which marker.
    pub max_orientation_at: (f64, String),
    /// Largest distance, at assembly, from a joint's marker j origin to the D-H axis.
    pub axis_offset: f64,
    /// Largest angle, at assembly, between a joint's z_j and the D-H axis direction.
    pub axis_angle: f64,
    /// The robot's reach bound (m), to judge the errors against.
    pub reach: f64,
}

/// Runs the mechanism over the simulation grid and compares it with D-H forward
/// kinematics of the robot in the same model file. Every D-H joint must have a
/// mechanism joint of the same name (revolute for revolute, translational for
/// prismatic); the D-H joint values are the motions' prescribed displacements (the
/// measured displacement for undriven joints). A marker on link i is compared with D-H
/// frame i times its offset at t = 0; a marker named `gripper` on the last link with the
/// D-H gripper frame itself (no offset taken from the mechanism).
pub fn crosscheck(
    mech: &Mechanism,
    options: &SimulationOptions,
) -> Result<CrosscheckReport, MbdError> {
    let Some(model) = mech.robot() else {
        return Err(MbdError::Crosscheck(
            "the model has no [robot] D-H rows".into(),
        ));
    };
    let n = model.dof();
    let mut links = Vec::with_capacity(n);
    for dh in model.joints() {
        let Some(jid) = mech.joint_id(dh.name()) else {
            return Err(MbdError::Crosscheck(format!(
                "the mechanism has no joint named `{}` (D-H joint)",
                dh.name()
            )));
        };
        let joint = mech.joint(jid);
        let want = match dh.kind() {
            JointKind::Revolute => Freedom::Rotational,
            JointKind::Prismatic => Freedom::Translational,
        };
        if joint.freedom != Some(want) {
            return Err(MbdError::Crosscheck(format!(
                "joint `{}` is {} in the mechanism but {} in the D-H rows",
                dh.name(),
                joint.kind.name(),
                dh.kind().name()
            )));
        }
        links.push((jid, mech.marker(joint.i).part, mech.motion_of(jid)));
    }
    let link_of = |p: PartId| links.iter().position(|l| l.1 == p);
    let markers: Vec<(MarkerId, usize)> = (0..mech.markers.len())
        .filter_map(|k| link_of(mech.markers[k].part).map(|l| (MarkerId(k), l)))
        .collect();
    if markers.is_empty() {
        return Err(MbdError::Crosscheck(
            "no marker is fixed on a part moved by a D-H joint".into(),
        ));
    }

    let (end, steps) = grid(mech, options)?;
    let opts = &options.solver;
    let mut data = MechanismData::new(mech);
    let assembly = assemble(mech, &mut data, opts)?;
    if assembly.dof > 0 {
        return Err(MbdError::NotKinematic { dof: assembly.dof });
    }
    let mut kd = KinematicsData::new(model);
    let mut q = vec![0.0; n];
    let joint_values = |data: &MechanismData, q: &mut [f64]| {
        for (k, &(jid, _, motion)) in links.iter().enumerate() {
            q[k] = motion.map_or(data.disp[jid.0], |m| data.drive[m.0][0]);
        }
    };
    let link_frame = |kd: &KinematicsData, l: usize| *get_frame(kd, l + 1);

    // Offsets at t = 0, and the axis check.
    joint_values(&data, &mut q);
    compute_forward_kinematics(model, &mut kd, &q);
    let offsets: Vec<Pose> = markers
        .iter()
        .map(|&(m, l)| {
            if mech.markers[m.0].name == "gripper" && l == n - 1 {
                // The kernel's own tool frame (exact, not re-derived from marker poses).
                model
                    .dh()
                    .map_or(*model.last_from_gripper(), |t| *t.last_from_gripper())
            } else {
                link_frame(&kd, l)
                    .inverse()
                    .compose(&get_marker_pose(mech, &data, m))
            }
        })
        .collect();
    let (mut axis_offset, mut axis_angle) = (0.0f64, 0.0f64);
    for (k, &(jid, _, _)) in links.iter().enumerate() {
        let (z_dh, p_dh) = crate::kinematics::joint_axis(model, &kd, k);
        let mj = get_marker_pose(mech, &data, mech.joint(jid).j);
        let z = mj.rotation.column(2).into_owned();
        axis_angle = axis_angle.max(z.cross(&z_dh).norm().atan2(z.dot(&z_dh)));
        axis_offset = axis_offset.max((mj.translation - p_dh).cross(&z_dh).norm());
    }

    let mut report = CrosscheckReport {
        steps,
        compared: markers
            .iter()
            .map(|&(m, _)| mech.markers[m.0].name.clone())
            .collect(),
        max_position_error: 0.0,
        max_position_at: (0.0, String::new()),
        max_orientation_error: 0.0,
        max_orientation_at: (0.0, String::new()),
        axis_offset,
        axis_angle,
        reach: model.reach_bound(),
    };
    for k in 0..=steps {
        let t = if k == steps {
            end
        } else {
            end * k as f64 / steps as f64
        };
        if k > 0 {
            solve_position(mech, &mut data, t, opts)?;
        }
        // Velocities and accelerations only feed the next step's predictor.
        solve_velocity(mech, &mut data)?;
        solve_acceleration(mech, &mut data)?;
        joint_values(&data, &mut q);
        compute_forward_kinematics(model, &mut kd, &q);
        for (&(m, l), off) in markers.iter().zip(&offsets) {
            let dh = link_frame(&kd, l).compose(off);
            let mb = get_marker_pose(mech, &data, m);
            let dp = (dh.translation - mb.translation).norm();
            let dr = rotation_log(&(dh.rotation.transpose() * mb.rotation)).norm();
            if dp > report.max_position_error {
                report.max_position_error = dp;
                report.max_position_at = (t, mech.markers[m.0].name.clone());
            }
            if dr > report.max_orientation_error {
                report.max_orientation_error = dr;
                report.max_orientation_at = (t, mech.markers[m.0].name.clone());
            }
        }
    }
    Ok(report)
}
