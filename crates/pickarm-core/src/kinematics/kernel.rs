//! The fast forward-kinematics and Jacobian kernel of standard D-H chains.
//!
//! Planned once per model ([`DhPlan`], at compile): consecutive links whose twist is 0
//! (parallel joint axes, the shoulder-elbow-wrist pitch joints of most arms) form a run.
//! Rotations about parallel axes commute with the translations along their common
//! normal plane, so a run `i..=j` collapses into
//!
//! ```text
//! Rz(theta_i) Tz(d_i) Tx(a_i) ... Rz(theta_j) Tz(d_j) Tx(a_j) Rx(alpha_j)
//!   = Trans(sum_k a_k (cos S_k, sin S_k, 0) + (0, 0, sum_k d_k)) Rz(S_j) Rx(alpha_j),
//!     S_k = theta_i + ... + theta_k,
//! ```
//!
//! one frame rotation per run instead of one per link. The sines and cosines of every
//! `S_k` are computed four at a time in SIMD lanes ([`sin_cos_x4`]), bit-identical to the
//! scalar kernel. Twists of 0, +-90 and 180 deg skip their multiplications, an identity
//! base rotation and a zero tool translation are skipped, and a tool rotation that
//! permutes axes costs nothing. Only the gripper pose (and for the Jacobian the joint
//! axes and origins) is formed, never the intermediate 4 x 4 frames.
use nalgebra::{Matrix3, Vector3};
use wide::f64x4;

use crate::model::{DhPlan, DhTable, Twist};
use crate::spatial::{Pose, sin_cos_x4};

/// A frame as four columns in SIMD registers (lane 3 unused): a column update
/// `u c + v s` is two multiplications and an addition of whole columns.
#[derive(Clone, Copy)]
struct Frame {
    x: f64x4,
    y: f64x4,
    z: f64x4,
    p: f64x4,
}

#[inline(always)]
fn col(v: [f64; 3]) -> f64x4 {
    f64x4::new([v[0], v[1], v[2], 0.0])
}

#[inline(always)]
fn add_rotated(f: &Frame, v: [f64; 3]) -> f64x4 {
    f.p + f.x * f64x4::splat(v[0]) + f.y * f64x4::splat(v[1]) + f.z * f64x4::splat(v[2])
}

/// Sines and cosines of the run-summed angles `S_k` (four lanes at a time).
#[inline(always)]
fn run_angles<const N: usize>(plan: &DhPlan, q: &[f64; N]) -> ([f64; 8], [f64; 8]) {
    let mut ang = [0.0f64; 8];
    let mut acc = 0.0;
    for k in 0..N {
        if plan.run_start[k] {
            acc = 0.0;
        }
        acc += plan.theta[k] + q[k] * plan.revolute[k];
        ang[k] = acc;
    }
    let mut s = [0.0f64; 8];
    let mut c = [0.0f64; 8];
    let (s0, c0) = sin_cos_x4(f64x4::new([ang[0], ang[1], ang[2], ang[3]]));
    let (s0, c0) = (s0.to_array(), c0.to_array());
    s[..4].copy_from_slice(&s0);
    c[..4].copy_from_slice(&c0);
    if N > 4 {
        let (s1, c1) = sin_cos_x4(f64x4::new([ang[4], ang[5], ang[6], ang[7]]));
        s[4..].copy_from_slice(&s1.to_array());
        c[4..].copy_from_slice(&c1.to_array());
    }
    (s, c)
}

/// The frame after a run's rotation `Rz(S_k) Rx(alpha_k)`.
#[inline(always)]
fn turn(plan: &DhPlan, k: usize, f: Frame, s: f64, c: f64, identity: bool) -> Frame {
    let Frame { x, y, z, p } = f;
    let (xn, yp) = if identity {
        (f64x4::new([c, s, 0.0, 0.0]), f64x4::new([-s, c, 0.0, 0.0]))
    } else {
        let (cv, sv) = (f64x4::splat(c), f64x4::splat(s));
        (x * cv + y * sv, y * cv - x * sv)
    };
    let (yn, zn) = match plan.twist[k] {
        Twist::Zero => (yp, z),
        Twist::Plus90 => (z, -yp),
        Twist::Minus90 => (-z, yp),
        _ => {
            let (ca, sa) = (
                f64x4::splat(plan.cos_alpha[k]),
                f64x4::splat(plan.sin_alpha[k]),
            );
            (yp * ca + z * sa, z * ca - yp * sa)
        }
    };
    Frame {
        x: xn,
        y: yn,
        z: zn,
        p,
    }
}

#[inline(always)]
fn start(table: &DhTable) -> Frame {
    let b = &table.world_from_base;
    let t = b.translation;
    let m = b.rotation.as_slice();
    Frame {
        x: col([m[0], m[1], m[2]]),
        y: col([m[3], m[4], m[5]]),
        z: col([m[6], m[7], m[8]]),
        p: col([t.x, t.y, t.z]),
    }
}

