//! Single-joint closed cases and the Ruckig fixtures: durations, samples, limits.
use super::*;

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
