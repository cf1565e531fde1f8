//! Whether the gripper can reach a point with a required approach inside the joint
//! limits, and why not: exact with the closed form for the waist-shoulder-elbow-wrist
//! family, numeric otherwise.
use nalgebra::{DMatrix, Vector3};

use crate::kinematics::ik::{
    ArmGeometry, GripperTarget, IkAnswer, IkError, IkMethod, IkOptions, IkRequest, OrientationGoal,
    PoseTarget, TargetOrientation, TaskMask, UnreachableKind, solve_arm, solve_ik_with,
    solve_numeric,
};
use crate::kinematics::{
    JacobianFrame, KinematicsData, compute_forward_kinematics, compute_jacobian, get_gripper_pose,
    get_jacobian,
};
use crate::model::Model;

/// The approach direction the gripper must have.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Approach {
    /// Horizontal, pointing away from the waist axis (pitch 0): the natural approach to
    /// hanging fruit from the aisle (the paper's `theta4 = -(theta2 + theta3)`).
    Horizontal,
    /// Any approach: only the position matters.
    Any,
    /// This direction (world coordinates, any length > 0).
    Vector(Vector3<f64>),
}

/// A required approach with its tolerance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ApproachRequirement {
    /// The nominal approach.
    pub approach: Approach,
    /// Largest angle allowed off the nominal approach (rad).
    pub tolerance: f64,
}

impl Default for ApproachRequirement {
    fn default() -> Self {
        Self {
            approach: Approach::Horizontal,
            tolerance: 0.0,
        }
    }
}

/// Why a point is not reachable with the required approach inside the limits.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum UnreachableReason {
    /// Beyond the stretched arm, whatever the approach.
    OutOfReach,
    /// Inside the folded arm's dead zone (or the lateral-offset cylinder), whatever the approach.
    TooClose,
    /// Geometrically reachable, but only with a joint outside its range.
    JointLimit,
    /// Reachable inside the limits, but not with the required approach.
    ApproachImpossible,
}

impl UnreachableReason {
    /// Short name for reports (`out of reach`, `too close`, `joint limit`, `approach impossible`).
    pub fn name(self) -> &'static str {
        match self {
            Self::OutOfReach => "out of reach",
            Self::TooClose => "too close",
            Self::JointLimit => "joint limit",
            Self::ApproachImpossible => "approach impossible",
        }
    }
}

/// The answer for one point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Reachability {
    /// Reachable; `manipulability` is Yoshikawa's measure of the 3 x n position Jacobian
    /// (m^min(3,n)), the best over the in-limit solutions found, when it was asked for.
    Reachable {
        /// Yoshikawa manipulability (0 when not computed).
        manipulability: f64,
    },
    /// Not reachable, with the reason.
    Unreachable(UnreachableReason),
}

impl Reachability {
    /// Whether the point is reachable.
    pub fn is_reachable(&self) -> bool {
        matches!(self, Self::Reachable { .. })
    }
}

/// Pitch scan step inside a tolerance interval (rad): 0.25 deg.
pub const PITCH_STEP: f64 = 0.25 * std::f64::consts::PI / 180.0;
/// Pitch scan step when checking any approach (rad): 1 deg.
pub const ANY_PITCH_STEP: f64 = std::f64::consts::PI / 180.0;

/// Decides reachability of points for one model. Build once, query from many threads
/// (each with its own [`KinematicsData`]).
#[derive(Debug, Clone)]
pub struct ReachChecker<'a> {
    model: &'a Model,
    geometry: Option<ArmGeometry>,
    requirement: ApproachRequirement,
    numeric: IkOptions,
}

/// Options of the numeric solver used for arms outside the closed-form family: few
/// starts (reachability is asked per cell), tolerances at the micrometre level.
pub fn reach_ik_options() -> IkOptions {
    IkOptions {
        position_tolerance: 1e-7,
        orientation_tolerance: 1e-6,
        max_iterations: 60,
        max_starts: 6,
        ..IkOptions::default()
    }
}

enum Attempt {
    Within(f64),
    OutsideLimits,
    Missed(UnreachableKind),
    OutOfPlane,
}

impl<'a> ReachChecker<'a> {
    /// A checker for `model` and `requirement`. Uses the closed form when the model is in
    /// the waist-shoulder-elbow-wrist family, the numeric solver otherwise.
    pub fn new(model: &'a Model, requirement: ApproachRequirement) -> Self {
        Self {
            model,
            geometry: ArmGeometry::from_model(model).ok(),
            requirement,
            numeric: reach_ik_options(),
        }
    }

