//! `pick` and the picking part of `demo`: the JSON contract (segments back to back, FK
//! at every grasp, outcome counts), the files of `--out`, located scenario errors, and
//! the demo's picking section equal to what `pick` prints.
use crate::run::{pickarm, stderr, stdout, temp_dir};
use serde_json::Value;

fn pick_json(args: &[&str]) -> Value {
    let o = pickarm(&[&["pick"], args, &["--json"]].concat());
    assert!(o.status.success(), "{}", stderr(&o));
    serde_json::from_str(&stdout(&o)).expect("pick --json is JSON")
}

/// The built-in example and the shipped file are the same scenario; the JSON keeps the
/// issue's keys, segments are back to back, picked fruit have FK-checked grasps.
#[test]
fn pick_json_contract_on_the_example_row() {
    let builtin = pick_json(&["eggplant-row"]);
    let file = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../models/eggplant_row.toml"
    );
    let from_file = pick_json(&[file]);
    assert_eq!(builtin["picks"], from_file["picks"]);
    for key in [
        "fruits",
        "picked",
        "harvest_rate",
        "total_time",
        "mean_cycle_time",
        "fruit_per_hour",
        "breakdown",
        "order",
        "picks",
    ] {
        assert!(builtin.get(key).is_some(), "missing {key}");
    }
    let picks = builtin["picks"].as_array().unwrap();
    assert_eq!(picks.len() as u64, builtin["fruits"].as_u64().unwrap());
    let picked = picks.iter().filter(|p| p["picked"] == true).count();
    assert_eq!(picked as u64, builtin["picked"].as_u64().unwrap());
    // Segments back to back over the whole run (in the run's order), summing to the
    // total time; the breakdown sums to it too.
    let order: Vec<&str> = builtin["order"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap())
        .collect();
    let mut end: Option<f64> = None;
    for id in &order {
        let p = picks.iter().find(|p| p["id"] == *id).unwrap();
        for seg in p["segments"].as_array().unwrap() {
            let start = seg["start"].as_f64().unwrap();
            if let Some(e) = end {
                assert!((start - e).abs() < 1e-9, "{id}: gap at {start} after {e}");
            }
            end = Some(start + seg["duration"].as_f64().unwrap());
        }
    }
    let total = builtin["total_time"].as_f64().unwrap();
    let sum: f64 = builtin["breakdown"]
        .as_object()
        .unwrap()
        .values()
        .map(|v| v.as_f64().unwrap())
        .sum();
    assert!((sum - total).abs() < 1e-6, "{sum} vs {total}");
    assert!(end.unwrap() <= total + 1e-9);
    // Every picked fruit's grasp joints put the gripper on the fruit (`fk`, m): the
    // robot stands at the world origin at stop 0 and drives along x, the example's
    // stops being 0, 0.8 and 1.6 m.
    for p in picks.iter().filter(|p| p["picked"] == true) {
        let shift = 0.8 * p["stop"].as_f64().unwrap();
        let q: Vec<String> = p["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| format!("{}", v.as_f64().unwrap()))
            .collect();
        let o = pickarm(&["fk", "--joints", &q.join(","), "--json"]);
        assert!(o.status.success(), "{}", stderr(&o));
        let fk: Value = serde_json::from_str(&stdout(&o)).unwrap();
        let pos = fk["tool"]["position"].as_array().unwrap();
        for (k, (a, b)) in pos
            .iter()
            .zip(p["position"].as_array().unwrap())
            .enumerate()
        {
            let a = a.as_f64().unwrap() + if k == 0 { shift } else { 0.0 };
            assert!(
                (a - b.as_f64().unwrap()).abs() < 1e-6,
                "{}: gripper {pos:?} vs fruit {}",
                p["id"],
                p["position"]
            );
        }
    }
    // Every unpicked fruit says why.
    for p in picks.iter().filter(|p| p["picked"] == false) {
        assert!(p["reason"].as_str().is_some_and(|r| !r.is_empty()));
    }
}

