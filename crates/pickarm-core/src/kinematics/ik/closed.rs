//! Closed-form candidates for a goal, in the order a reachability search wants them
//! (least approach deviation first), grouped so that a search can stop after the first
//! group with an answer inside the limits:
//!
//! * the 4-DOF waist-shoulder-elbow-wrist family, and 5-DOF arms that become it with
//!   one joint held (a lift, a wrist roll; sampled over that joint's range): an exact
//!   approach or pitch is solved directly; an approach cone becomes the in-plane
//!   directions within it, scanned at [`PITCH_STEP`] by increasing deviation; a free
//!   orientation scans the full turn of pitches at [`ANY_PITCH_STEP`];
//! * 6R arms: a full pose directly; an approach (or cone) at [`ROLLS`] gripper rolls
//!   about each direction of the cone's rings ([`cone_directions`]);
//! * 7R arms: a full pose at every sampled value of the redundant joint.
//!
//! Every candidate is checked by the caller against the true model (forward
//! kinematics, polish, limits); a candidate never counts unverified.
use nalgebra::{Matrix3, Rotation3, Unit, Vector3};

use super::analytic::{ArmSolutions, GripperTarget, TargetOrientation, arm_planes, solve_arm};
use super::answer::SolutionBranch;
use super::error::IkError;
use super::goal::{Aim, Goal, outward};
use super::request::{IkRequest, IkSearch, Redundancy};
use super::six::{Singularity, solve_six};
use crate::model::Model;
use crate::model::family::{ArmGeometry, LockedJoint, SixGeometry, locked_chain};
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Pitch step of the in-plane scan of an approach cone (rad): 0.25 deg.
pub const PITCH_STEP: f64 = 0.25 * std::f64::consts::PI / 180.0;
/// Pitch step of the scan of a free orientation (rad): 1 deg.
pub const ANY_PITCH_STEP: f64 = std::f64::consts::PI / 180.0;
/// Gripper rolls about an approach tried on 6R arms (every 45 deg).
pub const ROLLS: usize = 8;
/// Rings of directions of an approach cone for 6R arms: ring k (1..=3) at k/3 of the
/// half-angle with 6k directions.
pub const CONE_RINGS: usize = 3;

/// A closed-form answer before verification.
#[derive(Debug, Clone)]
pub(crate) struct Raw {
    pub joints: Vec<f64>,
    pub branch: Option<SolutionBranch>,
    pub singular: Option<Singularity>,
    pub redundant: Option<f64>,
    /// Whether the geometry is exactly of its family (else the answer is polished).
    pub exact: bool,
}

/// What the closed forms can say about a goal.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Coverage {
    /// No closed form applies to this model and goal; the reason.
    None(String),
    /// Every solution is among the candidates; when there is none, the error proves it.
    Complete(Option<IkError>),
    /// A sampled search (a cone, rolls, a held joint): more solutions may exist.
    Sampled,
}

/// Receives the candidates: `push` each one (true: stop now), `end_direction` after the
/// candidates of each approach direction (true: scan no further directions).
pub(crate) trait Sink {
    fn push(&mut self, raw: Raw) -> bool;
    fn end_direction(&mut self) -> bool;
}

/// Feeds the closed-form candidates of `goal` into `sink`; returns what they cover.
pub(crate) fn closed_form_candidates(
    model: &Model,
    request: &IkRequest,
    goal: &Goal,
    sink: &mut dyn Sink,
) -> Coverage {
    if let Some(geo) = model.arm_geometry() {
        if matches!(goal.aim, Aim::Rotation(_)) {
            return Coverage::None(
                "the 4-DOF closed form needs an approach direction or a pitch".into(),
            );
        }
        return planar(model, &[(None, geo.clone())], goal, sink, false);
    }
    if let Some(locked) = model.locked_joint() {
        return held_joint_candidates(model, request, locked, goal, sink);
    }
    if let Some(geo) = model.six_geometry() {
        return six_candidates(geo, goal, sink);
    }
    if let (Some(r), Aim::Rotation(rot)) = (model.redundant_joint(), goal.aim) {
        return redundant_candidates(
            model,
            request,
            r.joint,
            &Pose::new(rot, goal.position),
            sink,
        );
    }
    Coverage::None(if !model.analytic_reason().is_empty() {
        model.analytic_reason().to_string()
    } else if model.redundant_joint().is_some() {
        "the 7-DOF closed form needs a full pose (--rpy)".into()
    } else {
        "the 6-DOF closed forms need a full pose (--rpy)".into()
    })
}

