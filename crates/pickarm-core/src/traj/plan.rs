//! Planning: one Ruckig rest-to-rest calculation per pair of consecutive waypoints.
use rsruckig::prelude::{
    InputParameter, Ruckig, RuckigResult, Synchronization, ThrowErrorHandler,
    Trajectory as RuckigTrajectory,
};

use super::error::TrajError;
use super::limits::MotionLimits;
use super::trajectory::{JointProfile, Segment, Trajectory};

/// `start`, `via k` or `goal`.
fn role(index: usize, count: usize) -> String {
    match index {
        0 => "start".into(),
        i if i + 1 == count => "goal".into(),
        i => format!("via {i}"),
    }
}

/// Checks the limits and the waypoints (counts, finite values, joint ranges).
/// Smallest velocity, acceleration or jerk limit a trajectory is planned with (SI).
pub const MIN_LIMIT: f64 = 1e-9;
/// Largest velocity, acceleration or jerk limit a trajectory is planned with (SI).
pub const MAX_LIMIT: f64 = 1e12;

fn check(limits: &[MotionLimits], waypoints: &[Vec<f64>]) -> Result<(), TrajError> {
    if limits.is_empty() {
        return Err(TrajError::NoJoints);
    }
    for (k, l) in limits.iter().enumerate() {
        for (which, value) in [
            ("velocity", l.velocity),
            ("acceleration", l.acceleration),
            ("jerk", l.jerk),
        ] {
            // Limits far beyond any arm's make Ruckig's arithmetic fail: refused here.
            if !(value.is_finite() && (MIN_LIMIT..=MAX_LIMIT).contains(&value)) {
                return Err(TrajError::InvalidLimit {
                    joint: l.label(k),
                    which,
                    value,
                });
            }
        }
    }
    if waypoints.len() < 2 {
        return Err(TrajError::TooFewWaypoints {
            count: waypoints.len(),
        });
    }
    let count = waypoints.len();
    for (w, q) in waypoints.iter().enumerate() {
        if q.len() != limits.len() {
            return Err(TrajError::WrongJointCount {
                waypoint: w,
                role: role(w, count),
                expected: limits.len(),
                got: q.len(),
            });
        }
        for (k, (&value, l)) in q.iter().zip(limits).enumerate() {
            if !value.is_finite() || value.abs() > crate::limits::MAX_ANGLE {
                return Err(TrajError::NonFinite {
                    waypoint: w,
                    role: role(w, count),
                    joint: l.label(k),
                    value,
                });
            }
            let [lower, upper] = l.range;
            if !(value >= lower && value <= upper) {
                return Err(TrajError::OutsideRange {
                    waypoint: w,
                    role: role(w, count),
                    joint: l.label(k),
                    index: k,
                    value,
                    lower,
                    upper,
                    unit: l.unit(),
                });
            }
        }
    }
    Ok(())
}

/// Ruckig's non-success results, in words.
fn result_message(result: &RuckigResult) -> String {
    match result {
        RuckigResult::ErrorInvalidInput => "invalid input".into(),
        RuckigResult::ErrorTrajectoryDuration => {
            "the trajectory would last longer than Ruckig's limit of 7600 s (raise the limits)"
                .into()
        }
        RuckigResult::ErrorPositionalLimits => "position limits exceeded".into(),
        RuckigResult::ErrorZeroLimits => "a zero limit conflicts with the motion".into(),
        RuckigResult::ErrorExecutionTimeCalculation => {
            "no time-optimal profile found (step 1)".into()
        }
        RuckigResult::ErrorSynchronizationCalculation => {
            "the joints could not be synchronised (step 2)".into()
        }
        other => format!("unexpected result {other:?}"),
    }
}

