//! How often the reachability decision finds targets that are reachable by
//! construction (the gripper pose of a seeded random configuration inside the limits),
//! and at what cost: `cargo run --release -p pickarm-core --example reach_found -- MODEL
//! [--tip LINK] [approach|rpy|position|cone:DEG] [N] [STARTS]`.
use std::time::Instant;

use pickarm_core::kinematics::gripper_pose;
use pickarm_core::kinematics::ik::{IkOptions, IkRequest, IkSearch, OrientationGoal, solve_ik};
use pickarm_core::model::{UrdfOptions, load_model_with};
use pickarm_core::rng::SplitMix64;

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let mut options = UrdfOptions::default();
    if let Some(i) = args.iter().position(|a| a == "--tip") {
        options.tip = Some(args[i + 1].clone());
        args.drain(i..i + 2);
    }
    let (model, _) = load_model_with(&args[0], &options).unwrap();
    let goal = args.get(1).map_or("approach", String::as_str).to_string();
    let n: usize = args.get(2).map_or(200, |t| t.parse().unwrap());
    let starts: usize = args
        .get(3)
        .map_or(IkOptions::default().max_starts, |t| t.parse().unwrap());
    let mut rng = SplitMix64::new(2026);
    let (mut found, mut time) = (0usize, 0.0f64);
    let mut failures = Vec::new();
    for _ in 0..n {
        let q: Vec<f64> = model
            .joints()
            .iter()
            .map(|j| {
                let [lo, hi] = j.limits();
                rng.uniform(lo.max(-std::f64::consts::PI), hi.min(std::f64::consts::PI))
            })
            .collect();
        let pose = gripper_pose(&model, &q);
        let a = pose.rotation.column(2).into_owned();
        let (orientation, tolerance) = match goal.as_str() {
            "rpy" => (OrientationGoal::Rotation(pose.rotation), 0.0),
            "position" => (OrientationGoal::Free, 0.0),
            g if g.starts_with("cone:") => {
                // Tilt the wanted approach by 0.6 of the cone: still reachable.
                let deg: f64 = g[5..].parse().unwrap();
                let tilt = nalgebra::Rotation3::from_axis_angle(
                    &nalgebra::Unit::new_normalize(
                        a.cross(&nalgebra::Vector3::new(0.3, -0.7, 0.2)),
                    ),
                    0.6 * deg.to_radians(),
                );
                (OrientationGoal::Approach(tilt * a), deg.to_radians())
            }
            _ => (OrientationGoal::Approach(a), 0.0),
        };
        let request = IkRequest {
            tolerance,
            search: IkSearch::First,
            options: IkOptions {
                max_starts: starts,
                ..IkOptions::default()
            },
            ..IkRequest::new(&model, pose.translation, orientation)
        };
        let t0 = Instant::now();
        let r = solve_ik(&model, &request);
        time += t0.elapsed().as_secs_f64();
        match r {
            Ok(a) if a.chosen.is_some() => found += 1,
            other => failures.push(match other {
                Ok(_) => "outside limits".to_string(),
                Err(e) => e.to_string().chars().take(90).collect(),
            }),
        }
    }
    println!(
        "{}: {found}/{n} found ({goal}, {starts} starts), {:.1} us per target",
        model.name(),
        1e6 * time / n as f64
    );
    for f in failures.iter().take(5) {
        println!("  miss: {f}");
    }
}
