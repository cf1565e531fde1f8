//! The conversion of any serial chain (joint placements and axes, as URDF writes them)
//! into Denavit-Hartenberg rows. The table types themselves are in `dh_table.rs`
//! (re-exported here, where the model compiler and the info report take them from).
//!
//! # From a chain to D-H rows ([`dh_from_chain`])
//!
//! The joint axes at the zero configuration are lines `(o_k, z_k)`. Between consecutive
//! axes k and k+1 the rows need a common normal `x_k`, which this module chooses as
//! follows (the choice matters only where the normal is not unique):
//!
//! * **skew or intersecting axes**: `x_k = (z_k x z_{k+1}) / |z_k x z_{k+1}|`, through the
//!   closest points of the two lines. The twist `alpha` is then always in `(0, 180)` deg
//!   and the link length `a` carries the sign (as in the published UR D-H tables);
//! * **parallel axes**: the normal through the point where the previous normal meets
//!   axis k (so `d = 0` for that row), pointing from axis k to axis k+1; for
//!   coincident axes the previous `x` is kept (`a = 0`, `theta = 0`);
//! * **frame 0** lies on the first axis at the foot of the perpendicular from the chain's
//!   base origin, with `x_0 = x_1` (so the first joint offset is 0); the base transform
//!   carries the rest;
//! * **the last frame** is the frame of the last joint itself (standard: the last row is
//!   `a = alpha = d = theta = 0`; modified: `theta_n = d_n = 0`); the tool transform
//!   carries the rest.
//!
//! Each z axis points along its joint axis, so the table's joint values are the chain's
//! (an anti-parallel pair gets `alpha = 180` deg). Nearly parallel axes (the angle below
//! about 1e-6 rad but not zero) put the common normal far away, where D-H loses
//! precision; the conversion checks its forward kinematics against the chain's and
//! refuses a table that disagrees by more than [`DH_TOLERANCE`].
use nalgebra::{Matrix3, Vector3};

pub use super::dh_table::{Convention, DhRow, DhTable};
use super::joint::{Joint, JointKind, chain_gripper_pose};
use crate::rng::SplitMix64;
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Largest position disagreement (m, relative to the arm's size above 1 m) allowed
/// between a converted D-H table and the chain it came from.
pub const DH_TOLERANCE: f64 = 1e-12;

/// Why a chain has no accurate D-H table.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DhConversionError {
    /// The converted table's forward kinematics disagrees with the chain's.
    #[error(
        "no accurate D-H table: forward kinematics of the rows differs from the chain's by {error:.3e} m \
         (joint axes `{first}` and `{second}` are nearly but not exactly parallel, {angle:.3e} rad apart, \
         so their common normal is {distance:.3e} m away)"
    )]
    Inaccurate {
        /// Largest position difference found (m).
        error: f64,
        /// The joint pair with the worst-conditioned common normal.
        first: String,
        /// Its partner.
        second: String,
        /// The angle between their axes (rad).
        angle: f64,
        /// How far along the axes the common normal lies (m).
        distance: f64,
    },
    /// The chain has no joints.
    #[error("the chain has no joints")]
    Empty,
}

/// A joint axis line at the zero configuration, in the chain's base coordinates.
#[derive(Debug, Clone, Copy)]
struct AxisLine {
    point: V3,
    dir: V3,
}

/// Sines below this count as parallel axes.
const PARALLEL_SINE: f64 = 1e-12;

/// A common normal between two axis lines: its feet on each and its direction.
struct Normal {
    on_first: V3,
    on_second: V3,
    x: V3,
    /// Distance of the feet from the reference point along the first axis (conditioning).
    reach: f64,
}

fn common_normal(l0: &AxisLine, l1: &AxisLine, reference: V3, previous_x: V3) -> Normal {
    let n = l0.dir.cross(&l1.dir);
    let s = n.norm();
    if s < PARALLEL_SINE {
        let w = l1.point - reference;
        let v = w - l0.dir * w.dot(&l0.dir);
        if v.norm() <= 1e-12 {
            return Normal {
                on_first: reference,
                on_second: reference,
                x: previous_x,
                reach: 0.0,
            };
        }
        return Normal {
            on_first: reference,
            on_second: reference + v,
            x: v / v.norm(),
            reach: 0.0,
        };
    }
    let x = n / s;
    let w = l0.point - l1.point;
    let b = l0.dir.dot(&l1.dir);
    let d = l0.dir.dot(&w);
    let e = l1.dir.dot(&w);
    let denom = s * s;
    let t0 = (b * e - d) / denom;
    let t1 = (e - b * d) / denom;
    let on_first = l0.point + l0.dir * t0;
    Normal {
        on_first,
        on_second: l1.point + l1.dir * t1,
        x,
        reach: (on_first - reference).norm(),
    }
}