    /// Whether the exact closed form is used.
    pub fn is_analytic(&self) -> bool {
        self.geometry.is_some()
    }

    /// Reachability of world point `p` (m) with the requirement, or with `approach` when
    /// given (a per-point override). `manipulability` asks for the Yoshikawa measure.
    ///
    /// Closed form: the required approach becomes a set of pitches in the arm plane
    /// (horizontal: `[-tol, tol]`; a vector: the in-plane directions within `tol` of it;
    /// any: the full turn), scanned at [`PITCH_STEP`] (exact for `tol = 0`); each pitch is
    /// solved exactly with every branch. Numeric: the nominal approach (any: position
    /// only), from the zero configuration and seeded restarts; with a tolerance, then any
    /// approach within it ([`approach_cone`]: the position-only solution when its approach
    /// is inside, the cone's edge toward it, rings of directions), each solution checked
    /// by forward kinematics. A numeric failure cannot tell a joint limit from the reach,
    /// so it reports `OutOfReach`.
    pub fn check(
        &self,
        data: &mut KinematicsData,
        p: Vector3<f64>,
        approach: Option<Vector3<f64>>,
        manipulability: bool,
    ) -> Reachability {
        let approach = approach.map_or(self.requirement.approach, Approach::Vector);
        match &self.geometry {
            Some(geo) => self.check_analytic(geo, data, p, approach, manipulability),
            None => self.check_numeric(data, p, approach, manipulability),
        }
    }

    /// Whether `p` is reachable with the requirement (or `approach`), without the
    /// classification of failures that [`ReachChecker::check`] does: the cheap test for
    /// coverage fractions in design loops.
    pub fn reaches(
        &self,
        data: &mut KinematicsData,
        p: Vector3<f64>,
        approach: Option<Vector3<f64>>,
    ) -> bool {
        let approach = approach.map_or(self.requirement.approach, Approach::Vector);
        match &self.geometry {
            Some(geo) => self.pitch_scan(&p, approach).is_ok_and(|ps| {
                ps.iter().any(|&psi| {
                    matches!(self.attempt(geo, data, p, psi, false), Attempt::Within(_))
                })
            }),
            None => self.check_numeric(data, p, approach, false).is_reachable(),
        }
    }

    fn pitch_scan(&self, p: &Vector3<f64>, approach: Approach) -> Result<Vec<f64>, ()> {
        let tol = self.requirement.tolerance.max(0.0);
        let scan = |centre: f64, half: f64, step: f64| -> Vec<f64> {
            let n = (half / step).ceil() as usize;
            let mut v = vec![centre];
            for k in 1..=n {
                let d = (k as f64 * step).min(half);
                v.push(centre + d);
                v.push(centre - d);
            }
            v
        };
        match approach {
            Approach::Horizontal => Ok(scan(0.0, tol.min(std::f64::consts::PI), PITCH_STEP)),
            Approach::Any => Ok(scan(0.0, std::f64::consts::PI, ANY_PITCH_STEP)),
            Approach::Vector(v) => {
                let n = v.norm();
                if n.is_nan() || n <= 0.0 {
                    return Err(());
                }
                let v = v / n;
                let o = self.model.world_from_base().translation;
                let h = Vector3::new(p.x - o.x, p.y - o.y, 0.0);
                let e = if h.norm() > 1e-12 {
                    h.normalize()
                } else {
                    Vector3::new(v.x, v.y, 0.0)
                        .try_normalize(1e-12)
                        .unwrap_or(Vector3::x())
                };
                let t = Vector3::z().cross(&e);
                let dev = v.dot(&t).clamp(-1.0, 1.0).asin().abs();
                if dev > tol + 1e-9 {
                    return Err(());
                }
                let centre = v.z.atan2(v.dot(&e));
                let half = (tol.cos() / dev.cos()).clamp(-1.0, 1.0).acos();
                Ok(scan(centre, half, PITCH_STEP))
            }
        }
    }

    fn attempt(
        &self,
        geo: &ArmGeometry,
        data: &mut KinematicsData,
        p: Vector3<f64>,
        pitch: f64,
        manip: bool,
    ) -> Attempt {
        let target = GripperTarget {
            position: p,
            orientation: TargetOrientation::Pitch(pitch),
        };
        match solve_arm(geo, &target) {
            Ok(sols) => {
                let mut best: Option<f64> = None;
                for s in sols.as_slice().iter().filter(|s| s.within_limits) {
                    let m = if manip {
                        position_manipulability(self.model, data, &s.joints)
                    } else {
                        0.0
                    };
                    best = Some(best.map_or(m, |b: f64| b.max(m)));
                    if !manip {
                        break;
                    }
                }
                best.map_or(Attempt::OutsideLimits, Attempt::Within)
            }
            Err(IkError::Unreachable { kind, .. }) => Attempt::Missed(kind),
            Err(_) => Attempt::OutOfPlane,
        }
    }

