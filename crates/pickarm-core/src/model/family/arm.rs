//! The 4-DOF waist-shoulder-elbow-wrist family (the seed paper's arm): its geometry,
//! classified once at compile from the joint axes; `kinematics/ik/analytic.rs` solves it.
use crate::model::dh::dh_from_chain;
use crate::model::dh_table::{Convention, DhRow};
use crate::model::joint::{Joint, JointKind};
use crate::spatial::Pose;

/// The geometry the closed form needs, classified once at compile from the joint axes
/// (not from names or the file's D-H rows): 4 revolute joints, the waist axis
/// perpendicular to the shoulder axis, shoulder, elbow and wrist axes parallel, upper
/// arm and forearm of non-zero length, and a tool whose approach axis lies in the arm
/// plane. The numbers come from the chain's canonical standard D-H form
/// ([`dh_from_chain`] with parallel axes aligned), so a URDF arm of the family gets the
/// closed form as the D-H one does.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmGeometry {
    pub(crate) world_from_base: Pose,
    pub(crate) base_from_world: Pose,
    pub(crate) a1: f64,
    pub(crate) d1: f64,
    pub(crate) l2: f64,
    pub(crate) l3: f64,
    /// Wrist-point-to-gripper offset in the arm plane: along the last link and across it.
    pub(crate) wx: f64,
    pub(crate) wz: f64,
    /// Lateral offset of the arm plane along the shoulder axis (m).
    pub(crate) delta: f64,
    /// Angle of the tool's approach axis from the last link in the arm plane, cos / sin.
    pub(crate) beta: f64,
    pub(crate) cos_beta: f64,
    pub(crate) sin_beta: f64,
    /// Canonical D-H angle of joint k = `signs[k] * q_k + offsets[k]`.
    pub(crate) offsets: [f64; 4],
    pub(crate) signs: [f64; 4],
    pub(crate) limits: [[f64; 2]; 4],
    /// Whether the geometry is exactly of the family (to 1e-13); otherwise closed-form
    /// answers are polished on the true model.
    pub(crate) exact: bool,
}

/// How far (rad, or relative length) an arm may be from the family's geometry and still
/// be classified into it; answers are then polished by Newton steps on the true model.
pub const FAMILY_TOLERANCE: f64 = 1e-6;

impl ArmGeometry {
    /// Classifies a chain (see the type docs); `Err` says why it is not of the family.
    pub(crate) fn classify(
        world_from_base: &Pose,
        joints: &[Joint],
        last_from_gripper: &Pose,
    ) -> Result<Self, String> {
        if joints.len() != 4 {
            return Err(format!("it has {} joints, the family has 4", joints.len()));
        }
        if let Some(p) = joints.iter().find(|j| j.kind() != JointKind::Revolute) {
            return Err(format!("joint `{}` is prismatic", p.name()));
        }
        let c = dh_from_chain(
            world_from_base,
            joints,
            last_from_gripper,
            Convention::Standard,
            true,
        )
        .map_err(|e| e.to_string())?;
        let rows = c.table.rows();
        let mut deviation = check_axis_angles(rows, joints)?;
        check_link_lengths(rows)?;
        // Everything after the wrist joint's rotation, in that rotated frame 3: x along
        // the last link, y across it in the arm plane, z along the wrist axis.
        let f = rows[3]
            .fixed(Convention::Standard)
            .compose(c.table.last_from_gripper());
        let u = f.rotation.column(2);
        if u.z.abs() > FAMILY_TOLERANCE {
            return Err(format!(
                "the tool's approach axis leaves the arm plane by {:.6} deg",
                u.z.clamp(-1.0, 1.0).asin().to_degrees()
            ));
        }
        deviation = deviation.max(u.z.abs());
        let h = u.x.hypot(u.y);
        let base = *c.table.world_from_base();
        let limits = [0, 1, 2, 3].map(|k| joints[k].limits());
        Ok(Self {
            world_from_base: base,
            base_from_world: base.inverse(),
            a1: rows[0].a(),
            d1: rows[0].d(),
            l2: rows[1].a(),
            l3: rows[2].a(),
            wx: f.translation.x,
            wz: f.translation.y,
            delta: rows[1].d() + rows[2].d() + f.translation.z,
            beta: u.y.atan2(u.x),
            cos_beta: u.x / h,
            sin_beta: u.y / h,
            offsets: [0, 1, 2, 3].map(|k| rows[k].theta()),
            signs: [0, 1, 2, 3].map(|k| c.signs[k]),
            limits,
            exact: deviation < 1e-13,
        })
    }

    /// Upper-arm length L2 (m).
    pub fn upper_arm(&self) -> f64 {
        self.l2
    }
    /// Forearm length L3 (m).
    pub fn forearm(&self) -> f64 {
        self.l3
    }
    /// Whether the arm is exactly of the family (no polishing needed).
    pub fn is_exact(&self) -> bool {
        self.exact
    }
}

/// The canonical rows' twists: 90 deg between the waist and shoulder axes, 0 between
/// shoulder, elbow and wrist (within [`FAMILY_TOLERANCE`]). `Ok` holds the largest
/// deviation found, `Err` names the first pair of axes that is off.
fn check_axis_angles(rows: &[DhRow], joints: &[Joint]) -> Result<f64, String> {
    let mut deviation = 0.0f64;
    let mut check = |value: f64, want: f64, what: &str| -> Result<(), String> {
        let dev = (value - want).abs();
        if dev > FAMILY_TOLERANCE {
            return Err(format!(
                "{what} is {:.6} deg, the family needs {:.0} deg",
                value.to_degrees(),
                want.to_degrees()
            ));
        }
        deviation = deviation.max(dev);
        Ok(())
    };
    check(
        rows[0].alpha(),
        std::f64::consts::FRAC_PI_2,
        &format!(
            "the angle between the `{}` and `{}` axes",
            joints[0].name(),
            joints[1].name()
        ),
    )?;
    for k in 1..3 {
        check(
            rows[k].alpha(),
            0.0,
            &format!(
                "the angle between the `{}` and `{}` axes",
                joints[k].name(),
                joints[k + 1].name()
            ),
        )?;
    }
    Ok(deviation)
}

/// Upper arm and forearm (a2, a3) must have a length: the closed form divides by both.
fn check_link_lengths(rows: &[DhRow]) -> Result<(), String> {
    let scale = rows
        .iter()
        .map(|r| r.a().abs() + r.d().abs())
        .sum::<f64>()
        .max(1e-9);
    if rows[1].a().abs() <= 1e-9 * scale || rows[2].a().abs() <= 1e-9 * scale {
        return Err("upper arm and forearm lengths a2, a3 must not be zero".into());
    }
    Ok(())
}
