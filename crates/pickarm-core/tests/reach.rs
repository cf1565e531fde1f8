//! Issue 19: one reachability verdict, checked against an independent decision.
//!
//! `fixtures/reach_verdicts.json` (written by `tools/fixtures/reach_verdicts.py`: scipy's
//! bounded least squares from 200 seeded starts on Pinocchio's or numpy's forward
//! kinematics, nothing of pickarm's) labels 320 targets on eight arms (UR5, Panda, z1,
//! SO-100, Kinova, xArm7 from example-robot-data; the apple5 and lift5 example arms)
//! reachable or unreachable inside the joint limits, with approach, cone, pitch and
//! full-pose goals. pickarm's verdict must equal every label, and zone coverage, `ik`
//! and picking must give the same verdict on the same target (they share one decision).
use nalgebra::{Matrix3, Vector3};
use pickarm_core::kinematics::ik::{
    IkRequest, IkSearch, OrientationGoal, Unreached, reaches, solve_ik,
};
use pickarm_core::kinematics::{KinematicsData, gripper_pose};
use pickarm_core::model::{Model, UrdfOptions, load_model_file};
use pickarm_core::workspace::{
    Approach, ApproachRequirement, ReachChecker, Reachability, reach_request,
};
use serde_json::Value;

use crate::urdf::fixtures;

