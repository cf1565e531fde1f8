//! The 6R closed-form families (spherical wrist, three parallel axes; a spherical shoulder
//! as the reversed chain's wrist): which one an arm is, classified once at compile from
//! its joint axes and points, with the fixed vectors the solver needs.
//! `kinematics/ik/six.rs` solves it.
use nalgebra::Vector3;

use crate::model::joint::{Joint, JointKind};
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Which closed form applies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum SixFamily {
    /// Spherical wrist, shoulder and elbow axes parallel (PUMA 560, KUKA, ABB, Fanuc).
    SphericalWristParallel,
    /// Spherical wrist, waist and shoulder axes intersecting.
    SphericalWristIntersecting,
    /// Axes 2, 3, 4 parallel and axes 5, 6 intersecting (UR3/5/10, UR e-series).
    ThreeParallel,
}

impl SixFamily {
    /// A readable name.
    pub fn describe(self) -> &'static str {
        match self {
            Self::SphericalWristParallel => "spherical wrist, parallel shoulder and elbow",
            Self::SphericalWristIntersecting => "spherical wrist, intersecting waist and shoulder",
            Self::ThreeParallel => "three parallel axes (UR type)",
        }
    }
}

/// The geometry of a 6R arm of one of the families, classified once from the joint axes.
#[derive(Debug, Clone, PartialEq)]
pub struct SixGeometry {
    pub(crate) family: SixFamily,
    /// Solve the reversed chain (spherical shoulder).
    pub(crate) reversed: bool,
    /// World -> the frame the axes are written in.
    pub(crate) base_from_world: Pose,
    pub(crate) h: [V3; 6],
    pub(crate) p: [V3; 6],
    /// Gripper pose at q = 0 (solver frame).
    pub(crate) t0: Pose,
    /// The wrist centre (or the point of axes 5 and 6) at q = 0, and in gripper coordinates.
    pub(crate) w0: V3,
    pub(crate) w_gripper: V3,
    /// Signs of axes 3 and 4 relative to axis 2 (three-parallel family: q234 = q2 + s3 q3 + s4 q4).
    pub(crate) s3: f64,
    pub(crate) s4: f64,
    /// `R_T0^T h6`, `R_T0^T v6` (the goal rotation applied to them gives `R_goal h6`, `R_goal v6`).
    pub(crate) t0_h6: V3,
    pub(crate) t0_v6: V3,
    /// Unit vectors perpendicular to h6 (`v6`, `w6 = h6 x v6`) and to h2 (`v2`).
    pub(crate) v6: V3,
    pub(crate) w6: V3,
    pub(crate) v2: V3,
    /// The intersection of axes 1 and 2 (intersecting family).
    pub(crate) o12: V3,
    /// Whether the geometry is exactly of the family (to 1e-12 of the reach); otherwise
    /// answers are polished on the true model.
    pub(crate) exact: bool,
}

/// How far (relative to the arm's reach) axes may miss their intersection, or their
/// parallelism (rad), and still be classified into a family.
pub const SIX_TOLERANCE: f64 = 1e-6;

/// Closest points of two lines `(p, h)` (unit `h`): `(on first, on second, distance)`;
/// `None` for parallel lines.
fn closest_points(p1: &V3, h1: &V3, p2: &V3, h2: &V3) -> Option<(V3, V3, f64)> {
    let n = h1.cross(h2);
    let s2 = n.norm_squared();
    if s2 < 1e-18 {
        return None;
    }
    let w = p1 - p2;
    let b = h1.dot(h2);
    let d = h1.dot(&w);
    let e = h2.dot(&w);
    let t1 = (b * e - d) / s2;
    let t2 = (e - b * d) / s2;
    let a = p1 + h1 * t1;
    let c = p2 + h2 * t2;
    Some((a, c, (a - c).norm()))
}

/// Distance of the point `x` from the line `(p, h)` (unit `h`).
pub(crate) fn distance_to_line(x: &V3, p: &V3, h: &V3) -> f64 {
    let v = x - p;
    (v - h * h.dot(&v)).norm()
}

impl SixGeometry {
    /// Classifies a 6-joint chain (base coordinates: `world_from_base`, joints,
    /// `last_from_gripper`); `Err` says why no closed form applies.
    pub(crate) fn classify(
        world_from_base: &Pose,
        joints: &[Joint],
        last_from_gripper: &Pose,
    ) -> Result<Self, String> {
        if joints.len() != 6 {
            return Err(format!(
                "it has {} joints; the 6-DOF closed forms need 6",
                joints.len()
            ));
        }
        if let Some(j) = joints.iter().find(|j| j.kind() != JointKind::Revolute) {
            return Err(format!("joint `{}` is prismatic", j.name()));
        }
        let mut f = *world_from_base;
        let mut h = [V3::zeros(); 6];
        let mut p = [V3::zeros(); 6];
        for (k, j) in joints.iter().enumerate() {
            f = f.compose(j.parent_from_joint());
            h[k] = (f.rotation * j.axis()).normalize();
            p[k] = f.translation;
        }
        let t0 = f.compose(last_from_gripper);
        match Self::from_axes(Pose::IDENTITY, h, p, t0) {
            Ok(g) => Ok(g),
            Err(e) => Self::reversed(h, p, t0).map_err(|_| e),
        }
    }