/// A 5-DOF arm that is the 4-DOF family with one joint held: the planar closed form at
/// each sampled value of that joint (approach and pitch goals only).
fn held_joint_candidates(
    model: &Model,
    request: &IkRequest,
    locked: &LockedJoint,
    goal: &Goal,
    sink: &mut dyn Sink,
) -> Coverage {
    match goal.aim {
        Aim::Rotation(_) => {
            return Coverage::None(
                "the closed form of this arm with one joint held needs an approach direction or a pitch".into(),
            );
        }
        // Three equations for five joints: the numeric search meets them from
        // almost any start, sooner than a scan of every pitch at every held value.
        Aim::Free => {
            return Coverage::None(
                "a position-only goal leaves this arm two joints of freedom".into(),
            );
        }
        Aim::Approach { .. } => {}
    }
    let samples = locked.samples_for(request.from.get(locked.joint).copied());
    let geos: Vec<(Option<(usize, f64)>, ArmGeometry)> = samples
        .into_iter()
        .map(|(v, g)| (Some((locked.joint, v)), g))
        .collect();
    planar(model, &geos, goal, sink, true)
}

/// A 6R arm: a full pose directly, an approach (or cone) at [`ROLLS`] rolls about each
/// direction of the cone.
fn six_candidates(geo: &SixGeometry, goal: &Goal, sink: &mut dyn Sink) -> Coverage {
    match goal.aim {
        Aim::Rotation(r) => {
            let n = push_six(geo, &Pose::new(r, goal.position), None, sink);
            Coverage::Complete((n == 0).then(|| IkError::NoRealSolution {
                family: geo.family().describe().into(),
            }))
        }
        Aim::Approach { axis, cone, .. } => {
            for dir in cone_directions(&axis, cone) {
                for k in 0..ROLLS {
                    let roll = k as f64 * std::f64::consts::TAU / ROLLS as f64;
                    let pose = Pose::new(rotation_along(&dir, roll), goal.position);
                    if push_six(geo, &pose, None, sink) == usize::MAX {
                        return Coverage::Sampled;
                    }
                }
                if sink.end_direction() {
                    break;
                }
            }
            Coverage::Sampled
        }
        Aim::Free => Coverage::None("the 6-DOF closed forms need an orientation".into()),
    }
}

/// A 7R arm and a full pose: the 6R closed form of the chain left with redundant joint
/// `k` held at each of its values.
fn redundant_candidates(
    model: &Model,
    request: &IkRequest,
    k: usize,
    pose: &Pose,
    sink: &mut dyn Sink,
) -> Coverage {
    // Listing every solution adds the start's own value of the redundant joint
    // (the decision uses the fixed samples only).
    let start = (request.search == IkSearch::All).then(|| request.from[k]);
    let redundancy = request.redundancy.unwrap_or_default();
    let values = redundancy_values(model, k, redundancy, start);
    let mut any = 0;
    for v in values {
        let (b, j, t) = locked_chain(
            &model.world_from_base,
            &model.joints,
            &model.last_from_gripper,
            k,
            v,
        );
        if let Ok(geo) = SixGeometry::classify(&b, &j, &t) {
            let n = push_six(&geo, pose, Some((k, v)), sink);
            if n == usize::MAX {
                return Coverage::Sampled;
            }
            any += n;
        }
    }
    match redundancy {
        Redundancy::Fixed(v) => Coverage::Complete((any == 0).then(|| IkError::NoRealSolution {
            family: format!("7R with joint `{}` held at {v} rad", model.joints[k].name()),
        })),
        Redundancy::Sampled(_) => Coverage::Sampled,
    }
}

