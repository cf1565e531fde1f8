//! Closed-form IK of the waist-shoulder-elbow-wrist family (the seed paper's arm).
//!
//! The paper's eq. 7 is garbled (see `shared/spec/seed-notes.md`); this is the corrected
//! closed form, generalised to any link lengths, a shoulder offset `a1`, a lateral
//! offset of the arm plane (`d2 + d3 + d4` plus the tool's y offset), any base frame and
//! any tool frame whose approach axis lies in the arm plane:
//!
//! * `theta1 = atan2(py, px) - atan2(-delta, +-sqrt(px^2 + py^2 - delta^2))` (waist front/back);
//! * the pitch of the approach in the arm plane `psi = atan2(a_z, a . x1)` fixes
//!   `phi = theta2 + theta3 + theta4 = psi - beta` (beta: the tool's approach angle in frame 4);
//! * the wrist point `(m, n)` is the target minus the rotated wrist-to-gripper offset;
//! * `theta3 = +-acos((m^2 + n^2 - L2^2 - L3^2) / (2 L2 L3))` (elbow down/up);
//! * `theta2 = atan2(n, m) - atan2(L3 sin theta3, L2 + L3 cos theta3)`;
//! * `theta4 = phi - theta2 - theta3`.
//!
//! A reachable target has at most 4 solutions (2 waist x 2 elbow branches): theta2 is
//! fixed once theta1 and theta3 are, so the paper's "8" double counts.
use nalgebra::Vector3;

use super::error::{IkError, UnreachableKind};
use super::select::normalize_into_limits;
use crate::model::Model;
use crate::model::family::ArmGeometry;
use crate::spatial::{atan2, sin_cos};

/// Largest angle (rad) by which a requested approach may leave the arm plane before
/// [`solve_arm`] refuses it; smaller deviations are projected into the plane.
pub const APPROACH_PLANE_TOLERANCE: f64 = 1e-6;

/// `sin(APPROACH_PLANE_TOLERANCE)` (to rounding: the cubic term is 1.7e-19).
const PLANE_SINE: f64 = APPROACH_PLANE_TOLERANCE;

/// Waist branch: facing the target, or turned 180 deg and reaching over backwards.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum WaistBranch {
    /// `theta1 = atan2(py, px)` (for no lateral offset): the arm faces the target.
    Front,
    /// `theta1 + 180 deg`: the signed radial distance is negative.
    Back,
}

/// Elbow branch, relative to the line from shoulder to wrist point, seen with the
/// base z axis up.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum ElbowBranch {
    /// Elbow above the shoulder-wrist line (`sin theta3 < 0`).
    Up,
    /// Elbow below the shoulder-wrist line (`sin theta3 >= 0`).
    Down,
}

/// Which of the (up to) four closed-form solutions this is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
pub struct Branch {
    /// Waist front or back.
    pub waist: WaistBranch,
    /// Elbow up or down.
    pub elbow: ElbowBranch,
}

/// How the gripper must be oriented at the target.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TargetOrientation {
    /// Approach direction (gripper z axis) in world coordinates, any length > 0. It
    /// must lie in the vertical plane of the arm through the target.
    Approach(Vector3<f64>),
    /// Pitch of the approach above the horizontal (rad), pointing away from the
    /// waist axis: 0 is a horizontal approach, the paper's `theta4 = -(theta2 + theta3)`.
    Pitch(f64),
}

/// A gripper target for the analytic solver.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GripperTarget {
    /// Gripper centre in world coordinates (m).
    pub position: Vector3<f64>,
    /// Approach direction or pitch.
    pub orientation: TargetOrientation,
}

/// One closed-form solution.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmSolution {
    /// Joint values (rad), each revolute angle normalised into its range where a 2 pi
    /// shift allows it.
    pub joints: [f64; 4],
    /// Which branch produced it.
    pub branch: Branch,
    /// Whether every joint is inside its limits.
    pub within_limits: bool,
}

