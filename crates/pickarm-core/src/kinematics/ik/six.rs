//! Every analytic inverse-kinematics solution of 6R arms with a spherical wrist or three
//! parallel axes, by subproblem decomposition.
//!
//! The chain is read as a product of exponentials at q = 0 (joint axes `h_i` through
//! points `p_i`, gripper pose `T0`, base coordinates): `T(q) = E1(q1) ... E6(q6) T0`.
//! Classified once from that geometry (never from names or D-H rows), in any convention
//! and from URDF:
//!
//! * **spherical wrist** (axes 4, 5, 6 meet in the wrist centre `W`, fixed in the gripper
//!   frame: PUMA 560, most industrial arms; Pieper's case). The position problem
//!   `E1 E2 E3 W = W_target` is solved for
//!   - axes 2 and 3 parallel: `q1` by subproblem 4 (the component of `W` along `h2` is
//!     unchanged by joints 2 and 3), `q3` by subproblem 3 (distance to axis 2), `q2` by
//!     subproblem 1; or
//!   - axes 1 and 2 intersecting in `O`: `q3` by subproblem 3 (distance to `O`), `q1`, `q2`
//!     by subproblem 2;
//!
//!   then the orientation `R4 R5 R6 = N` by subproblem 4 (`q5`) and subproblem 1 (`q4`, `q6`).
//! * **three parallel axes** 2, 3, 4 with axes 5 and 6 meeting in `P` (Universal Robots):
//!   `q1` by subproblem 4 (the component of `P` along `h2`), `q5` by subproblem 4 on
//!   `h2 . R5 h6`, `q6` and `q2 + q3 + q4` by subproblem 1, `q3` by subproblem 3 and `q2`
//!   by subproblem 1 on the point of axis 4.
//!
//! A spherical shoulder (axes 1, 2, 3 meeting, as in the Panda with its seventh joint
//! locked) is solved as the reversed chain's spherical wrist. Up to 8 solutions, each
//! tagged with its branch; wrist (axes 4 and 6 aligned) and shoulder (target on axis 1)
//! singularities return a representative of the family and say so.
use nalgebra::Vector3;

use super::subproblems::{DEGENERATE, Turn, rotate, sp1, sp2, sp3, sp4};
use crate::model::family::{SixFamily, SixGeometry, distance_to_line};
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Shoulder branch: facing the wrist (or flange) point, or turned round.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ShoulderBranch {
    /// The arm's plane faces the target (the usual "front" or "righty" posture).
    Front,
    /// The arm reaches over backwards.
    Back,
}

/// Elbow branch, seen along the first axis ("up" for an upright arm).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ElbowSide {
    /// The elbow lies on the side of the shoulder-wrist line toward +h1.
    Up,
    /// The other side.
    Down,
}

/// Wrist branch: the sign of the middle wrist joint (q5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum WristBranch {
    /// `q5 >= 0`.
    NoFlip,
    /// `q5 < 0`.
    Flip,
}

/// A singular configuration of an analytic solution: a one-parameter family of
/// solutions exists; the solution given is one representative.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Singularity {
    /// Axes 4 and 6 aligned: only `q4 + q6` (or `q4 - q6`) is determined; `q4` is
    /// set to 0.
    Wrist,
    /// The wrist point on axis 1: `q1` is free; it is set to 0.
    Shoulder,
}

/// The branch of a 6-DOF solution.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Branch6 {
    /// Shoulder front or back.
    pub shoulder: ShoulderBranch,
    /// Elbow up or down.
    pub elbow: ElbowSide,
    /// Wrist flip or not.
    pub wrist: WristBranch,
}

/// One analytic solution (joint values wrapped to (-pi, pi]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SixSolution {
    /// Joint values (rad).
    pub joints: [f64; 6],
    /// Its branch.
    pub branch: Branch6,
    /// Set when the configuration is singular.
    pub singular: Option<Singularity>,
}

/// Up to eight solutions, without allocation.
#[derive(Debug, Clone, Copy)]
pub struct SixSolutions {
    items: [SixSolution; 8],
    len: usize,
}

