//! The Paden-Kahan subproblems of rotations about known axes, the pieces every analytic
//! 6-DOF solution here is assembled from (after Paden 1985, Kahan; written as in
//! Elias & Wen, "IK-Geo: unified robot inverse kinematics using subproblem
//! decomposition", 2022). Axes `k`, `h` are unit vectors; `R(k, t)` is the rotation by
//! `t` about `k`. Each returns its angles without allocation; "no solution" is `None`
//! or an empty set, never a least-squares guess.
use nalgebra::Vector3;

use crate::spatial::atan2;

type V3 = Vector3<f64>;

/// Tolerance on the cosine-like quantities of subproblems 3 and 4: a value beyond 1 by
/// at most this counts as tangent (one double root) rather than no solution.
pub(crate) const TANGENT: f64 = 1e-12;

/// Below this, a vector's component perpendicular to an axis counts as zero: the angle
/// about that axis is then undetermined (a singular configuration).
pub(crate) const DEGENERATE: f64 = 1e-9;

/// `R(k, t) p` by Rodrigues' formula.
#[inline(always)]
pub(crate) fn rotate(k: &V3, t: f64, p: &V3) -> V3 {
    let (s, c) = crate::spatial::sin_cos(t);
    p * c + k.cross(p) * s + k * (k.dot(p) * (1.0 - c))
}

/// Up to two angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Angles {
    pub values: [f64; 2],
    pub len: usize,
}

