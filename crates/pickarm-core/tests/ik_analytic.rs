//! The closed-form IK: round trips, branch count, limits, unreachable targets.
use nalgebra::Vector3;
use pickarm_core::kinematics::gripper_pose;
use pickarm_core::kinematics::ik::{
    ArmGeometry, ElbowBranch, GripperTarget, IkError, IkRequest, OrientationGoal, SolutionBranch,
    TargetOrientation, UnreachableKind, WaistBranch, solve_arm, solve_ik,
};
use pickarm_core::kinematics::wrap_angle;
use pickarm_core::model::Model;
use pickarm_core::rng::SplitMix64;

use crate::common::{eggplant, general_family_arm};

fn round_trip(model: &Model, samples: usize, seed: u64) {
    let geo = ArmGeometry::from_model(model).unwrap();
    let mut rng = SplitMix64::new(seed);
    let mut max_pos_err: f64 = 0.0;
    for _ in 0..samples {
        // Joint values over a full turn (not only within limits): every branch is exercised.
        let q: Vec<f64> = (0..4)
            .map(|_| rng.uniform(-std::f64::consts::PI, std::f64::consts::PI))
            .collect();
        let pose = gripper_pose(model, &q);
        let approach = pose.rotation.column(2).into_owned();
        let target = GripperTarget {
            position: pose.translation,
            orientation: TargetOrientation::Approach(approach),
        };
        let sols = solve_arm(&geo, &target).unwrap_or_else(|e| panic!("q = {q:?}: {e}"));
        assert!(sols.len() <= 4);
        let found = sols.as_slice().iter().any(|s| {
            s.joints
                .iter()
                .zip(&q)
                .all(|(a, b)| wrap_angle(a - b).abs() < 1e-6)
        });
        assert!(found, "original {q:?} not among {:?}", sols.as_slice());
        for s in sols.as_slice() {
            let p = gripper_pose(model, &s.joints);
            let err = (p.translation - pose.translation).norm();
            max_pos_err = max_pos_err.max(err);
            assert!(err < 1e-9, "solution reproduces the target to {err} m");
            assert!((p.rotation.column(2) - approach).norm() < 1e-9);
            let within = model
                .joints()
                .iter()
                .zip(&s.joints)
                .all(|(j, &v)| j.within_limits(v));
            assert_eq!(within, s.within_limits);
        }
    }
    assert!(max_pos_err < 1e-9);
}

#[test]
fn round_trip_10000_configurations_eggplant() {
    round_trip(&eggplant(), 10_000, 11);
}

#[test]
fn round_trip_general_family_geometry() {
    round_trip(&general_family_arm(), 5_000, 12);
}

#[test]
fn a_generic_target_has_exactly_four_solutions_one_per_branch() {
    let geo = ArmGeometry::from_model(&eggplant()).unwrap();
    let target = GripperTarget {
        position: Vector3::new(0.5196, 0.3, 0.5),
        orientation: TargetOrientation::Pitch(0.0),
    };
    let sols = solve_arm(&geo, &target).unwrap();
    assert_eq!(sols.len(), 4);
    let branches: Vec<_> = sols
        .as_slice()
        .iter()
        .map(|s| (s.branch.waist, s.branch.elbow))
        .collect();
    assert_eq!(
        branches,
        vec![
            (WaistBranch::Front, ElbowBranch::Up),
            (WaistBranch::Front, ElbowBranch::Down),
            (WaistBranch::Back, ElbowBranch::Up),
            (WaistBranch::Back, ElbowBranch::Down)
        ]
    );
    // Horizontal approach: theta2 + theta3 + theta4 = 0 on the front branch (the
    // paper's theta4 = -(theta2 + theta3)), and elbow-up has theta3 < 0.
    for s in &sols.as_slice()[..2] {
        assert!((s.joints[1] + s.joints[2] + s.joints[3]).abs() < 1e-12);
    }
    assert!(sols.as_slice()[0].joints[2] < 0.0 && sols.as_slice()[1].joints[2] > 0.0);
    // Waist: 30 deg azimuth front, -150 deg back.
    assert!((sols.as_slice()[0].joints[0] - 30f64.to_radians()).abs() < 1e-4);
    assert!((sols.as_slice()[2].joints[0] + 150f64.to_radians()).abs() < 1e-4);
}