/// Plans a rest-to-rest, time-optimal, jerk-limited, time-synchronised trajectory
/// through `waypoints` (the first is the start, the last the goal, those between are
/// vias; each has one value per joint, rad or m), under `limits` (one per joint, see
/// [`motion_limits`](super::motion_limits)).
///
/// Each pair of consecutive waypoints is one [`Segment`], computed by Ruckig (the
/// rsruckig port, offline `calculate`, its default `Synchronization::Time`): every joint
/// starts at rest (zero velocity and acceleration), all joints arrive together, at
/// rest, in the least time the slowest of them needs under its velocity, acceleration
/// and jerk limits. **The arm stops at every via.** That keeps each segment exactly
/// time-optimal and checkable against Ruckig; passing through vias without stopping
/// would be faster but no longer optimal or reproducible. Rest-to-rest moves are
/// monotonic in every joint, so the whole trajectory stays inside the joint ranges when
/// the waypoints do. Any number of joints (Ruckig's dynamic-DoF mode).
///
/// Errors: no joints, fewer than two waypoints, a waypoint with the wrong number of
/// values, a non-finite value, a limit that is not a positive finite number, a waypoint
/// outside its joint's range (named, with the waypoint's index), or Ruckig's own
/// failure with its message. Never panics.
///
/// ```
/// use pickarm_core::traj::{MotionLimits, plan_trajectory};
/// let limits = vec![MotionLimits::new(1.0, 2.0, 8.0); 2];
/// let traj = plan_trajectory(&limits, &[vec![0.0, 0.0], vec![1.0, -0.5]]).unwrap();
/// // The first joint is the slower: it cruises at 1 rad/s, T = d/v + v/a + a/j.
/// assert!((traj.duration() - (1.0 / 1.0 + 0.5 + 0.25)).abs() < 1e-12);
/// let (q, qd, _) = traj.sample(traj.duration());
/// assert!((q[1] + 0.5).abs() < 1e-9 && qd[0].abs() < 1e-12);
/// ```
pub fn plan_trajectory(
    limits: &[MotionLimits],
    waypoints: &[Vec<f64>],
) -> Result<Trajectory, TrajError> {
    check(limits, waypoints)?;
    let n = limits.len();
    let mut otg = Ruckig::<0, ThrowErrorHandler>::new(Some(n), 0.0);
    let mut input = InputParameter::<0>::new(Some(n));
    input.synchronization = Synchronization::Time;
    for (k, l) in limits.iter().enumerate() {
        input.max_velocity[k] = l.velocity;
        input.max_acceleration[k] = l.acceleration;
        input.max_jerk[k] = l.jerk;
    }
    let mut out = RuckigTrajectory::<0>::new(Some(n));
    let mut segments = Vec::with_capacity(waypoints.len() - 1);
    let mut start = 0.0;
    for (s, pair) in waypoints.windows(2).enumerate() {
        let fail = |message: String| TrajError::Ruckig {
            segment: s,
            message,
        };
        for (k, (&from, &to)) in pair[0].iter().zip(&pair[1]).enumerate() {
            input.current_position[k] = from;
            input.current_velocity[k] = 0.0;
            input.current_acceleration[k] = 0.0;
            input.target_position[k] = to;
            input.target_velocity[k] = 0.0;
            input.target_acceleration[k] = 0.0;
        }
        match otg.calculate(&input, &mut out) {
            Ok(RuckigResult::Working | RuckigResult::Finished) => {}
            Ok(other) => return Err(fail(result_message(&other))),
            Err(e) => return Err(fail(e.to_string())),
        }
        let duration = out.get_duration();
        if !(duration.is_finite() && duration >= 0.0) {
            return Err(fail(format!("duration {duration} s")));
        }
        let section = &out.get_profiles()[0];
        let mut profiles = Vec::with_capacity(n);
        for k in 0..n {
            let p = &section[k];
            // From rest there is nothing to brake: a brake pre-phase would mean a
            // start state outside the limits, which rest never is.
            if p.brake.duration > 0.0 {
                return Err(fail(format!("unexpected brake phase for joint {}", k + 1)));
            }
            profiles.push(JointProfile {
                t_sum: p.t_sum,
                j: p.j,
                a: p.a,
                v: p.v,
                p: p.p,
            });
        }
        let independent = (0..n)
            .map(|k| out.get_independent_min_durations()[k])
            .collect();
        segments.push(Segment {
            from: pair[0].clone(),
            to: pair[1].clone(),
            duration,
            start,
            independent,
            profiles,
        });
        start += duration;
    }
    Ok(Trajectory {
        dof: n,
        segments,
        duration: start,
    })
}