/// The directions of an approach cone: the axis, then rings at `k/3` of the half-angle
/// with `6k` directions each (k = 1..=3), by increasing deviation.
pub(crate) fn cone_directions(axis: &V3, cone: f64) -> Vec<V3> {
    let a = axis.normalize();
    let mut out = vec![a];
    if cone <= 0.0 {
        return out;
    }
    let helper = if a.x.abs() < 0.9 { V3::x() } else { V3::y() };
    let u = a.cross(&helper).normalize();
    let v = a.cross(&u);
    for ring in 1..=CONE_RINGS {
        let angle = cone * ring as f64 / CONE_RINGS as f64;
        let count = 6 * ring;
        for k in 0..count {
            let phi = std::f64::consts::TAU * k as f64 / count as f64;
            let side = u * phi.cos() + v * phi.sin();
            out.push(a * angle.cos() + side * angle.sin());
        }
    }
    out
}

/// A gripper rotation with z along the unit `a` and x as close to straight down as `a`
/// allows, turned by `roll` about `a`.
pub(crate) fn rotation_along(a: &V3, roll: f64) -> Matrix3<f64> {
    let down = -V3::z();
    let mut x = down - a * a.dot(&down);
    if x.norm() < 1e-6 {
        x = V3::x() - a * a.x;
    }
    let x = Rotation3::from_axis_angle(&Unit::new_normalize(*a), roll) * x.normalize();
    Matrix3::from_columns(&[x, a.cross(&x), *a])
}

/// A solution's joints with the held joint's value (`locked`: its index and value) put
/// back in its place.
#[inline(always)]
fn with_locked(joints: &[f64], locked: Option<(usize, f64)>) -> Vec<f64> {
    let mut joints = joints.to_vec();
    if let Some((k, v)) = locked {
        joints.insert(k, v);
    }
    joints
}

/// Pushes the 6R solutions of `pose`; returns how many, or `usize::MAX` when the sink
/// asked to stop.
fn push_six(
    geo: &SixGeometry,
    pose: &Pose,
    locked: Option<(usize, f64)>,
    sink: &mut dyn Sink,
) -> usize {
    let sols = solve_six(geo, pose);
    for s in sols.as_slice() {
        let joints = with_locked(&s.joints, locked);
        let raw = Raw {
            joints,
            branch: Some(SolutionBranch::Arm6(s.branch)),
            singular: s.singular,
            redundant: locked.map(|(_, v)| v),
            exact: geo.is_exact(),
        };
        if sink.push(raw) {
            return usize::MAX;
        }
    }
    sols.len()
}

/// The values of the redundant joint to solve at: the fixed one, or `n` evenly spaced
/// over the range followed by `start` when given.
pub(crate) fn redundancy_values(
    model: &Model,
    k: usize,
    r: Redundancy,
    start: Option<f64>,
) -> Vec<f64> {
    match r {
        Redundancy::Fixed(v) => vec![v],
        Redundancy::Sampled(n) => {
            let [lo, hi] = model.joints[k].limits();
            let (lo, hi) = (lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI));
            (0..n)
                .map(|i| lo + (hi - lo) * (i as f64 + 0.5) / n as f64)
                .chain(start)
                .collect()
        }
    }
}

/// One direction group of a planar scan: an approach, or the exact pitch.
#[derive(Debug, Clone, Copy)]
enum Planar {
    Direction(V3),
    Pitch(f64),
}