/// A right-handed frame with origin `o`, z axis `z` and x axis `x` (re-orthogonalised).
fn frame(o: V3, z: V3, x: V3) -> Pose {
    let x = (x - z * x.dot(&z)).normalize();
    let y = z.cross(&x);
    Pose::new(Matrix3::from_columns(&[x, y, z]), o)
}

/// Any unit vector perpendicular to `z`, preferring the projection of `hint`.
fn perpendicular(z: V3, hint: V3) -> V3 {
    for h in [hint, V3::x(), V3::y()] {
        let v = h - z * h.dot(&z);
        if v.norm() > 1e-6 {
            return v.normalize();
        }
    }
    unreachable!("x and y cannot both be parallel to a unit z")
}

/// Rounds rounding noise to exact values: |x| below 1e-14 to 0.
fn clean(x: f64) -> f64 {
    if x.abs() < 1e-14 { 0.0 } else { x }
}

/// Rounds an angle within 1e-14 rad of a multiple of 90 deg to that multiple.
fn clean_angle(x: f64) -> f64 {
    use std::f64::consts::FRAC_PI_2;
    let k = (x / FRAC_PI_2).round();
    if (x - k * FRAC_PI_2).abs() < 1e-14 {
        k * FRAC_PI_2
    } else {
        x
    }
}

/// The row between two consecutive D-H frames (`prev_from_next`), for a joint of `kind`.
fn row_between(convention: Convention, t: &Pose, kind: JointKind) -> DhRow {
    let r = &t.rotation;
    let p = &t.translation;
    let (a, alpha, d, theta) = match convention {
        Convention::Standard => {
            let theta = r[(1, 0)].atan2(r[(0, 0)]);
            let alpha = r[(2, 1)].atan2(r[(2, 2)]);
            let (s, c) = theta.sin_cos();
            (p.x * c + p.y * s, alpha, p.z, theta)
        }
        Convention::Modified => {
            let theta = (-r[(0, 1)]).atan2(r[(0, 0)]);
            let alpha = (-r[(1, 2)]).atan2(r[(2, 2)]);
            let (s, c) = alpha.sin_cos();
            (p.x, alpha, -s * p.y + c * p.z, theta)
        }
    };
    DhRow::new(
        kind,
        clean(a),
        clean_angle(alpha),
        clean(d),
        clean_angle(clean(theta)),
    )
}

/// A D-H table converted from a chain, with the joint-value signs it needs.
#[derive(Debug, Clone, PartialEq)]
pub struct ConvertedDh {
    /// The table.
    pub table: DhTable,
    /// `+1` or `-1` per joint: the table's joint value is `sign * q`. All `+1` unless the
    /// conversion was asked to align parallel axes.
    pub signs: Vec<f64>,
    /// Largest position difference from the chain's forward kinematics found in the
    /// check (m).
    pub max_error: f64,
}

/// Converts a serial chain (`world_from_base`, joints with placements and axes,
/// `last_from_gripper`) into a D-H table of `convention` whose forward kinematics equals
/// the chain's (see the module docs for the choices made). With `align_parallel`,
/// an axis anti-parallel to its predecessor is turned around (its sign becomes -1) so
/// parallel axes get `alpha = 0`: the canonical form the closed-form IK classifies.
pub fn dh_from_chain(
    world_from_base: &Pose,
    joints: &[Joint],
    last_from_gripper: &Pose,
    convention: Convention,
    align_parallel: bool,
) -> Result<ConvertedDh, DhConversionError> {
    let n = joints.len();
    if n == 0 {
        return Err(DhConversionError::Empty);
    }
    let frames = joint_frames_at_zero(joints);
    let gripper = frames[n - 1].compose(last_from_gripper);
    let (lines, signs) = axis_lines(&frames, joints, align_parallel);
    let normals = NormalChain::along(&lines, &frames[0]);
    let dh_frames = dh_frames(convention, &lines, &normals);
    let rows: Vec<DhRow> = (0..n)
        .map(|k| {
            let t = dh_frames[k].inverse().compose(&dh_frames[k + 1]);
            row_between(convention, &t, joints[k].kind)
        })
        .collect();
    let table = DhTable::new(
        convention,
        rows,
        world_from_base.compose(&dh_frames[0]),
        dh_frames[n].inverse().compose(&gripper),
    );

    // Check: the table against the chain at the zero configuration and seeded random ones.
    let scale = 1.0f64.max(
        frames
            .iter()
            .map(|f| f.translation.norm())
            .fold(gripper.translation.norm(), f64::max),
    );
    let chain = Chain {
        world_from_base,
        joints,
        last_from_gripper,
    };
    let max_error = max_fk_error(&chain, &table, &signs, scale);
    if max_error.is_nan() || max_error > DH_TOLERANCE * scale {
        return Err(inaccurate(&normals.normals, &lines, joints, max_error));
    }
    Ok(ConvertedDh {
        table,
        signs,
        max_error,
    })
}