/// Up to four solutions, without allocation.
#[derive(Debug, Clone, Copy)]
pub struct ArmSolutions {
    items: [ArmSolution; 4],
    len: usize,
}

impl ArmSolutions {
    fn new() -> Self {
        let empty = ArmSolution {
            joints: [0.0; 4],
            branch: Branch {
                waist: WaistBranch::Front,
                elbow: ElbowBranch::Up,
            },
            within_limits: false,
        };
        Self {
            items: [empty; 4],
            len: 0,
        }
    }
    fn push(&mut self, s: ArmSolution) {
        self.items[self.len] = s;
        self.len += 1;
    }
    /// The solutions as a slice (order: front-up, front-down, back-up, back-down,
    /// without the branches that do not exist or coincide with an earlier one).
    pub fn as_slice(&self) -> &[ArmSolution] {
        &self.items[..self.len]
    }
    /// Number of solutions.
    pub fn len(&self) -> usize {
        self.len
    }
    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

impl ArmGeometry {
    /// The closed-form geometry of `model`, or why it is not of the family.
    pub fn from_model(model: &Model) -> Result<Self, IkError> {
        if let Some(g) = &model.arm {
            return Ok(g.clone());
        }
        Self::classify(
            &model.world_from_base,
            &model.joints,
            &model.last_from_gripper,
        )
        .map_err(|reason| IkError::NotInFamily { reason })
    }

