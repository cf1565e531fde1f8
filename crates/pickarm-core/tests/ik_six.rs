//! Every analytic solution of 6R arms (spherical wrist: PUMA 560; three parallel axes:
//! UR5; from D-H rows and from URDF) against EAIK (fixtures by
//! `tools/fixtures/eaik_ik.py`), random round trips, singular cases, and the 7R Panda with
//! its redundant joint as a parameter.
use nalgebra::Matrix3;
use pickarm_core::kinematics::gripper_pose;
use pickarm_core::kinematics::ik::{
    IkMethod, IkRequest, OrientationGoal, Redundancy, Singularity, SolverUsed, solve_ik, solve_six,
};
use pickarm_core::kinematics::wrap_angle;
use pickarm_core::model::{Model, builtin_model, load_urdf_file};
use pickarm_core::rng::SplitMix64;
use pickarm_core::spatial::Pose;
use serde_json::Value;

use crate::common::random_q;
use crate::urdf::fixtures;

fn pose_request(model: &Model, pose: &Pose) -> IkRequest {
    IkRequest {
        method: IkMethod::Auto,
        ..IkRequest::new(
            model,
            pose.translation,
            OrientationGoal::Rotation(pose.rotation),
        )
    }
}

fn same_mod_2pi(a: &[f64], b: &[f64], tol: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| wrap_angle(x - y).abs() < tol)
}

fn pose_error(model: &Model, q: &[f64], target: &Pose) -> f64 {
    let p = gripper_pose(model, q);
    (p.translation - target.translation).norm() + (p.rotation - target.rotation).abs().max()
}

/// EAIK's solution set (every solution it found that reproduces the pose) equals ours,
/// modulo 2 pi, on 30 random poses per arm; every solution of ours reproduces the pose
/// to 1e-10 and the original configuration is among them.
#[test]
fn solution_sets_match_eaik() {
    let text = std::fs::read_to_string(fixtures().join("eaik_ik.json")).unwrap();
    let fx: Value = serde_json::from_str(&text).unwrap();
    for arm in fx["arms"].as_array().unwrap() {
        let name = arm["name"].as_str().unwrap();
        let model = builtin_model(name).unwrap();
        assert!(model.six_geometry().is_some(), "{name} is classified");
        let geo = model.six_geometry().unwrap();
        for case in arm["cases"].as_array().unwrap() {
            let m = &case["pose"];
            let f = |r: usize, c: usize| m[r][c].as_f64().unwrap();
            let target = Pose::new(
                Matrix3::new(
                    f(0, 0),
                    f(0, 1),
                    f(0, 2),
                    f(1, 0),
                    f(1, 1),
                    f(1, 2),
                    f(2, 0),
                    f(2, 1),
                    f(2, 2),
                ),
                nalgebra::Vector3::new(f(0, 3), f(1, 3), f(2, 3)),
            );
            let eaik: Vec<Vec<f64>> = case["solutions"]
                .as_array()
                .unwrap()
                .iter()
                .map(|s| {
                    s.as_array()
                        .unwrap()
                        .iter()
                        .map(|x| x.as_f64().unwrap())
                        .collect()
                })
                .collect();
            let ours: Vec<Vec<f64>> = solve_six(geo, &target)
                .as_slice()
                .iter()
                .map(|s| s.joints.to_vec())
                .collect();
            for e in &eaik {
                assert!(
                    ours.iter().any(|o| same_mod_2pi(o, e, 1e-7)),
                    "{name}: EAIK solution {e:?} missing from {ours:?}"
                );
            }
            for o in &ours {
                assert!(pose_error(&model, o, &target) < 1e-10, "{name}: {o:?}");
                assert!(
                    eaik.iter().any(|e| same_mod_2pi(o, e, 1e-7)),
                    "{name}: extra solution {o:?}"
                );
            }
            let q0: Vec<f64> = case["q_original"]
                .as_array()
                .unwrap()
                .iter()
                .map(|x| x.as_f64().unwrap())
                .collect();
            assert!(ours.iter().any(|o| same_mod_2pi(o, &q0, 1e-7)));
            // Through solve_ik: analytic, verified, within-limits flags right.
            let ans = solve_ik(&model, &pose_request(&model, &target)).unwrap();
            assert_eq!(ans.solver, SolverUsed::Analytic);
            for s in &ans.solutions {
                assert!(s.position_error < 1e-10 && s.orientation_error < 1e-9);
                let inside = model
                    .joints()
                    .iter()
                    .zip(&s.joints)
                    .all(|(j, &v)| j.within_limits(v));
                assert_eq!(s.within_limits, inside);
            }
        }
    }
}

/// 2000 random configurations per arm: the original is among the solutions, and a
/// generic pose has 8 distinct solutions (modulo 2 pi).
#[test]
fn random_configurations_are_recovered_with_eight_solutions() {
    for name in ["puma560", "ur5"] {
        let model = builtin_model(name).unwrap();
        let geo = model.six_geometry().unwrap();
        let mut rng = SplitMix64::new(77);
        let mut eight = 0;
        for _ in 0..2000 {
            let q = random_q(&model, &mut rng);
            let target = gripper_pose(&model, &q);
            let sols = solve_six(geo, &target);
            assert!(
                sols.as_slice()
                    .iter()
                    .any(|s| same_mod_2pi(&s.joints, &q, 1e-7)),
                "{name}: {q:?}"
            );
            for s in sols.as_slice() {
                assert!(pose_error(&model, &s.joints, &target) < 1e-9, "{name}");
            }
            if sols.len() == 8 {
                eight += 1;
            }
        }
        // The PUMA's random poses are generic: 8 real solutions (a UR arm has fewer where
        // its wrist-1 subproblem has no real root, as EAIK also finds).
        if name == "puma560" {
            assert!(eight > 1900, "{name}: {eight} of 2000 had 8 solutions");
        }
    }
}