/// Joint frames at q = 0 in base coordinates.
fn joint_frames_at_zero(joints: &[Joint]) -> Vec<Pose> {
    let mut frames = Vec::with_capacity(joints.len());
    let mut f = Pose::IDENTITY;
    for j in joints {
        f = f.compose(&j.parent_from_joint);
        frames.push(f);
    }
    frames
}

/// The joints' axis lines at q = 0 and the joint-value signs: all `+1`, unless
/// `align_parallel` turns an axis anti-parallel to its predecessor around (`-1`).
fn axis_lines(
    frames: &[Pose],
    joints: &[Joint],
    align_parallel: bool,
) -> (Vec<AxisLine>, Vec<f64>) {
    let n = joints.len();
    let mut signs = vec![1.0; n];
    let mut lines: Vec<AxisLine> = frames
        .iter()
        .zip(joints)
        .map(|(f, j)| AxisLine {
            point: f.translation,
            dir: (f.rotation * j.axis).normalize(),
        })
        .collect();
    if align_parallel {
        for k in 1..n {
            let (prev, cur) = (lines[k - 1].dir, lines[k].dir);
            if prev.cross(&cur).norm() < PARALLEL_SINE && prev.dot(&cur) < 0.0 {
                lines[k].dir = -cur;
                signs[k] = -1.0;
            }
        }
    }
    (lines, signs)
}

/// The common normals between consecutive axes, chosen in order from frame 0's origin.
struct NormalChain {
    /// Frame 0's origin: the foot of the perpendicular from the base origin on axis 1.
    origin0: V3,
    /// Between axes k and k+1.
    normals: Vec<Normal>,
    /// Where the last normal meets the last axis (frame 0's origin without normals).
    last_foot: V3,
    /// The last normal's direction (a perpendicular to axis 1 without normals).
    last_x: V3,
}

impl NormalChain {
    /// The normals along `lines`, the first joint's frame `first_frame` supplying the
    /// x direction kept for coincident axes.
    fn along(lines: &[AxisLine], first_frame: &Pose) -> Self {
        let n = lines.len();
        let l0 = lines[0];
        let origin0 = l0.point - l0.dir * l0.point.dot(&l0.dir);
        let mut normals = Vec::with_capacity(n.saturating_sub(1));
        let mut reference = origin0;
        let mut previous_x = perpendicular(l0.dir, first_frame.rotation.column(0).into_owned());
        for k in 0..n - 1 {
            let nk = common_normal(&lines[k], &lines[k + 1], reference, previous_x);
            reference = nk.on_second;
            previous_x = nk.x;
            normals.push(nk);
        }
        Self {
            origin0,
            normals,
            last_foot: reference,
            last_x: previous_x,
        }
    }
}

/// The D-H frames in base coordinates (n + 1 of them for n axes).
fn dh_frames(convention: Convention, lines: &[AxisLine], chain: &NormalChain) -> Vec<Pose> {
    let n = lines.len();
    let normals = &chain.normals;
    match convention {
        Convention::Standard => {
            let first_x = normals.first().map_or(chain.last_x, |nk| nk.x);
            let mut fs = vec![frame(chain.origin0, lines[0].dir, first_x)];
            for (k, nk) in normals.iter().enumerate() {
                fs.push(frame(nk.on_second, lines[k + 1].dir, nk.x));
            }
            let last = *fs.last().expect("frame 0");
            fs.push(last);
            fs
        }
        Convention::Modified => {
            let mut fs = Vec::with_capacity(n + 1);
            for (k, nk) in normals.iter().enumerate() {
                fs.push(frame(nk.on_first, lines[k].dir, nk.x));
            }
            fs.push(frame(chain.last_foot, lines[n - 1].dir, chain.last_x));
            let first = fs[0];
            fs.insert(0, first);
            fs
        }
    }
}

/// The chain a table was converted from.
struct Chain<'a> {
    world_from_base: &'a Pose,
    joints: &'a [Joint],
    last_from_gripper: &'a Pose,
}