    fn check_analytic(
        &self,
        geo: &ArmGeometry,
        data: &mut KinematicsData,
        p: Vector3<f64>,
        approach: Approach,
        manip: bool,
    ) -> Reachability {
        let mut any_outside = false;
        let mut nominal_miss = None;
        if let Ok(pitches) = self.pitch_scan(&p, approach) {
            for &psi in &pitches {
                match self.attempt(geo, data, p, psi, manip) {
                    Attempt::Within(m) => return Reachability::Reachable { manipulability: m },
                    Attempt::OutsideLimits => any_outside = true,
                    Attempt::Missed(k) => {
                        nominal_miss.get_or_insert(k);
                    }
                    Attempt::OutOfPlane => {}
                }
            }
        }
        if any_outside {
            return Reachability::Unreachable(UnreachableReason::JointLimit);
        }
        // Not with the required approach: is the point reachable at all?
        let mut reachable_outside = false;
        let mut miss = nominal_miss;
        if !matches!(approach, Approach::Any) {
            let mut psi = -std::f64::consts::PI;
            while psi < std::f64::consts::PI {
                match self.attempt(geo, data, p, psi, false) {
                    Attempt::Within(_) => {
                        return Reachability::Unreachable(UnreachableReason::ApproachImpossible);
                    }
                    Attempt::OutsideLimits => reachable_outside = true,
                    Attempt::Missed(k) => {
                        miss.get_or_insert(k);
                    }
                    Attempt::OutOfPlane => {}
                }
                psi += ANY_PITCH_STEP;
            }
        }
        if reachable_outside {
            return Reachability::Unreachable(UnreachableReason::JointLimit);
        }
        Reachability::Unreachable(match miss {
            Some(UnreachableKind::TooFar) | None => UnreachableReason::OutOfReach,
            Some(_) => UnreachableReason::TooClose,
        })
    }

    fn check_numeric(
        &self,
        data: &mut KinematicsData,
        p: Vector3<f64>,
        approach: Approach,
        manip: bool,
    ) -> Reachability {
        let n = self.model.dof();
        let q0 = self.model.zero_configuration();
        let mut q = vec![0.0; n];
        let o = self.model.world_from_base().translation;
        let outward = Vector3::new(p.x - o.x, p.y - o.y, 0.0)
            .try_normalize(1e-12)
            .unwrap_or(Vector3::x());
        let dir = match approach {
            Approach::Horizontal => Some(outward),
            Approach::Any => None,
            Approach::Vector(v) => Some(v),
        };
        let solve = |dir: Option<Vector3<f64>>, data: &mut KinematicsData, q: &mut [f64]| match dir
        {
            Some(a) if a.norm() > 0.0 => {
                let t = PoseTarget::position_approach(p, a);
                solve_numeric(
                    self.model,
                    data,
                    &t,
                    TaskMask::PositionApproach,
                    &q0,
                    &self.numeric,
                    q,
                )
                .is_ok()
            }
            Some(_) => false,
            None => {
                let t = PoseTarget::new(crate::spatial::Pose::from_translation(p));
                solve_numeric(
                    self.model,
                    data,
                    &t,
                    TaskMask::Position,
                    &q0,
                    &self.numeric,
                    q,
                )
                .is_ok()
            }
        };
        let tol = self.requirement.tolerance.max(0.0);
        let found = match dir {
            Some(a) if tol > 0.0 && a.norm() > 0.0 => {
                self.solve_in_cone(data, p, a.normalize(), tol, &q0, &mut q)
            }
            _ => solve(dir, data, &mut q),
        };
        if found {
            let m = if manip {
                position_manipulability(self.model, data, &q)
            } else {
                0.0
            };
            return Reachability::Reachable { manipulability: m };
        }
        if dir.is_some() && solve(None, data, &mut q) {
            return Reachability::Unreachable(UnreachableReason::ApproachImpossible);
        }
        Reachability::Unreachable(UnreachableReason::OutOfReach)
    }
}