fn verdicts() -> Value {
    let text = std::fs::read_to_string(fixtures().join("reach_verdicts.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn v3(v: &Value) -> Vector3<f64> {
    let a: Vec<f64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    Vector3::new(a[0], a[1], a[2])
}

fn arm_model(arm: &Value) -> Model {
    let rel = arm["model"].as_str().unwrap();
    let base = match arm["model_relative_to"].as_str().unwrap() {
        "crates/pickarm-core" => std::path::Path::new(env!("CARGO_MANIFEST_DIR")).to_path_buf(),
        _ => fixtures(),
    };
    let path = base.join(rel);
    if arm["format"] == "urdf" {
        let opts = UrdfOptions {
            tip: arm["tip"].as_str().map(String::from),
            base: arm["base"].as_str().map(String::from),
            ..Default::default()
        };
        pickarm_core::model::load_urdf_file(&path, &opts).unwrap().0
    } else {
        load_model_file(&path).unwrap()
    }
}

/// The request of one fixture target (the decision only).
fn target_request(model: &Model, t: &Value) -> IkRequest {
    let p = v3(&t["position"]);
    let tol = t["tolerance"].as_f64().unwrap_or(0.0);
    let (orientation, tolerance) = match t["goal"].as_str().unwrap() {
        "approach" => (OrientationGoal::Approach(v3(&t["axis"])), tol),
        "pitch" => (OrientationGoal::Pitch(0.0), tol),
        "rotation" => {
            let r = t["rotation"].as_array().unwrap();
            let m = Matrix3::from_fn(|i, j| r[i][j].as_f64().unwrap());
            (OrientationGoal::Rotation(m), 0.0)
        }
        "free" => (OrientationGoal::Free, 0.0),
        other => panic!("unknown goal {other}"),
    };
    IkRequest {
        tolerance,
        search: IkSearch::First,
        ..IkRequest::new(model, p, orientation)
    }
}

#[test]
fn verdicts_equal_an_independent_decision_on_eight_arms() {
    let fx = verdicts();
    let mut disagreements = Vec::new();
    let mut counted = 0;
    for arm in fx["arms"].as_array().unwrap() {
        let model = arm_model(arm);
        let mut data = KinematicsData::new(&model);
        for (k, t) in arm["targets"].as_array().unwrap().iter().enumerate() {
            let label = t["label"].as_str().unwrap();
            if label == "ambiguous" {
                continue;
            }
            counted += 1;
            let request = target_request(&model, t);
            let found = reaches(&model, &mut data, &request);
            if found != (label == "reachable") {
                disagreements.push(format!(
                    "{} target {k} ({}, {}): fixture {label}, pickarm {}",
                    arm["name"].as_str().unwrap(),
                    t["source"].as_str().unwrap_or(""),
                    t["goal"].as_str().unwrap(),
                    if found { "reachable" } else { "not reached" }
                ));
            }
            // Every answer reported as a success is checked: the chosen solution is at
            // the target by FK and inside the limits.
            if found {
                let a = solve_ik(&model, &request).unwrap();
                let q = &a.solutions[a.chosen.unwrap()].joints;
                let pose = gripper_pose(&model, q);
                assert!((pose.translation - request.position).norm() < 1e-9);
                assert!(
                    model
                        .joints()
                        .iter()
                        .zip(q)
                        .all(|(j, v)| j.within_limits(*v))
                );
            }
            // "Out of reach" only when proved: the fixture's bound check agrees.
            if let Err(pickarm_core::kinematics::ik::IkError::OutOfReach { .. }) =
                solve_ik(&model, &request)
            {
                assert!(
                    t["proved_out_of_reach"].as_bool().unwrap(),
                    "{} target {k}: pickarm proves out of reach, the fixture's bound does not",
                    arm["name"]
                );
            }
        }
    }
    assert!(counted >= 300, "{counted}");
    assert!(
        disagreements.is_empty(),
        "{} of {counted} verdicts differ:\n{}",
        disagreements.len(),
        disagreements.join("\n")
    );
}

/// Coverage (the zone's checker), `ik` (its report's status) and a picking task's
/// decision (the grasp request) answer the same question the same way: one fixture arm
/// each with approach cones and pitch goals.
#[test]
fn coverage_ik_and_pick_requests_agree_on_every_target() {
    let fx = verdicts();
    for arm in fx["arms"].as_array().unwrap() {
        let model = arm_model(arm);
        let mut data = KinematicsData::new(&model);
        for t in arm["targets"].as_array().unwrap() {
            let goal = t["goal"].as_str().unwrap();
            let tol = t["tolerance"].as_f64().unwrap_or(0.0);
            let p = v3(&t["position"]);
            let approach = match goal {
                "approach" => Approach::Vector(v3(&t["axis"])),
                "pitch" => Approach::Horizontal,
                _ => continue,
            };
            let checker = ReachChecker::new(
                &model,
                ApproachRequirement {
                    approach,
                    tolerance: tol,
                },
            );
            let coverage = checker.check(&mut data, p, None, false);
            let request = reach_request(&model, p, approach, tol);
            let ik = solve_ik(
                &model,
                &IkRequest {
                    search: IkSearch::All,
                    ..request.clone()
                },
            );
            let ik_reached = matches!(&ik, Ok(a) if a.chosen.is_some());
            assert_eq!(
                coverage.is_reachable(),
                ik_reached,
                "{} at {p:?}",
                arm["name"]
            );
            if let (Reachability::Unreachable(reason), Err(e)) = (coverage, &ik) {
                assert_eq!(Some(reason), e.unreached(), "{} at {p:?}: {e}", arm["name"]);
            }
            if let (Reachability::Unreachable(reason), Ok(_)) = (coverage, &ik) {
                assert_eq!(reason, Unreached::JointLimit);
            }
        }
    }
}

fn lift5() -> Model {
    load_model_file(
        &std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("models/examples/lift5.toml"),
    )
    .unwrap()
}

/// A cone on a lift arm is a continuum of solutions (every lift value, every direction
/// of the cone): the listing holds the configurations of one direction of the scan, the
/// least deviation with one inside the limits (16 lift samples x 4 branches at most, and
/// the numeric answers), each checked by FK, not every sample of the continuum.
#[test]
fn a_cone_lists_the_configurations_of_one_direction() {
    let model = lift5();
    let mut data = KinematicsData::new(&model);
    let tolerance = 20f64.to_radians();
    for p in [
        [-0.3, 0.0, 1.5],
        [0.5, 0.0, 0.5],
        [0.1, 0.0, 0.1],
        [1.05, 0.0, 1.0],
    ] {
        let p = Vector3::from(p);
        let request = IkRequest {
            tolerance,
            ..reach_request(&model, p, Approach::Vector(Vector3::x()), tolerance)
        };
        let answer = solve_ik(
            &model,
            &IkRequest {
                search: IkSearch::All,
                ..request.clone()
            },
        )
        .unwrap();
        assert!(answer.chosen.is_some(), "{p:?}");
        assert!(
            answer.solutions.len() <= 16 * 4 + 5,
            "{p:?}: {}",
            answer.solutions.len()
        );
        let closed: Vec<f64> = answer
            .solutions
            .iter()
            .filter(|s| s.branch.is_some())
            .map(|s| s.deviation)
            .collect();
        for d in &closed {
            assert!((d - closed[0]).abs() < 1e-9, "{p:?}: deviations {closed:?}");
        }
        for s in &answer.solutions {
            let pose = gripper_pose(&model, &s.joints);
            assert!((pose.translation - p).norm() < 1e-9);
            let a = pose.rotation.column(2).into_owned();
            assert!(a.angle(&Vector3::x()) <= tolerance + 1e-9);
        }
        // The decision is the same one.
        assert!(reaches(&model, &mut data, &request));
    }
}

/// lift5's arm plane contains the waist axis (no lateral offset) whatever the lift, so
/// an approach along +x to (1.0, 0.45, 1.35) m leaves it by atan(0.45 / 1.0) = 24.23 deg:
/// beyond a 20 deg cone, proved, even where the position alone is at the edge of reach.
#[test]
fn an_approach_out_of_the_arm_plane_is_proved_impossible() {
    let model = lift5();
    let p = Vector3::new(1.0, 0.45, 1.35);
    let tolerance = 20f64.to_radians();
    let e = solve_ik(
        &model,
        &reach_request(&model, p, Approach::Vector(Vector3::x()), tolerance),
    )
    .unwrap_err();
    let expected = (0.45f64 / 1.0).atan().to_degrees();
    assert!(
        matches!(
            &e,
            pickarm_core::kinematics::ik::IkError::ApproachImpossible { proven: true, .. }
        ),
        "{e}"
    );
    assert!(e.to_string().contains(&format!("{expected:.2} deg")), "{e}");
    assert_eq!(e.unreached(), Some(Unreached::ApproachImpossible));
}

/// Zone coverage point by point against `fixtures/zone_scan.json` (written by
/// `tools/fixtures/zone_scan.py`: numpy D-H FK, 400,000 seeded joint samples and a
/// damped Gauss-Newton search from the nearest, nothing of pickarm's): lift5, apple5 and
/// offset5 (a 5R arm with a shoulder offset, numeric IK only) with fixed approach
/// vectors, cones and the radial approach over a grid and seeded boxes of points. Every
/// point the scan labels is unreached by coverage exactly when the scan found no
/// configuration.
#[test]
fn zone_coverage_equals_an_independent_scan_point_by_point() {
    let text = std::fs::read_to_string(fixtures().join("zone_scan.json")).unwrap();
    let fx: Value = serde_json::from_str(&text).unwrap();
    let dir = crate::common::TempDir::new("zone-scan");
    let mut compared = 0;
    for case in fx["cases"].as_array().unwrap() {
        let model_path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../..")
            .join(case["model"].as_str().unwrap());
        let model = load_model_file(&model_path).unwrap();
        let mut csv = String::from("x,y,z\n");
        for p in case["points_mm"].as_array().unwrap() {
            let p: Vec<f64> = p
                .as_array()
                .unwrap()
                .iter()
                .map(|v| v.as_f64().unwrap())
                .collect();
            csv.push_str(&format!("{},{},{}\n", p[0], p[1], p[2]));
        }
        dir.write("points.csv", &csv);
        let approach = match &case["approach"] {
            Value::String(s) if s == "radial" => "\"horizontal\"".to_string(),
            v => v.to_string(),
        };
        let zone = pickarm_core::workspace::parse_zone_str(
            &format!(
                "[zone]\nunit = \"mm\"\npoints = \"points.csv\"\napproach = {approach}\ntolerance = {}\n",
                case["tolerance_deg"]
            ),
            "zone.toml",
            pickarm_core::model::LengthUnit::Millimetre,
            Some(dir.path()),
        )
        .unwrap();
        let coverage = pickarm_core::workspace::compute_coverage(&model, &zone);
        let unreached: std::collections::BTreeSet<usize> = coverage
            .unreached_points
            .iter()
            .map(|u| u.id.parse().unwrap())
            .collect();
        let mut differ = Vec::new();
        for (k, label) in case["labels"].as_array().unwrap().iter().enumerate() {
            let id = k + 1;
            match label.as_str().unwrap() {
                "reachable" if unreached.contains(&id) => {
                    differ.push(format!("{id}: scan reaches it"))
                }
                "unreachable" if !unreached.contains(&id) => {
                    differ.push(format!("{id}: scan does not"))
                }
                "ambiguous" => continue,
                _ => {}
            }
            compared += 1;
        }
        assert!(
            differ.is_empty(),
            "{} {} {} {} deg: {differ:?}",
            case["arm"],
            case["points_kind"],
            case["approach"],
            case["tolerance_deg"]
        );
    }
    assert!(compared >= 900, "{compared}");
}
