//! Trajectories (issue 11): single-DoF durations against closed forms, multi-DoF
//! durations and samples against Ruckig 0.19.4 (fixtures by
//! `tools/fixtures/ruckig_durations.py`), limits kept on 1 ms samples, vias, the
//! default limits, errors, and the trajectory driving a mechanism.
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

#[test]
fn single_dof_reaching_velocity_and_acceleration() {
    let (d, v, a, j) = (3.0, 1.0, 2.0, 10.0);
    assert!(v >= a * a / j && d >= v * (v / a + a / j));
    let t = one_dof(d, v, a, j);
    let expected = d / v + v / a + a / j;
    assert!(
        rel(t.duration(), expected) < 1e-12,
        "{} {expected}",
        t.duration()
    );
    // Both limits are reached, neither is exceeded.
    let samples = t.samples(1e-4).unwrap();
    let vmax = samples.iter().map(|s| s.qd[0].abs()).fold(0.0, f64::max);
    let amax = samples.iter().map(|s| s.qdd[0].abs()).fold(0.0, f64::max);
    assert!(
        (vmax - v).abs() < 1e-12 && (amax - a).abs() < 1e-12,
        "{vmax} {amax}"
    );
    // The same backwards.
    let back = one_dof(-d, v, a, j);
    assert!(rel(back.duration(), expected) < 1e-12);
}

#[test]
fn single_dof_reaching_velocity_only() {
    let (d, v, a, j): (f64, f64, f64, f64) = (2.0, 0.5, 4.0, 10.0);
    assert!(v < a * a / j && d >= 2.0 * v * (v / j).sqrt());
    let t = one_dof(d, v, a, j);
    let expected = d / v + 2.0 * (v / j).sqrt();
    assert!(
        rel(t.duration(), expected) < 1e-12,
        "{} {expected}",
        t.duration()
    );
    let amax = t
        .samples(1e-4)
        .unwrap()
        .iter()
        .map(|s| s.qdd[0].abs())
        .fold(0.0, f64::max);
    // The peak is a corner of the acceleration curve: the 0.1 ms samples miss it by at
    // most j * 0.1 ms.
    let peak = (v * j).sqrt();
    assert!(amax <= peak + 1e-12 && amax > peak - j * 1e-4, "{amax}");
}

#[test]
fn single_dof_reaching_acceleration_only() {
    let (d, v, a, j): (f64, f64, f64, f64) = (1.5, 2.0, 1.0, 5.0);
    assert!(v >= a * a / j && d < v * (v / a + a / j) && d >= 2.0 * a.powi(3) / (j * j));
    let t = one_dof(d, v, a, j);
    let expected = a / j + ((a / j).powi(2) + 4.0 * d / a).sqrt();
    assert!(
        rel(t.duration(), expected) < 1e-12,
        "{} {expected}",
        t.duration()
    );
    let vp = a / 2.0 * (-a / j + ((a / j).powi(2) + 4.0 * d / a).sqrt());
    let (_, qd, _) = t.sample(t.duration() / 2.0);
    assert!((qd[0] - vp).abs() < 1e-12, "{} {vp}", qd[0]);
    let back = one_dof(-d, v, a, j);
    assert!(rel(back.duration(), expected) < 1e-12);
}

#[test]
fn single_dof_short_move_reaching_neither() {
    let (d, v, a, j): (f64, f64, f64, f64) = (0.05, 1.0, 2.0, 10.0);
    let t1 = (d / (2.0 * j)).cbrt();
    assert!(j * t1 < a && j * t1 * t1 < v);
    let t = one_dof(d, v, a, j);
    let expected = 4.0 * t1;
    assert!(
        rel(t.duration(), expected) < 1e-12,
        "{} {expected}",
        t.duration()
    );
    let (_, qd, _) = t.sample(t.duration() / 2.0);
    assert!((qd[0] - j * t1 * t1).abs() < 1e-12);
}

// ---------------------------------------------------------------------------------
// (b) Ruckig's fixtures.

struct Case {
    start: Vec<f64>,
    target: Vec<f64>,
    limits: Vec<MotionLimits>,
    duration: f64,
    independent: Vec<f64>,
    samples: Option<Vec<serde_json::Value>>,
}

