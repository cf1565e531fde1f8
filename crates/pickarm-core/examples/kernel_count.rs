//! Runs the FK and Jacobian kernels a fixed number of times, for instruction counts under
//! `valgrind --tool=callgrind` (deterministic, unlike timings on a shared machine):
//! `cargo build --release --example kernel_count && valgrind --tool=callgrind
//! target/release/examples/kernel_count fk eggplant`.
use std::hint::black_box;

use pickarm_core::kinematics::{JacobianFrame, KinematicsData, compute_jacobian, gripper_pose};
use pickarm_core::model::builtin_model;
use pickarm_core::rng::SplitMix64;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let what = args.get(1).map_or("fk", |s| s.as_str());
    let name = args.get(2).map_or("eggplant", |s| s.as_str());
    let reps: usize = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(100_000);
    let model = builtin_model(name).expect("built-in model");
    let mut rng = SplitMix64::new(7);
    let qs: Vec<Vec<f64>> = (0..1024)
        .map(|_| (0..model.dof()).map(|_| rng.uniform(-3.0, 3.0)).collect())
        .collect();
    let mut data = KinematicsData::new(&model);
    let mut acc = 0.0;
    let targets: Vec<pickarm_core::spatial::Pose> =
        qs.iter().map(|q| gripper_pose(&model, q)).collect();
    for i in 0..reps {
        let q = &qs[i & 1023];
        match what {
            "fk" => acc += black_box(gripper_pose(&model, black_box(q))).translation.x,
            "ik" => {
                let t = &targets[i & 1023];
                let n = if let Some(geo) = model.arm_geometry() {
                    let target = pickarm_core::kinematics::ik::GripperTarget {
                        position: t.translation,
                        orientation: pickarm_core::kinematics::ik::TargetOrientation::Approach(
                            t.rotation.column(2).into(),
                        ),
                    };
                    pickarm_core::kinematics::ik::solve_arm(geo, black_box(&target))
                        .map_or(0, |s| s.len())
                } else {
                    pickarm_core::kinematics::ik::solve_six(
                        model.six_geometry().unwrap(),
                        black_box(t),
                    )
                    .len()
                };
                acc += n as f64;
            }
            _ => {
                compute_jacobian(&model, &mut data, black_box(q), JacobianFrame::World);
                acc += data_first(&data);
            }
        }
    }
    println!("{acc}");
}

fn data_first(d: &KinematicsData) -> f64 {
    pickarm_core::kinematics::get_jacobian(d)[(0, 0)]
}