#[test]
fn hand_derived_solution_of_a_symmetric_target() {
    // Shoulder at z = 340 mm. Target: gripper 180 mm beyond a wrist point at
    // (r, z) = (350, 340 + 350) mm, horizontal approach, azimuth 0. With L2 = L3 = 350 the
    // elbow-down solution is theta2 = 0 (upper arm horizontal), theta3 = +90 deg (forearm
    // straight up), theta4 = -90 deg.
    let geo = ArmGeometry::from_model(&eggplant()).unwrap();
    let target = GripperTarget {
        position: Vector3::new(0.35 + 0.18, 0.0, 0.34 + 0.35),
        orientation: TargetOrientation::Approach(Vector3::x()),
    };
    let sols = solve_arm(&geo, &target).unwrap();
    let down = sols.as_slice().iter().find(|s| {
        s.branch
            == pickarm_core::kinematics::ik::Branch {
                waist: WaistBranch::Front,
                elbow: ElbowBranch::Down,
            }
    });
    let q = down.unwrap().joints;
    let expected = [0.0, 0.0, 90f64.to_radians(), -90f64.to_radians()];
    for k in 0..4 {
        assert!(
            (q[k] - expected[k]).abs() < 1e-12,
            "joint {k}: {} vs {}",
            q[k],
            expected[k]
        );
    }
    // Elbow up: theta2 = 90 deg (upper arm up), theta3 = -90 deg, theta4 = 0.
    let up = sols.as_slice()[0].joints;
    let expected = [0.0, 90f64.to_radians(), -90f64.to_radians(), 0.0];
    for k in 0..4 {
        assert!((up[k] - expected[k]).abs() < 1e-12);
    }
}

#[test]
fn unreachable_target_reports_distance_outside_the_annulus() {
    let geo = ArmGeometry::from_model(&eggplant()).unwrap();
    // Wrist point 2000 - 180 = 1820 mm from the shoulder; the arm reaches 700 mm.
    let target = GripperTarget {
        position: Vector3::new(2.0, 0.0, 0.34),
        orientation: TargetOrientation::Pitch(0.0),
    };
    match solve_arm(&geo, &target) {
        Err(IkError::Unreachable {
            kind: UnreachableKind::TooFar,
            distance_outside,
        }) => {
            assert!(
                (distance_outside - 1.12).abs() < 1e-12,
                "{distance_outside}"
            );
        }
        other => panic!("expected unreachable, got {other:?}"),
    }
    // Too close is impossible for L2 = L3; use unequal lengths (general arm: 420 / 310).
}

#[test]
fn too_close_with_unequal_links() {
    // L2 = 400, L3 = 250 mm: the folded arm leaves a 150 mm hole around the shoulder.
    let model = pickarm_core::model::load_model_str(
        "name='u'\n[units]\nlength='mm'\nangle='deg'\n[robot]\ntool={rpy=[0,90,0]}\n\
         [[robot.links]]\nname='w'\nalpha=90\n[[robot.links]]\nname='s'\na=400\n\
         [[robot.links]]\nname='e'\na=250\n[[robot.links]]\nname='r'\na=100\nalpha=90\n",
        "u.toml",
    )
    .unwrap();
    let geo = ArmGeometry::from_model(&model).unwrap();
    // Horizontal approach, gripper 100 mm beyond a wrist point 60 mm above the shoulder:
    // the wrist point is 90 mm inside the 150 mm hole.
    let target = GripperTarget {
        position: Vector3::new(0.1, 0.0, 0.06),
        orientation: TargetOrientation::Pitch(0.0),
    };
    match solve_arm(&geo, &target) {
        Err(IkError::Unreachable {
            kind: UnreachableKind::TooClose,
            distance_outside,
        }) => {
            assert!(
                (distance_outside - 0.09).abs() < 1e-12,
                "{distance_outside}"
            );
        }
        other => panic!("expected too close, got {other:?}"),
    }
}

#[test]
fn approach_out_of_the_arm_plane_is_refused_with_the_angle() {
    let geo = ArmGeometry::from_model(&eggplant()).unwrap();
    let ten = 10f64.to_radians();
    let target = GripperTarget {
        position: Vector3::new(0.6, 0.0, 0.5),
        orientation: TargetOrientation::Approach(Vector3::new(ten.cos(), ten.sin(), 0.0)),
    };
    match solve_arm(&geo, &target) {
        Err(IkError::ApproachOutOfPlane { deviation }) => assert!((deviation - ten).abs() < 1e-12),
        other => panic!("expected out of plane, got {other:?}"),
    }
}

