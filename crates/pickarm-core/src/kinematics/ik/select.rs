//! Joint-range normalisation, limit checks and the rules that pick one IK solution.
use std::f64::consts::TAU;

use crate::model::{JointKind, Model};

/// The representative of revolute angle `q` (mod 2 pi) that lies in `limits` and is
/// nearest to `reference`; when no 2 pi shift brings it into the range, the
/// representative nearest to the range.
#[inline]
pub fn normalize_into_limits(q: f64, limits: [f64; 2], reference: f64) -> f64 {
    let [lo, hi] = limits;
    // The representative nearest the reference; the common case is already in range.
    let base = super::super::angles::wrap_angle(q - reference) + reference;
    if base >= lo && base <= hi {
        return base;
    }
    if !base.is_finite() {
        return base;
    }
    // The first whole-turn shift toward the range; further shifts move away from the
    // reference, so this is the nearest in-range representative if any is.
    let (inside, beyond) = if base < lo {
        let c = base + ceil_nonneg((lo - base) / TAU) * TAU;
        (c, c - TAU)
    } else {
        let c = base - ceil_nonneg((base - hi) / TAU) * TAU;
        (c, c + TAU)
    };
    if inside >= lo && inside <= hi {
        return inside;
    }
    // No representative in range: the one closest to it.
    let excess = |c: f64| if c < lo { lo - c } else { c - hi };
    if excess(inside) <= excess(beyond) {
        inside
    } else {
        beyond
    }
}

/// `ceil(v)` for `0 <= v < 2^51` without a libm call (baseline x86-64 has no rounding
/// instruction): round to nearest by the `1.5 * 2^52` trick, then step up if below.
#[inline]
fn ceil_nonneg(v: f64) -> f64 {
    const TOINT: f64 = 1.5 / f64::EPSILON;
    let r = (v + TOINT) - TOINT;
    if r < v { r + 1.0 } else { r }
}

/// A joint outside its range.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct LimitViolation {
    /// Joint index (0-based).
    pub joint: usize,
    /// The joint value (rad or m).
    pub value: f64,
    /// Signed excess beyond the nearest limit (negative below the lower limit).
    pub excess: f64,
}

/// Every joint of `q` outside its range.
pub fn limit_violations(model: &Model, q: &[f64]) -> Vec<LimitViolation> {
    model
        .joints()
        .iter()
        .zip(q)
        .enumerate()
        .filter_map(|(joint, (j, &value))| {
            let excess = j.limit_excess(value);
            (excess != 0.0).then_some(LimitViolation {
                joint,
                value,
                excess,
            })
        })
        .collect()
}

/// Default weights for [`choose_nearest`]: the paper's rule "move small joints more,
/// large joints less". Joint i of n (from the base) weighs `n - i`: for the eggplant
/// arm 4, 3, 2, 1 (waist, shoulder, elbow, wrist).
pub fn default_joint_weights(model: &Model) -> Vec<f64> {
    let n = model.dof();
    (0..n).map(|i| (n - i) as f64).collect()
}

fn shifted_toward(model: &Model, q: &[f64], from: &[f64], out: &mut Vec<f64>) {
    out.clear();
    for ((j, &qi), &fi) in model.joints().iter().zip(q).zip(from) {
        out.push(match j.kind() {
            JointKind::Revolute => normalize_into_limits(qi, j.limits(), fi),
            JointKind::Prismatic => qi,
        });
    }
}

fn within(model: &Model, q: &[f64]) -> bool {
    model
        .joints()
        .iter()
        .zip(q)
        .all(|(j, &v)| j.within_limits(v))
}

/// Picks, among the candidates inside the joint limits, the one with the least weighted
/// joint travel `sum w_i |q_i - from_i|` from `from`. Revolute angles of every candidate
/// are first shifted by whole turns to the in-range representative nearest `from`
/// (the candidates are updated in place). Returns the index, or `None` when no
/// candidate is within the limits.
pub fn choose_nearest(
    model: &Model,
    candidates: &mut [Vec<f64>],
    from: &[f64],
    weights: &[f64],
) -> Option<usize> {
    let cost = |q: &[f64]| -> f64 {
        q.iter()
            .zip(from)
            .zip(weights)
            .map(|((a, b), w)| w * (a - b).abs())
            .sum()
    };
    pick(model, candidates, from, cost, |a, b| a < b)
}

