//! Every reported design reproduces: its files, written for `pickarm pick`, give the
//! metrics the search reported (1e-9 relative), for every point of the front.
use pickarm_core::codesign::{optimize_codesign, variant_files};
use pickarm_core::pick::{load_pick_task, plan_picks};

use super::apple_wall_study;
use crate::common::TempDir;

#[test]
fn every_front_point_reproduces_with_pick_on_its_written_files() {
    let study = apple_wall_study(8, 3);
    let report = optimize_codesign(&study).unwrap();
    assert!(!report.pareto.is_empty());
    let dir = TempDir::new("codesign-reproduce");
    for (k, point) in report.pareto.iter().enumerate() {
        let files = variant_files(&study, &point.values, &format!("design{k}")).unwrap();
        if let Some((name, text)) = &files.model {
            dir.write(name, text);
        }
        let scenario = dir.write(&format!("design{k}_scenario.toml"), &files.scenario);
        let task = load_pick_task(&scenario).unwrap_or_else(|e| panic!("{e:#}"));
        let pick = plan_picks(&task).unwrap().report;
        for (name, expected) in &point.metrics.0 {
            let got = match name.as_str() {
                "fruit_per_hour" => pick.fruit_per_hour,
                "harvest_rate" => pick.harvest_rate,
                "reach_sum" => {
                    let rows = task.model.dh_given().unwrap().rows();
                    rows[1].a() + rows[2].a()
                }
                other => panic!("metric {other} not compared"),
            };
            assert!(
                (got - expected).abs() <= 1e-9 * expected.abs(),
                "design {k} {name}: pick {got}, search {expected}"
            );
        }
    }
}

/// The design as written is scored on the scenario unchanged: its metrics are
/// `pickarm pick`'s on the example scenario.
#[test]
fn the_written_design_is_the_scenario_as_written() {
    let study = apple_wall_study(4, 0);
    let report = optimize_codesign(&study).unwrap();
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/examples/apple_wall.toml"
    );
    let pick = plan_picks(&load_pick_task(std::path::Path::new(path)).unwrap())
        .unwrap()
        .report;
    assert_eq!(
        report.base.metrics.get("fruit_per_hour"),
        Some(pick.fruit_per_hour)
    );
    assert_eq!(
        report.base.metrics.get("harvest_rate"),
        Some(pick.harvest_rate)
    );
    assert!((report.base.metrics.get("reach_sum").unwrap() - 1.0).abs() < 1e-12);
}
