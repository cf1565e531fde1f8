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

/// A metre-unit URDF arm (the SO-100): a joint-origin variable writes the URDF with
/// that `<origin>` replaced, and `pick` on the written files gives the design's metrics.
#[test]
fn a_urdf_joint_origin_design_reproduces_from_its_written_urdf() {
    let dir = TempDir::new("codesign-urdf");
    let urdf = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/fixtures/urdf/so100/so100.urdf"
    );
    dir.write(
        "fruit.csv",
        "id,x,y,z\nf1,0.0,-0.20,0.05\nf2,0.05,-0.22,0.04\nf3,-0.05,-0.21,0.06\nf4,0.08,-0.18,0.03\n",
    );
    dir.write(
        "task.toml",
        &format!(
            "name = \"so100\"\nmodel = \"{urdf}\"\ntip = \"gripper\"\n[units]\nlength = \"m\"\nangle = \"rad\"\n\
             [fruits]\nfile = \"fruit.csv\"\nradius = 0.015\n[approach]\ndirection = [0, 0, -1]\npre_grasp = 0.04\n\
             speed = 0.1\nacceleration = 0.5\ntolerance = 0.8\n[home]\njoints = [0, 1.0, -1.0, 0, 0]\n\
             [drop]\njoints = [1.2, 1.0, -1.0, 0, 0]\n[obstacles]\nfloor = -0.01\nlink_radius = 0.01\n"
        ),
    );
    let study = super::study_in(
        &dir,
        "scenario = \"task.toml\"\n[[variables]]\nname = \"forearm_z\"\njoint = \"wrist_flex\"\nfield = \"z\"\n\
         bounds = [0.10, 0.18]\n[[variables]]\nname = \"yaw\"\nkind = \"base\"\nfield = \"yaw\"\nbounds = [-0.5, 0.5]\n\
         [[variables]]\nname = \"forearm_roll\"\njoint = \"wrist_flex\"\nfield = \"roll\"\nbounds = [-1.2, -0.8]\n\
         [[objectives]]\nmetric = \"fruit_per_hour\"\nsense = \"max\"\n[[objectives]]\nmetric = \"reach_sum\"\nsense = \"min\"\n",
    );
    let values = [0.1234567, -0.3, -1.1];
    let score = pickarm_core::codesign::evaluate_design(&study, &values);
    assert!(score.feasible, "{:?}", score.reason);
    let (model, _) = study.variant(&values).unwrap();
    let files = variant_files(&study, &values, "v").unwrap();
    let (name, text) = files.model.expect("the arm changed");
    assert!(
        name.ends_with(".urdf") && text.contains("xyz=\"0 0.0052 0.1234567\""),
        "{text}"
    );
    let out = TempDir::new("codesign-urdf-out");
    out.write(&name, &text);
    let scenario = out.write("v_scenario.toml", &files.scenario);
    let task = load_pick_task(&scenario).unwrap();
    // The written URDF is the variant's arm, and pick gives the design's fruit per hour.
    let q = [0.3, 1.1, -0.9, 0.2, 0.1];
    let (a, b) = (
        pickarm_core::kinematics::gripper_pose(&model, &q),
        pickarm_core::kinematics::gripper_pose(&task.model, &q),
    );
    assert!((a.translation - b.translation).norm() < 1e-15);
    let pick = plan_picks(&task).unwrap().report;
    assert_eq!(Some(pick.fruit_per_hour), Some(score.metrics[0]));
    assert!((score.metrics[1] - 0.1234567).abs() < 1e-15);
    // The gripper's own joint is off the chain the scenario picks: an error.
    let off = std::fs::read_to_string(dir.join("study.toml"))
        .unwrap()
        .replace(
            "joint = \"wrist_flex\"\nfield = \"z\"",
            "joint = \"gripper\"\nfield = \"z\"",
        );
    let path = dir.write("off.toml", &off);
    let e = pickarm_core::codesign::parse_codesign_str(
        &off,
        &path.display().to_string(),
        Some(dir.path()),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("is not on the chain"), "{e}");
}
