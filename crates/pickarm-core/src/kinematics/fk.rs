//! Forward kinematics of D-H chains.
use nalgebra::{Matrix3, Vector3};

use super::data::KinematicsData;
use crate::model::{Convention, DhRow, DhTable, JointKind, Kernel, Model, Twist};
use crate::spatial::{Pose, sin_cos};

/// A frame as plain columns, passed by value so a chain of links stays in registers
/// (a `Pose` updated in place through slices was spilled to the stack on every link,
/// with store-forwarding stalls that cost more than the arithmetic).
#[derive(Clone, Copy)]
pub(crate) struct Columns {
    x: [f64; 3],
    y: [f64; 3],
    z: [f64; 3],
    p: [f64; 3],
}

impl Columns {
    #[inline(always)]
    pub(crate) fn from_pose(pose: &Pose) -> Self {
        let m = pose.rotation.as_slice(); // column-major
        let t = &pose.translation;
        Self {
            x: [m[0], m[1], m[2]],
            y: [m[3], m[4], m[5]],
            z: [m[6], m[7], m[8]],
            p: [t.x, t.y, t.z],
        }
    }

    #[inline(always)]
    pub(crate) fn to_pose(self) -> Pose {
        let (x, y, z) = (self.x, self.y, self.z);
        Pose {
            rotation: Matrix3::new(x[0], y[0], z[0], x[1], y[1], z[1], x[2], y[2], z[2]),
            translation: Vector3::new(self.p[0], self.p[1], self.p[2]),
        }
    }
}

#[inline(always)]
fn rot(u: [f64; 3], v: [f64; 3], c: f64, s: f64) -> [f64; 3] {
    [
        u[0] * c + v[0] * s,
        u[1] * c + v[1] * s,
        u[2] * c + v[2] * s,
    ]
}

#[inline(always)]
fn neg(u: [f64; 3]) -> [f64; 3] {
    [-u[0], -u[1], -u[2]]
}

/// One D-H row applied to a frame (`f * A_i(q)`), column by column: cheaper than forming
/// `A_i` and multiplying 4 x 4 matrices.
///
/// Standard (seed paper eq. 3): `A = Rz(theta) Tz(d) Tx(a) Rx(alpha)`.
/// Modified (Craig): `A = Rx(alpha) Tx(a) Rz(theta) Tz(d)`.
#[inline(always)]
pub(crate) fn link_step(convention: Convention, joint: &DhRow, q: f64, f: Columns) -> Columns {
    let (st, ct) = sin_cos(link_theta(joint, q));
    link_step_sc(convention, joint, q, (st, ct), f)
}

/// The D-H angle theta of a link at joint value `q`.
#[inline(always)]
fn link_theta(joint: &DhRow, q: f64) -> f64 {
    match joint.kind {
        JointKind::Revolute => joint.theta + q,
        JointKind::Prismatic => joint.theta,
    }
}

/// [`link_step`] with `(sin theta, cos theta)` already computed.
#[inline(always)]
fn link_step_sc(
    convention: Convention,
    joint: &DhRow,
    q: f64,
    (st, ct): (f64, f64),
    f: Columns,
) -> Columns {
    let d = match joint.kind {
        JointKind::Revolute => joint.d,
        JointKind::Prismatic => joint.d + q,
    };
    let (ca, sa) = joint.cs_alpha();
    // (u c + v s, v c - u s) for the twist angle, multiplications skipped at 0 / +-90.
    let twist = |u: [f64; 3], v: [f64; 3]| match joint.twist {
        Twist::Zero => (u, v),
        Twist::Plus90 => (v, neg(u)),
        Twist::Minus90 => (neg(v), u),
        Twist::Half => (neg(u), neg(v)),
        Twist::General => (rot(u, v, ca, sa), rot(v, u, ca, -sa)),
    };
    let Columns { x, y, z, p } = f;
    match convention {
        Convention::Standard => {
            let xn = rot(x, y, ct, st);
            let yp = rot(y, x, ct, -st);
            let p = [
                p[0] + z[0] * d + xn[0] * joint.a,
                p[1] + z[1] * d + xn[1] * joint.a,
                p[2] + z[2] * d + xn[2] * joint.a,
            ];
            let (yn, zn) = twist(yp, z);
            Columns {
                x: xn,
                y: yn,
                z: zn,
                p,
            }
        }
        Convention::Modified => {
            let (yp, zp) = twist(y, z);
            let xn = rot(x, yp, ct, st);
            let yn = rot(yp, x, ct, -st);
            let p = [
                p[0] + x[0] * joint.a + zp[0] * d,
                p[1] + x[1] * joint.a + zp[1] * d,
                p[2] + x[2] * joint.a + zp[2] * d,
            ];
            Columns {
                x: xn,
                y: yn,
                z: zp,
                p,
            }
        }
    }
}