/// The largest gripper-pose difference (position plus rotation entries times `scale`)
/// between `table` and `chain`, at the zero configuration and seven seeded random ones.
fn max_fk_error(chain: &Chain, table: &DhTable, signs: &[f64], scale: f64) -> f64 {
    let mut rng = SplitMix64::new(0xD4_7AB1E);
    let mut q = vec![0.0; chain.joints.len()];
    let mut max_error = 0.0f64;
    for trial in 0..8 {
        for (qi, j) in q.iter_mut().zip(chain.joints) {
            *qi = if trial == 0 {
                0.0
            } else {
                match j.kind {
                    JointKind::Revolute => rng.uniform(-3.0, 3.0),
                    JointKind::Prismatic => rng.uniform(-0.5, 0.5) * scale,
                }
            };
        }
        let fk = chain_gripper_pose(
            chain.world_from_base,
            chain.joints,
            chain.last_from_gripper,
            &q,
        );
        let dh = table.gripper_pose_plain(&q, signs);
        let e = (fk.translation - dh.translation).norm()
            + (fk.rotation - dh.rotation).abs().max() * scale;
        max_error = max_error.max(e);
    }
    max_error
}

/// The refusal of a table off by `max_error`, naming the joint pair whose common normal
/// lies farthest away (the worst-conditioned one).
fn inaccurate(
    normals: &[Normal],
    lines: &[AxisLine],
    joints: &[Joint],
    max_error: f64,
) -> DhConversionError {
    let n = joints.len();
    let (k, worst) = normals
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.reach.total_cmp(&b.1.reach))
        .map(|(k, nk)| (k, nk.reach))
        .unwrap_or((0, 0.0));
    let angle = if n > 1 {
        lines[k].dir.cross(&lines[k + 1].dir).norm().asin()
    } else {
        0.0
    };
    DhConversionError::Inaccurate {
        error: max_error,
        first: joints[k].name.clone(),
        second: joints[(k + 1).min(n - 1)].name.clone(),
        angle,
        distance: worst,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kinematics::gripper_pose;
    use crate::model::builtin_model;

    /// Every built-in converted to both conventions (with and without aligned parallel
    /// axes) has the forward kinematics of the file's rows.
    #[test]
    fn builtins_round_trip_through_both_conventions() {
        for name in crate::model::BUILTIN_NAMES {
            let model = builtin_model(name).unwrap();
            for convention in [Convention::Standard, Convention::Modified] {
                for align in [false, true] {
                    let c = dh_from_chain(
                        model.world_from_base(),
                        model.joints(),
                        model.last_from_gripper(),
                        convention,
                        align,
                    )
                    .unwrap();
                    let mut rng = SplitMix64::new(5);
                    for _ in 0..200 {
                        let q: Vec<f64> =
                            (0..model.dof()).map(|_| rng.uniform(-4.0, 4.0)).collect();
                        let a = gripper_pose(&model, &q);
                        let b = c.table.gripper_pose_plain(&q, &c.signs);
                        assert!(
                            (a.translation - b.translation).norm() < 1e-12
                                && (a.rotation - b.rotation).abs().max() < 1e-12,
                            "{name} {convention:?} align={align}"
                        );
                    }
                }
            }
        }
    }

    /// The eggplant chain converts back to the rows of its model file.
    #[test]
    fn eggplant_rows_are_recovered() {
        let model = builtin_model("eggplant").unwrap();
        let c = dh_from_chain(
            model.world_from_base(),
            model.joints(),
            model.last_from_gripper(),
            Convention::Standard,
            false,
        )
        .unwrap();
        let rows = c.table.rows();
        let given = model.dh_given().unwrap().rows();
        for k in 0..3 {
            assert!((rows[k].a() - given[k].a()).abs() < 1e-15, "a{k}");
            assert!(
                (rows[k].alpha() - given[k].alpha()).abs() < 1e-15,
                "alpha{k}"
            );
            assert!(rows[k].d().abs() < 1e-15 && rows[k].theta().abs() < 1e-15);
        }
        assert!((c.table.world_from_base().translation.z - 0.34).abs() < 1e-15);
    }

    /// Nearly parallel axes (1e-9 rad apart) have no accurate D-H table: refused, named.
    #[test]
    fn nearly_parallel_axes_are_refused_with_the_joint_names() {
        let axis_y = V3::y();
        let tilt = Pose::new(
            *nalgebra::Rotation3::from_axis_angle(&V3::z_axis(), 1e-9).matrix(),
            V3::new(0.4, 0.0, 0.0),
        );
        let joints = vec![
            Joint::new(
                "a",
                JointKind::Revolute,
                Pose::IDENTITY,
                axis_y,
                [-1.0, 1.0],
            ),
            Joint::new("b", JointKind::Revolute, tilt, axis_y, [-1.0, 1.0]),
        ];
        let tool = Pose::from_translation(V3::new(0.3, 0.0, 0.0));
        let e = dh_from_chain(&Pose::IDENTITY, &joints, &tool, Convention::Standard, false)
            .unwrap_err();
        assert!(e.to_string().contains("`a` and `b`"), "{e}");
    }
}
