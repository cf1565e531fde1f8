//! Cost of the reachability decision per point, by verdict, on a box of points around
//! an arm: `cargo run --release -p pickarm-core --example reach_cost -- MODEL [horizontal|any|ax,ay,az] [TOL_DEG] [N]`
//! (MODEL a built-in name or a path; N points per side of the box, default 12).
use std::time::Instant;

use pickarm_core::kinematics::KinematicsData;
use pickarm_core::model::{UrdfOptions, load_model_with};
use pickarm_core::workspace::{Approach, ApproachRequirement, ReachChecker, Reachability};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let model_name = args.get(1).map_or("eggplant", String::as_str);
    let approach: Approach = args
        .get(2)
        .map_or("horizontal", String::as_str)
        .parse()
        .unwrap();
    let tol: f64 = args.get(3).map_or(0.0, |t| t.parse().unwrap());
    let n: usize = args.get(4).map_or(12, |t| t.parse().unwrap());
    let (model, _) = load_model_with(model_name, &UrdfOptions::default()).unwrap();
    let checker = ReachChecker::new(
        &model,
        ApproachRequirement {
            approach,
            tolerance: tol.to_radians(),
        },
    );
    let r = model.reach_bound();
    let base = model.world_from_base().translation;
    let mut data = KinematicsData::new(&model);
    let mut by: std::collections::BTreeMap<String, (usize, f64)> = Default::default();
    for i in 0..n {
        for j in 0..n {
            for k in 0..n {
                let f = |t: usize| -r + 2.0 * r * (t as f64 + 0.5) / n as f64;
                let p = base + nalgebra::Vector3::new(f(i), f(j), f(k)) * 0.8;
                let t0 = Instant::now();
                let v = checker.check(&mut data, p, None, false);
                let dt = t0.elapsed().as_secs_f64();
                let key = match v {
                    Reachability::Reachable { .. } => "reachable".to_string(),
                    Reachability::Unreachable(u) => u.name().to_string(),
                };
                if let Some((s, it)) = iterations_of_not_found(&model, &checker, p) {
                    let e = by.entry("~its/start (not found)".into()).or_default();
                    e.0 += s;
                    e.1 += it as f64 * 1e-6;
                }
                let e = by.entry(key).or_default();
                e.0 += 1;
                e.1 += dt;
            }
        }
    }
    for (k, (c, t)) in by {
        println!("{k:>20}: {c:6} points, {:9.1} us each", 1e6 * t / c as f64);
    }
}

#[allow(dead_code)]
fn iterations_of_not_found(
    model: &pickarm_core::model::Model,
    checker: &ReachChecker,
    p: nalgebra::Vector3<f64>,
) -> Option<(usize, usize)> {
    let req = checker.request(p, None);
    match pickarm_core::kinematics::ik::solve_ik(model, &req) {
        Err(pickarm_core::kinematics::ik::IkError::NotFound {
            starts, iterations, ..
        }) => Some((starts, iterations)),
        _ => None,
    }
}
