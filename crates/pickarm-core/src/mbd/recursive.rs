//! The joint-coordinate (recursive) solver for open chains with every joint driven.
//!
//! When the mechanism is a tree grown from ground through fixed, revolute and
//! translational joints (marker i on the child, as in ADAMS), and every revolute and
//! translational joint carries a displacement motion, the motion fixes every joint
//! value, so nothing needs solving: positions, velocities and accelerations follow from
//! ground outward, and the joint forces from the tips inward (Newton-Euler, Luh, Walker
//! & Paul 1980), in O(parts) per step instead of a Newton iteration and an LU solve of
//! the Cartesian constraint equations. The Cartesian solver stays for closed loops,
//! velocity and acceleration motions, and free coordinates; both fill the same
//! [`MechanismData`] and `crosscheck`/the tests prove they agree.
//!
//! Outward, for a child `c` hung from parent `p` at joint origin `o` with world axis `z`
//! and joint value `q` (`d = r_c - o`, `e = o - r_p`):
//! revolute `w_c = w_p + q' z`, `alpha_c = alpha_p + q'' z + w_p x q' z`,
//! `v_c = v_p + w_p x e + w_c x d`, `a_c = a_p + alpha_p x e + w_p x (w_p x e) + alpha_c x d
//! + w_c x (w_c x d)`; translational `w_c = w_p`, `v_c = v_p + w_p x (r_c - r_p) + q' z`,
//! `a_c = a_p + alpha_p x (r_c - r_p) + w_p x (w_p x (r_c - r_p)) + 2 w_p x q' z + q'' z`.
//!
//! Inward, each part needs the wrench `F = m (a - g)`, `N = I alpha + w x I w` (about its
//! centre of mass); the joint above it transmits that plus its children's, moved to the
//! joint origin; the motion supplies the component along (about) the axis.
use nalgebra::{Matrix3, Vector3};

use super::data::MechanismData;
use super::element::{JointType, MotionType};
use super::error::MbdError;
use super::mechanism::Mechanism;
use super::tree::{Tree, TreeLink};
use crate::spatial::Pose;

type V3 = Vector3<f64>;

impl Tree {
    /// The tree of `mech`, or `None` when the recursive solver does not apply (a
    /// closed loop, a joint other than fixed / revolute / translational, a joint whose
    /// marker i is not on the child, an undriven or velocity / acceleration motion).
    pub(crate) fn of(mech: &Mechanism) -> Option<Self> {
        let np = mech.parts.len();
        let mut placed = vec![false; np];
        placed[0] = true;
        let mut used = vec![false; mech.joints.len()];
        let mut links = Vec::with_capacity(np - 1);
        let motion_of: Vec<Option<usize>> = (0..mech.joints.len())
            .map(|k| mech.motions.iter().position(|m| m.joint.0 == k))
            .collect();
        if mech
            .motions
            .iter()
            .any(|m| m.kind != MotionType::Displacement)
        {
            return None;
        }
        if mech
            .motions
            .iter()
            .enumerate()
            .any(|(k, m)| motion_of[m.joint.0] != Some(k))
        {
            return None; // two motions on one joint
        }
        loop {
            let mut grew = false;
            for (k, j) in mech.joints.iter().enumerate() {
                if used[k] {
                    continue;
                }
                let (pi, pj) = (mech.markers[j.i.0].part.0, mech.markers[j.j.0].part.0);
                match (placed[pi], placed[pj]) {
                    (false, true) => {}
                    (true, true) => return None,  // a loop
                    (true, false) => return None, // marker i on the parent side
                    (false, false) => continue,
                }
                let driven = motion_of[k];
                match j.kind {
                    JointType::Fixed if driven.is_none() => {}
                    JointType::Revolute | JointType::Translational if driven.is_some() => {}
                    _ => return None,
                }
                used[k] = true;
                placed[pi] = true;
                grew = true;
                links.push(TreeLink {
                    part: pi,
                    parent: pj,
                    joint: k,
                    kind: j.kind,
                    motion: driven,
                    parent_from_j: mech.markers[j.j.0].part_from_marker,
                    i_from_child: mech.markers[j.i.0].part_from_marker.inverse(),
                });
            }
            if !grew {
                break;
            }
        }
        (placed.iter().all(|&p| p) && used.iter().all(|&u| u)).then_some(Self { links })
    }
}