fn fixture_cases() -> Vec<Case> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/fixtures/ruckig_durations.json");
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let nums = |x: &serde_json::Value| -> Vec<f64> {
        x.as_array()
            .unwrap()
            .iter()
            .map(|y| y.as_f64().unwrap())
            .collect()
    };
    v["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            let (vm, am, jm) = (
                nums(&c["max_velocity"]),
                nums(&c["max_acceleration"]),
                nums(&c["max_jerk"]),
            );
            Case {
                start: nums(&c["start"]),
                target: nums(&c["target"]),
                limits: (0..vm.len())
                    .map(|k| MotionLimits::new(vm[k], am[k], jm[k]))
                    .collect(),
                duration: c["duration"].as_f64().unwrap(),
                independent: nums(&c["independent_min_durations"]),
                samples: c["samples"].as_array().cloned(),
            }
        })
        .collect()
}

#[test]
fn durations_match_ruckig_fixtures() {
    let cases = fixture_cases();
    assert_eq!(cases.len(), 80);
    let mut worst = (0.0f64, 0usize);
    for (i, c) in cases.iter().enumerate() {
        let t = plan_trajectory(&c.limits, &[c.start.clone(), c.target.clone()]).unwrap();
        let e = rel(t.duration(), c.duration);
        if e > worst.0 {
            worst = (e, i);
        }
        assert!(
            e < 1e-9,
            "case {i}: {} vs Ruckig {}",
            t.duration(),
            c.duration
        );
        let seg = &t.segments()[0];
        for (k, (&mine, &theirs)) in seg
            .independent_durations()
            .iter()
            .zip(&c.independent)
            .enumerate()
        {
            assert!(
                rel(mine, theirs) < 1e-9,
                "case {i} joint {k}: {mine} vs {theirs}"
            );
        }
    }
    eprintln!(
        "largest relative duration difference from Ruckig 0.19.4: {:.2e} (case {})",
        worst.0, worst.1
    );
}

#[test]
fn sampled_trajectories_match_ruckig_fixtures() {
    let cases = fixture_cases();
    let sampled: Vec<&Case> = cases.iter().filter(|c| c.samples.is_some()).collect();
    assert_eq!(sampled.len(), 5);
    let mut worst = 0.0f64;
    for (i, c) in sampled.iter().enumerate() {
        let t = plan_trajectory(&c.limits, &[c.start.clone(), c.target.clone()]).unwrap();
        for s in c.samples.as_ref().unwrap() {
            let time = s["time"].as_f64().unwrap();
            let (q, qd, qdd) = t.sample(time);
            for (key, mine) in [("q", &q), ("qd", &qd), ("qdd", &qdd)] {
                for (k, want) in s[key].as_array().unwrap().iter().enumerate() {
                    let want = want.as_f64().unwrap();
                    let err = (mine[k] - want).abs();
                    worst = worst.max(err);
                    assert!(
                        err < 1e-9 * (1.0 + want.abs()),
                        "sampled case {i}, t = {time}, {key}[{k}]: {} vs Ruckig {want}",
                        mine[k]
                    );
                }
            }
        }
    }
    eprintln!("largest sample difference from Ruckig 0.19.4: {worst:.2e}");
}

// ---------------------------------------------------------------------------------
// (c) Limits on 1 ms samples, start and end at rest together.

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

#[test]
fn limits_hold_on_fixture_cases() {
    for c in fixture_cases()
        .iter()
        .filter(|c| c.start.len() > 1)
        .take(12)
    {
        let t = plan_trajectory(&c.limits, &[c.start.clone(), c.target.clone()]).unwrap();
        check_limits(&t, &c.limits);
    }
}

