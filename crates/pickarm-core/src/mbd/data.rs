//! State and scratch of the multibody solver, and the `get_*` readers.
use nalgebra::{Matrix3, UnitQuaternion, Vector3};

use super::element::{JointId, JointType, MarkerId, MotionId, PartId};
use super::linalg::DenseLu;
use super::mechanism::Mechanism;
use crate::spatial::Pose;

type V3 = Vector3<f64>;

/// Options of the multibody solver. SI: residuals are in m (position equations) or
/// dimensionless / rad (orientation and angle equations).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverOptions {
    /// Newton-Raphson stops when every constraint residual is at most this. Default
    /// 1e-10 (ADAMS's default error is 1e-4).
    pub tolerance: f64,
    /// Most Newton iterations in one position solve (assembly gets four times as many).
    /// Default 25.
    pub max_iterations: usize,
    /// A constraint row whose component outside the span of the rows before it is less
    /// than this fraction of its norm is redundant. Default 1e-8.
    pub rank_tolerance: f64,
    /// An LU pivot below this fraction of the largest Jacobian entry means the
    /// mechanism locks up. Default 1e-12.
    pub singular_tolerance: f64,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            tolerance: 1e-10,
            max_iterations: 25,
            rank_tolerance: 1e-8,
            singular_tolerance: 1e-12,
        }
    }
}

/// State and preallocated scratch for one [`Mechanism`]: part positions (Euler
/// parameters for the orientations), velocities, accelerations, constraint residuals,
/// Jacobian, LU factors and Lagrange multipliers. Made once with
/// [`MechanismData::new`] at the declared positions; the solver stages
/// ([`assemble`](super::assemble), [`solve_position`](super::solve_position),
/// [`solve_velocity`](super::solve_velocity),
/// [`solve_acceleration`](super::solve_acceleration),
/// [`solve_forces`](super::solve_forces)) fill it without allocating.
#[derive(Debug, Clone)]
pub struct MechanismData {
    pub(crate) nc: usize,
    pub(crate) time: f64,
    /// 0: positions valid at `time`; 1: and velocities; 2: and accelerations; 3: and forces.
    pub(crate) level: u8,
    pub(crate) assembled: bool,
    pub(crate) r: Vec<V3>,
    pub(crate) quat: Vec<UnitQuaternion<f64>>,
    pub(crate) rot: Vec<Matrix3<f64>>,
    pub(crate) v: Vec<V3>,
    pub(crate) w: Vec<V3>,
    pub(crate) a: Vec<V3>,
    pub(crate) alpha: Vec<V3>,
    pub(crate) phi: Vec<f64>,
    pub(crate) jac: Vec<f64>,
    pub(crate) rows: Vec<usize>,
    pub(crate) redundant: Vec<usize>,
    pub(crate) square: Vec<f64>,
    pub(crate) lu: DenseLu,
    pub(crate) lu_valid: bool,
    pub(crate) rhs: Vec<f64>,
    pub(crate) lambda: Vec<f64>,
    pub(crate) drive: Vec<[f64; 3]>,
    pub(crate) base: Vec<(f64, f64, f64)>,
    pub(crate) disp: Vec<f64>,
    /// The state before the last position attempt (to retry in smaller steps).
    pub(crate) saved: Snapshot,
    /// Recursive solver: per joint, the world axis and origin, and the wrench it
    /// transmits to its child (force, moment about the origin); per motion, the
    /// driver force; and whether these (not the multipliers) hold the current forces.
    pub(crate) tree_axis: Vec<(V3, V3)>,
    pub(crate) tree_wrench: Vec<(V3, V3)>,
    pub(crate) tree_driver: Vec<f64>,
    pub(crate) tree_forces: bool,
    /// The recursive solver updated `rot` but not `quat` (see [`Self::sync_quaternions`]).
    pub(crate) quat_stale: bool,
}

/// The part of a [`MechanismData`] a position solve changes.
#[derive(Debug, Clone)]
pub(crate) struct Snapshot {
    time: f64,
    level: u8,
    r: Vec<V3>,
    quat: Vec<UnitQuaternion<f64>>,
    v: Vec<V3>,
    w: Vec<V3>,
    a: Vec<V3>,
    alpha: Vec<V3>,
    drive: Vec<[f64; 3]>,
    base: Vec<(f64, f64, f64)>,
    disp: Vec<f64>,
}

impl MechanismData {
    /// Saves the state into `saved` (no allocation).
    pub(crate) fn save(&mut self) {
        let s = &mut self.saved;
        s.time = self.time;
        s.level = self.level;
        s.r.copy_from_slice(&self.r);
        s.quat.copy_from_slice(&self.quat);
        s.v.copy_from_slice(&self.v);
        s.w.copy_from_slice(&self.w);
        s.a.copy_from_slice(&self.a);
        s.alpha.copy_from_slice(&self.alpha);
        s.drive.copy_from_slice(&self.drive);
        s.base.copy_from_slice(&self.base);
        s.disp.copy_from_slice(&self.disp);
    }