    /// The reversed chain: a spherical shoulder (axes 1, 2, 3 meeting) becomes the
    /// spherical wrist of `T^-1 = T0^-1 E6^-1 ... E1^-1`, whose joint j turns by
    /// `-q_(7-j)` about original axis 7 - j written through `T0^-1`.
    fn reversed(h: [V3; 6], p: [V3; 6], t0: Pose) -> Result<Self, String> {
        let inv = t0.inverse();
        let hr: [V3; 6] = std::array::from_fn(|j| inv.rotation * h[5 - j]);
        let pr: [V3; 6] = std::array::from_fn(|j| inv.transform_point(&p[5 - j]));
        let mut g = Self::from_axes(Pose::IDENTITY, hr, pr, inv)?;
        g.reversed = true;
        Ok(g)
    }

    /// Classifies axes and points (in the solver frame, `base_from_world` maps world
    /// targets into it) with the gripper pose `t0` at q = 0.
    fn from_axes(base_from_world: Pose, h: [V3; 6], p: [V3; 6], t0: Pose) -> Result<Self, String> {
        let scale = p
            .iter()
            .map(|x| x.norm())
            .fold(t0.translation.norm(), f64::max)
            .max(1e-3);
        let Some((family, w0, miss)) = match_family(&h, &p, scale) else {
            return Err(
                "no analytic form: the last three axes do not meet in a point (spherical wrist) \
                 with parallel shoulder and elbow or intersecting waist and shoulder axes, and axes \
                 2, 3, 4 are not parallel with axes 5 and 6 meeting"
                    .into(),
            );
        };
        let exact = miss < 1e-12 * scale;
        Ok(Self::assemble(family, base_from_world, h, p, t0, w0, exact))
    }

    /// The geometry of an arm of `family` whose wrist point (or point of axes 5 and 6) is
    /// `w0` at q = 0: the fixed vectors and signs the solver reads.
    fn assemble(
        family: SixFamily,
        base_from_world: Pose,
        h: [V3; 6],
        p: [V3; 6],
        t0: Pose,
        w0: V3,
        exact: bool,
    ) -> Self {
        let sign = |a: &V3, b: &V3| if a.dot(b) >= 0.0 { 1.0 } else { -1.0 };
        let w_gripper = t0.inverse().transform_point(&w0);
        let v6 = any_perpendicular(&h[5]);
        let o12 =
            closest_points(&p[0], &h[0], &p[1], &h[1]).map_or(p[0], |(a, b, _)| (a + b) / 2.0);
        Self {
            family,
            reversed: false,
            base_from_world,
            h,
            p,
            t0,
            w0,
            w_gripper,
            s3: sign(&h[2], &h[1]),
            s4: sign(&h[3], &h[1]),
            t0_h6: t0.rotation.transpose() * h[5],
            t0_v6: t0.rotation.transpose() * v6,
            v6,
            w6: h[5].cross(&v6),
            v2: any_perpendicular(&h[1]),
            o12,
            exact,
        }
    }

    /// The family.
    pub fn family(&self) -> SixFamily {
        self.family
    }
    /// Whether the arm is solved as its reversed chain (spherical shoulder).
    pub fn is_reversed(&self) -> bool {
        self.reversed
    }
    /// Whether the geometry is exactly of the family.
    pub fn is_exact(&self) -> bool {
        self.exact
    }
}

/// Which family the axes `(p_k, h_k)` form (spherical wrists first), with the wrist point
/// (or the point of axes 5 and 6) at q = 0 and how far (m) the axes are from the family's
/// exact form; `None` when none applies. `scale` is the arm's reach.
fn match_family(h: &[V3; 6], p: &[V3; 6], scale: f64) -> Option<(SixFamily, V3, f64)> {
    let tol = SIX_TOLERANCE * scale;
    let parallel = |a: &V3, b: &V3| a.cross(b).norm() < SIX_TOLERANCE;
    let meet = |i: usize, j: usize| closest_points(&p[i], &h[i], &p[j], &h[j]);
    // A common point of three axes.
    let common = |a: usize, b: usize, c: usize| -> Option<(V3, f64)> {
        for (x, y, z) in [(a, b, c), (b, c, a), (a, c, b)] {
            if let Some((m, n, d)) = meet(x, y) {
                if d < tol {
                    let w = (m + n) / 2.0;
                    let dz = distance_to_line(&w, &p[z], &h[z]);
                    if dz < tol {
                        return Some((w, d.max(dz)));
                    }
                }
            }
        }
        None
    };
    if let Some((w0, miss)) = common(3, 4, 5) {
        if parallel(&h[1], &h[2]) && !parallel(&h[0], &h[1]) {
            let dev = h[1].cross(&h[2]).norm() * scale;
            return Some((SixFamily::SphericalWristParallel, w0, miss.max(dev)));
        }
        if let Some((_, _, d)) = meet(0, 1) {
            if d < tol {
                return Some((SixFamily::SphericalWristIntersecting, w0, miss.max(d)));
            }
        }
    }
    if parallel(&h[1], &h[2]) && parallel(&h[1], &h[3]) && !parallel(&h[0], &h[1]) {
        if let Some((a, b, d)) = meet(4, 5) {
            if d < tol && !parallel(&h[4], &h[1]) {
                let dev = (h[1].cross(&h[2]).norm() + h[1].cross(&h[3]).norm()) * scale;
                return Some((SixFamily::ThreeParallel, (a + b) / 2.0, d.max(dev)));
            }
        }
    }
    None
}

/// A unit vector perpendicular to the unit `h`.
fn any_perpendicular(h: &V3) -> V3 {
    let c = if h.x.abs() < 0.9 { V3::x() } else { V3::y() };
    (c - h * h.dot(&c)).normalize()
}