#[test]
fn every_joint_count_from_1_to_8_with_vias() {
    let mut rng = SplitMix64::new(11);
    for n in 1..=8 {
        let limits: Vec<MotionLimits> = (0..n)
            .map(|_| {
                MotionLimits::new(
                    rng.uniform(0.3, 2.0),
                    rng.uniform(1.0, 8.0),
                    rng.uniform(5.0, 60.0),
                )
            })
            .collect();
        let mut waypoints: Vec<Vec<f64>> = (0..4)
            .map(|_| (0..n).map(|_| rng.uniform(-1.5, 1.5)).collect())
            .collect();
        // One joint that stays put in one segment.
        waypoints[2][0] = waypoints[1][0];
        let t = plan_trajectory(&limits, &waypoints).unwrap();
        assert_eq!((t.dof(), t.segments().len()), (n, 3));
        let sum: f64 = t.segments().iter().map(|s| s.duration()).sum();
        assert!((t.duration() - sum).abs() < 1e-12);
        // Each segment is the one Ruckig plans alone.
        for (s, seg) in t.segments().iter().enumerate() {
            let alone = plan_trajectory(&limits, &waypoints[s..s + 2]).unwrap();
            assert_eq!(alone.duration(), seg.duration());
            let limiting = seg.limiting_joint();
            assert_eq!(seg.independent_durations()[limiting], seg.duration());
        }
        check_limits(&t, &limits);
    }
}

#[test]
fn time_scaled_limits_stretch_the_same_motion() {
    let limits: Vec<MotionLimits> = vec![
        MotionLimits::new(1.0, 3.0, 20.0),
        MotionLimits::new(0.5, 1.0, 4.0),
    ];
    let w = [vec![0.0, 0.2], vec![1.2, -0.4]];
    let fast = plan_trajectory(&limits, &w).unwrap();
    let half: Vec<MotionLimits> = limits.iter().map(|l| l.time_scaled(0.5)).collect();
    let slow = plan_trajectory(&half, &w).unwrap();
    assert!(rel(slow.duration(), 2.0 * fast.duration()) < 1e-12);
    for k in 0..=10 {
        let t = fast.duration() * k as f64 / 10.0;
        let (a, _, _) = fast.sample(t);
        let (b, _, _) = slow.sample(2.0 * t);
        for i in 0..2 {
            assert!((a[i] - b[i]).abs() < 1e-9, "{a:?} {b:?}");
        }
    }
    let l = limits[0].scaled(2.0);
    assert_eq!((l.velocity, l.acceleration, l.jerk), (2.0, 6.0, 40.0));
    let l = limits[0]
        .with_velocity(0.1)
        .with_acceleration(0.2)
        .with_jerk(0.3);
    assert_eq!((l.velocity, l.acceleration, l.jerk), (0.1, 0.2, 0.3));
    // Lower limits never make a move faster.
    let slower = plan_trajectory(&[limits[0].with_jerk(5.0), limits[1].clone()], &w).unwrap();
    assert!(slower.duration() >= fast.duration());
}

// ---------------------------------------------------------------------------------
// (d) Vias.

#[test]
fn trajectory_stops_at_every_via_on_a_segment_boundary() {
    let model = builtin_model("eggplant").unwrap();
    let limits = motion_limits(&model);
    let waypoints = vec![
        vec![0.0, 0.0, 0.0, 0.0],
        vec![0.8, 0.4, -0.6, 0.3],
        vec![-0.5, 0.9, -1.2, -0.4],
        vec![0.1, -0.2, 0.3, 0.0],
    ];
    let t = plan_trajectory(&limits, &waypoints).unwrap();
    assert_eq!(t.segments().len(), 3);
    let mut time = 0.0;
    for (s, seg) in t.segments().iter().enumerate() {
        assert_eq!(seg.from(), &waypoints[s][..]);
        assert_eq!(seg.to(), &waypoints[s + 1][..]);
        assert_eq!(seg.start_time(), time);
        let (q, qd, qdd) = t.sample(time);
        assert_eq!(q, waypoints[s]);
        assert!(qd.iter().chain(&qdd).all(|x| *x == 0.0));
        time += seg.duration();
    }
    assert_eq!(t.duration(), time);
    // Just before each boundary the arm arrives at the via.
    for seg in &t.segments()[..2] {
        let (q, qd, _) = t.sample(seg.end_time() - 1e-12);
        for k in 0..4 {
            assert!((q[k] - seg.to()[k]).abs() < 1e-9 && qd[k].abs() < 1e-9);
        }
    }
    check_limits(&t, &limits);
    // The allocation-free sampler gives the same numbers.
    let (mut q, mut qd, mut qdd) = ([0.0; 4], [0.0; 4], [0.0; 4]);
    for k in 0..50 {
        let time = t.duration() * k as f64 / 49.0;
        t.sample_into(time, &mut q, &mut qd, &mut qdd).unwrap();
        assert_eq!(t.sample(time), (q.to_vec(), qd.to_vec(), qdd.to_vec()));
        for j in 0..4 {
            assert_eq!(t.sample_joint(time, j), Some([q[j], qd[j], qdd[j]]));
        }
    }
    assert_eq!(t.sample_joint(0.0, 4), None);
}