/// The 4-DOF family (or a 5-DOF arm with one joint held at each of `geos`' values):
/// the exact goal directly, or the scan of a cone or of every pitch.
fn planar(
    model: &Model,
    geos: &[(Option<(usize, f64)>, ArmGeometry)],
    goal: &Goal,
    sink: &mut dyn Sink,
    sampled: bool,
) -> Coverage {
    let groups = match planar_groups(model, geos, goal, sampled) {
        Ok(groups) => groups,
        Err(coverage) => return coverage,
    };
    let exact_goal =
        groups.len() == 1 && goal.cone() <= 0.0 && matches!(goal.aim, Aim::Approach { .. });
    let mut proof: Option<IkError> = None;
    let mut any = false;
    'groups: for g in &groups {
        for (locked, geo) in geos {
            let orientation = match *g {
                Planar::Direction(d) => TargetOrientation::Approach(d),
                Planar::Pitch(psi) => TargetOrientation::Pitch(psi),
            };
            let target = GripperTarget {
                position: goal.position,
                orientation,
            };
            match solve_arm(geo, &target) {
                Ok(sols) => {
                    any |= !sols.as_slice().is_empty();
                    if push_arm_solutions(&sols, *locked, geo, sink) {
                        break 'groups;
                    }
                }
                Err(e) => {
                    if proof.is_none() {
                        proof = Some(e);
                    }
                }
            }
        }
        if sink.end_direction() {
            break;
        }
    }
    if exact_goal && !sampled {
        Coverage::Complete(if any { None } else { proof })
    } else {
        Coverage::Sampled
    }
}

/// The direction groups a planar scan of `goal` tries, in order; or, when no arm plane
/// comes within the approach cone, the coverage proving it.
fn planar_groups(
    model: &Model,
    geos: &[(Option<(usize, f64)>, ArmGeometry)],
    goal: &Goal,
    sampled: bool,
) -> Result<Vec<Planar>, Coverage> {
    let Some((_, first)) = geos.first() else {
        return Err(Coverage::None(
            "no value of the held joint is within its range".into(),
        ));
    };
    Ok(match goal.aim {
        Aim::Approach {
            elevation: Some((psi, _)),
            cone,
            ..
        } if cone <= 0.0 => vec![Planar::Pitch(psi)],
        Aim::Approach {
            axis,
            cone,
            elevation: None,
        } if cone <= 0.0 => vec![Planar::Direction(axis)],
        Aim::Approach { .. } => {
            let (groups, least) = plane_scan(model, first, goal);
            if groups.is_empty() && (!sampled || same_planes(geos, &goal.position)) {
                // No arm plane through the target comes within the cone (at any value
                // of a held joint that leaves the planes where they are: a lift along
                // the waist axis, a roll): proved.
                return Err(Coverage::Complete(Some(IkError::ApproachOutOfPlane {
                    deviation: least,
                })));
            }
            groups
        }
        // Every in-plane direction, pitched away from the waist axis in each branch's
        // plane: 0, +1, -1, +2, ... deg.
        Aim::Free => pitch_sequence(0.0, std::f64::consts::PI, ANY_PITCH_STEP),
        Aim::Rotation(_) => unreachable!("refused by the caller"),
    })
}

/// Hands every arm solution to `sink`, with the held joint's value put back in its place;
/// true when the sink wants no more.
#[inline]
fn push_arm_solutions(
    sols: &ArmSolutions,
    locked: Option<(usize, f64)>,
    geo: &ArmGeometry,
    sink: &mut dyn Sink,
) -> bool {
    for s in sols.as_slice() {
        let joints = with_locked(&s.joints, locked);
        let raw = Raw {
            joints,
            branch: Some(SolutionBranch::Arm4(s.branch)),
            singular: None,
            redundant: None,
            exact: geo.is_exact(),
        };
        if sink.push(raw) {
            return true;
        }
    }
    false
}

