//! Distinct configurations: joint vectors that put every body in the same place are one
//! configuration, listed once. A revolute joint at `q` and at `q + 2 pi k` is the same
//! configuration (on a joint whose range spans more than a turn both may be in range:
//! the copies differ only in cable wind-up); the copy nearest the start is listed, the
//! others on request.
use std::f64::consts::TAU;

use super::select::normalize_into_limits;
use crate::model::{JointKind, Model};

/// At most this many whole-turn copies of one configuration are listed; beyond it the
/// answer's note says how many were left out.
pub const MAX_TURN_COPIES: usize = 256;

/// The listed joint values of configuration `q`: every revolute joint turned by whole
/// turns to the value within its range nearest `from` (nearest the range when no turn
/// brings it inside); prismatic joints as they are.
pub(crate) fn representative(model: &Model, q: &[f64], from: &[f64]) -> Vec<f64> {
    model
        .joints()
        .iter()
        .zip(q.iter().zip(from))
        .map(|(j, (&v, &f))| match j.kind() {
            JointKind::Revolute => normalize_into_limits(v, j.limits(), f),
            JointKind::Prismatic => v,
        })
        .collect()
}

/// Whether `a` and `b` are the same configuration: every joint within `1e-9` (rad or m),
/// revolute joints modulo a whole turn.
pub(crate) fn same_configuration(model: &Model, a: &[f64], b: &[f64]) -> bool {
    model
        .joints()
        .iter()
        .zip(a.iter().zip(b))
        .all(|(j, (&x, &y))| match j.kind() {
            JointKind::Revolute => crate::kinematics::angles::wrap_angle(x - y).abs() < 1e-9,
            JointKind::Prismatic => (x - y).abs() < 1e-9,
        })
}

/// The other joint values of configuration `q` within the joint ranges (whole-turn
/// copies on joints whose range spans more than a turn), in odometer order, at most
/// [`MAX_TURN_COPIES`]; and how many there are in all (unlimited joints have infinitely
/// many and are left at their value).
pub(crate) fn turn_copies(model: &Model, q: &[f64]) -> (Vec<Vec<f64>>, usize) {
    let per_joint: Vec<Vec<f64>> = model
        .joints()
        .iter()
        .zip(q)
        .map(|(j, &v)| {
            let [lo, hi] = j.limits();
            if j.kind() != JointKind::Revolute
                || !(lo.is_finite() && hi.is_finite())
                || !j.within_limits(v)
            {
                return vec![v];
            }
            // Every v + 2 pi k within [lo, hi], v itself included.
            let first = v - ((v - lo) / TAU).floor() * TAU;
            let mut out = Vec::new();
            let mut x = first;
            while x <= hi + 1e-12 {
                let c = x.clamp(lo, hi);
                if (c - v).abs() < 1e-9 {
                    out.push(v);
                } else {
                    out.push(c);
                }
                x += TAU;
            }
            if out.is_empty() {
                out.push(v);
            }
            out
        })
        .collect();
    let total = per_joint
        .iter()
        .map(Vec::len)
        .try_fold(1usize, |acc, n| acc.checked_mul(n))
        .unwrap_or(usize::MAX);
    let n = per_joint.len();
    let mut idx = vec![0usize; n];
    let mut copies = Vec::new();
    loop {
        let joints: Vec<f64> = (0..n).map(|k| per_joint[k][idx[k]]).collect();
        if joints.iter().zip(q).any(|(a, b)| (a - b).abs() >= 1e-9) {
            if copies.len() == MAX_TURN_COPIES {
                break;
            }
            copies.push(joints);
        }
        let mut k = 0;
        while k < n {
            idx[k] += 1;
            if idx[k] < per_joint[k].len() {
                break;
            }
            idx[k] = 0;
            k += 1;
        }
        if k == n {
            break;
        }
    }
    (copies, total.saturating_sub(1))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn ur5_configuration_has_63_turn_copies_within_its_two_turn_ranges() {
        let model = crate::model::builtin_model("ur5").unwrap();
        let q = [0.3, -1.0, 2.0, -0.5, 1.2, 0.1];
        let (copies, total) = turn_copies(&model, &q);
        // +-2 pi ranges: two in-range values per joint, 2^6 - 1 others.
        assert_eq!((copies.len(), total), (63, 63));
        for c in &copies {
            assert!(same_configuration(&model, c, &q));
            assert!(
                c.iter()
                    .zip(model.joints())
                    .all(|(v, j)| j.within_limits(*v))
            );
        }
        let rep = representative(
            &model,
            &[0.3 + 2.0 * PI, -1.0, 2.0, -0.5, 1.2, 0.1 - 2.0 * PI],
            &[0.0; 6],
        );
        assert!(
            rep.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-12),
            "{rep:?}"
        );
    }
}