#[test]
fn report_json_shape_and_grid() {
    let limits = vec![MotionLimits::new(1.0, 2.0, 8.0); 2];
    let t = plan_trajectory(&limits, &[vec![0.0, 0.0], vec![0.5, 0.1], vec![0.0, 0.0]]).unwrap();
    let dt = 0.01;
    let report = TrajectoryReport::new(&t, dt).unwrap();
    let steps = t.sample_steps(dt).unwrap();
    assert_eq!(steps, (t.duration() / dt).ceil() as usize);
    let v = serde_json::to_value(&report).unwrap();
    let keys = |x: &serde_json::Value| {
        let mut k: Vec<String> = x.as_object().unwrap().keys().cloned().collect();
        k.sort();
        k
    };
    assert_eq!(keys(&v), ["duration", "samples", "segments"]);
    assert_eq!(keys(&v["segments"][0]), ["duration", "from", "to"]);
    assert_eq!(keys(&v["samples"][0]), ["q", "qd", "qdd", "time"]);
    assert_eq!(v["segments"].as_array().unwrap().len(), 2);
    let samples = v["samples"].as_array().unwrap();
    assert_eq!(samples.len(), steps + 1);
    assert_eq!(samples[0]["time"], 0.0);
    assert_eq!(samples[steps]["time"].as_f64().unwrap(), t.duration());
    assert_eq!(v["duration"].as_f64().unwrap(), t.duration());
    // Grid edge cases: an exact multiple is not rounded up, a zero-length move has one sample.
    let one = one_dof(3.0, 1.0, 2.0, 10.0); // 3.7 s
    assert_eq!(one.sample_steps(0.1).unwrap(), 37);
    // A subnormal step overflows duration / dt: too many samples, not one step.
    for dt in [1e-309, 5e-324, 1e-300] {
        assert!(
            matches!(
                one.sample_steps(dt),
                Err(pickarm_core::traj::TrajError::TooManySamples { .. })
            ),
            "dt {dt:e}: {:?}",
            one.sample_steps(dt)
        );
    }
    let still = plan_trajectory(&limits, &[vec![0.2, 0.2], vec![0.2, 0.2]]).unwrap();
    assert_eq!(still.duration(), 0.0);
    assert_eq!(still.samples(0.01).unwrap().len(), 1);
}

#[test]
fn trajectory_is_plain_shareable_data() {
    fn send_sync<T: Send + Sync>() {}
    send_sync::<Trajectory>();
    send_sync::<MotionLimits>();
}

// ---------------------------------------------------------------------------------
// Default limits.

#[test]
fn default_limits_fill_in_what_the_model_omits() {
    let model = load_model_str(
        r#"
name = "limits"
[units]
length = "mm"
angle = "deg"
[[robot.links]]
name = "none"
[[robot.links]]
name = "v_only"
max_velocity = 90
[[robot.links]]
name = "all"
max_velocity = 90
max_acceleration = 180
max_jerk = 720
limits = [-45, 45]
[[robot.links]]
name = "slide"
type = "prismatic"
limits = [0, 500]
[[robot.links]]
name = "slide_va"
type = "prismatic"
max_velocity = 100
max_acceleration = 300
"#,
        "limits.toml",
    )
    .unwrap();
    let l = motion_limits(&model);
    let close = |l: &MotionLimits, v: f64, a: f64, j: f64| {
        rel(l.velocity, v) < 1e-12 && rel(l.acceleration, a) < 1e-12 && rel(l.jerk, j) < 1e-12
    };
    assert!(close(&l[0], PI / 2.0, 2.0 * PI, 8.0 * PI), "{:?}", l[0]);
    assert!(close(&l[1], PI / 2.0, 2.0 * PI, 8.0 * PI), "{:?}", l[1]);
    assert!(close(&l[2], PI / 2.0, PI, 4.0 * PI), "{:?}", l[2]);
    assert!(close(&l[3], 0.5, 2.0, 8.0), "{:?}", l[3]);
    assert!(close(&l[4], 0.1, 0.3, 1.2), "{:?}", l[4]);
    assert_eq!(l[2].name, "all");
    assert_eq!(l[3].kind, JointKind::Prismatic);
    assert!(rel(l[2].range[1], PI / 4.0) < 1e-12 && rel(l[3].range[1], 0.5) < 1e-12);
    assert_eq!(l[0].range, [f64::NEG_INFINITY, f64::INFINITY]);
}

