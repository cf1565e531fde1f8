//! Numeric IK: success rates on reachable targets, honesty on unreachable ones.
use nalgebra::Vector3;
use pickarm_core::kinematics::ik::{IkError, IkOptions, PoseTarget, TaskMask, solve_numeric};
use pickarm_core::kinematics::{KinematicsData, gripper_pose};
use pickarm_core::model::{Model, builtin_model};
use pickarm_core::rng::SplitMix64;

use crate::common::{eggplant, random_q};

/// Solves `count` targets made by FK of random in-limit configurations, from random
/// initial guesses; returns the success rate, checking every reported success.
fn success_rate(model: &Model, mask: TaskMask, count: usize, seed: u64) -> f64 {
    let mut rng = SplitMix64::new(seed);
    let mut data = KinematicsData::new(model);
    let mut q = vec![0.0; model.dof()];
    let options = IkOptions {
        seed,
        ..IkOptions::default()
    };
    let mut ok = 0;
    for _ in 0..count {
        let q_true = random_q(model, &mut rng);
        let q0 = random_q(model, &mut rng);
        let pose = gripper_pose(model, &q_true);
        let target = match mask {
            TaskMask::PositionApproach => {
                PoseTarget::position_approach(pose.translation, pose.rotation.column(2).into())
            }
            _ => PoseTarget::new(pose),
        };
        if let Ok(report) = solve_numeric(model, &mut data, &target, mask, &q0, &options, &mut q) {
            let reached = gripper_pose(model, &q);
            let pos = (reached.translation - pose.translation).norm();
            assert!(
                pos <= options.position_tolerance * 1.0001,
                "claimed success at {pos} m"
            );
            assert!(report.position_error <= options.position_tolerance);
            match mask {
                TaskMask::PositionApproach => {
                    assert!((reached.rotation.column(2) - pose.rotation.column(2)).norm() < 1e-8)
                }
                TaskMask::FullPose => assert!((reached.rotation - pose.rotation).amax() < 1e-8),
                TaskMask::Position => {}
            }
            for (j, v) in model.joints().iter().zip(&q) {
                assert!(j.within_limits(*v));
            }
            ok += 1;
        }
    }
    ok as f64 / count as f64
}

#[test]
fn four_dof_position_and_approach_success_rate() {
    let rate = success_rate(&eggplant(), TaskMask::PositionApproach, 1000, 21);
    println!(
        "eggplant position+approach success rate: {:.2} %",
        rate * 100.0
    );
    assert!(rate >= 0.99, "success rate {rate}");
}

#[test]
fn puma560_full_pose_success_rate() {
    let rate = success_rate(
        &builtin_model("puma560").unwrap(),
        TaskMask::FullPose,
        1000,
        22,
    );
    println!("PUMA 560 full-pose success rate: {:.2} %", rate * 100.0);
    assert!(rate >= 0.995, "success rate {rate}");
}

#[test]
fn ur5_full_pose_success_rate() {
    let rate = success_rate(&builtin_model("ur5").unwrap(), TaskMask::FullPose, 1000, 23);
    println!("UR5 full-pose success rate: {:.2} %", rate * 100.0);
    assert!(rate >= 0.995, "success rate {rate}");
}

#[test]
fn position_only_success_rate() {
    let rate = success_rate(&eggplant(), TaskMask::Position, 500, 24);
    assert!(rate >= 0.99, "success rate {rate}");
}

#[test]
fn unreachable_targets_are_never_reported_solved() {
    let model = eggplant();
    let mut data = KinematicsData::new(&model);
    let mut q = vec![0.0; 4];
    let options = IkOptions {
        max_starts: 10,
        ..IkOptions::default()
    };
    let mut rng = SplitMix64::new(25);
    for _ in 0..50 {
        // Beyond the 880 mm reach from the shoulder.
        let dir = Vector3::new(
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        )
        .normalize();
        let p = Vector3::new(0.0, 0.0, 0.34) + dir * rng.uniform(0.9, 2.0);
        let target = PoseTarget::position_approach(p, dir);
        match solve_numeric(
            &model,
            &mut data,
            &target,
            TaskMask::PositionApproach,
            &[0.0; 4],
            &options,
            &mut q,
        ) {
            Err(IkError::NotConverged { position_error, .. }) => {
                assert!(position_error > 0.019, "residual {position_error}");
            }
            other => panic!("unreachable target reported as {other:?}"),
        }
    }
    // A reachable position with an orientation a 4-DOF arm cannot take (approach out
    // of the arm plane, full-pose mask).
    let pose = gripper_pose(&model, &[0.3, 0.2, -0.5, 0.4]);
    let twisted = pickarm_core::spatial::Pose::new(
        pose.rotation * nalgebra::Rotation3::from_axis_angle(&Vector3::x_axis(), 0.5).matrix(),
        pose.translation,
    );
    let r = solve_numeric(
        &model,
        &mut data,
        &PoseTarget::new(twisted),
        TaskMask::FullPose,
        &[0.0; 4],
        &options,
        &mut q,
    );
    assert!(matches!(r, Err(IkError::NotConverged { .. })), "{r:?}");
}

#[test]
fn inputs_are_checked() {
    let model = eggplant();
    let mut data = KinematicsData::new(&model);
    let mut q = vec![0.0; 3];
    let target = PoseTarget::position_approach(Vector3::new(0.6, 0.0, 0.5), Vector3::x());
    let r = solve_numeric(
        &model,
        &mut data,
        &target,
        TaskMask::Position,
        &[0.0; 4],
        &IkOptions::default(),
        &mut q,
    );
    assert_eq!(
        r,
        Err(IkError::WrongJointCount {
            expected: 4,
            got: 3
        })
    );
}