impl ReachChecker<'_> {
    /// Numeric IK for `p` with the approach within `tol` (rad) of the unit vector `a`:
    /// the directions of [`approach_cone`] in turn (the position-only solution first
    /// checked as it is), each solution verified by forward kinematics. `q` holds the
    /// solution when it returns true.
    fn solve_in_cone(
        &self,
        data: &mut KinematicsData,
        p: Vector3<f64>,
        a: Vector3<f64>,
        tol: f64,
        q0: &[f64],
        q: &mut [f64],
    ) -> bool {
        let ok = |data: &mut KinematicsData, q: &[f64]| {
            within_cone(
                self.model,
                data,
                q,
                p,
                a,
                tol,
                self.numeric.position_tolerance,
            )
        };
        let exact = |dir: Vector3<f64>, start: &[f64], data: &mut KinematicsData, q: &mut [f64]| {
            let t = PoseTarget::position_approach(p, dir);
            solve_numeric(
                self.model,
                data,
                &t,
                TaskMask::PositionApproach,
                start,
                &self.numeric,
                q,
            )
            .is_ok()
        };
        if exact(a, q0, data, q) && ok(data, q) {
            return true;
        }
        // Position only: its approach may already be inside the cone.
        let t = PoseTarget::new(crate::spatial::Pose::from_translation(p));
        let mut free = vec![0.0; q.len()];
        let free_ok = solve_numeric(
            self.model,
            data,
            &t,
            TaskMask::Position,
            q0,
            &self.numeric,
            &mut free,
        )
        .is_ok();
        if free_ok {
            if ok(data, &free) {
                q.copy_from_slice(&free);
                return true;
            }
            compute_forward_kinematics(self.model, data, &free);
            let got = get_gripper_pose(data).rotation.column(2).into_owned();
            // The cone's edge toward the approach the arm takes there, from there.
            if let Some(edge) = toward(a, got, tol) {
                if exact(edge, &free, data, q) && ok(data, q) {
                    return true;
                }
            }
        }
        let start: Vec<f64> = if free_ok { free } else { q0.to_vec() };
        for dir in approach_cone(a, tol).into_iter().skip(1) {
            if exact(dir, &start, data, q) && ok(data, q) {
                return true;
            }
        }
        false
    }
}

/// The unit vector at angle `tol` from unit `a` toward `b` (`None` when `b` is
/// parallel to `a`).
fn toward(a: Vector3<f64>, b: Vector3<f64>, tol: f64) -> Option<Vector3<f64>> {
    let side = (b - a * a.dot(&b)).try_normalize(1e-12)?;
    Some(a * tol.cos() + side * tol.sin())
}

/// Directions within `tol` (rad) of the unit vector `a`, nominal first: rings at the
/// full and at half the tolerance, 8 and 4 directions (the edge first: where a limited
/// arm most often gets).
pub fn approach_cone(a: Vector3<f64>, tol: f64) -> Vec<Vector3<f64>> {
    let a = a.normalize();
    let mut out = vec![a];
    if tol <= 0.0 {
        return out;
    }
    let helper = if a.x.abs() < 0.9 {
        Vector3::x()
    } else {
        Vector3::y()
    };
    let u = a.cross(&helper).normalize();
    let v = a.cross(&u);
    for (angle, count) in [(tol, 8), (0.5 * tol, 4)] {
        for k in 0..count {
            let phi = std::f64::consts::TAU * k as f64 / count as f64;
            let side = u * phi.cos() + v * phi.sin();
            out.push(a * angle.cos() + side * angle.sin());
        }
    }
    out
}

/// Whether the gripper at `q` is at `p` (within `position_tolerance`, m) with its
/// approach within `tol` (rad) of `a`, by forward kinematics.
fn within_cone(
    model: &Model,
    data: &mut KinematicsData,
    q: &[f64],
    p: Vector3<f64>,
    a: Vector3<f64>,
    tol: f64,
    position_tolerance: f64,
) -> bool {
    if !model
        .joints()
        .iter()
        .zip(q)
        .all(|(j, &v)| v >= j.limits()[0] && v <= j.limits()[1])
    {
        return false;
    }
    compute_forward_kinematics(model, data, q);
    let pose = get_gripper_pose(data);
    let approach = pose.rotation.column(2).into_owned();
    let angle = approach.dot(&a).clamp(-1.0, 1.0).acos();
    (pose.translation - p).norm() <= 10.0 * position_tolerance.max(1e-9) && angle <= tol + 1e-9
}

