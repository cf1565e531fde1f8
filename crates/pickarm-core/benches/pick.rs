//! A 1000-fruit picking task (target: under 2 s on 2 cores): the example eggplant row
//! grown to 400 plants along 160 m, the platform stopping every 0.8 m (201 stops),
//! optimized order; feasibility of every fruit, the three orders built and timed.
//! Run: `cargo bench -p pickarm-core --bench pick`.
use std::hint::black_box;
use std::path::Path;

use criterion::{Criterion, criterion_group, criterion_main};
use pickarm_core::pick::{compile_pick_task, parse_scenario_str, plan_picks};

/// The example scenario with the row and the stops extended.
fn long_row() -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("models/eggplant_row.toml");
    let text = std::fs::read_to_string(path).expect("example scenario");
    let stops: Vec<String> = (0..=200).map(|k| (800 * k).to_string()).collect();
    let out = text
        .replace("x = [-400, 2000]", "x = [-400, 160000]")
        .replace(
            "stops = [0, 800, 1600]",
            &format!("stops = [{}]", stops.join(", ")),
        );
    assert!(
        out.contains("x = [-400, 160000]") && out.contains(", 160000]"),
        "the example's row and stops changed"
    );
    out
}

fn thousand_fruit(c: &mut Criterion) {
    let text = long_row();
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("models");
    let scenario = parse_scenario_str(&text, "long_row.toml", Some(&dir)).expect("parses");
    assert!(
        (950..=1050).contains(&scenario.fruits.len()),
        "{} fruit",
        scenario.fruits.len()
    );
    let task = compile_pick_task(scenario).expect("compiles");
    let mut group = c.benchmark_group("pick");
    group.sample_size(10);
    group.bench_function("eggplant_row_1000_fruit", |b| {
        b.iter(|| plan_picks(black_box(&task)).expect("plans").report.picked)
    });
    group.finish();
}

criterion_group!(benches, thousand_fruit);
criterion_main!(benches);