// ---------------------------------------------------------------------------------
// (e) Errors.

#[test]
fn errors_name_the_problem() {
    let model = builtin_model("eggplant").unwrap();
    let limits = motion_limits(&model);
    let zero = vec![0.0; 4];
    let err = |l: &[MotionLimits], w: &[Vec<f64>]| plan_trajectory(l, w).unwrap_err();

    assert_eq!(err(&[], &[vec![], vec![]]), TrajError::NoJoints);
    assert_eq!(
        err(&limits, std::slice::from_ref(&zero)),
        TrajError::TooFewWaypoints { count: 1 }
    );
    let e = err(&limits, &[zero.clone(), vec![0.0; 3], zero.clone()]);
    assert!(
        matches!(&e, TrajError::WrongJointCount { waypoint: 1, expected: 4, got: 3, role } if role == "via 1"),
        "{e:?}"
    );
    assert_eq!(
        e.to_string(),
        "waypoint 1 (via 1) has 3 joint value(s), expected 4"
    );
    let e = err(&limits, &[zero.clone(), vec![0.0, f64::NAN, 0.0, 0.0]]);
    assert!(
        matches!(&e, TrajError::NonFinite { waypoint: 1, joint, role, .. } if joint == "`shoulder`" && role == "goal"),
        "{e:?}"
    );
    // Outside a joint range: the elbow's is [-150, 150] deg.
    let e = err(&limits, &[vec![0.0, 0.0, 2.7, 0.0], zero.clone()]);
    match &e {
        TrajError::OutsideRange {
            waypoint: 0,
            joint,
            value,
            upper,
            ..
        } => {
            assert_eq!(joint, "`elbow`");
            assert_eq!(*value, 2.7);
            assert!(rel(*upper, 150f64.to_radians()) < 1e-12);
        }
        other => panic!("{other:?}"),
    }
    assert!(
        e.to_string()
            .starts_with("waypoint 0 (start), joint `elbow`: 2.7 rad is outside the joint range"),
        "{e}"
    );
    for (bad, which) in [
        (limits[1].with_velocity(0.0), "velocity"),
        (limits[1].with_acceleration(-1.0), "acceleration"),
        (limits[1].with_jerk(f64::INFINITY), "jerk"),
        (limits[1].with_jerk(f64::NAN), "jerk"),
    ] {
        let mut l = limits.clone();
        l[1] = bad;
        let e = err(&l, &[zero.clone(), zero.clone()]);
        assert!(
            matches!(&e, TrajError::InvalidLimit { joint, which: w, .. } if joint == "`shoulder`" && *w == which),
            "{e:?}"
        );
    }
    // Unnamed joints are numbered from 1.
    let e = err(&[MotionLimits::new(1.0, 1.0, 0.0)], &[vec![0.0], vec![1.0]]);
    assert_eq!(
        e.to_string(),
        "joint 1: max jerk 0e0 must be a finite number from 1e-9 to 1e12 (SI: rad or m per s, s², s³)"
    );
    // Limits so small or large that Ruckig's arithmetic fails are refused the same way.
    for tiny in [1e-300, 1e-10, 1e13] {
        let e = err(
            &[MotionLimits::new(tiny, 1.0, 1.0)],
            &[vec![0.0], vec![1.0]],
        );
        assert!(
            matches!(
                e,
                TrajError::InvalidLimit {
                    which: "velocity",
                    ..
                }
            ),
            "{e:?}"
        );
    }
    // Ruckig's own failures come back as errors with its message, not panics: a move
    // longer than Ruckig's 7600 s.
    let e = err(
        &[
            MotionLimits::new(1e-4, 1.0, 1.0),
            MotionLimits::new(1.0, 1.0, 1.0),
        ],
        &[vec![0.0, 0.0], vec![1.0, 1.0]],
    );
    assert!(matches!(&e, TrajError::Ruckig { segment: 0, .. }), "{e:?}");
    assert!(e.to_string().contains("Ruckig failed"), "{e}");

    // Sampling errors.
    let t = plan_trajectory(&limits, &[zero.clone(), vec![0.1; 4]]).unwrap();
    for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        assert!(matches!(t.samples(dt), Err(TrajError::InvalidStep { .. })));
    }
    assert!(matches!(
        t.samples(t.duration() / (2.0 * MAX_SAMPLES as f64)),
        Err(TrajError::TooManySamples { .. })
    ));
    let mut short = [0.0; 3];
    let (mut a, mut b) = ([0.0; 4], [0.0; 4]);
    assert_eq!(
        t.sample_into(0.1, &mut a, &mut short, &mut b),
        Err(TrajError::BufferLength {
            buffer: "qd",
            expected: 4,
            got: 3
        })
    );
}