impl SixSolutions {
    fn new() -> Self {
        let empty = SixSolution {
            joints: [0.0; 6],
            branch: Branch6 {
                shoulder: ShoulderBranch::Front,
                elbow: ElbowSide::Up,
                wrist: WristBranch::NoFlip,
            },
            singular: None,
        };
        Self {
            items: [empty; 8],
            len: 0,
        }
    }
    fn push(&mut self, s: SixSolution) {
        if self.len < 8 {
            self.items[self.len] = s;
            self.len += 1;
        }
    }
    /// The solutions.
    pub fn as_slice(&self) -> &[SixSolution] {
        &self.items[..self.len]
    }
    /// How many.
    pub fn len(&self) -> usize {
        self.len
    }
    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// Every analytic solution for the world pose `target` of the gripper (at most 8),
/// unverified: [`super::solve_ik`] checks each by forward kinematics, polishes inexact
/// geometries and expands them over the joint ranges. Allocation-free.
pub fn solve_six(geo: &SixGeometry, target: &Pose) -> SixSolutions {
    let mut t = geo.base_from_world.compose(target);
    if geo.reversed {
        t = t.inverse();
    }
    let mut out = SixSolutions::new();
    match geo.family {
        SixFamily::SphericalWristParallel | SixFamily::SphericalWristIntersecting => {
            spherical_wrist(geo, &t, &mut out)
        }
        SixFamily::ThreeParallel => three_parallel(geo, &t, &mut out),
    }
    if geo.reversed {
        // Back to the original joints; the wrist tag follows the original q5 (shoulder
        // and elbow tags are those of the reversed chain).
        for s in &mut out.items[..out.len] {
            let q = s.joints;
            s.joints = std::array::from_fn(|j| crate::kinematics::angles::wrap_angle(-q[5 - j]));
            s.branch.wrist = wrist_branch(s.joints[4]);
        }
    }
    out
}

/// `E_k(t) x`: the point `x` turned by `t` about axis k.
#[inline(always)]
fn turn(geo: &SixGeometry, k: usize, t: Turn, x: &V3) -> V3 {
    geo.p[k] + rotate(&geo.h[k], t, &(x - geo.p[k]))
}

/// `R(h_k, t) v` for a direction.
#[inline(always)]
fn spin(geo: &SixGeometry, k: usize, t: Turn, v: &V3) -> V3 {
    rotate(&geo.h[k], t, v)
}

fn shoulder_branch(geo: &SixGeometry, q1: Turn, target_point: &V3) -> ShoulderBranch {
    // The arm's forward direction: where the point of interest lay at q = 0, turned by q1.
    let (h1, p1) = (&geo.h[0], &geo.p[0]);
    let flat = |v: V3| v - h1 * h1.dot(&v);
    let forward = rotate(h1, q1, &flat(geo.w0 - p1));
    if forward.dot(&flat(target_point - p1)) >= 0.0 {
        ShoulderBranch::Front
    } else {
        ShoulderBranch::Back
    }
}

fn elbow_side(h1: &V3, shoulder: &V3, elbow: &V3, wrist: &V3) -> ElbowSide {
    let line = wrist - shoulder;
    let e = elbow - shoulder;
    let off = if line.norm_squared() > 0.0 {
        e - line * (e.dot(&line) / line.norm_squared())
    } else {
        e
    };
    if off.dot(h1) >= 0.0 {
        ElbowSide::Up
    } else {
        ElbowSide::Down
    }
}

/// A solution of either 6R solver: its joints, its shoulder and elbow branches, the
/// wrist's read from q5, and the singularity it is at (the wrist's named before the
/// shoulder's). Inlined into the solvers' loops, as the code it replaces was.
#[inline(always)]
fn six_solution(
    joints: [f64; 6],
    (shoulder, elbow): (ShoulderBranch, ElbowSide),
    wrist_singular: bool,
    shoulder_singular: bool,
) -> SixSolution {
    SixSolution {
        joints,
        branch: Branch6 {
            shoulder,
            elbow,
            wrist: wrist_branch(joints[4]),
        },
        singular: if wrist_singular {
            Some(Singularity::Wrist)
        } else if shoulder_singular {
            Some(Singularity::Shoulder)
        } else {
            None
        },
    }
}

fn wrist_branch(q5: f64) -> WristBranch {
    if crate::kinematics::angles::wrap_angle(q5) >= 0.0 {
        WristBranch::NoFlip
    } else {
        WristBranch::Flip
    }
}

/// The wrist of a spherical-wrist (or the last three joints' orientation problem):
/// `R4 R5 R6 = N` with `N = R123^T R_goal`, solved on vectors only. `u4` is
/// `R123 h4`, `gh6` and `gv` are `R_goal h6` and `R_goal v` (`v` perpendicular to h6),
/// `back` turns a world vector by `R123^T`.
#[allow(clippy::too_many_arguments)]
#[inline(always)]
fn wrist(
    geo: &SixGeometry,
    q123: [Turn; 3],
    u4: &V3,
    nh6: &V3,
    nv: &V3,
    gh6: &V3,
    shoulder: ShoulderBranch,
    elbow: ElbowSide,
    shoulder_singular: bool,
    out: &mut SixSolutions,
) {
    let h = &geo.h;
    let s4 = sp4(&h[3], &h[4], &h[5], u4.dot(gh6));
    for &q5 in s4.as_slice() {
        let r5h6 = spin(geo, 4, q5, &h[5]);
        let perp = r5h6 - h[3] * h[3].dot(&r5h6);
        let (q4, wrist_singular) = match sp1(&h[3], &r5h6, nh6) {
            Some(q4) if perp.norm_squared() > 1e-14 => (q4, false),
            _ => (Turn::ZERO, true),
        };
        // R6 v = R5^T R4^T N v.
        let w = spin(geo, 4, q5.neg(), &spin(geo, 3, q4.neg(), nv));
        let Some(q6) = sp1(&h[5], &geo.v6, &w) else {
            continue;
        };
        out.push(six_solution(
            [
                q123[0].radians(),
                q123[1].radians(),
                q123[2].radians(),
                q4.radians(),
                q5.radians(),
                q6.radians(),
            ],
            (shoulder, elbow),
            wrist_singular,
            shoulder_singular,
        ));
    }
}

// A math kernel kept whole: Pieper's decomposition of the module docs (subproblems 4, 3,
// 1 or 3, 2 for the position, then the wrist) over every branch, on vectors only and
// allocation-free in the benchmarked hot path.
fn spherical_wrist(geo: &SixGeometry, t: &Pose, out: &mut SixSolutions) {
    let (h, p) = (&geo.h, &geo.p);
    let wt = t.transform_point(&geo.w_gripper);
    // R_goal = R_t R_T0^T, applied to h6 and v6 only.
    let gh6 = t.rotation * geo.t0_h6;
    let gv = t.rotation * geo.t0_v6;
    let mut positions = [[Turn::ZERO; 3]; 4];
    let mut shoulder_singular = [false; 4];
    let mut n = 0;
    match geo.family {
        SixFamily::SphericalWristParallel => {
            // h2 . E1(q1)^-1 W_t = h2 . W0: subproblem 4 in -q1.
            let d = h[1].dot(&(geo.w0 - p[0]));
            let s4 = sp4(&h[1], &h[0], &(wt - p[0]), d);
            let (roots, singular): ([Turn; 2], usize) = (s4.values, s4.len);
            let (roots, singular) =
                if singular == 0 && distance_to_line(&wt, &p[0], &h[0]) < DEGENERATE {
                    (([Turn::ZERO; 2], 1), true)
                } else {
                    ((roots, singular), false)
                };
            for &m in &roots.0[..roots.1] {
                let q1 = m.neg();
                let w1 = turn(geo, 0, m, &wt);
                // Joint 2 keeps the distance to any point of its axis.
                let s3 = sp3(&h[2], &(geo.w0 - p[2]), &(p[1] - p[2]), (w1 - p[1]).norm());
                for &q3 in s3.as_slice() {
                    let e3w = turn(geo, 2, q3, &geo.w0);
                    if let Some(q2) = sp1(&h[1], &(e3w - p[1]), &(w1 - p[1])) {
                        if n < 4 {
                            positions[n] = [q1, q2, q3];
                            shoulder_singular[n] = singular;
                            n += 1;
                        }
                    }
                }
            }
        }
        _ => {
            let o = geo.o12;
            let d = (wt - o).norm();
            let s3 = sp3(&h[2], &(geo.w0 - p[2]), &(o - p[2]), d);
            for &q3 in s3.as_slice() {
                let x = turn(geo, 2, q3, &geo.w0) - o;
                let y = wt - o;
                let (pairs, np) = sp2(&h[0], &h[1], &x, &y);
                for &(q1, q2) in &pairs[..np] {
                    if n < 4 {
                        positions[n] = [q1, q2, q3];
                        n += 1;
                    }
                }
            }
        }
    }
    for (i, &[q1, q2, q3]) in positions[..n].iter().enumerate() {
        // u4 = R1 R2 R3 h4; N h6 = R3^T R2^T R1^T gh6; N v = R123^T gv.
        let u4 = spin(geo, 0, q1, &spin(geo, 1, q2, &spin(geo, 2, q3, &h[3])));
        let back = |v: &V3| {
            spin(
                geo,
                2,
                q3.neg(),
                &spin(geo, 1, q2.neg(), &spin(geo, 0, q1.neg(), v)),
            )
        };
        let (nh6, nv) = (back(&gh6), back(&gv));
        let shoulder = shoulder_branch(geo, q1, &wt);
        // The elbow point: axis 3's point turned by q1, q2.
        let sh = turn(geo, 0, q1, &p[1]);
        let el = turn(geo, 0, q1, &turn(geo, 1, q2, &p[2]));
        let elbow = elbow_side(&h[0], &sh, &el, &wt);
        wrist(
            geo,
            [q1, q2, q3],
            &u4,
            &nh6,
            &nv,
            &gh6,
            shoulder,
            elbow,
            shoulder_singular[i],
            out,
        );
    }
}

// A math kernel kept whole: the three-parallel-axes decomposition of the module docs
// (q1, q5, q6, q2 + q3 + q4, q3, q2 in that order, each by a subproblem) over every
// branch, allocation-free in the benchmarked hot path.
fn three_parallel(geo: &SixGeometry, t: &Pose, out: &mut SixSolutions) {
    let (h, p) = (&geo.h, &geo.p);
    let pt = t.transform_point(&geo.w_gripper);
    let gh6 = t.rotation * geo.t0_h6;
    let gv = t.rotation * geo.t0_v6;
    // q1: h2 . E1^-1 P_t = h2 . P0 (subproblem 4 in -q1).
    let s4 = sp4(&h[1], &h[0], &(pt - p[0]), h[1].dot(&(geo.w0 - p[0])));
    let (roots, shoulder_singular) =
        if s4.len == 0 && distance_to_line(&pt, &p[0], &h[0]) < DEGENERATE {
            (([Turn::ZERO; 2], 1), true)
        } else {
            ((s4.values, s4.len), false)
        };
    for &m in &roots.0[..roots.1] {
        let q1 = m.neg();
        // M = R1^T R_goal = R234 R5 R6, on vectors: M h6 and M v.
        let (mh6, mv) = (spin(geo, 0, m, &gh6), spin(geo, 0, m, &gv));
        let shoulder = shoulder_branch(geo, q1, &pt);
        let q5s = sp4(&h[1], &h[4], &h[5], h[1].dot(&mh6));
        for &q5 in q5s.as_slice() {
            // q6: R6^T (R5^T h2) = M^T h2, i.e. h2 . M x = (R6^T R5^T h2) . x: take the
            // components of M^T h2 from M v, M (h6 x v) and M h6.
            let a = spin(geo, 4, q5.neg(), &h[1]);
            let mth2 = geo.v6 * h[1].dot(&mv)
                + geo.w6 * h[1].dot(&(mh6.cross(&mv)))
                + h[5] * h[1].dot(&mh6);
            let perp = a - h[5] * h[5].dot(&a);
            let (q6, wrist_singular) = match sp1(&h[5], &a, &mth2) {
                Some(x) if perp.norm_squared() > 1e-14 => (x.neg(), false),
                _ => (Turn::ZERO, true),
            };
            // R234 = M R6^T R5^T: turn v (perpendicular to h2): R234 v = M R6^T R5^T v2.
            let v2 = geo.v2;
            let x = spin(geo, 5, q6.neg(), &spin(geo, 4, q5.neg(), &v2));
            // M x from M's action on the basis (v6, w6, h6).
            let mx = mv * x.dot(&geo.v6) + mh6.cross(&mv) * x.dot(&geo.w6) + mh6 * x.dot(&h[5]);
            let Some(q234) = sp1(&h[1], &v2, &mx) else {
                continue;
            };
            // The point of axis 4 at the target: E2 E3 p4 = E1^-1 P_t - R234 (P0 - p4).
            let p1t = turn(geo, 0, m, &pt);
            let p4t = p1t - rotate(&h[1], q234, &(geo.w0 - p[3]));
            let d = (p4t - p[1]).norm();
            let s3 = sp3(&h[2], &(p[3] - p[2]), &(p[1] - p[2]), d);
            for &q3 in s3.as_slice() {
                let e3p4 = turn(geo, 2, q3, &p[3]);
                let Some(q2) = sp1(&h[1], &(e3p4 - p[1]), &(p4t - p[1])) else {
                    continue;
                };
                // q4 = (q234 - q2 - s3 q3) s4, as turns.
                let rest = q234
                    .plus(q2.neg())
                    .plus(if geo.s3 > 0.0 { q3.neg() } else { q3 });
                let q4 = if geo.s4 > 0.0 { rest } else { rest.neg() };
                let sh = turn(geo, 0, q1, &p[1]);
                let el = turn(geo, 0, q1, &turn(geo, 1, q2, &p[2]));
                let wr = turn(geo, 0, q1, &p4t);
                out.push(six_solution(
                    [
                        q1.radians(),
                        q2.radians(),
                        q3.radians(),
                        q4.radians(),
                        q5.radians(),
                        q6.radians(),
                    ],
                    (shoulder, elbow_side(&h[0], &sh, &el, &wr)),
                    wrist_singular,
                    shoulder_singular,
                ));
            }
        }
    }
}
