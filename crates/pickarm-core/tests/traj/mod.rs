//! Trajectories (issue 11): single-DoF durations against closed forms, multi-DoF
//! durations and samples against Ruckig 0.19.4 (fixtures by
//! `tools/fixtures/ruckig_durations.py`), limits kept on 1 ms samples, vias, the
//! default limits, errors, and the trajectory driving a mechanism.
mod ruckig;
mod runs;

use std::f64::consts::PI;

use pickarm_core::mbd::{SimulationOptions, load_mechanism, simulate, with_trajectory};
use pickarm_core::model::{JointKind, builtin_model, load_model_str};
use pickarm_core::rng::SplitMix64;
use pickarm_core::traj::{
    MAX_SAMPLES, MotionLimits, TrajError, Trajectory, TrajectoryReport, motion_limits,
    plan_trajectory,
};

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs().max(1e-300)
}

fn one_dof(d: f64, v: f64, a: f64, j: f64) -> Trajectory {
    plan_trajectory(&[MotionLimits::new(v, a, j)], &[vec![0.3], vec![0.3 + d]]).unwrap()
}

// ---------------------------------------------------------------------------------
// (a) Single DoF, rest to rest over a distance d > 0 with limits v, a, j.
//
// The time-optimal jerk-limited profile is symmetric: an acceleration phase from rest
// to the peak velocity vp, a cruise at vp (only when vp = v), and the mirrored
// deceleration. The acceleration phase has jerk +j until the acceleration reaches its
// peak ap, holds ap (only when ap = a), then jerk -j back to zero acceleration. Its
// velocity curve is point-symmetric about its midpoint, so its mean velocity is vp / 2
// and it covers vp * T_acc / 2.
//
// * Reaches a and v (v >= a^2 / j, and d long enough): T_acc = a/j + (v - a^2/j)/a + a/j
//   = v/a + a/j. Accelerating and decelerating cover v * T_acc, the cruise takes
//   (d - v T_acc) / v, so T = 2 T_acc + d/v - T_acc = d/v + v/a + a/j.
//   Valid for d >= v (v/a + a/j).
// * Reaches v but not a (v < a^2 / j): the acceleration peaks at sqrt(v j) < a after
//   t1 = sqrt(v/j), T_acc = 2 sqrt(v/j), so T = d/v + 2 sqrt(v/j). Valid for
//   d >= 2 v sqrt(v/j).
// * Reaches a but not v (v >= a^2 / j, d < v (v/a + a/j)): no cruise, the peak velocity
//   vp < v solves d = vp T_acc(vp) = vp^2/a + vp a/j, so
//   vp = (a/2) (-a/j + sqrt(a^2/j^2 + 4 d/a)) and T = 2 (vp/a + a/j)
//   = a/j + sqrt(a^2/j^2 + 4 d/a). Valid while vp >= a^2/j, i.e. d >= 2 a^3 / j^2.
// * Reaches neither (short move): four jerk phases of equal length t1, peak acceleration
//   j t1 < a, peak velocity vp = j t1^2 < v, distance d = 2 vp t1 = 2 j t1^3, so
//   T = 4 t1 = 4 cbrt(d / (2 j)).

/// Checks every sample of `t` (steps of at most 1 ms) against `limits`: speed and
/// acceleration within the limits, jerk (finite differences of the acceleration, which
/// is continuous and piecewise linear, so a difference quotient is a mean jerk) within
/// the jerk limit, positions between each segment's end points; every joint that moves
/// in a segment starts and stops with the segment, at rest.
fn check_limits(t: &Trajectory, limits: &[MotionLimits]) {
    let samples = t.samples(1e-3).unwrap();
    let h = samples[1].time - samples[0].time;
    assert!(h <= 1e-3 + 1e-15);
    for w in samples.windows(2) {
        for (k, l) in limits.iter().enumerate() {
            let (s, n) = (&w[0], &w[1]);
            assert!(
                s.qd[k].abs() <= l.velocity * (1.0 + 1e-9),
                "t = {} joint {k} qd {}",
                s.time,
                s.qd[k]
            );
            assert!(
                s.qdd[k].abs() <= l.acceleration * (1.0 + 1e-9),
                "t = {} joint {k} qdd {}",
                s.time,
                s.qdd[k]
            );
            let jerk = (n.qdd[k] - s.qdd[k]) / (n.time - s.time);
            assert!(
                jerk.abs() <= l.jerk * (1.0 + 1e-6) + 1e-6,
                "t = {} joint {k} jerk {jerk}",
                s.time
            );
        }
    }
    for seg in t.segments() {
        let (t0, t1) = (seg.start_time(), seg.end_time());
        let (q0, qd0, qdd0) = t.sample(t0);
        let (q1, qd1, qdd1) = t.sample(t1 - 1e-13);
        assert_eq!(q0, seg.from());
        for k in 0..t.dof() {
            assert_eq!((qd0[k], qdd0[k]), (0.0, 0.0));
            assert!(
                (q1[k] - seg.to()[k]).abs() < 1e-9,
                "{} {}",
                q1[k],
                seg.to()[k]
            );
            assert!(
                qd1[k].abs() < 1e-9 && qdd1[k].abs() < 1e-9,
                "{} {}",
                qd1[k],
                qdd1[k]
            );
            // Together: a moving joint still moves 1 ms before the end and 1 ms after the
            // start.
            if seg.from()[k] != seg.to()[k] && seg.duration() > 3e-3 {
                let (_, a, _) = t.sample(t0 + 1e-3);
                let (_, b, _) = t.sample(t1 - 1e-3);
                assert!(a[k] != 0.0 && b[k] != 0.0, "joint {k}: {} {}", a[k], b[k]);
            }
            // Monotonic, inside the segment's end points.
            let (lo, hi) = (
                seg.from()[k].min(seg.to()[k]),
                seg.from()[k].max(seg.to()[k]),
            );
            for s in samples.iter().filter(|s| s.time >= t0 && s.time <= t1) {
                assert!(
                    s.q[k] >= lo - 1e-9 && s.q[k] <= hi + 1e-9,
                    "joint {k}: {} not in [{lo}, {hi}]",
                    s.q[k]
                );
            }
        }
    }
    let (q, qd, qdd) = t.sample(t.duration() + 1.0);
    let last = t.segments().last().unwrap();
    for k in 0..t.dof() {
        assert!((q[k] - last.to()[k]).abs() < 1e-9 && qd[k] == 0.0 && qdd[k] == 0.0);
    }
}
