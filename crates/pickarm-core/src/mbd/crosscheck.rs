//! The seed paper's central claim, automated: the multibody solution of a D-H robot's
//! mechanism against the robot's D-H forward kinematics at every step.
use super::data::{MechanismData, SolverOptions, get_marker_pose};
use super::element::{Freedom, JointId, MarkerId, MotionId, PartId};
use super::error::MbdError;
use super::mechanism::Mechanism;
use super::simulate::{SimulationOptions, grid};
use super::solve::{assemble, solve_position};
use super::stages::{solve_acceleration, solve_velocity};
use crate::kinematics::{KinematicsData, compute_forward_kinematics, get_frame};
use crate::model::{JointKind, Model};
use crate::spatial::{Pose, rotation_log};

/// What [`crosscheck`] found. Lengths in m, angles in rad. Serializes as the JSON of
/// `pickarm crosscheck --json` without the verdict (see [`CrosscheckVerdict`]): the
/// errors with their unit in the key (`max_position_error_m`, `axis_angle_rad`, ...),
/// the places as `{"time", "marker"}`.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CrosscheckReport {
    /// The model's name.
    pub model: String,
    /// Steps compared (instants minus one).
    pub steps: usize,
    /// Markers compared (every marker on a part moved by a D-H joint).
    pub compared: Vec<String>,
    /// Largest distance between a marker's multibody position and its D-H position.
    #[serde(rename = "max_position_error_m")]
    pub max_position_error: f64,
    /// When and for which marker.
    #[serde(serialize_with = "time_and_marker")]
    pub max_position_at: (f64, String),
    /// Largest rotation angle between a marker's multibody and D-H orientation.
    #[serde(rename = "max_orientation_error_rad")]
    pub max_orientation_error: f64,
    /// When and for which marker.
    #[serde(serialize_with = "time_and_marker")]
    pub max_orientation_at: (f64, String),
    /// Largest distance, at assembly, from a joint's marker j origin to the D-H axis.
    #[serde(rename = "axis_offset_m")]
    pub axis_offset: f64,
    /// Largest angle, at assembly, between a joint's z_j and the D-H axis direction.
    #[serde(rename = "axis_angle_rad")]
    pub axis_angle: f64,
    /// The robot's reach bound (m), to judge the errors against.
    #[serde(rename = "reach_m")]
    pub reach: f64,
}

fn time_and_marker<S: serde::Serializer>(v: &(f64, String), s: S) -> Result<S::Ok, S::Error> {
    use serde::ser::SerializeStruct;
    let mut st = s.serialize_struct("At", 2)?;
    st.serialize_field("time", &v.0)?;
    st.serialize_field("marker", &v.1)?;
    st.end()
}

impl CrosscheckReport {
    /// The largest position difference as a fraction of the reach.
    pub fn relative_position_error(&self) -> f64 {
        self.max_position_error / self.reach.max(f64::MIN_POSITIVE)
    }

    /// The verdict at `tolerance`: pass when the relative position difference and the
    /// orientation difference (rad) are both at most `tolerance`.
    pub fn judge(&self, tolerance: f64) -> CrosscheckVerdict {
        let relative = self.relative_position_error();
        CrosscheckVerdict {
            report: self.clone(),
            max_position_error_relative: relative,
            tolerance,
            pass: relative <= tolerance && self.max_orientation_error <= tolerance,
        }
    }
}