    /// Brings the orientation quaternions up to date with the rotation matrices (after
    /// the recursive solver, which only forms matrices).
    pub(crate) fn sync_quaternions(&mut self) {
        if self.quat_stale {
            for (q, r) in self.quat.iter_mut().zip(&self.rot).skip(1) {
                *q = UnitQuaternion::from_rotation_matrix(
                    &nalgebra::Rotation3::from_matrix_unchecked(*r),
                );
            }
            self.quat_stale = false;
        }
    }

    /// Restores the state saved by [`MechanismData::save`].
    pub(crate) fn restore(&mut self) {
        let s = &self.saved;
        self.time = s.time;
        self.level = s.level;
        self.r.copy_from_slice(&s.r);
        self.quat.copy_from_slice(&s.quat);
        for (rot, q) in self.rot.iter_mut().zip(&self.quat).skip(1) {
            *rot = *q.to_rotation_matrix().matrix();
        }
        self.v.copy_from_slice(&s.v);
        self.w.copy_from_slice(&s.w);
        self.a.copy_from_slice(&s.a);
        self.alpha.copy_from_slice(&s.alpha);
        self.drive.copy_from_slice(&s.drive);
        self.base.copy_from_slice(&s.base);
        self.disp.copy_from_slice(&s.disp);
    }

    /// Buffers sized for `mech`, parts at their declared positions, time 0.
    pub fn new(mech: &Mechanism) -> Self {
        let np = mech.parts.len();
        let nc = 6 * (np - 1);
        let m = mech.equations.len();
        let r: Vec<V3> = mech
            .parts
            .iter()
            .enumerate()
            .map(|(k, p)| if k == 0 { V3::zeros() } else { p.cm })
            .collect();
        Self {
            nc,
            time: 0.0,
            level: 0,
            assembled: false,
            r,
            quat: vec![UnitQuaternion::identity(); np],
            rot: vec![Matrix3::identity(); np],
            v: vec![V3::zeros(); np],
            w: vec![V3::zeros(); np],
            a: vec![V3::zeros(); np],
            alpha: vec![V3::zeros(); np],
            phi: vec![0.0; m],
            jac: vec![0.0; m * nc],
            rows: (0..m).collect(),
            redundant: Vec::new(),
            square: vec![0.0; nc * nc],
            lu: DenseLu::new(nc),
            lu_valid: false,
            rhs: vec![0.0; nc.max(m)],
            lambda: vec![0.0; m],
            drive: vec![[0.0; 3]; mech.motions.len()],
            base: vec![(0.0, 0.0, 0.0); mech.motions.len()],
            disp: vec![0.0; mech.joints.len()],
            tree_axis: vec![(V3::zeros(), V3::zeros()); mech.joints.len()],
            tree_wrench: vec![(V3::zeros(), V3::zeros()); mech.joints.len()],
            tree_driver: vec![0.0; mech.motions.len()],
            tree_forces: false,
            quat_stale: false,
            saved: Snapshot {
                time: 0.0,
                level: 0,
                r: vec![V3::zeros(); np],
                quat: vec![UnitQuaternion::identity(); np],
                v: vec![V3::zeros(); np],
                w: vec![V3::zeros(); np],
                a: vec![V3::zeros(); np],
                alpha: vec![V3::zeros(); np],
                drive: vec![[0.0; 3]; mech.motions.len()],
                base: vec![(0.0, 0.0, 0.0); mech.motions.len()],
                disp: vec![0.0; mech.joints.len()],
            },
        }
    }

    /// Time (s) of the state.
    pub fn time(&self) -> f64 {
        self.time
    }

    /// Number of coordinates (6 per moving part).
    pub fn coordinates(&self) -> usize {
        self.nc
    }

    /// Equations found redundant (and dropped) by the last assembly, as indices for
    /// [`Mechanism::equation_name`].
    pub fn redundant_equations(&self) -> &[usize] {
        &self.redundant
    }

    /// Degrees of freedom: coordinates minus independent equations (valid after
    /// [`assemble`](super::assemble)).
    pub fn dof(&self) -> usize {
        self.nc - self.rows.len()
    }
}

/// `world_from_part` (body frame at the centre of mass; see [`super::Part`]).
/// Needs a position solve first.
pub fn get_part_pose(data: &MechanismData, part: PartId) -> Pose {
    Pose::new(data.rot[part.0], data.r[part.0])
}