/// `world_from_gripper` at joint values `q` (rad for revolute, m for prismatic).
/// Allocation-free; `q.len()` must equal `model.dof()` (checked in debug builds).
pub fn gripper_pose(model: &Model, q: &[f64]) -> Pose {
    debug_assert_eq!(q.len(), model.dof());
    match &model.kernel {
        Kernel::Dh(table) => dh_gripper_pose(table, q),
        Kernel::Chain => model.gripper_pose_reference(q),
    }
}

#[inline(always)]
fn dh_gripper_pose(table: &DhTable, q: &[f64]) -> Pose {
    if let Some(plan) = &table.plan {
        return super::kernel::planned_gripper_pose(table, plan, q);
    }
    dh_gripper_pose_per_link(table, q)
}

/// The per-link kernel (modified D-H and long chains; the reference of the planned one).
#[inline(always)]
pub(crate) fn dh_gripper_pose_per_link(table: &DhTable, q: &[f64]) -> Pose {
    let f = Columns::from_pose(&table.world_from_base);
    // Fixed-length chains unroll completely (the common 4- and 6-joint arms), so the
    // independent sines and cosines and the serial frame updates interleave.
    let last = match table.rows.len() {
        4 => chain::<4>(table, q, f),
        5 => chain::<5>(table, q, f),
        6 => chain::<6>(table, q, f),
        7 => chain::<7>(table, q, f),
        _ => table.rows.iter().zip(q).fold(f, |f, (joint, &qi)| {
            link_step(table.convention, joint, qi, f)
        }),
    };
    attach_tool(table, &last.to_pose())
}

#[inline(always)]
fn chain<const N: usize>(table: &DhTable, q: &[f64], mut f: Columns) -> Columns {
    let joints: &[DhRow; N] = table.rows[..N].try_into().expect("N joints");
    let q: &[f64; N] = q[..N].try_into().expect("N joint values");
    let mut sc = [(0.0, 1.0); N];
    for k in 0..N {
        sc[k] = sin_cos(link_theta(&joints[k], q[k]));
    }
    for k in 0..N {
        f = link_step_sc(table.convention, &joints[k], q[k], sc[k], f);
    }
    f
}

/// `world_from_last * last_from_gripper`, as a column permutation when the tool
/// rotation is one (no multiplications).
#[inline(always)]
fn attach_tool(table: &DhTable, last: &Pose) -> Pose {
    match table.tool_axes {
        Some(axes) => {
            let r = &last.rotation;
            let col = |k: usize| r.column(axes[k].0) * axes[k].1;
            Pose {
                rotation: Matrix3::from_columns(&[col(0), col(1), col(2)]),
                translation: last.rotation * table.last_from_gripper.translation + last.translation,
            }
        }
        None => last.compose(&table.last_from_gripper),
    }
}

/// Fills `data` with every frame and the gripper pose at `q`.
///
/// Frame 0 is the base; for a model with a D-H table, frame i is the D-H frame after
/// row i, otherwise the frame of joint i - 1 after its motion (the frame of body i).
/// Panics if `q.len() != model.dof()` or `data` was made for another model size.
pub fn compute_forward_kinematics(model: &Model, data: &mut KinematicsData, q: &[f64]) {
    assert_eq!(q.len(), model.dof(), "joint vector length");
    assert_eq!(data.dof(), model.dof(), "KinematicsData size");
    match &model.kernel {
        Kernel::Dh(table) => {
            let mut f = Columns::from_pose(&table.world_from_base);
            data.frames[0] = table.world_from_base;
            // Sines and cosines first (independent, they pipeline), then the serial chain.
            for (slot, (joint, &qi)) in data.sin_cos.iter_mut().zip(table.rows.iter().zip(q)) {
                *slot = sin_cos(link_theta(joint, qi));
            }
            for (i, (joint, &qi)) in table.rows.iter().zip(q).enumerate() {
                f = link_step_sc(table.convention, joint, qi, data.sin_cos[i], f);
                data.frames[i + 1] = f.to_pose();
            }
            data.gripper = attach_tool(table, &data.frames[model.dof()]);
        }
        Kernel::Chain => {
            let mut f = model.world_from_base;
            data.frames[0] = f;
            for (i, (j, &qi)) in model.joints.iter().zip(q).enumerate() {
                f = f.compose(&j.parent_from_joint).compose(&j.motion(qi));
                data.frames[i + 1] = f;
            }
            data.gripper = f.compose(&model.last_from_gripper);
        }
    }
}