impl Angles {
    const NONE: Angles = Angles {
        values: [0.0; 2],
        len: 0,
    };
    pub fn as_slice(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

/// Subproblem 1: the angle `t` with `R(k, t) p = q`, from the components of `p` and `q`
/// perpendicular to `k`. `None` when `p` has no such component (any angle would do).
#[inline]
pub(crate) fn sp1(k: &V3, p: &V3, q: &V3) -> Option<f64> {
    let pp = p - k * k.dot(p);
    let qp = q - k * k.dot(q);
    if pp.norm() < DEGENERATE || qp.norm() < DEGENERATE {
        return None;
    }
    Some(atan2(k.dot(&pp.cross(&qp)), pp.dot(&qp)))
}

/// Subproblem 3: the angles `t` with `|R(k, t) p - q| = d` (up to two).
#[inline]
pub(crate) fn sp3(k: &V3, p: &V3, q: &V3, d: f64) -> Angles {
    let (kp, kq) = (k.dot(p), k.dot(q));
    let pp = p - k * kp;
    let qp = q - k * kq;
    let (a, b) = (pp.norm(), qp.norm());
    if a < DEGENERATE || b < DEGENERATE {
        return Angles::NONE;
    }
    let dz = kp - kq;
    let c = (a * a + b * b + dz * dz - d * d) / (2.0 * a * b);
    let t0 = atan2(k.dot(&pp.cross(&qp)), pp.dot(&qp));
    cos_pair(t0, c)
}

/// Subproblem 4: the angles `t` with `h . R(k, t) p = d` (up to two).
#[inline]
pub(crate) fn sp4(h: &V3, k: &V3, p: &V3, d: f64) -> Angles {
    let kp = k.dot(p);
    let pp = p - k * kp;
    let a = h.dot(&pp);
    let b = h.dot(&k.cross(p));
    let r = a.hypot(b);
    if r < DEGENERATE {
        return Angles::NONE;
    }
    let c = (d - h.dot(k) * kp) / r;
    cos_pair(atan2(b, a), c)
}

/// The angles `t0 +- acos(c)`: two, one (tangent, |c| within [`TANGENT`] of 1) or none.
#[inline]
fn cos_pair(t0: f64, c: f64) -> Angles {
    if c.is_nan() || c.abs() > 1.0 + TANGENT {
        return Angles::NONE;
    }
    if c.abs() >= 1.0 - TANGENT {
        let t = if c > 0.0 {
            t0
        } else {
            t0 + std::f64::consts::PI
        };
        return Angles {
            values: [t, t],
            len: 1,
        };
    }
    let w = c.acos();
    Angles {
        values: [t0 + w, t0 - w],
        len: 2,
    }
}

/// Subproblem 2: the angle pairs `(t1, t2)` with `R(k1, t1) R(k2, t2) p = q` (up to
/// two), for non-parallel `k1`, `k2` and `|p| = |q|`.
pub(crate) fn sp2(k1: &V3, k2: &V3, p: &V3, q: &V3) -> ([(f64, f64); 2], usize) {
    // x = R(k2, t2) p = R(k1, -t1) q: on both circles. Write x = a k1 + b k2 + c k1 x k2.
    let k12 = k1.dot(k2);
    let denom = k12 * k12 - 1.0;
    let (k1q, k2p) = (k1.dot(q), k2.dot(p));
    let a = (k12 * k2p - k1q) / denom;
    let b = (k12 * k1q - k2p) / denom;
    let n = k1.cross(k2);
    let nn = n.norm_squared();
    let c2 = (p.norm_squared() - a * a - b * b - 2.0 * a * b * k12) / nn;
    if c2.is_nan() || c2 < -TANGENT * p.norm_squared().max(1e-300) / nn {
        return ([(0.0, 0.0); 2], 0);
    }
    let c = c2.max(0.0).sqrt();
    let mut out = [(0.0, 0.0); 2];
    let mut len = 0;
    let roots: &[f64] = if c * nn.sqrt() < DEGENERATE * p.norm().max(1.0) {
        &[0.0]
    } else {
        &[1.0, -1.0]
    };
    for &sign in roots {
        let x = k1 * a + k2 * b + n * (sign * c);
        let (Some(t2), Some(t1)) = (sp1(k2, p, &x), sp1(k1, &x, q)) else {
            continue;
        };
        out[len] = (t1, t2);
        len += 1;
    }
    (out, len)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    fn unit(rng: &mut SplitMix64) -> V3 {
        V3::new(
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        )
        .normalize()
    }

    fn close_angle(a: f64, b: f64) -> bool {
        crate::kinematics::wrap_angle(a - b).abs() < 1e-9
    }

    #[test]
    fn subproblems_recover_random_angles() {
        let mut rng = SplitMix64::new(1);
        for _ in 0..2000 {
            let (k, h, p) = (unit(&mut rng), unit(&mut rng), unit(&mut rng) * 0.7);
            let t = rng.uniform(-3.0, 3.0);
            let q = rotate(&k, t, &p);
            assert!(close_angle(sp1(&k, &p, &q).unwrap(), t));
            // SP3 with q2 arbitrary: the distance of R p from q2.
            let q2 = unit(&mut rng) * 0.5;
            let d = (q - q2).norm();
            let s3 = sp3(&k, &p, &q2, d);
            assert!(s3.as_slice().iter().any(|&x| close_angle(x, t)), "sp3");
            for &x in s3.as_slice() {
                assert!(((rotate(&k, x, &p) - q2).norm() - d).abs() < 1e-9);
            }
            let s4 = sp4(&h, &k, &p, h.dot(&q));
            assert!(s4.as_slice().iter().any(|&x| close_angle(x, t)), "sp4");
            let k2 = unit(&mut rng);
            let t2 = rng.uniform(-3.0, 3.0);
            let q = rotate(&k, t, &rotate(&k2, t2, &p));
            let (pairs, n) = sp2(&k, &k2, &p, &q);
            assert!(
                pairs[..n]
                    .iter()
                    .any(|&(a, b)| close_angle(a, t) && close_angle(b, t2)),
                "sp2"
            );
            for &(a, b) in &pairs[..n] {
                assert!((rotate(&k, a, &rotate(&k2, b, &p)) - q).norm() < 1e-9);
            }
        }
    }

    #[test]
    fn impossible_subproblems_have_no_solution() {
        let (k, p) = (V3::z(), V3::new(1.0, 0.0, 0.0));
        assert_eq!(sp3(&k, &p, &V3::zeros(), 5.0).len, 0);
        assert_eq!(sp4(&V3::x(), &k, &p, 2.0).len, 0);
        assert!(sp1(&k, &V3::z(), &V3::z()).is_none());
        // Tangent: one double root.
        assert_eq!(sp4(&V3::x(), &k, &p, 1.0).len, 1);
    }
}