/// Velocity of the part's centre of mass and its angular velocity, world (m/s, rad/s).
/// Needs [`solve_velocity`](super::solve_velocity).
pub fn get_part_velocity(data: &MechanismData, part: PartId) -> (V3, V3) {
    (data.v[part.0], data.w[part.0])
}

/// `world_from_marker`. Needs a position solve.
pub fn get_marker_pose(mech: &Mechanism, data: &MechanismData, marker: MarkerId) -> Pose {
    let m = &mech.markers[marker.0];
    get_part_pose(data, m.part).compose(&m.part_from_marker)
}

/// World velocity of the marker's origin (m/s). Needs [`solve_velocity`](super::solve_velocity).
pub fn get_marker_velocity(mech: &Mechanism, data: &MechanismData, marker: MarkerId) -> V3 {
    let m = &mech.markers[marker.0];
    let p = m.part.0;
    let s = data.rot[p] * m.part_from_marker.translation;
    data.v[p] + data.w[p].cross(&s)
}

/// World acceleration of the marker's origin (m/s^2). Needs
/// [`solve_acceleration`](super::solve_acceleration).
pub fn get_marker_acceleration(mech: &Mechanism, data: &MechanismData, marker: MarkerId) -> V3 {
    let m = &mech.markers[marker.0];
    let p = m.part.0;
    let s = data.rot[p] * m.part_from_marker.translation;
    data.a[p] + data.alpha[p].cross(&s) + data.w[p].cross(&data.w[p].cross(&s))
}

/// The joint's scalar displacement (rad or m, continuous over turns), if it has a
/// freedom. Needs a position solve.
pub fn get_joint_displacement(
    mech: &Mechanism,
    data: &MechanismData,
    joint: JointId,
) -> Option<f64> {
    mech.joints[joint.0].freedom.map(|_| data.disp[joint.0])
}

/// The force (N) or torque (N m) that `motion` applies to the part of its joint's
/// marker i, along / about z_j, positive in the direction of positive displacement.
/// Needs [`solve_forces`](super::solve_forces).
pub fn get_driver_force(mech: &Mechanism, data: &MechanismData, motion: MotionId) -> f64 {
    if data.tree_forces {
        return data.tree_driver[motion.0];
    }
    let eq = mech.equations.len() - mech.motions.len() + motion.0;
    -data.lambda[eq]
}

/// The reaction of `joint` (motions excluded) on the part of marker i: force (N) and
/// torque about marker i's origin (N m), world components. Needs
/// [`solve_forces`](super::solve_forces).
pub fn get_joint_reaction(mech: &Mechanism, data: &MechanismData, joint: JointId) -> (V3, V3) {
    use super::equations::Source;
    if data.tree_forces {
        return tree_reaction(mech, data, joint.0);
    }
    let j = &mech.joints[joint.0];
    let (mi, mj) = (&mech.markers[j.i.0], &mech.markers[j.j.0]);
    // Take the generalised force on whichever side moves; Newton's third law for the other.
    let (part, sign) = if mi.part.0 != 0 {
        (mi.part.0, 1.0)
    } else {
        (mj.part.0, -1.0)
    };
    if part == 0 {
        return (V3::zeros(), V3::zeros());
    }
    let c = 6 * (part - 1);
    let (mut f, mut t) = (V3::zeros(), V3::zeros());
    for (k, eq) in mech.equations.iter().enumerate() {
        if eq.source != Source::Joint(joint) || data.lambda[k] == 0.0 {
            continue;
        }
        let row = &data.jac[k * data.nc..(k + 1) * data.nc];
        f -= V3::new(row[c], row[c + 1], row[c + 2]) * data.lambda[k];
        t -= V3::new(row[c + 3], row[c + 4], row[c + 5]) * data.lambda[k];
    }
    // `t` is about the part's centre of mass: move it to marker i's origin.
    let p_i = get_marker_pose(mech, data, j.i).translation;
    let t_i = t - (p_i - data.r[part]).cross(&f);
    (f * sign, t_i * sign)
}

/// The reaction (motion excluded) of joint `k` on its marker-i part about marker i's
/// origin, world: the transmitted wrench less the motion's share.
fn tree_reaction(mech: &Mechanism, data: &MechanismData, k: usize) -> (V3, V3) {
    let (f, n) = data.tree_wrench[k];
    let (z, o) = data.tree_axis[k];
    let j = &mech.joints[k];
    let (f, n) = match j.kind {
        JointType::Revolute if mech.motion_of(JointId(k)).is_some() => (f, n - z * n.dot(&z)),
        JointType::Translational if mech.motion_of(JointId(k)).is_some() => (f - z * f.dot(&z), n),
        _ => (f, n),
    };
    let pi = get_marker_pose(mech, data, j.i).translation;
    (f, n - (pi - o).cross(&f))
}
