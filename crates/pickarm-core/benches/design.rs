//! One design of the apple-wall co-design study scored on its 30-fruit picking task
//! (target: at least 100 designs per second on 2 cores): the variant compiled from the
//! edited specs, every fruit's feasibility (IK, collisions), the three orders built and
//! timed (Ruckig), the metrics measured. `codesign_eval` is one design on the calling
//! thread (its inner loops in parallel); `codesign_eval_batch16` scores 16 different
//! designs in parallel, as a generation of the search does (throughput = 16 / time).
//! Run: `cargo bench -p pickarm-core --bench design`.
use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pickarm_core::codesign::{evaluate_design, load_codesign_study};
use rayon::prelude::*;

fn codesign_eval(c: &mut Criterion) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/examples/apple_wall_study.toml");
    let study = load_codesign_study(&path).expect("the example study loads");
    assert_eq!(study.base_task.scenario.fruits.len(), 30);
    // The chosen design of the example's front, and 16 designs around it.
    let chosen = vec![400.0, 470.0, 780.0, 560.0, 1.5];
    let designs: Vec<Vec<f64>> = (0..16)
        .map(|k| {
            let k = k as f64;
            vec![
                400.0 + 20.0 * (k % 4.0),
                470.0 + 10.0 * k,
                600.0 + 10.0 * k,
                560.0 + 20.0 * (k % 5.0),
                1.0 + 0.25 * (k % 3.0),
            ]
        })
        .collect();
    let mut group = c.benchmark_group("design");
    group.sample_size(20);
    group.bench_function("codesign_eval", |b| {
        b.iter(|| evaluate_design(&study, black_box(&chosen)).metrics[0])
    });
    group.throughput(Throughput::Elements(16));
    group.bench_function("codesign_eval_batch16", |b| {
        b.iter(|| {
            designs
                .par_iter()
                .map(|x| evaluate_design(&study, black_box(x)).metrics[0])
                .sum::<f64>()
        })
    });
    group.finish();
}

criterion_group!(benches, codesign_eval);
criterion_main!(benches);