/// The UR5 from its URDF (rounded pi/2 in the file, so only nearly of the family) gets
/// the analytic solutions too, polished to 1e-10 on the true model.
#[test]
fn urdf_ur5_is_analytic_and_polished() {
    let opts = pickarm_core::model::UrdfOptions {
        tip: Some("tool0".into()),
        ..Default::default()
    };
    let (model, _) = load_urdf_file(&fixtures().join("urdf/ur5/ur5_robot.urdf"), &opts).unwrap();
    let geo = model.six_geometry().expect("UR type");
    assert_eq!(
        geo.family(),
        pickarm_core::kinematics::ik::SixFamily::ThreeParallel
    );
    let mut rng = SplitMix64::new(5);
    for _ in 0..100 {
        let q = random_q(&model, &mut rng);
        let target = gripper_pose(&model, &q);
        let ans = solve_ik(&model, &pose_request(&model, &target)).unwrap();
        assert_eq!(ans.solver, SolverUsed::Analytic);
        assert!(
            ans.solutions
                .iter()
                .any(|s| same_mod_2pi(&s.joints, &q, 1e-7))
        );
        for s in &ans.solutions {
            assert!(pose_error(&model, &s.joints, &target) < 1e-9);
        }
    }
}

/// PUMA 560 with q5 = 0 (axes 4 and 6 aligned): the family is represented and flagged;
/// q4 + q6 is what the pose fixes.
#[test]
fn wrist_singularity_returns_a_flagged_representative() {
    let model = builtin_model("puma560").unwrap();
    let q = [0.4, 0.3, -0.5, 0.7, 0.0, 0.2];
    let target = gripper_pose(&model, &q);
    let sols = solve_six(model.six_geometry().unwrap(), &target);
    let singular: Vec<_> = sols
        .as_slice()
        .iter()
        .filter(|s| s.singular == Some(Singularity::Wrist))
        .collect();
    assert!(!singular.is_empty(), "{:?}", sols.as_slice());
    for s in sols.as_slice() {
        assert!(pose_error(&model, &s.joints, &target) < 1e-9);
    }
    // The representative of the original family has q4 + q6 = 0.9.
    assert!(
        singular
            .iter()
            .any(|s| wrap_angle(s.joints[3] + s.joints[5] - 0.9).abs() < 1e-9
                && wrap_angle(s.joints[0] - 0.4).abs() < 1e-9)
    );
}

/// An arm of neither family (SO-100, 5-DOF) falls back to the numeric solver, saying why.
#[test]
fn other_arms_fall_back_to_numeric_with_the_reason() {
    let model = builtin_model("eggplant").unwrap();
    let t = gripper_pose(&model, &[0.2, 0.3, -0.4, 0.1]);
    let ans = solve_ik(&model, &pose_request(&model, &t)).unwrap();
    assert_eq!(ans.solver, SolverUsed::Numeric);
    assert!(
        ans.note.as_deref().unwrap_or("").contains("approach"),
        "{:?}",
        ans.note
    );
}

/// The Panda (7R): analytic with the last joint as the parameter; at the original q7
/// the original configuration is among the solutions, all verified.
#[test]
fn panda_is_analytic_with_the_redundant_joint_as_parameter() {
    let opts = pickarm_core::model::UrdfOptions {
        tip: Some("panda_hand".into()),
        ..Default::default()
    };
    let (model, _) = load_urdf_file(&fixtures().join("urdf/panda/panda.urdf"), &opts).unwrap();
    let r = model.redundant_joint().expect("Panda is classified");
    assert_eq!(r.joint, 6);
    let mut rng = SplitMix64::new(3);
    for _ in 0..50 {
        let q = random_q(&model, &mut rng);
        let target = gripper_pose(&model, &q);
        let mut req = pose_request(&model, &target);
        req.redundancy = Some(Redundancy::Fixed(q[6]));
        let ans = solve_ik(&model, &req).unwrap();
        assert_eq!(ans.solver, SolverUsed::Analytic);
        assert!(
            ans.solutions
                .iter()
                .any(|s| same_mod_2pi(&s.joints, &q, 1e-7)),
            "{q:?}"
        );
        for s in &ans.solutions {
            assert!(pose_error(&model, &s.joints, &target) < 1e-9);
            assert_eq!(s.redundant, Some(q[6]));
        }
        // Sampled (the start's q7 among the values): solutions at several values of q7,
        // each exact; at the start q7 = the original, the original is found.
        req.redundancy = Some(Redundancy::Sampled(8));
        req.from = q.clone();
        let ans = solve_ik(&model, &req).unwrap();
        assert_eq!(ans.solver, SolverUsed::Analytic);
        assert!(
            ans.solutions
                .iter()
                .any(|s| same_mod_2pi(&s.joints, &q, 1e-7))
        );
        for s in &ans.solutions {
            assert!(pose_error(&model, &s.joints, &target) < 1e-9);
        }
    }
}
