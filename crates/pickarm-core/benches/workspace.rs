//! Workspace sampling of the eggplant arm: joint samples per second (issue 6 target:
//! >= 20 M/s on 2 cores).
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pickarm_core::model::builtin_model;
use pickarm_core::workspace::{WorkspaceOptions, compute_workspace};

fn sampling(c: &mut Criterion) {
    let model = builtin_model("eggplant").expect("built-in model");
    let mut group = c.benchmark_group("workspace");
    let samples = 4_000_000;
    group.throughput(Throughput::Elements(samples));
    group.sample_size(10);
    for (name, voxel_cells) in [("section", 0), ("section+voxels", 96)] {
        let options = WorkspaceOptions {
            samples,
            voxel_cells,
            ..WorkspaceOptions::default()
        };
        group.bench_function(name, |b| {
            b.iter(|| compute_workspace(&model, &options).expect("sampling"))
        });
    }
    group.finish();
}

criterion_group!(benches, sampling);
criterion_main!(benches);