/// Whether the arm planes through `p` are the same at every held value of `geos`.
fn same_planes(geos: &[(Option<(usize, f64)>, ArmGeometry)], p: &V3) -> bool {
    let planes: Vec<Option<[V3; 2]>> = geos
        .iter()
        .map(|(_, g)| arm_planes(g, p).map(|a| [a[0].1, a[1].1]))
        .collect();
    planes.windows(2).all(|w| match (&w[0], &w[1]) {
        (Some(a), Some(b)) => (a[0] - b[0]).norm() < 1e-9 && (a[1] - b[1]).norm() < 1e-9,
        _ => false,
    })
}

/// Pitches `centre`, `centre + step`, `centre - step`, ... out to `half` on each side
/// (the last step cut to land on `half`).
fn pitch_sequence(centre: f64, half: f64, step: f64) -> Vec<Planar> {
    let steps = (half / step - 1e-9).ceil().max(0.0) as usize;
    let mut out = vec![Planar::Pitch(centre)];
    for k in 1..=steps {
        let d = (k as f64 * step).min(half);
        out.push(Planar::Pitch(centre + d));
        if d < std::f64::consts::PI {
            out.push(Planar::Pitch(centre - d));
        }
    }
    out
}

/// The in-plane approaches of an approach cone for the 4-DOF family, by increasing
/// deviation from the cone's axis. A pitch goal's cone is the pitches within the
/// half-angle in each branch's plane; an approach vector's is, per arm plane through the
/// target, the directions of that plane within the cone, every [`PITCH_STEP`] from the
/// one nearest the axis.
///
/// Also returns the least angle between the axis and an arm plane.
fn plane_scan(model: &Model, geo: &ArmGeometry, goal: &Goal) -> (Vec<Planar>, f64) {
    let Aim::Approach {
        axis,
        cone,
        elevation,
    } = goal.aim
    else {
        return (Vec::new(), 0.0);
    };
    if let Some((psi, _)) = elevation {
        return (
            pitch_sequence(psi, cone.min(std::f64::consts::PI), PITCH_STEP),
            0.0,
        );
    }
    let mut least = f64::INFINITY;
    let base = model.world_from_base().translation;
    let radial = outward(&base, &goal.position).unwrap_or(V3::x());
    let up = V3::z();
    let mut scored: Vec<(f64, V3)> = Vec::new();
    let planes: Vec<V3> = match arm_planes(geo, &goal.position) {
        Some(p) => {
            let (a, b) = (p[0].1, p[1].1);
            if a.cross(&b).norm() < 1e-12 {
                vec![a]
            } else {
                vec![a, b]
            }
        }
        // On the waist axis every vertical plane contains the target: the plane of the
        // axis's own horizontal direction.
        None => vec![
            up.cross(
                &V3::new(axis.x, axis.y, 0.0)
                    .try_normalize(1e-12)
                    .unwrap_or(radial),
            ),
        ],
    };
    for n in planes {
        let e = (radial - n * radial.dot(&n))
            .try_normalize(1e-12)
            .unwrap_or_else(|| n.cross(&up));
        let dev = axis.dot(&n).abs().clamp(0.0, 1.0).asin();
        least = least.min(dev);
        if dev > cone + 1e-12 {
            continue;
        }
        let half = (cone.cos() / dev.cos()).clamp(-1.0, 1.0).acos();
        let centre = axis.dot(&up).atan2(axis.dot(&e));
        for g in pitch_sequence(centre, half, PITCH_STEP) {
            if let Planar::Pitch(psi) = g {
                let d = e * psi.cos() + up * psi.sin();
                scored.push((super::goal::angle_between(&d, &axis), d));
            }
        }
    }
    // Stable: equal deviations keep the plane and side order.
    scored.sort_by(|a, b| a.0.total_cmp(&b.0));
    (
        scored
            .into_iter()
            .map(|(_, d)| Planar::Direction(d))
            .collect(),
        least,
    )
}