#[test]
fn limits_are_checked_and_angles_normalised_into_range() {
    let model = eggplant();
    // Target behind the robot: the front branch needs waist = 180 deg (in range, edge)
    // and the back branch waist = 0 with the shoulder folded over beyond +-90 deg.
    let request = IkRequest::new(
        &model,
        Vector3::new(-0.6, 0.0, 0.5),
        OrientationGoal::Pitch(0.0),
    );
    let answer = solve_ik(&model, &request).unwrap();
    assert_eq!(answer.solutions.len(), 4);
    for s in &answer.solutions {
        for (j, v) in model.joints().iter().zip(&s.joints) {
            let [lo, hi] = j.limits();
            // Every angle is wrapped into its range whenever a 2 pi shift can do it.
            if !j.within_limits(*v) {
                assert!(!(lo..=hi).contains(&(v + std::f64::consts::TAU)));
                assert!(!(lo..=hi).contains(&(v - std::f64::consts::TAU)));
            }
        }
        assert_eq!(s.within_limits, s.violations.is_empty());
    }
    let back: Vec<_> = answer
        .solutions
        .iter()
        .filter(
            |s| matches!(s.branch, Some(SolutionBranch::Arm4(b)) if b.waist == WaistBranch::Back),
        )
        .collect();
    assert!(
        back.iter()
            .all(|s| !s.within_limits && s.violations.iter().any(|v| v.joint == 1))
    );
    let chosen = &answer.solutions[answer.chosen.unwrap()];
    assert!(chosen.within_limits);
    assert!((chosen.joints[0].abs() - std::f64::consts::PI).abs() < 1e-9);
}

#[test]
fn nearest_prefers_moving_the_small_joints() {
    let model = eggplant();
    let geo = ArmGeometry::from_model(&model).unwrap();
    let target = GripperTarget {
        position: Vector3::new(0.5, 0.1, 0.45),
        orientation: TargetOrientation::Pitch(0.0),
    };
    let sols = solve_arm(&geo, &target).unwrap();
    let mut cands: Vec<Vec<f64>> = sols.as_slice().iter().map(|s| s.joints.to_vec()).collect();
    let from = vec![0.0; 4];
    let w = pickarm_core::kinematics::ik::default_joint_weights(&model);
    assert_eq!(w, vec![4.0, 3.0, 2.0, 1.0]);
    let i = pickarm_core::kinematics::ik::choose_nearest(&model, &mut cands, &from, &w).unwrap();
    // Independent evaluation of the weighted cost over the in-limit candidates.
    let cost = |q: &[f64]| -> f64 { q.iter().zip(&w).map(|(a, b)| a.abs() * b).sum() };
    for (k, c) in cands.iter().enumerate() {
        let within = model
            .joints()
            .iter()
            .zip(c)
            .all(|(j, &v)| j.within_limits(v));
        if within {
            assert!(
                cost(&cands[i]) <= cost(c) + 1e-12,
                "candidate {k} is cheaper"
            );
        }
    }
    // Shortest with equal speeds minimises the largest joint move.
    let j = pickarm_core::kinematics::ik::choose_shortest(&model, &mut cands, &from, 1.0).unwrap();
    let tmax = |q: &[f64]| q.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for c in &cands {
        if model
            .joints()
            .iter()
            .zip(c)
            .all(|(jt, &v)| jt.within_limits(v))
        {
            assert!(tmax(&cands[j]) <= tmax(c) + 1e-12);
        }
    }
}

#[test]
fn models_outside_the_family_are_refused_with_a_reason() {
    let puma = pickarm_core::model::builtin_model("puma560").unwrap();
    match ArmGeometry::from_model(&puma) {
        Err(IkError::NotInFamily { reason }) => assert!(reason.contains("6 joints")),
        other => panic!("{other:?}"),
    }
}

/// A pitch of +-90 deg is straight up or down: defined on the waist axis too, where a
/// horizontal direction is not (the same target solves as with approach (0, 0, +-1)).
#[test]
fn vertical_pitch_on_the_waist_axis_is_the_vertical_approach() {
    let model = eggplant();
    let request = |orientation| IkRequest::new(&model, Vector3::new(0.0, 0.0, 1.22), orientation);
    let up = Vector3::new(0.0, 0.0, 1.0);
    for method in ["analytic", "numeric"] {
        let mut pitch = request(OrientationGoal::Pitch(std::f64::consts::FRAC_PI_2));
        let mut approach = request(OrientationGoal::Approach(up));
        if method == "numeric" {
            pitch.method = pickarm_core::kinematics::ik::IkMethod::Numeric;
            approach.method = pickarm_core::kinematics::ik::IkMethod::Numeric;
        }
        let by_pitch = solve_ik(&model, &pitch).expect(method);
        let by_approach = solve_ik(&model, &approach).expect(method);
        assert!(!by_pitch.solutions.is_empty(), "{method}");
        if method == "analytic" {
            assert_eq!(by_pitch.solutions.len(), by_approach.solutions.len());
        }
        for s in &by_pitch.solutions {
            let pose = gripper_pose(&model, &s.joints);
            assert!((pose.translation - request(OrientationGoal::Free).position).norm() < 1e-9);
            assert!((pose.rotation.column(2) - up).norm() < 1e-9, "{method}");
        }
    }
    // Off the vertical, the axis still has no horizontal direction.
    let tilted = request(OrientationGoal::Pitch(1.0));
    assert!(matches!(
        solve_ik(&model, &tilted),
        Err(IkError::PitchOnAxis)
    ));
}