/// `world_from_frame_i` left by the last [`compute_forward_kinematics`]; i = 0 is the
/// base frame.
pub fn get_frame(data: &KinematicsData, i: usize) -> &Pose {
    &data.frames[i]
}

/// `world_from_gripper` left by the last [`compute_forward_kinematics`] or
/// [`compute_jacobian`](super::compute_jacobian).
pub fn get_gripper_pose(data: &KinematicsData) -> &Pose {
    &data.gripper
}

/// The axis of joint `i` and a point on it, in world coordinates, from frames filled
/// by [`compute_forward_kinematics`]: `z_{i-1}` (standard D-H), `z_i` (modified), or the
/// joint's own axis in its frame (chain kernel).
#[inline]
pub(crate) fn joint_axis(
    model: &Model,
    data: &KinematicsData,
    i: usize,
) -> (Vector3<f64>, Vector3<f64>) {
    let f = match &model.kernel {
        Kernel::Dh(t) => match t.convention {
            Convention::Standard => &data.frames[i],
            Convention::Modified => &data.frames[i + 1],
        },
        Kernel::Chain => {
            let f = &data.frames[i + 1];
            return (f.rotation * model.joints[i].axis, f.translation);
        }
    };
    (f.rotation.column(2).into_owned(), f.translation)
}

/// A pose in report form, SI: the origin (m), the homogeneous matrix as 4 rows
/// (`world_from_frame`, translation in m) and the fixed-axis roll-pitch-yaw (rad,
/// `R = Rz(yaw) Ry(pitch) Rx(roll)`).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PoseReport {
    /// Origin `[x, y, z]` (m).
    pub position: [f64; 3],
    /// The 4 x 4 matrix, row by row.
    pub matrix: [[f64; 4]; 4],
    /// Roll, pitch, yaw (rad).
    pub rpy: [f64; 3],
}

impl PoseReport {
    /// The report form of `pose`.
    pub fn new(pose: &Pose) -> Self {
        let t = &pose.translation;
        Self {
            position: [t.x, t.y, t.z],
            matrix: pose.to_rows(1.0),
            rpy: crate::spatial::rpy_from_rotation(&pose.rotation),
        }
    }
}

/// One frame of [`FkReport::frames`].
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FrameReport {
    /// `base`, then the joint names (frame i after joint i).
    pub name: String,
    /// `world_from_frame` as 4 rows (translation in m).
    pub matrix: [[f64; 4]; 4],
}

/// Forward kinematics at one configuration in report form: what `pickarm fk --json`
/// prints. SI: joints in rad / m, translations in m; `length_unit` is the model's
/// length unit, a display hint only.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct FkReport {
    /// The model's name.
    pub model: String,
    /// The model's length unit (`mm`, `m`): a display hint, the numbers are SI.
    pub length_unit: &'static str,
    /// The joint values (rad / m).
    pub joints: Vec<f64>,
    /// The joint names, base to tip.
    pub joint_names: Vec<String>,
    /// The gripper (tool) pose.
    pub tool: PoseReport,
    /// Every joint frame, base first (only when asked for).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub frames: Option<Vec<FrameReport>>,
}