/// Positions, velocities, accelerations and forces at `time` by the tree (see the module
/// docs), into `data` as the Cartesian stages would leave it (level 3). Drive functions
/// failing at `time` are errors naming the motion.
// A math kernel kept whole: the outward pass (positions, velocities, accelerations,
// part by part from ground) and the inward pass (wrenches from the tips) share the
// per-link frames and axes computed in the first, and run at every step of a
// simulation; split into functions they would pass a dozen locals each.
pub(crate) fn solve_tree(
    mech: &Mechanism,
    tree: &Tree,
    data: &mut MechanismData,
    time: f64,
) -> Result<(), MbdError> {
    for (k, m) in mech.motions.iter().enumerate() {
        data.drive[k] = m
            .function
            .eval(time)
            .map_err(|message| MbdError::Function {
                motion: m.name.clone(),
                time,
                message,
            })?;
    }
    let g = mech.gravity;
    // Outward: kinematics.
    for l in &tree.links {
        let [q, qd, qdd] = l.motion.map_or([0.0; 3], |m| data.drive[m]);
        let (rp, rot_p) = (data.r[l.parent], data.rot[l.parent]);
        let (vp, wp, ap, alp) = (
            data.v[l.parent],
            data.w[l.parent],
            data.a[l.parent],
            data.alpha[l.parent],
        );
        let world_j = Pose::new(rot_p, rp).compose(&l.parent_from_j);
        let z = world_j.rotation.column(2).into_owned();
        let o = world_j.translation;
        let motion = match l.kind {
            JointType::Revolute => {
                let (s, c) = crate::spatial::sin_cos(q);
                Pose::new(
                    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0),
                    V3::zeros(),
                )
            }
            JointType::Translational => Pose::from_translation(V3::new(0.0, 0.0, q)),
            _ => Pose::IDENTITY,
        };
        let child = world_j.compose(&motion).compose(&l.i_from_child);
        let rc = child.translation;
        let (w, al, v, a) = match l.kind {
            JointType::Revolute => {
                let w = wp + z * qd;
                let al = alp + z * qdd + wp.cross(&(z * qd));
                let (e, d) = (o - rp, rc - o);
                let v = vp + wp.cross(&e) + w.cross(&d);
                let a = ap
                    + alp.cross(&e)
                    + wp.cross(&wp.cross(&e))
                    + al.cross(&d)
                    + w.cross(&w.cross(&d));
                (w, al, v, a)
            }
            JointType::Translational => {
                let e = rc - rp;
                let v = vp + wp.cross(&e) + z * qd;
                let a = ap
                    + alp.cross(&e)
                    + wp.cross(&wp.cross(&e))
                    + wp.cross(&(z * qd)) * 2.0
                    + z * qdd;
                (wp, alp, v, a)
            }
            _ => {
                let e = rc - rp;
                (
                    wp,
                    alp,
                    vp + wp.cross(&e),
                    ap + alp.cross(&e) + wp.cross(&wp.cross(&e)),
                )
            }
        };
        let p = l.part;
        data.r[p] = rc;
        data.rot[p] = child.rotation;
        data.v[p] = v;
        data.w[p] = w;
        data.a[p] = a;
        data.alpha[p] = al;
        if l.motion.is_some() {
            data.disp[l.joint] = q;
        }
        data.tree_axis[l.joint] = (z, o);
    }
    // Inward: the wrench each joint transmits to its child, about the joint origin.
    for w in data.tree_wrench.iter_mut() {
        *w = (V3::zeros(), V3::zeros());
    }
    for l in tree.links.iter().rev() {
        let p = l.part;
        let part = &mech.parts[p];
        let m = part.mass.unwrap_or(0.0);
        let inertia: Matrix3<f64> = data.rot[p] * part.inertia * data.rot[p].transpose();
        let w = data.w[p];
        let f_self = (data.a[p] - g) * m;
        let n_self = inertia * data.alpha[p] + w.cross(&(inertia * w));
        let (z, o) = data.tree_axis[l.joint];
        // Own inertia plus what the children's joints take (already about their origins).
        let (mut f, mut n) = (f_self, n_self + (data.r[p] - o).cross(&f_self));
        for c in tree.links.iter().filter(|c| c.parent == p) {
            let (fc, nc) = data.tree_wrench[c.joint];
            let (_, oc) = data.tree_axis[c.joint];
            f += fc;
            n += nc + (oc - o).cross(&fc);
        }
        data.tree_wrench[l.joint] = (f, n);
        if let Some(mo) = l.motion {
            data.tree_driver[mo] = match l.kind {
                JointType::Revolute => n.dot(&z),
                _ => f.dot(&z),
            };
        }
    }
    data.time = time;
    data.level = 3;
    data.tree_forces = true;
    data.quat_stale = true;
    Ok(())
}
