//! The Paden-Kahan subproblems of rotations about known axes, the pieces every analytic
//! 6-DOF solution here is assembled from (after Paden 1985, Kahan; written as in
//! Elias & Wen, "IK-Geo: unified robot inverse kinematics using subproblem
//! decomposition", 2022). Axes `k`, `h` are unit vectors; `R(k, t)` is the rotation by
//! `t` about `k`.
//!
//! Angles are carried as their cosine and sine ([`Turn`]): every solution is a ratio of
//! dot and cross products, so the solver chains rotations without a single `sin`,
//! `cos` or `acos`, and forms the angle (`atan2`) once per joint at the end. Each
//! subproblem returns its angles without allocation; "no solution" is `None` or an
//! empty set, never a least-squares guess.
use nalgebra::Vector3;

type V3 = Vector3<f64>;

/// Tolerance on the cosine-like quantities of subproblems 3 and 4: a value beyond 1 by
/// at most this counts as tangent (one double root) rather than no solution.
pub(crate) const TANGENT: f64 = 1e-12;

/// Below this, a vector's component perpendicular to an axis counts as zero: the angle
/// about that axis is then undetermined (a singular configuration).
pub(crate) const DEGENERATE: f64 = 1e-9;

/// An angle as `(cos, sin)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Turn {
    pub c: f64,
    pub s: f64,
}

impl Turn {
    pub const ZERO: Turn = Turn { c: 1.0, s: 0.0 };

    /// The angle itself (rad, in (-pi, pi]).
    #[inline(always)]
    pub fn radians(self) -> f64 {
        crate::spatial::atan2(self.s, self.c)
    }

    /// The angle of a point `(x, y)` (not both 0).
    #[inline(always)]
    pub fn of(x: f64, y: f64) -> Turn {
        let r = (x * x + y * y).sqrt();
        Turn { c: x / r, s: y / r }
    }

    /// `self + other`.
    #[inline(always)]
    pub fn plus(self, o: Turn) -> Turn {
        Turn {
            c: self.c * o.c - self.s * o.s,
            s: self.s * o.c + self.c * o.s,
        }
    }

    /// `-self`.
    #[inline(always)]
    pub fn neg(self) -> Turn {
        Turn {
            c: self.c,
            s: -self.s,
        }
    }
}

/// `R(k, t) p` by Rodrigues' formula.
#[inline(always)]
pub(crate) fn rotate(k: &V3, t: Turn, p: &V3) -> V3 {
    p * t.c + k.cross(p) * t.s + k * (k.dot(p) * (1.0 - t.c))
}

/// Up to two angles.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Turns {
    pub values: [Turn; 2],
    pub len: usize,
}

impl Turns {
    const NONE: Turns = Turns {
        values: [Turn::ZERO; 2],
        len: 0,
    };
    pub fn as_slice(&self) -> &[Turn] {
        &self.values[..self.len]
    }
}

/// Subproblem 1: the angle `t` with `R(k, t) p = q`, from the components of `p` and `q`
/// perpendicular to `k`. `None` when `p` has no such component (any angle would do).
#[inline]
pub(crate) fn sp1(k: &V3, p: &V3, q: &V3) -> Option<Turn> {
    let pp = p - k * k.dot(p);
    let qp = q - k * k.dot(q);
    if pp.norm_squared() < DEGENERATE * DEGENERATE || qp.norm_squared() < DEGENERATE * DEGENERATE {
        return None;
    }
    Some(Turn::of(pp.dot(&qp), k.dot(&pp.cross(&qp))))
}

/// Subproblem 3: the angles `t` with `|R(k, t) p - q| = d` (up to two).
#[inline]
pub(crate) fn sp3(k: &V3, p: &V3, q: &V3, d: f64) -> Turns {
    let (kp, kq) = (k.dot(p), k.dot(q));
    let pp = p - k * kp;
    let qp = q - k * kq;
    let (a2, b2) = (pp.norm_squared(), qp.norm_squared());
    if a2 < DEGENERATE * DEGENERATE || b2 < DEGENERATE * DEGENERATE {
        return Turns::NONE;
    }
    let ab = (a2 * b2).sqrt();
    let dz = kp - kq;
    let c = (a2 + b2 + dz * dz - d * d) / (2.0 * ab);
    let t0 = Turn {
        c: pp.dot(&qp) / ab,
        s: k.dot(&pp.cross(&qp)) / ab,
    };
    cos_pair(t0, c)
}