/// A [`CrosscheckReport`] judged against a tolerance: what `pickarm crosscheck --json`
/// prints (the report's fields, then these).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct CrosscheckVerdict {
    /// The comparison.
    #[serde(flatten)]
    pub report: CrosscheckReport,
    /// [`CrosscheckReport::relative_position_error`].
    pub max_position_error_relative: f64,
    /// Largest accepted relative position difference and orientation difference (rad).
    pub tolerance: f64,
    /// Whether both are within the tolerance.
    pub pass: bool,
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
    let links = dh_links(mech, model)?;
    let markers = compared_markers(mech, &links)?;

    let (end, steps) = grid(options)?;
    let opts = &options.solver;
    let mut data = MechanismData::new(mech);
    let assembly = assemble(mech, &mut data, opts)?;
    if assembly.dof > 0 {
        return Err(MbdError::NotKinematic { dof: assembly.dof });
    }
    let mut kd = KinematicsData::new(model);
    let mut q = vec![0.0; n];

    // Offsets at t = 0, and the axis check.
    dh_joint_values(&links, &data, &mut q);
    compute_forward_kinematics(model, &mut kd, &q);
    let offsets = marker_offsets(mech, model, &kd, &data, &markers);
    let (axis_offset, axis_angle) = axis_errors(mech, model, &kd, &data, &links);

    let mut report = CrosscheckReport {
        model: mech.name.clone(),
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
    let mut last = 0.0;
    for k in 0..=steps {
        let t = if k == steps {
            end
        } else {
            end * k as f64 / steps as f64
        };
        if k > 0 {
            step_to(mech, &mut data, last, t, opts)?;
        }
        last = t;
        // Velocities and accelerations only feed the next step's predictor.
        solve_velocity(mech, &mut data)?;
        solve_acceleration(mech, &mut data)?;
        dh_joint_values(&links, &data, &mut q);
        compute_forward_kinematics(model, &mut kd, &q);
        compare_markers(&mut report, mech, &kd, &data, &markers, &offsets, t);
    }
    Ok(report)
}

/// A D-H joint's mechanism joint, the part it moves (the D-H link) and its motion.
type Link = (JointId, PartId, Option<MotionId>);

/// The mechanism joint of each D-H joint, by name, which must move the same freedom
/// (else the two models are not the same robot and comparing them means nothing).
fn dh_links(mech: &Mechanism, model: &Model) -> Result<Vec<Link>, MbdError> {
    let mut links = Vec::with_capacity(model.dof());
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
    Ok(links)
}

/// Every marker on a part moved by a D-H joint, with the index of its link.
fn compared_markers(mech: &Mechanism, links: &[Link]) -> Result<Vec<(MarkerId, usize)>, MbdError> {
    let link_of = |p: PartId| links.iter().position(|l| l.1 == p);
    let markers: Vec<(MarkerId, usize)> = (0..mech.markers.len())
        .filter_map(|k| link_of(mech.markers[k].part).map(|l| (MarkerId(k), l)))
        .collect();
    if markers.is_empty() {
        return Err(MbdError::Crosscheck(
            "no marker is fixed on a part moved by a D-H joint".into(),
        ));
    }
    Ok(markers)
}

/// The D-H joint values of the mechanism state: a driven joint's prescribed
/// displacement, else its measured one.
fn dh_joint_values(links: &[Link], data: &MechanismData, q: &mut [f64]) {
    for (k, &(jid, _, motion)) in links.iter().enumerate() {
        q[k] = motion.map_or(data.disp[jid.0], |m| data.drive[m.0][0]);
    }
}

/// D-H frame of link `l` (frame 0 is the base).
fn link_frame(kd: &KinematicsData, l: usize) -> Pose {
    *get_frame(kd, l + 1)
}

/// Each compared marker's pose in its D-H link frame at t = 0, held fixed over the run.
fn marker_offsets(
    mech: &Mechanism,
    model: &Model,
    kd: &KinematicsData,
    data: &MechanismData,
    markers: &[(MarkerId, usize)],
) -> Vec<Pose> {
    let n = model.dof();
    markers
        .iter()
        .map(|&(m, l)| {
            if mech.markers[m.0].name == "gripper" && l == n - 1 {
                // The kernel's own tool frame (exact, not re-derived from marker poses).
                model
                    .dh()
                    .map_or(*model.last_from_gripper(), |t| *t.last_from_gripper())
            } else {
                link_frame(kd, l)
                    .inverse()
                    .compose(&get_marker_pose(mech, data, m))
            }
        })
        .collect()
}