/// [`FkReport`] of `model` at `q` (rad / m), with every joint frame when `frames`.
/// Errors: `q` of the wrong length ([`IkError::WrongJointCount`](super::ik::IkError)).
pub fn fk_report(model: &Model, q: &[f64], frames: bool) -> Result<FkReport, super::ik::IkError> {
    super::joint_values::check_len(model, q)?;
    let mut data = KinematicsData::new(model);
    compute_forward_kinematics(model, &mut data, q);
    let frames = frames.then(|| {
        (0..=model.dof())
            .map(|i| FrameReport {
                name: if i == 0 {
                    "base".to_string()
                } else {
                    model.joints()[i - 1].name().to_string()
                },
                matrix: get_frame(&data, i).to_rows(1.0),
            })
            .collect()
    });
    Ok(FkReport {
        model: model.name().to_string(),
        length_unit: model.display_units().length.symbol(),
        joints: q.to_vec(),
        joint_names: model
            .joints()
            .iter()
            .map(|j| j.name().to_string())
            .collect(),
        tool: PoseReport::new(get_gripper_pose(&data)),
        frames,
    })
}

#[cfg(test)]
mod report_tests {
    use super::*;

    /// The paper's eq. 4 in closed form (m): a planar arm in the waist's vertical plane,
    /// `r = L2 c2 + L3 c23 + L4 c234`, `z = L1 + L2 s2 + L3 s23 + L4 s234`.
    fn eq4(q: &[f64]) -> [f64; 3] {
        let (l1, l2, l3, l4) = (0.340, 0.350, 0.350, 0.180);
        let (a2, a23, a234) = (q[1], q[1] + q[2], q[1] + q[2] + q[3]);
        let r = l2 * a2.cos() + l3 * a23.cos() + l4 * a234.cos();
        let z = l1 + l2 * a2.sin() + l3 * a23.sin() + l4 * a234.sin();
        [r * q[0].cos(), r * q[0].sin(), z]
    }

    #[test]
    fn fk_report_is_si_and_matches_eq_4() {
        let model = crate::model::builtin_model("eggplant").unwrap();
        let q = [
            0.4,
            30f64.to_radians(),
            -45f64.to_radians(),
            -40f64.to_radians(),
        ];
        let r = fk_report(&model, &q, true).unwrap();
        let want = eq4(&q);
        for (k, w) in want.iter().enumerate() {
            assert!((r.tool.position[k] - w).abs() < 1e-12, "{k}: {r:?}");
            assert_eq!(r.tool.matrix[k][3], r.tool.position[k]);
        }
        // The approach (gripper z) is the last link's direction (C1 C234, S1 C234, S234).
        let a234 = q[1] + q[2] + q[3];
        let approach = [q[0].cos() * a234.cos(), q[0].sin() * a234.cos(), a234.sin()];
        for (k, a) in approach.iter().enumerate() {
            assert!((r.tool.matrix[k][2] - a).abs() < 1e-12);
        }
        // rpy rebuilds the rotation.
        let back = crate::spatial::rotation_from_rpy(r.tool.rpy);
        for i in 0..3 {
            for j in 0..3 {
                assert!((back[(i, j)] - r.tool.matrix[i][j]).abs() < 1e-12);
            }
        }
        assert_eq!(r.length_unit, "mm");
        assert_eq!(r.joints, q.to_vec());
        assert_eq!(r.joint_names, ["waist", "shoulder", "elbow", "wrist"]);
        let frames = r.frames.as_ref().unwrap();
        let names: Vec<&str> = frames.iter().map(|f| f.name.as_str()).collect();
        assert_eq!(names, ["base", "waist", "shoulder", "elbow", "wrist"]);
        // Frame 0 is the base: the shoulder axis 340 mm up.
        assert!((frames[0].matrix[2][3] - 0.34).abs() < 1e-15);
        // Frame 4 (wrist) is the gripper centre here (zero tool translation).
        assert!((frames[4].matrix[0][3] - want[0]).abs() < 1e-12);
    }

    #[test]
    fn fk_report_serializes_the_documented_keys() {
        let model = crate::model::builtin_model("eggplant").unwrap();
        let v = serde_json::to_value(fk_report(&model, &[0.0; 4], false).unwrap()).unwrap();
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(|k| k.as_str()).collect();
        assert_eq!(
            keys,
            ["joint_names", "joints", "length_unit", "model", "tool"],
            "no frames unless asked"
        );
        // SI: 880 mm out, 340 mm up.
        let p = &v["tool"]["position"];
        assert!((p[0].as_f64().unwrap() - 0.88).abs() < 1e-12, "{p}");
        assert!((p[2].as_f64().unwrap() - 0.34).abs() < 1e-12, "{p}");
        assert!(fk_report(&model, &[0.0; 3], false).is_err());
    }
}