#[test]
fn pick_out_writes_every_file_and_bad_scenarios_exit_2() {
    let dir = temp_dir("pick-out");
    let out = dir.join("run");
    let o = pickarm(&["pick", "eggplant-row", "--out", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for f in [
        "picks.csv",
        "summary.json",
        "trajectory.csv",
        "pick_map_top.svg",
        "pick_map_top.png",
        "pick_map_side.svg",
        "pick_cycle_times.svg",
        "pick_breakdown.png",
        "pick.gif",
        "pick.glb",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    // The scenario of the issue, word for word, runs on a fruit CSV of ours; the same
    // with a missing CSV is a located error.
    let issue = "name = \"row-1\"\nmodel = \"eggplant\"\norder = \"optimized\"\n\
        [units]\nlength = \"mm\"\nangle = \"deg\"\n[fruits]\nfile = \"fruits.csv\"\n\
        [approach]\ndirection = \"radial\"\npre_grasp = 80\nspeed = 200\nacceleration = 1000\n\
        [times]\ndetect = 0.0\ngrip = 0.5\ndetach = 1.0\nrelease = 0.3\n\
        [home]\njoints = [0, 30, -60, 30]\n[drop]\njoints = [90, 0, -30, 30]\nevery = 1\n";
    std::fs::write(
        dir.join("fruits.csv"),
        "id,x,y,z\na,500,100,450\nb,450,-150,400\nfar,3000,0,400\n",
    )
    .unwrap();
    let good = dir.join("row-1.toml");
    std::fs::write(&good, issue).unwrap();
    let r = pick_json(&[good.to_str().unwrap()]);
    assert_eq!(r["fruits"], 3);
    let far = r["picks"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["id"] == "far")
        .unwrap();
    assert_eq!(far["picked"], false);
    assert!(
        far["reason"].as_str().unwrap().contains("out of reach"),
        "{far}"
    );
    let bad = dir.join("bad.toml");
    std::fs::write(&bad, issue.replace("fruits.csv", "nowhere.csv")).unwrap();
    let o = pickarm(&["pick", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let e = stderr(&o);
    assert!(
        e.contains("bad.toml:8:") && e.contains("nowhere.csv"),
        "{e}"
    );
    let o = pickarm(&["pick", "no-such-scenario"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no-such-scenario"), "{}", stderr(&o));
    assert!(stdout(&o).is_empty());
}

/// `demo` runs the eggplant row: its `picking/summary.json` is what `pick eggplant-row
/// --json` prints, and the report's section quotes its numbers.
#[test]
fn demo_includes_the_picking_task() {
    let dir = temp_dir("demo-pick");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_pickarm"))
        .args(["demo", "--samples", "100000"])
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", stderr(&o));
    let out = dir.join("pickarm-out");
    let summary: Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("picking/summary.json")).unwrap())
            .unwrap();
    let direct = pick_json(&["eggplant-row"]);
    assert_eq!(summary, direct);
    let md = std::fs::read_to_string(out.join("report.md")).unwrap();
    let section = md
        .split("\n## Picking task\n")
        .nth(1)
        .expect("a Picking task section")
        .split("\n## ")
        .next()
        .unwrap();
    let picked = format!(
        "| fruit picked | {} of {} (",
        direct["picked"], direct["fruits"]
    );
    assert!(section.contains(&picked), "{section}");
    let total = format!(
        "| total time | {:.1} s |",
        direct["total_time"].as_f64().unwrap()
    );
    assert!(section.contains(&total), "{section}");
    assert!(section.contains("(picking/pick_map_top.svg)"));
    for p in direct["picks"].as_array().unwrap() {
        if p["picked"] == false {
            assert!(section.contains(p["reason"].as_str().unwrap()), "{section}");
        }
    }
    assert!(stdout(&o).contains("picking `eggplant-row`: "));
    // The picking run's own viewer: its scene with the glb of the whole run.
    let html = std::fs::read_to_string(out.join("report.html")).unwrap();
    assert!(html.contains("class=\"pickarm-viewer\" data-scene=\"pickarm-scene-2\""));
    let start = html
        .find("<script type=\"application/json\" id=\"pickarm-scene-2\">")
        .expect("picking scene");
    let scene = &html[start..];
    let scene = &scene[scene.find('>').unwrap() + 1..scene.find("</script>").unwrap()];
    let scene: Value = serde_json::from_str(&scene.replace("<\\/", "</")).unwrap();
    let times = scene["times"].as_array().unwrap();
    let last = times.last().unwrap().as_f64().unwrap();
    assert!((last - direct["total_time"].as_f64().unwrap()).abs() < 1e-6);
    assert!(scene["glb"].as_str().is_some_and(|g| g.len() > 1000));
}

/// One reachability verdict, fruit by fruit: a scenario's fruit file used as a zone
/// (`workspace --zone`) lists as unreached exactly the fruit `pick` leaves for a reach
/// reason (out of reach, approach impossible, outside the limits, not found), with the
/// same reason; the other fruit are picked or fail a later picking stage (the straight
/// approach, a collision). On the lift5 example arm (a prismatic lift under the 4-DOF
/// family: closed form over the held lift, numeric search otherwise) with fixed
/// approach vectors and cones, the radial approach and its zone name `horizontal`.
#[test]
fn zone_coverage_and_pick_agree_fruit_by_fruit() {
    let dir = temp_dir("pick-coverage");
    let model = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../pickarm-core/models/examples/lift5.toml"
    );
    // A 5 x 4 x 4 grid of fruit in front of the arm, numbered by row (no id column).
    let mut csv = String::from("x,y,z\n");
    for x in [600, 700, 800, 900, 1000] {
        for y in [-450, -150, 150, 450] {
            for z in [450, 750, 1050, 1350] {
                csv.push_str(&format!("{x},{y},{z}\n"));
            }
        }
    }
    std::fs::write(dir.join("fruit.csv"), csv).unwrap();
    let reach_reasons = [
        "out of reach",
        "too close",
        "approach impossible",
        "outside the joint limits",
        "no IK solution found",
    ];
    let cases = [
        ("[1, 0, 0]", "[1, 0, 0]", 20),
        ("[0, 1, 0]", "[0, 1, 0]", 60),
        ("[0.5, 0.5, -0.7]", "[0.5, 0.5, -0.7]", 30),
        ("\"radial\"", "\"horizontal\"", 0),
        ("\"radial\"", "\"horizontal\"", 15),
    ];
    let mut reached_somewhere = 0;
    let mut unreached_somewhere = 0;
    for (direction, approach, tolerance) in cases {
        let zone = dir.join("zone.toml");
        std::fs::write(
            &zone,
            format!(
                "[zone]\nunit = \"mm\"\npoints = \"fruit.csv\"\napproach = {approach}\ntolerance = {tolerance}\n"
            ),
        )
        .unwrap();
        let scenario = dir.join("task.toml");
        std::fs::write(
            &scenario,
            format!(
                "name = \"lift5\"\nmodel = \"{model}\"\norder = \"given\"\n[units]\nlength = \"mm\"\nangle = \"deg\"\n\
                 [fruits]\nfile = \"fruit.csv\"\n[approach]\ndirection = {direction}\ntolerance = {tolerance}\n\
                 [home]\njoints = [400, 0, 30, -60, 30]\n[drop]\njoints = [400, -90, 30, -60, 30]\nevery = 0\n"
            ),
        )
        .unwrap();
        let o = pickarm(&[
            "workspace",
            "-m",
            model,
            "--zone",
            zone.to_str().unwrap(),
            "--samples",
            "20000",
            "--dexterity-cells",
            "4",
            "--voxel-cells",
            "0",
            "--json",
        ]);
        assert!(o.status.success(), "{}", stderr(&o));
        let w: Value = serde_json::from_str(&stdout(&o)).unwrap();
        let coverage: std::collections::BTreeMap<String, String> =
            w["coverage_detail"]["unreached_points"]
                .as_array()
                .map(|a| {
                    a.iter()
                        .map(|p| {
                            (
                                p["id"].as_str().unwrap().to_string(),
                                p["reason"].as_str().unwrap().to_string(),
                            )
                        })
                        .collect()
                })
                .unwrap_or_default();
        let p = pick_json(&[scenario.to_str().unwrap()]);
        let picks = p["picks"].as_array().unwrap();
        assert_eq!(picks.len(), 80);
        let by_pick: std::collections::BTreeMap<String, String> = picks
            .iter()
            .filter(|f| f["picked"] == false)
            .map(|f| {
                (
                    f["id"].as_str().unwrap().to_string(),
                    f["reason"].as_str().unwrap().to_string(),
                )
            })
            .filter(|(_, reason)| reach_reasons.contains(&reason.as_str()))
            .collect();
        assert_eq!(
            coverage, by_pick,
            "direction {direction}, tolerance {tolerance}: coverage vs pick"
        );
        let covered = w["coverage_detail"]["covered"].as_u64().unwrap() as usize;
        assert_eq!(covered, 80 - coverage.len());
        reached_somewhere += covered;
        unreached_somewhere += coverage.len();
    }
    // The cases are not trivial: both verdicts occur.
    assert!(reached_somewhere > 40 && unreached_somewhere > 40);
}