/// Largest distance of a joint's marker j origin from the D-H axis and largest angle
/// between its z_j and the axis, at assembly.
fn axis_errors(
    mech: &Mechanism,
    model: &Model,
    kd: &KinematicsData,
    data: &MechanismData,
    links: &[Link],
) -> (f64, f64) {
    let (mut axis_offset, mut axis_angle) = (0.0f64, 0.0f64);
    for (k, &(jid, _, _)) in links.iter().enumerate() {
        let (z_dh, p_dh) = crate::kinematics::joint_axis(model, kd, k);
        let mj = get_marker_pose(mech, data, mech.joint(jid).j);
        let z = mj.rotation.column(2).into_owned();
        axis_angle = axis_angle.max(z.cross(&z_dh).norm().atan2(z.dot(&z_dh)));
        axis_offset = axis_offset.max((mj.translation - p_dh).cross(&z_dh).norm());
    }
    (axis_offset, axis_angle)
}

/// Moves the solution from `last` to `t`. Over a coarse step the drives are followed in
/// pieces (as the run's violation check does), so Newton stays on the branch it
/// started on.
fn step_to(
    mech: &Mechanism,
    data: &mut MechanismData,
    last: f64,
    t: f64,
    opts: &SolverOptions,
) -> Result<(), MbdError> {
    let pieces = super::tracker::substeps(mech, last, t);
    for j in 1..pieces {
        let tj = last + (t - last) * j as f64 / pieces as f64;
        solve_position(mech, data, tj, opts)?;
        solve_velocity(mech, data)?;
        solve_acceleration(mech, data)?;
    }
    solve_position(mech, data, t, opts)?;
    Ok(())
}

/// Each compared marker's multibody pose against its D-H pose at `t`, keeping the
/// largest position and orientation differences (the first marker reaching them).
fn compare_markers(
    report: &mut CrosscheckReport,
    mech: &Mechanism,
    kd: &KinematicsData,
    data: &MechanismData,
    markers: &[(MarkerId, usize)],
    offsets: &[Pose],
    t: f64,
) {
    for (&(m, l), off) in markers.iter().zip(offsets) {
        let dh = link_frame(kd, l).compose(off);
        let mb = get_marker_pose(mech, data, m);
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

#[cfg(test)]
mod report_tests {
    use super::*;

    fn report(position_error: f64, orientation_error: f64) -> CrosscheckReport {
        CrosscheckReport {
            model: "m".into(),
            steps: 10,
            compared: vec!["gripper".into()],
            max_position_error: position_error,
            max_position_at: (0.5, "gripper".into()),
            max_orientation_error: orientation_error,
            max_orientation_at: (0.25, "gripper".into()),
            axis_offset: 0.0,
            axis_angle: 0.0,
            reach: 0.8,
        }
    }

    #[test]
    fn the_verdict_judges_the_error_against_the_reach() {
        // 0.4 nm on a 0.8 m reach is 5e-10 of it.
        let v = report(4e-10, 1e-10).judge(1e-9);
        assert!((v.max_position_error_relative - 5e-10).abs() < 1e-24);
        assert!(v.pass);
        assert!(
            !report(1e-9, 1e-10).judge(1e-9).pass,
            "1.25e-9 of the reach"
        );
        assert!(!report(1e-10, 2e-9).judge(1e-9).pass, "orientation");
        let json = serde_json::to_value(report(4e-10, 1e-10).judge(1e-9)).unwrap();
        assert_eq!(json["max_position_error_m"], 4e-10);
        assert_eq!(json["reach_m"], 0.8);
        assert_eq!(
            json["max_orientation_at"],
            serde_json::json!({ "time": 0.25, "marker": "gripper" })
        );
        assert_eq!(
            (json["tolerance"].as_f64(), json["pass"].as_bool()),
            (Some(1e-9), Some(true))
        );
        assert_eq!(json["model"], "m");
    }

    #[test]
    fn crosscheck_of_the_paper_model_passes() {
        let c = crosscheck(
            &crate::mbd::load_mechanism("eggplant").unwrap(),
            &SimulationOptions {
                steps: Some(20),
                ..Default::default()
            },
        )
        .unwrap();
        assert_eq!(c.model, "eggplant");
        // The reach bound: 350 + 350 + 180 mm (SI).
        assert!((c.reach - 0.88).abs() < 1e-12);
        assert!(c.judge(1e-9).pass, "{c:?}");
    }
}
