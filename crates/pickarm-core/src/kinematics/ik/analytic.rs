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
use crate::model::{Convention, JointKind, Model};
use crate::spatial::{Pose, atan2};

/// Largest angle (rad) by which a requested approach may leave the arm plane before
/// [`solve_arm`] refuses it; smaller deviations are projected into the plane.
pub const APPROACH_PLANE_TOLERANCE: f64 = 1e-6;

const GEOMETRY_TOLERANCE: f64 = 1e-12;

/// Waist branch: facing the target, or turned 180 deg and reaching over backwards.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum WaistBranch {
    /// `theta1 = atan2(py, px)` (for no lateral offset): the arm faces the target.
    Front,
    /// `theta1 + 180 deg`: the signed radial distance is negative.
    Back,
}

/// Elbow branch, relative to the line from shoulder to wrist point, seen with the
/// base z axis up.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElbowBranch {
    /// Elbow above the shoulder-wrist line (`sin theta3 < 0`).
    Up,
    /// Elbow below the shoulder-wrist line (`sin theta3 >= 0`).
    Down,
}

/// Which of the (up to) four closed-form solutions this is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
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

/// The geometry the closed form needs, extracted once from a [`Model`] after checking
/// that it belongs to the family: 4 revolute joints, standard D-H, alpha = (90, 0, 0, 90)
/// deg, L2, L3 > 0, and a tool whose approach axis lies in the arm plane.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmGeometry {
    base_from_world: Pose,
    a1: f64,
    d1: f64,
    l2: f64,
    l3: f64,
    /// Wrist-point-to-gripper offset in the arm plane, in frame-4 terms (along x4, along -z4).
    wx: f64,
    wz: f64,
    /// Lateral offset of the arm plane along z1 (m).
    delta: f64,
    /// Angle of the tool's approach axis from x4 in the arm plane, and its cos / sin.
    beta: f64,
    cos_beta: f64,
    sin_beta: f64,
    offsets: [f64; 4],
    limits: [[f64; 2]; 4],
}

impl ArmGeometry {
    /// Checks the family conditions and extracts the geometry.
    pub fn from_model(model: &Model) -> Result<Self, IkError> {
        let fail = |reason: String| Err(IkError::NotInFamily { reason });
        if model.dof() != 4 {
            return fail(format!("it has {} joints, the family has 4", model.dof()));
        }
        if model.convention() != Convention::Standard {
            return fail(
                "it uses modified D-H; the closed form is written for standard D-H".into(),
            );
        }
        let j = model.joints();
        if let Some(p) = j.iter().find(|j| j.kind() != JointKind::Revolute) {
            return fail(format!("joint `{}` is prismatic", p.name()));
        }
        let expect = [(1.0, 0.0), (0.0, 1.0), (0.0, 1.0), (1.0, 0.0)]; // (sin, cos) of 90, 0, 0, 90
        for (k, (joint, (s, c))) in j.iter().zip(expect).enumerate() {
            let (ca, sa) = joint.cs_alpha();
            if (sa - s).abs() > GEOMETRY_TOLERANCE || (ca - c).abs() > GEOMETRY_TOLERANCE {
                return fail(format!(
                    "alpha{} = {:.6} deg, the family needs alpha = (90, 0, 0, 90) deg",
                    k + 1,
                    joint.alpha().to_degrees()
                ));
            }
        }
        if j[1].a() <= 0.0 || j[2].a() <= 0.0 {
            return fail("upper arm and forearm lengths a2, a3 must be positive".into());
        }
        let tool = model.last_from_gripper();
        let u = tool.rotation.column(2);
        if u.y.abs() > GEOMETRY_TOLERANCE {
            return fail(
                "the tool's approach axis is not in the arm plane (its y4 component is not 0)"
                    .into(),
            );
        }
        let t = tool.translation;
        Ok(Self {
            base_from_world: model.world_from_base().inverse(),
            a1: j[0].a(),
            d1: j[0].d(),
            l2: j[1].a(),
            l3: j[2].a(),
            wx: j[3].a() + t.x,
            wz: -t.z,
            delta: j[1].d() + j[2].d() + j[3].d() + t.y,
            beta: (-u.z).atan2(u.x),
            cos_beta: u.x / u.x.hypot(u.z),
            sin_beta: -u.z / u.x.hypot(u.z),
            offsets: [j[0].theta(), j[1].theta(), j[2].theta(), j[3].theta()],
            limits: [j[0].limits(), j[1].limits(), j[2].limits(), j[3].limits()],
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
}

/// Every closed-form solution for `target` (at most 4), each tagged with its branch and
/// whether it is within the joint limits. Allocation-free.
///
/// Errors: [`IkError::ApproachOutOfPlane`] when the approach leaves the arm plane by more
/// than [`APPROACH_PLANE_TOLERANCE`]; [`IkError::Unreachable`] with the wrist point's
/// distance outside the annulus when no branch reaches.
pub fn solve_arm(geo: &ArmGeometry, target: &GripperTarget) -> Result<ArmSolutions, IkError> {
    let p = geo.base_from_world.transform_point(&target.position);
    let approach = match target.orientation {
        TargetOrientation::Approach(a) => {
            let a = geo.base_from_world.transform_vector(&a);
            let n = a.norm();
            if n.is_nan() || n <= 0.0 {
                return Err(IkError::ZeroApproach);
            }
            Some(a / n)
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
    let (cg, sg, gamma) = if on_axis {
        // theta1 is free on the waist axis: take it from the approach's horizontal part.
        match approach {
            Some(a) if a.x.hypot(a.y) > 1e-9 => {
                let h = a.x.hypot(a.y);
                (a.x / h, a.y / h, atan2(a.y, a.x))
            }
            Some(_) => (1.0, 0.0, 0.0),
            None => return Err(IkError::PitchOnAxis),
        }
    } else {
        let rho = rho2.sqrt();
        (p.x / rho, p.y / rho, atan2(p.y, p.x))
    };
    let mut out = ArmSolutions::new();
    let mut nearest_miss: Option<(UnreachableKind, f64)> = None;
    let mut least_deviation = f64::INFINITY;
    let plane_tolerance = APPROACH_PLANE_TOLERANCE.sin();
    for (waist, radial) in [(WaistBranch::Front, rr), (WaistBranch::Back, -rr)] {
        // theta1 = gamma - atan2(-delta, radial): (cos, sin) of the correction angle.
        let (cb, sb, correction) = if geo.delta == 0.0 {
            match waist {
                WaistBranch::Front => (1.0, 0.0, 0.0),
                WaistBranch::Back => (-1.0, 0.0, std::f64::consts::PI),
            }
        } else {
            let h = (radial * radial + geo.delta * geo.delta).sqrt();
            (radial / h, -geo.delta / h, atan2(-geo.delta, radial))
        };
        let theta1 = gamma - correction;
        let (c1, s1) = (cg * cb + sg * sb, sg * cb - cg * sb);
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
        if lateral.abs() > plane_tolerance {
            least_deviation = least_deviation.min(lateral.clamp(-1.0, 1.0).asin().abs());
            continue;
        }
        let along = a_world.x * c1 + a_world.y * s1;
        let h = (along * along + a_world.z * a_world.z).sqrt();
        let (cpsi, spsi) = (along / h, a_world.z / h);
        let phi = atan2(a_world.z, along) - geo.beta;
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
        let theta3_abs = c3.acos();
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
                joints[k] = normalize_into_limits(raw[k] - geo.offsets[k], lim, 0.0);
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
                        .all(|(a, b)| super::super::wrap_angle(a - b).abs() < 1e-12)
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
