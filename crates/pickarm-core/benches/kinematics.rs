//! Kinematics benchmarks: FK, Jacobian, analytic and numeric IK, on the eggplant arm
//! (4-DOF) and the PUMA 560 (6-DOF). Run: `cargo bench -p pickarm-core --bench kinematics`.
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use pickarm_core::kinematics::ik::{
    ArmGeometry, GripperTarget, IkMethod, IkOptions, IkRequest, OrientationGoal, PoseTarget,
    TargetOrientation, TaskMask, solve_arm, solve_ik_with, solve_numeric, solve_six,
};
use pickarm_core::kinematics::{
    JacobianFrame, KinematicsData, compute_forward_kinematics, compute_jacobian, gripper_pose,
};
use pickarm_core::model::{Model, builtin_model};
use pickarm_core::rng::SplitMix64;

fn random_configs(model: &Model, count: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut rng = SplitMix64::new(seed);
    (0..count)
        .map(|_| {
            model
                .joints()
                .iter()
                .map(|j| {
                    let [lo, hi] = j.limits();
                    rng.uniform(lo.max(-3.1), hi.min(3.1))
                })
                .collect()
        })
        .collect()
}

fn kinematics(c: &mut Criterion) {
    for name in ["eggplant", "puma560"] {
        let model = builtin_model(name).unwrap();
        let qs = random_configs(&model, 1024, 7);
        let mut data = KinematicsData::new(&model);
        let mut k = 0;
        c.bench_function(&format!("{name}/fk_gripper_pose"), |b| {
            b.iter(|| {
                k = (k + 1) & 1023;
                black_box(gripper_pose(&model, black_box(&qs[k])))
            })
        });
        c.bench_function(&format!("{name}/fk_all_frames"), |b| {
            b.iter(|| {
                k = (k + 1) & 1023;
                compute_forward_kinematics(&model, &mut data, black_box(&qs[k]));
            })
        });
        c.bench_function(&format!("{name}/jacobian_world"), |b| {
            b.iter(|| {
                k = (k + 1) & 1023;
                compute_jacobian(&model, &mut data, black_box(&qs[k]), JacobianFrame::World);
            })
        });
    }

    // Analytic IK, all solutions, at targets made by FK of random configurations.
    let model = builtin_model("eggplant").unwrap();
    let geo = ArmGeometry::from_model(&model).unwrap();
    let targets: Vec<GripperTarget> = random_configs(&model, 1024, 8)
        .iter()
        .map(|q| {
            let p = gripper_pose(&model, q);
            GripperTarget {
                position: p.translation,
                orientation: TargetOrientation::Approach(p.rotation.column(2).into()),
            }
        })
        .collect();
    let mut k = 0;
    c.bench_function("eggplant/ik_analytic_all_solutions", |b| {
        b.iter(|| {
            k = (k + 1) & 1023;
            black_box(solve_arm(&geo, black_box(&targets[k])).unwrap())
        })
    });

    // Every analytic solution of the 6R arms (spherical wrist, three parallel axes).
    for name in ["puma560", "ur5"] {
        let model = builtin_model(name).unwrap();
        let geo = model.six_geometry().expect("a 6R family").clone();
        let targets: Vec<_> = random_configs(&model, 1024, 11)
            .iter()
            .map(|q| gripper_pose(&model, q))
            .collect();
        let mut k = 0;
        c.bench_function(&format!("{name}/ik_analytic_all_solutions"), |b| {
            b.iter(|| {
                k = (k + 1) & 1023;
                black_box(solve_six(&geo, black_box(&targets[k])))
            })
        });
    }
    // The full request: every solution verified by FK, each configuration listed once,
    // limit-checked, one chosen.
    for name in ["eggplant", "puma560", "ur5"] {
        let model = builtin_model(name).unwrap();
        let mut data = KinematicsData::new(&model);
        let requests: Vec<IkRequest> = random_configs(&model, 256, 12)
            .iter()
            .map(|q| {
                let p = gripper_pose(&model, q);
                let orientation = if name == "eggplant" {
                    OrientationGoal::Approach(p.rotation.column(2).into())
                } else {
                    OrientationGoal::Rotation(p.rotation)
                };
                IkRequest {
                    method: IkMethod::Auto,
                    ..IkRequest::new(&model, p.translation, orientation)
                }
            })
            .collect();
        let mut k = 0;
        c.bench_function(&format!("{name}/ik_solve_verified"), |b| {
            b.iter(|| {
                k = (k + 1) & 255;
                black_box(
                    solve_ik_with(&model, &mut data, black_box(&requests[k]))
                        .map(|a| a.solutions.len()),
                )
            })
        });
    }

    // Numeric IK from random initial guesses.
    for (name, mask) in [
        ("eggplant", TaskMask::PositionApproach),
        ("puma560", TaskMask::FullPose),
    ] {
        let model = builtin_model(name).unwrap();
        let goals = random_configs(&model, 256, 9);
        let starts = random_configs(&model, 256, 10);
        let targets: Vec<PoseTarget> = goals
            .iter()
            .map(|q| {
                let p = gripper_pose(&model, q);
                match mask {
                    TaskMask::PositionApproach => {
                        PoseTarget::position_approach(p.translation, p.rotation.column(2).into())
                    }
                    _ => PoseTarget::new(p),
                }
            })
            .collect();
        let mut data = KinematicsData::new(&model);
        let mut q = vec![0.0; model.dof()];
        let options = IkOptions::default();
        let mut k = 0;
        c.bench_function(&format!("{name}/ik_numeric_{mask:?}"), |b| {
            b.iter(|| {
                k = (k + 1) & 255;
                let r = solve_numeric(
                    &model,
                    &mut data,
                    &targets[k],
                    mask,
                    &starts[k],
                    &options,
                    &mut q,
                );
                black_box(r.is_ok())
            })
        });
    }
}

criterion_group!(benches, kinematics);
criterion_main!(benches);