/// Picks the candidate inside the limits that the arm reaches in the least time when
/// every joint moves at its speed limit and all joints start and stop together:
/// `max_i |q_i - from_i| / v_i`. Joints without a speed limit use `default_speed`
/// (rad/s or m/s). Ties (within 1e-12 s) go to the smaller total travel.
pub fn choose_shortest(
    model: &Model,
    candidates: &mut [Vec<f64>],
    from: &[f64],
    default_speed: f64,
) -> Option<usize> {
    let cost = |q: &[f64]| -> (f64, f64) {
        let time = model
            .joints()
            .iter()
            .zip(q.iter().zip(from))
            .map(|(j, (a, b))| (a - b).abs() / j.max_velocity().unwrap_or(default_speed))
            .fold(0.0, f64::max);
        let travel: f64 = q.iter().zip(from).map(|(a, b)| (a - b).abs()).sum();
        (time, travel)
    };
    let better = |a: &(f64, f64), b: &(f64, f64)| {
        if (a.0 - b.0).abs() > 1e-12 {
            a.0 < b.0
        } else {
            a.1 < b.1
        }
    };
    pick(model, candidates, from, cost, better)
}

fn pick<K>(
    model: &Model,
    candidates: &mut [Vec<f64>],
    from: &[f64],
    cost: impl Fn(&[f64]) -> K,
    better: impl Fn(&K, &K) -> bool,
) -> Option<usize> {
    let mut best: Option<(usize, K)> = None;
    let mut buf = Vec::with_capacity(model.dof());
    for (i, c) in candidates.iter_mut().enumerate() {
        shifted_toward(model, c, from, &mut buf);
        c.copy_from_slice(&buf);
        if !within(model, c) {
            continue;
        }
        let k = cost(c);
        if best.as_ref().is_none_or(|(_, b)| better(&k, b)) {
            best = Some((i, k));
        }
    }
    best.map(|(i, _)| i)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn normalisation_cases() {
        let deg = |x: f64| x.to_radians();
        // In range already.
        assert!((normalize_into_limits(deg(30.0), [-PI, PI], 0.0) - deg(30.0)).abs() < 1e-15);
        // 350 deg is -10 deg in a +-180 range.
        assert!((normalize_into_limits(deg(350.0), [-PI, PI], 0.0) + deg(10.0)).abs() < 1e-12);
        // A 0..360 range keeps 350 deg.
        assert!(
            (normalize_into_limits(deg(-10.0), [0.0, 2.0 * PI], 0.0) - deg(350.0)).abs() < 1e-12
        );
        // A +-360 range: the representative nearest the reference.
        assert!(
            (normalize_into_limits(deg(-10.0), [-2.0 * PI, 2.0 * PI], deg(300.0)) - deg(350.0))
                .abs()
                < 1e-12
        );
        assert!(
            (normalize_into_limits(deg(350.0), [-2.0 * PI, 2.0 * PI], deg(-300.0)) + deg(10.0))
                .abs()
                < 1e-12
        );
        // No shift reaches a +-90 range from 170 deg: stays the nearest (170 deg, 80 beyond).
        assert!(
            (normalize_into_limits(deg(170.0), [-PI / 2.0, PI / 2.0], 0.0) - deg(170.0)).abs()
                < 1e-12
        );
        // -190 deg in +-90: 170 deg is 80 beyond, -190 is 100 beyond: 170 deg.
        assert!(
            (normalize_into_limits(deg(-190.0), [-PI / 2.0, PI / 2.0], 0.0) - deg(170.0)).abs()
                < 1e-12
        );
        // Range far from zero: [400, 500] deg takes 60 deg + 360.
        assert!(
            (normalize_into_limits(deg(60.0), [deg(400.0), deg(500.0)], 0.0) - deg(420.0)).abs()
                < 1e-12
        );
    }
}
