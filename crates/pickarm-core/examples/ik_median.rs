//! Median per-target time and success rate of numeric full-pose IK on the PUMA 560 from
//! random initial guesses: `cargo run --release -p pickarm-core --example ik_median`.
use pickarm_core::kinematics::ik::{IkOptions, PoseTarget, TaskMask, solve_numeric};
use pickarm_core::kinematics::{KinematicsData, gripper_pose};
use pickarm_core::model::builtin_model;
use pickarm_core::rng::SplitMix64;

fn main() {
    for (name, mask) in [
        ("puma560", TaskMask::FullPose),
        ("ur5", TaskMask::FullPose),
        ("eggplant", TaskMask::PositionApproach),
    ] {
        let model = builtin_model(name).unwrap();
        let mut rng = SplitMix64::new(99);
        let mut data = KinematicsData::new(&model);
        let mut q = vec![0.0; model.dof()];
        let random = |rng: &mut SplitMix64| -> Vec<f64> {
            model
                .joints()
                .iter()
                .map(|j| {
                    let [lo, hi] = j.limits();
                    rng.uniform(lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI))
                })
                .collect()
        };
        let (mut times, mut ok) = (Vec::new(), 0);
        let n = 5000;
        for _ in 0..n {
            let (goal, start) = (random(&mut rng), random(&mut rng));
            let pose = gripper_pose(&model, &goal);
            let target = match mask {
                TaskMask::PositionApproach => {
                    PoseTarget::position_approach(pose.translation, pose.rotation.column(2).into())
                }
                _ => PoseTarget::new(pose),
            };
            let t = std::time::Instant::now();
            let r = solve_numeric(
                &model,
                &mut data,
                &target,
                mask,
                &start,
                &IkOptions::default(),
                &mut q,
            );
            times.push(t.elapsed().as_secs_f64() * 1e6);
            ok += r.is_ok() as usize;
        }
        times.sort_by(f64::total_cmp);
        println!(
            "{name} {mask:?}: success {:.2} % of {n}, median {:.1} us, p90 {:.1} us, mean {:.1} us",
            100.0 * ok as f64 / n as f64,
            times[n / 2],
            times[n * 9 / 10],
            times.iter().sum::<f64>() / n as f64
        );
    }
}
