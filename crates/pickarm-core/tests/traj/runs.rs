//! Many joints, vias, time scaling, the report, defaults, errors and driving a mechanism.
use super::*;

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