/// [`solve_ik`](crate::kinematics::ik::solve_ik) with any approach within `tolerance`
/// (rad) of the requested one (`request.orientation` an approach or a pitch; other goals
/// are solved as they are): the requested approach first, then in-plane pitches within
/// the tolerance by increasing deviation (what the closed forms take), then the
/// position-only solution when its approach is within the tolerance, then the
/// directions of [`approach_cone`]. The first answer with a solution inside the joint
/// limits is returned, its approach checked by forward kinematics to be within the
/// tolerance, with a note saying how far off the requested approach it is; when none
/// has one, the answer (or error) for the requested approach.
pub fn solve_ik_within(
    model: &Model,
    request: &IkRequest,
    tolerance: f64,
) -> Result<IkAnswer, IkError> {
    let mut data = KinematicsData::new(model);
    let nominal = solve_ik_with(model, &mut data, request);
    if tolerance <= 0.0 || matches!(&nominal, Ok(a) if a.chosen.is_some()) {
        return nominal;
    }
    let p = request.position;
    let o = model.world_from_base().translation;
    let outward = Vector3::new(p.x - o.x, p.y - o.y, 0.0)
        .try_normalize(1e-12)
        .unwrap_or(Vector3::x());
    let axis = match request.orientation {
        OrientationGoal::Approach(v) => match v.try_normalize(1e-300) {
            Some(v) => v,
            None => return nominal,
        },
        OrientationGoal::Pitch(psi) => outward * psi.cos() + Vector3::z() * psi.sin(),
        _ => return nominal,
    };
    let accept = |answer: IkAnswer, data: &mut KinematicsData| -> Option<IkAnswer> {
        let chosen = answer.chosen?;
        let q = &answer.solutions[chosen].joints;
        compute_forward_kinematics(model, data, q);
        let pose = get_gripper_pose(data);
        let got = pose.rotation.column(2).into_owned();
        let off = got.dot(&axis).clamp(-1.0, 1.0).acos();
        if off > tolerance + 1e-9 || (pose.translation - p).norm() > 1e-6 {
            return None;
        }
        let mut answer = answer;
        let note = format!(
            "approach {:.3} deg from the requested one (tolerance {:.3} deg)",
            off.to_degrees(),
            tolerance.to_degrees()
        );
        answer.note = Some(match answer.note.take() {
            Some(n) => format!("{n}; {note}"),
            None => note,
        });
        Some(answer)
    };
    let with = |goal: OrientationGoal| IkRequest {
        orientation: goal,
        ..request.clone()
    };
    // In the vertical plane through the target: pitches within the tolerance.
    let centre = axis.z.atan2(axis.dot(&outward));
    let lateral = axis
        .dot(&Vector3::z().cross(&outward))
        .clamp(-1.0, 1.0)
        .asin()
        .abs();
    if lateral <= tolerance {
        let half = (tolerance.cos() / lateral.cos()).clamp(-1.0, 1.0).acos();
        let steps = (half / PITCH_STEP).ceil() as usize;
        for k in 1..=steps {
            let d = (k as f64 * PITCH_STEP).min(half);
            for psi in [centre + d, centre - d] {
                let dir = outward * psi.cos() + Vector3::z() * psi.sin();
                if let Ok(a) =
                    solve_ik_with(model, &mut data, &with(OrientationGoal::Approach(dir)))
                {
                    if let Some(a) = accept(a, &mut data) {
                        return Ok(a);
                    }
                }
            }
        }
    }
    let numeric = |goal: OrientationGoal| IkRequest {
        method: IkMethod::Numeric,
        ..with(goal)
    };
    if let Ok(a) = solve_ik_with(model, &mut data, &numeric(OrientationGoal::Free)) {
        if let Some(a) = accept(a, &mut data) {
            return Ok(a);
        }
    }
    for dir in approach_cone(axis, tolerance).into_iter().skip(1) {
        for req in [
            with(OrientationGoal::Approach(dir)),
            numeric(OrientationGoal::Approach(dir)),
        ] {
            if let Ok(a) = solve_ik_with(model, &mut data, &req) {
                if let Some(a) = accept(a, &mut data) {
                    return Ok(a);
                }
            }
        }
    }
    nominal
}

/// Yoshikawa's manipulability of the 3 x n position rows of the world Jacobian at `q`.
pub fn position_manipulability(model: &Model, data: &mut KinematicsData, q: &[f64]) -> f64 {
    compute_jacobian(model, data, q, JacobianFrame::World);
    let j = get_jacobian(data);
    let jp = DMatrix::from_fn(3, model.dof(), |r, c| j[(r, c)]);
    crate::kinematics::manipulability(&jp).yoshikawa
}