#[inline(always)]
fn gripper(table: &DhTable, plan: &DhPlan, f: Frame) -> Pose {
    let mut p = f.p;
    if plan.tool_offset {
        let t = table.last_from_gripper.translation;
        p = add_rotated(&f, [t.x, t.y, t.z]);
    }
    let cols = [f.x, f.y, f.z];
    let (gx, gy, gz) = match table.tool_axes {
        Some(axes) => {
            let pick = |k: usize| {
                let (i, sgn) = axes[k];
                cols[i] * f64x4::splat(sgn)
            };
            (pick(0), pick(1), pick(2))
        }
        None => {
            let r = &table.last_from_gripper.rotation;
            let pick = |k: usize| {
                f.x * f64x4::splat(r[(0, k)])
                    + f.y * f64x4::splat(r[(1, k)])
                    + f.z * f64x4::splat(r[(2, k)])
            };
            (pick(0), pick(1), pick(2))
        }
    };
    let (gx, gy, gz, p) = (gx.to_array(), gy.to_array(), gz.to_array(), p.to_array());
    Pose {
        rotation: Matrix3::new(
            gx[0], gy[0], gz[0], gx[1], gy[1], gz[1], gx[2], gy[2], gz[2],
        ),
        translation: Vector3::new(p[0], p[1], p[2]),
    }
}

/// The chain walk shared by the pose and the Jacobian kernels; `visit(k, z, o)` sees
/// every joint's axis and origin (world) before the gripper is formed. Unrolled over the
/// joints (N is a constant), so the per-joint flags are the only branches and they are
/// the same on every call.
#[inline(always)]
#[allow(unused_assignments)] // the last unrolled step's updates are not read
fn walk<const N: usize>(
    table: &DhTable,
    plan: &DhPlan,
    q: &[f64; N],
    mut visit: impl FnMut(usize, f64x4, f64x4),
) -> Pose {
    let (s, c) = run_angles(plan, q);
    let mut f = start(table);
    let mut identity = plan.base_identity;
    let mut v = [0.0f64; 3];
    macro_rules! step {
        ($k:expr) => {
            if $k < N {
                let k = $k;
                // Joint k's axis is z of the frame before its run; its origin the run's
                // start plus the offset of the run's links before it.
                let o = if identity {
                    f.p + col(v)
                } else {
                    add_rotated(&f, v)
                };
                visit(k, f.z, o);
                v[0] += plan.a[k] * c[k];
                v[1] += plan.a[k] * s[k];
                v[2] += plan.d[k] + q[k] * plan.prismatic[k];
                if plan.run_end[k] {
                    if plan.translates[k] {
                        f.p = if identity {
                            f.p + col(v)
                        } else {
                            add_rotated(&f, v)
                        };
                    }
                    v = [0.0; 3];
                    f = turn(plan, k, f, s[k], c[k], identity);
                    identity = false;
                }
            }
        };
    }
    step!(0);
    step!(1);
    step!(2);
    step!(3);
    step!(4);
    step!(5);
    step!(6);
    step!(7);
    gripper(table, plan, f)
}

/// `world_from_gripper` at `q` by the plan.
#[inline]
pub(crate) fn planned_gripper_pose(table: &DhTable, plan: &DhPlan, q: &[f64]) -> Pose {
    macro_rules! go {
        ($n:literal) => {
            walk::<$n>(table, plan, q[..$n].try_into().expect("dof"), |_, _, _| {})
        };
    }
    match plan.n {
        1 => go!(1),
        2 => go!(2),
        3 => go!(3),
        4 => go!(4),
        5 => go!(5),
        6 => go!(6),
        7 => go!(7),
        _ => go!(8),
    }
}

/// The world geometric Jacobian (6 x n, column-major into `out`, rows `v; omega` with
/// the gripper centre as reference point) and the gripper pose, by the plan: each
/// joint's axis is its run's common z axis, its origin the run's start plus the partial
/// run offset; column `[z x (p - o); z]` (revolute) or `[z; 0]` (prismatic).
#[inline]
pub(crate) fn planned_jacobian(table: &DhTable, plan: &DhPlan, q: &[f64], out: &mut [f64]) -> Pose {
    fn go<const N: usize>(table: &DhTable, plan: &DhPlan, q: &[f64], out: &mut [f64]) -> Pose {
        let q: &[f64; N] = q[..N].try_into().expect("dof");
        let mut axes = [[0.0f64; 4]; N];
        let mut origins = [[0.0f64; 4]; N];
        let g = walk::<N>(table, plan, q, |k, z, o| {
            axes[k] = z.to_array();
            origins[k] = o.to_array();
        });
        let p = [g.translation.x, g.translation.y, g.translation.z];
        let out: &mut [f64] = &mut out[..6 * N];
        for k in 0..N {
            let z = axes[k];
            let o = origins[k];
            let d = [p[0] - o[0], p[1] - o[1], p[2] - o[2]];
            let r = plan.revolute[k];
            let col = &mut out[6 * k..6 * k + 6];
            // Revolute: [z x d; z]; prismatic: [z; 0] (blended by the 0/1 weights).
            let pr = plan.prismatic[k];
            col[0] = r * (z[1] * d[2] - z[2] * d[1]) + pr * z[0];
            col[1] = r * (z[2] * d[0] - z[0] * d[2]) + pr * z[1];
            col[2] = r * (z[0] * d[1] - z[1] * d[0]) + pr * z[2];
            col[3] = r * z[0];
            col[4] = r * z[1];
            col[5] = r * z[2];
        }
        g
    }
    match plan.n {
        1 => go::<1>(table, plan, q, out),
        2 => go::<2>(table, plan, q, out),
        3 => go::<3>(table, plan, q, out),
        4 => go::<4>(table, plan, q, out),
        5 => go::<5>(table, plan, q, out),
        6 => go::<6>(table, plan, q, out),
        7 => go::<7>(table, plan, q, out),
        _ => go::<8>(table, plan, q, out),
    }
}