    /// Gripper centre in world coordinates at `q`, by the family's closed-form position
    /// kinematics: four `sin_cos` of angle sums instead of four frame updates. With
    /// `R = a1 + a2 C2 + a3 C23 + wx C234 - wz S234`, `Z = d1 + a2 S2 + a3 S23 + wx S234
    /// + wz C234` and the lateral offset `L`, the point in the base frame is
    /// `(R C1 + L S1, R S1 - L C1, Z)`. Exact for an exact family member.
    #[inline(always)]
    pub fn gripper_position(&self, q: &[f64]) -> Vector3<f64> {
        let s = &self.signs;
        let o = &self.offsets;
        let t1 = s[0] * q[0] + o[0];
        let t2 = s[1] * q[1] + o[1];
        let t23 = t2 + s[2] * q[2] + o[2];
        let t234 = t23 + s[3] * q[3] + o[3];
        let (s1, c1) = sin_cos(t1);
        let (s2, c2) = sin_cos(t2);
        let (s23, c23) = sin_cos(t23);
        let (s234, c234) = sin_cos(t234);
        let r = self.a1 + self.l2 * c2 + self.l3 * c23 + self.wx * c234 - self.wz * s234;
        let z = self.d1 + self.l2 * s2 + self.l3 * s23 + self.wx * s234 + self.wz * c234;
        let p = Vector3::new(r * c1 + self.delta * s1, r * s1 - self.delta * c1, z);
        self.world_from_base.transform_point(&p)
    }
}

impl ArmGeometry {
    /// [`ArmGeometry::gripper_position`] of four configurations at once (SIMD lanes):
    /// `q[k]` holds joint k of the four. Bit-identical to four scalar calls.
    #[inline(always)]
    pub fn gripper_position4(&self, q: &[wide::f64x4; 4]) -> [[f64; 4]; 3] {
        use wide::f64x4;
        let sp = |k: usize| f64x4::splat(self.signs[k]);
        let op = |k: usize| f64x4::splat(self.offsets[k]);
        let t1 = sp(0) * q[0] + op(0);
        let t2 = sp(1) * q[1] + op(1);
        let t23 = t2 + (sp(2) * q[2] + op(2));
        let t234 = t23 + (sp(3) * q[3] + op(3));
        let (s1, c1) = crate::spatial::sin_cos_x4(t1);
        let (s2, c2) = crate::spatial::sin_cos_x4(t2);
        let (s23, c23) = crate::spatial::sin_cos_x4(t23);
        let (s234, c234) = crate::spatial::sin_cos_x4(t234);
        let f = f64x4::splat;
        let r =
            f(self.a1) + f(self.l2) * c2 + f(self.l3) * c23 + f(self.wx) * c234 - f(self.wz) * s234;
        let z =
            f(self.d1) + f(self.l2) * s2 + f(self.l3) * s23 + f(self.wx) * s234 + f(self.wz) * c234;
        let x = r * c1 + f(self.delta) * s1;
        let y = r * s1 - f(self.delta) * c1;
        let b = &self.world_from_base;
        let m = &b.rotation;
        let t = &b.translation;
        let row = |i: usize| {
            (f(m[(i, 0)]) * x + f(m[(i, 1)]) * y + f(m[(i, 2)]) * z + f(t[i])).to_array()
        };
        [row(0), row(1), row(2)]
    }
}

/// `(cos, sin)` of theta1 for a waist branch: `theta1 = gamma - atan2(-delta, radial)`
/// with `gamma` the target's direction from the waist axis, as the turn of a sum (no
/// trigonometry).
fn waist_turn(
    geo: &ArmGeometry,
    (cg, sg): (f64, f64),
    waist: WaistBranch,
    radial: f64,
) -> (f64, f64) {
    let (cb, sb) = if geo.delta == 0.0 {
        match waist {
            WaistBranch::Front => (1.0, 0.0),
            WaistBranch::Back => (-1.0, 0.0),
        }
    } else {
        let h = (radial * radial + geo.delta * geo.delta).sqrt();
        (radial / h, -geo.delta / h)
    };
    (cg * cb + sg * sb, sg * cb - cg * sb)
}

/// The arm planes through a target position, one per waist branch, as world unit
/// normals: an approach can be met exactly only inside one of them (the 4-DOF arm has
/// no wrist roll or yaw). A picking task with an approach tolerance projects the wanted
/// approach into each plane and keeps those within the tolerance. `None` when the
/// target is inside the lateral offset or on the waist axis (every plane contains it).
pub fn arm_planes(
    geo: &ArmGeometry,
    position: &Vector3<f64>,
) -> Option<[(WaistBranch, Vector3<f64>); 2]> {
    let p = geo.base_from_world.transform_point(position);
    let rho2 = p.x * p.x + p.y * p.y;
    let lat2 = geo.delta * geo.delta;
    let rr = (rho2 - lat2).max(0.0).sqrt();
    if rho2 <= lat2 || rr <= 1e-12 * (geo.l2 + geo.l3) {
        return None;
    }
    let rho = rho2.sqrt();
    let world_from_base = geo.base_from_world.inverse();
    let normal = |waist, radial| {
        let (c1, s1) = waist_turn(geo, (p.x / rho, p.y / rho), waist, radial);
        (
            waist,
            world_from_base.transform_vector(&Vector3::new(s1, -c1, 0.0)),
        )
    };
    Some([
        normal(WaistBranch::Front, rr),
        normal(WaistBranch::Back, -rr),
    ])
}

/// Every closed-form solution for `target` (at most 4), each tagged with its branch and
/// whether it is within the joint limits. Allocation-free.
///
/// Errors: [`IkError::ApproachOutOfPlane`] when the approach leaves the arm plane by more
/// than [`APPROACH_PLANE_TOLERANCE`]; [`IkError::Unreachable`] with the wrist point's
/// distance outside the annulus when no branch reaches.
// A math kernel kept whole: the closed form above, step by step (waist, pitch, wrist
// point, elbow, shoulder, wrist) over both waist and elbow branches, sharing the sines and
// cosines formed once per branch; it runs allocation-free in the benchmarked hot path.
pub fn solve_arm(geo: &ArmGeometry, target: &GripperTarget) -> Result<ArmSolutions, IkError> {
    let p = geo.base_from_world.transform_point(&target.position);
    let approach = match target.orientation {
        TargetOrientation::Approach(a) => {
            let a = crate::spatial::unit_direction(&a).ok_or(IkError::ZeroApproach)?;
            Some(geo.base_from_world.transform_vector(&a))
        }
        TargetOrientation::Pitch(_) => None,
    };

    let rho2 = p.x * p.x + p.y * p.y;
    let lat2 = geo.delta * geo.delta;
    if rho2 < lat2 * (1.0 - 1e-15) {
        return Err(IkError::Unreachable {
            kind: UnreachableKind::InsideOffset,
            distance_outside: geo.delta.abs() - rho2.sqrt(),
        });
    }
    let rr = (rho2 - lat2).max(0.0).sqrt();
    let axis_scale = geo.l2 + geo.l3;
    let on_axis = rr <= 1e-12 * axis_scale && geo.delta.abs() <= 1e-12 * axis_scale;
    // Direction of the target from the waist axis (theta1 before the offset correction).
    // Sines and cosines are formed algebraically; only the angles themselves need atan2.
    let (cg, sg) = if on_axis {
        // theta1 is free on the waist axis: take it from the approach's horizontal part.
        match approach {
            Some(a) if a.x * a.x + a.y * a.y > 1e-18 => {
                let h = (a.x * a.x + a.y * a.y).sqrt();
                (a.x / h, a.y / h)
            }
            Some(_) => (1.0, 0.0),
            // A vertical pitch (+-90 deg) is straight up or down whatever the waist
            // angle: any direction serves.
            None => match target.orientation {
                TargetOrientation::Pitch(psi) if psi.cos().abs() <= 1e-12 => (1.0, 0.0),
                _ => return Err(IkError::PitchOnAxis),
            },
        }
    } else {
        let rho = rho2.sqrt();
        (p.x / rho, p.y / rho)
    };
    let mut out = ArmSolutions::new();
    let mut nearest_miss: Option<(UnreachableKind, f64)> = None;
    let mut least_deviation = f64::INFINITY;
    for (waist, radial) in [(WaistBranch::Front, rr), (WaistBranch::Back, -rr)] {
        let (c1, s1) = waist_turn(geo, (cg, sg), waist, radial);
        // Approach in frame 0: given, or from the pitch, pointing away from the waist
        // axis in this branch's plane (along +x1 in front, -x1 behind).
        let a_world = match (approach, target.orientation) {
            (Some(a), _) => a,
            (None, TargetOrientation::Pitch(psi)) => {
                let (s, c) = psi.sin_cos();
                let away = if radial >= 0.0 { 1.0 } else { -1.0 };
                Vector3::new(c1, s1, 0.0) * (away * c) + Vector3::z() * s
            }
            (None, TargetOrientation::Approach(_)) => unreachable!("approach is Some for Approach"),
        };
        // The approach must lie in this branch's arm plane (normal z1 = (S1, -C1, 0)).
        // Without a lateral offset both branches share one plane; with one they do not.
        let lateral = a_world.x * s1 - a_world.y * c1;
        if lateral.abs() > PLANE_SINE {
            least_deviation = least_deviation.min(lateral.clamp(-1.0, 1.0).asin().abs());
            continue;
        }
        let along = a_world.x * c1 + a_world.y * s1;
        let h = (along * along + a_world.z * a_world.z).sqrt();
        let (cpsi, spsi) = (along / h, a_world.z / h);
        let (cp, sp) = (
            cpsi * geo.cos_beta + spsi * geo.sin_beta,
            spsi * geo.cos_beta - cpsi * geo.sin_beta,
        );
        let m = radial - geo.a1 - (geo.wx * cp - geo.wz * sp);
        let n = p.z - geo.d1 - (geo.wx * sp + geo.wz * cp);
        let dist2 = m * m + n * n;
        let c3 = (dist2 - geo.l2 * geo.l2 - geo.l3 * geo.l3) / (2.0 * geo.l2 * geo.l3);
        if c3.is_nan() || c3.abs() > 1.0 + 1e-12 {
            let dist = dist2.sqrt();
            let miss = if c3 > 1.0 {
                (UnreachableKind::TooFar, dist - (geo.l2 + geo.l3))
            } else {
                (UnreachableKind::TooClose, (geo.l2 - geo.l3).abs() - dist)
            };
            if nearest_miss.is_none_or(|(_, d)| miss.1 < d) {
                nearest_miss = Some(miss);
            }
            continue;
        }
        let c3 = c3.clamp(-1.0, 1.0);
        let s3_abs = (1.0 - c3 * c3).sqrt();
        // The angles once per branch: theta1, phi = theta2 + theta3 + theta4, |theta3|.
        let theta1 = atan2(s1, c1);
        let phi = atan2(sp, cp);
        let theta3_abs = atan2(s3_abs, c3);
        for (elbow, s3, theta3) in [
            (ElbowBranch::Up, -s3_abs, -theta3_abs),
            (ElbowBranch::Down, s3_abs, theta3_abs),
        ] {
            let k1 = geo.l2 + geo.l3 * c3;
            let k2 = geo.l3 * s3;
            let theta2 = atan2(n * k1 - m * k2, m * k1 + n * k2);
            let theta4 = phi - theta2 - theta3;
            let raw = [theta1, theta2, theta3, theta4];
            let mut joints = [0.0; 4];
            let mut within = true;
            for k in 0..4 {
                let lim = geo.limits[k];
                joints[k] =
                    normalize_into_limits(geo.signs[k] * (raw[k] - geo.offsets[k]), lim, 0.0);
                within &= joints[k] >= lim[0] && joints[k] <= lim[1];
            }
            // Branches coincide only at the boundary of the workspace (elbow stretched or
            // folded) or on the waist axis; elsewhere the four are distinct.
            let degenerate = s3_abs < 1e-9 || rr < 1e-9 * axis_scale;
            let duplicate = degenerate
                && out.as_slice().iter().any(|s| {
                    s.joints
                        .iter()
                        .zip(&joints)
                        .all(|(a, b)| super::super::angles::wrap_angle(a - b).abs() < 1e-12)
                });
            if !duplicate {
                out.push(ArmSolution {
                    joints,
                    branch: Branch { waist, elbow },
                    within_limits: within,
                });
            }
        }
    }
    if out.is_empty() {
        return Err(match nearest_miss {
            Some((kind, distance_outside)) => IkError::Unreachable {
                kind,
                distance_outside,
            },
            None => IkError::ApproachOutOfPlane {
                deviation: least_deviation,
            },
        });
    }
    Ok(out)
}

#[cfg(test)]
mod tests {
    use crate::kinematics::gripper_pose;
    use crate::rng::SplitMix64;