/// Subproblem 4: the angles `t` with `h . R(k, t) p = d` (up to two).
#[inline]
pub(crate) fn sp4(h: &V3, k: &V3, p: &V3, d: f64) -> Turns {
    let kp = k.dot(p);
    let pp = p - k * kp;
    let a = h.dot(&pp);
    let b = h.dot(&k.cross(p));
    let r2 = a * a + b * b;
    if r2 < DEGENERATE * DEGENERATE {
        return Turns::NONE;
    }
    let r = r2.sqrt();
    let c = (d - h.dot(k) * kp) / r;
    cos_pair(Turn { c: a / r, s: b / r }, c)
}

/// The angles `t0 +- acos(c)`: two, one (tangent, |c| within [`TANGENT`] of 1) or none,
/// without `acos`: `cos(t0 +- w) = cos t0 c -+ sin t0 sin w`, `sin w = sqrt(1 - c^2)`.
#[inline]
fn cos_pair(t0: Turn, c: f64) -> Turns {
    if c.is_nan() || c.abs() > 1.0 + TANGENT {
        return Turns::NONE;
    }
    if c.abs() >= 1.0 - TANGENT {
        let t = if c > 0.0 {
            t0
        } else {
            Turn { c: -t0.c, s: -t0.s }
        };
        return Turns {
            values: [t, t],
            len: 1,
        };
    }
    let w = Turn {
        c,
        s: (1.0 - c * c).sqrt(),
    };
    Turns {
        values: [t0.plus(w), t0.plus(w.neg())],
        len: 2,
    }
}

/// Subproblem 2: the angle pairs `(t1, t2)` with `R(k1, t1) R(k2, t2) p = q` (up to
/// two), for non-parallel `k1`, `k2` and `|p| = |q|`.
pub(crate) fn sp2(k1: &V3, k2: &V3, p: &V3, q: &V3) -> ([(Turn, Turn); 2], usize) {
    // x = R(k2, t2) p = R(k1, -t1) q: on both circles. Write x = a k1 + b k2 + c k1 x k2.
    let k12 = k1.dot(k2);
    let denom = k12 * k12 - 1.0;
    let (k1q, k2p) = (k1.dot(q), k2.dot(p));
    let a = (k12 * k2p - k1q) / denom;
    let b = (k12 * k1q - k2p) / denom;
    let n = k1.cross(k2);
    let nn = n.norm_squared();
    let c2 = (p.norm_squared() - a * a - b * b - 2.0 * a * b * k12) / nn;
    let mut out = [(Turn::ZERO, Turn::ZERO); 2];
    if c2.is_nan() || c2 < -TANGENT * p.norm_squared().max(1e-300) / nn {
        return (out, 0);
    }
    let c = c2.max(0.0).sqrt();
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

    fn close_angle(a: Turn, b: f64) -> bool {
        crate::kinematics::angles::wrap_angle(a.radians() - b).abs() < 1e-9
    }

    fn turn(t: f64) -> Turn {
        Turn {
            c: t.cos(),
            s: t.sin(),
        }
    }

    #[test]
    fn subproblems_recover_random_angles() {
        let mut rng = SplitMix64::new(1);
        for _ in 0..2000 {
            let (k, h, p) = (unit(&mut rng), unit(&mut rng), unit(&mut rng) * 0.7);
            let t = rng.uniform(-3.0, 3.0);
            let q = rotate(&k, turn(t), &p);
            assert!(close_angle(sp1(&k, &p, &q).unwrap(), t));
            // SP3 with q2 arbitrary: the distance of R p from q2.
            let q2 = unit(&mut rng) * 0.5;
            let d = (q - q2).norm();
            let s3 = sp3(&k, &p, &q2, d);
            assert!(s3.as_slice().iter().any(|&x| close_angle(x, t)), "sp3");
            for &x in s3.as_slice() {
                assert!(((rotate(&k, x, &p) - q2).norm() - d).abs() < 1e-9);
                assert!((x.c * x.c + x.s * x.s - 1.0).abs() < 1e-14);
            }
            let s4 = sp4(&h, &k, &p, h.dot(&q));
            assert!(s4.as_slice().iter().any(|&x| close_angle(x, t)), "sp4");
            let k2 = unit(&mut rng);
            let t2 = rng.uniform(-3.0, 3.0);
            let q = rotate(&k, turn(t), &rotate(&k2, turn(t2), &p));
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
        // Tangent: one double root; on the far side, the half turn.
        let t = sp4(&V3::x(), &k, &p, 1.0);
        assert_eq!(t.len, 1);
        assert!(close_angle(t.values[0], 0.0));
        let t = sp4(&V3::x(), &k, &p, -1.0);
        assert_eq!(t.len, 1);
        assert!(close_angle(t.values[0], std::f64::consts::PI));
    }
}