// ---------------------------------------------------------------------------------
// Driving the multibody mechanism.

#[test]
fn trajectory_drives_the_paper_mechanism() {
    let mech = load_mechanism("eggplant").unwrap();
    let model = mech.robot().unwrap().clone();
    let limits = motion_limits(&model);
    let t = plan_trajectory(
        &limits,
        &[
            vec![0.2, 0.1, -0.3, 0.1],
            vec![0.9, 0.5, -1.0, 0.4],
            vec![0.0, 0.0, 0.0, 0.0],
        ],
    )
    .unwrap();
    let driven = with_trajectory(&mech, &t).unwrap();
    assert_eq!(driven.motions().len(), mech.motions().len());
    let steps = t.sample_steps(0.01).unwrap();
    let res = simulate(
        &driven,
        &SimulationOptions {
            end: Some(t.duration()),
            steps: Some(steps),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(res.times.len(), steps + 1);
    let samples = t.samples(0.01).unwrap();
    for (k, j) in model.joints().iter().enumerate() {
        let series = res.joint(j.name()).unwrap();
        assert!(series.driven);
        for (i, s) in samples.iter().enumerate() {
            assert!((res.times[i] - s.time).abs() < 1e-12);
            assert!(
                (series.displacement[i] - s.q[k]).abs() < 1e-8,
                "{} {}",
                series.displacement[i],
                s.q[k]
            );
            assert!((series.velocity[i] - s.qd[k]).abs() < 1e-7);
            assert!((series.acceleration[i] - s.qdd[k]).abs() < 1e-6);
        }
    }
    // Over the trajectory's duration (the mechanism carries no run settings).
    let res = simulate(
        &driven,
        &SimulationOptions {
            end: Some(t.duration()),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(*res.times.last().unwrap(), t.duration());
    assert!(res.violations.is_empty(), "{:?}", res.violations);
}

#[test]
fn trajectory_drives_a_generated_mechanism_and_checks_its_joints() {
    let mech = load_mechanism("puma560").unwrap();
    assert!(mech.motions().is_empty());
    let model = mech.robot().unwrap().clone();
    let limits = motion_limits(&model);
    let q1 = vec![0.3, -0.2, 0.4, 0.5, -0.3, 0.6];
    let t = plan_trajectory(&limits, &[vec![0.0; 6], q1.clone()]).unwrap();
    let driven = with_trajectory(&mech, &t).unwrap();
    assert_eq!(driven.motions().len(), 6);
    let res = simulate(&driven, &SimulationOptions::default()).unwrap();
    let end = res.times.len() - 1;
    for (k, j) in model.joints().iter().enumerate() {
        let s = res.joint(j.name()).unwrap();
        assert!((s.displacement[end] - q1[k]).abs() < 1e-8);
        assert!(s.torque.iter().all(|x| x.is_finite()));
    }
    // A trajectory of the wrong size is refused.
    let two = plan_trajectory(&limits[..2], &[vec![0.0; 2], vec![0.1; 2]]).unwrap();
    let e = with_trajectory(&mech, &two).unwrap_err();
    assert!(e.to_string().contains("2 joint(s), the robot 6"), "{e}");
}