    #[test]
    fn family_position_kinematics_matches_general_fk() {
        let offset = crate::model::load_model_str(
            "name = \"g\"\n[units]\nlength = \"mm\"\nangle = \"deg\"\n[robot]\nbase = { translation = [100, -50, 300], rpy = [0, 0, 25] }\n\
             tool = { translation = [20, 7, 15], rpy = [0, 70, 0] }\n\
             [[robot.links]]\nname = \"w\"\na = 40\nalpha = 90\nd = 120\ntheta = 10\n\
             [[robot.links]]\nname = \"s\"\na = 420\nd = 30\ntheta = -5\n\
             [[robot.links]]\nname = \"e\"\na = 310\nd = -12\ntheta = 20\n\
             [[robot.links]]\nname = \"r\"\na = 150\nalpha = 90\nd = 8\n",
            "g.toml",
        )
        .unwrap();
        for model in [crate::model::builtin_model("eggplant").unwrap(), offset] {
            let geo = model.arm_geometry().expect("family");
            assert!(geo.is_exact());
            let mut rng = SplitMix64::new(11);
            for _ in 0..1000 {
                let q: Vec<f64> = (0..4).map(|_| rng.uniform(-3.0, 3.0)).collect();
                let d = (geo.gripper_position(&q) - gripper_pose(&model, &q).translation).norm();
                assert!(d < 1e-12, "{d}");
            }
        }
        assert!(
            crate::model::builtin_model("ur5")
                .unwrap()
                .arm_geometry()
                .is_none()
        );
    }
}
