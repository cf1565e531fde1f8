//! The paper model simulated for 5 s at 1 kHz (5000 steps): positions, velocities,
//! accelerations and driver torques at every step (target: <= 50 ms).
//! Run: `cargo bench -p pickarm-core --bench mbd`.
use std::hint::black_box;

use criterion::{Criterion, criterion_group, criterion_main};
use pickarm_core::mbd::{
    MechanismData, SimulationOptions, SolverOptions, assemble, load_mechanism, simulate,
    solve_acceleration, solve_forces, solve_position, solve_velocity,
};

fn paper_model(c: &mut Criterion) {
    let mech = load_mechanism("eggplant").expect("built-in model loads");
    let mut group = c.benchmark_group("eggplant 5 s at 1 kHz");
    group.sample_size(20);
    // The whole run as `pickarm simulate` does it: results recorded, violations found.
    let options = SimulationOptions {
        end: Some(5.0),
        steps: Some(5000),
        ..Default::default()
    };
    group.bench_function("simulate (5000 steps, results + violations)", |b| {
        b.iter(|| {
            simulate(&mech, black_box(&options))
                .expect("runs")
                .times
                .len()
        })
    });
    // The solver stages alone.
    let solver = SolverOptions::default();
    group.bench_function("solver stages (5000 steps)", |b| {
        b.iter(|| {
            let mut data = MechanismData::new(&mech);
            assemble(&mech, &mut data, &solver).expect("assembles");
            let mut sum = 0.0;
            for k in 0..=5000 {
                let t = 5.0 * k as f64 / 5000.0;
                if k > 0 {
                    solve_position(&mech, &mut data, t, &solver).expect("position");
                }
                solve_velocity(&mech, &mut data).expect("velocity");
                solve_acceleration(&mech, &mut data).expect("acceleration");
                solve_forces(&mech, &mut data).expect("forces");
                sum += data.time();
            }
            black_box(sum)
        })
    });
    group.finish();
}

criterion_group!(benches, paper_model);
criterion_main!(benches);
