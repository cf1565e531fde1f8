//! `info`, `model`, `fk`, `ik`, `demo`.
use serde_json::Value;

use crate::run::{pickarm, stderr, stdout, temp_dir};

fn json(o: &std::process::Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("bad JSON ({e}): {}", stdout(o)))
}

#[test]
fn fk_json_contract_at_zero_and_a_bent_pose() {
    let o = pickarm(&["fk", "--joints", "0,0,0,0", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["model"], "eggplant");
    // The model's unit is a display hint: every number is SI (m, rad).
    assert_eq!(v["length_unit"], "mm");
    let p: Vec<f64> = v["tool"]["position"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    assert!((p[0] - 0.880).abs() < 1e-12 && p[1].abs() < 1e-12 && (p[2] - 0.340).abs() < 1e-12);
    let m = v["tool"]["matrix"].as_array().unwrap();
    assert_eq!(m.len(), 4);
    assert_eq!(m[3], serde_json::json!([0.0, 0.0, 0.0, 1.0]));
    assert_eq!(m[0][3], v["tool"]["position"][0]);
    // The approach (gripper z, third column) points along world x at zero, and `rpy`
    // rebuilds the matrix: R = Rz(yaw) Ry(pitch) Rx(roll).
    let r = |i: usize, j: usize| m[i][j].as_f64().unwrap();
    assert!((r(0, 2) - 1.0).abs() < 1e-12, "{m:?}");
    let rpy: Vec<f64> = (0..3)
        .map(|k| v["tool"]["rpy"][k].as_f64().unwrap())
        .collect();
    let (sr, cr) = rpy[0].sin_cos();
    let (sp, cp) = rpy[1].sin_cos();
    let (sy, cy) = rpy[2].sin_cos();
    let rebuilt = [
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ];
    for (i, row) in rebuilt.iter().enumerate() {
        for (j, x) in row.iter().enumerate() {
            assert!(
                (x - r(i, j)).abs() < 1e-12,
                "R[{i}][{j}]: {x} vs {}",
                r(i, j)
            );
        }
    }

    // Degrees with the d suffix; eq. 4: z = 340 + 350 sin 30 + 350 sin(-15) + 180 sin(-5) (mm).
    let o = pickarm(&["fk", "--joints", "0,30d,-45d,-40d", "--json", "--frames"]);
    let v = json(&o);
    let z = v["tool"]["position"][2].as_f64().unwrap();
    let expected = (340.0
        + 350.0 * 30f64.to_radians().sin()
        + 350.0 * (-15f64).to_radians().sin()
        + 180.0 * (-55f64).to_radians().sin())
        / 1000.0;
    assert!((z - expected).abs() < 1e-12, "{z} vs {expected}");
    let q1 = v["joints"][1].as_f64().unwrap();
    assert!((q1 - 30f64.to_radians()).abs() < 1e-15);
    let frames = v["frames"].as_array().unwrap();
    assert_eq!(frames.len(), 5);
    assert_eq!(frames[0]["name"], "base");
    assert_eq!(frames[4]["name"], "wrist");
}

#[test]
fn ik_json_contract_reachable() {
    let o = pickarm(&[
        "ik",
        "--position",
        "519.6152422706632,300,500",
        "--pitch",
        "0d",
        "--all",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["reachable"], true);
    let sols = v["solutions"].as_array().unwrap();
    assert_eq!(sols.len(), 4);
    let chosen = v["chosen"].as_u64().unwrap() as usize;
    assert_eq!(sols[chosen]["within_limits"], true);
    assert!(
        sols.iter()
            .all(|s| s["branch"]["waist"].is_string() && s["violations"].is_array())
    );
    // Waist 30 deg on the front branch.
    assert!((sols[0]["joints"][0].as_f64().unwrap() - 30f64.to_radians()).abs() < 1e-9);
    // Round trip through fk: the chosen solution puts the gripper on the target.
    let q: Vec<String> = sols[chosen]["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.to_string())
        .collect();
    let f = json(&pickarm(&["fk", "--joints", &q.join(","), "--json"]));
    let p = &f["tool"]["position"];
    assert!((p[0].as_f64().unwrap() - 0.5196152422706632).abs() < 1e-9);
    assert!((p[2].as_f64().unwrap() - 0.500).abs() < 1e-9);
    // Every solution reproduces the target (m) and the horizontal approach.
    for s in sols {
        assert!(s["position_error"].as_f64().unwrap() < 1e-10, "{s}");
    }
    assert_eq!(v["status"], "solved");
}

#[test]
fn ik_unreachable_exits_1_with_json_and_a_reason() {
    // 2000 mm from the base origin, beyond the 350 + 350 + 180 mm reach bound: proved.
    let o = pickarm(&["ik", "--position", "2000,0,340", "--pitch", "0", "--json"]);
    assert_eq!(o.status.code(), Some(1));
    let v = json(&o);
    assert_eq!(v["reachable"], false);
    assert_eq!(v["status"], "unreachable");
    assert_eq!(v["chosen"], Value::Null);
    assert!(v["solutions"].as_array().unwrap().is_empty());
    assert!(
        v["error"]
            .as_str()
            .unwrap()
            .contains("2000.0 mm from the base origin, beyond the arm's longest reach of 880.0 mm"),
        "{}",
        v["error"]
    );
    // Inside the bound: 300 mm out, 800 mm above the shoulder with a horizontal approach
    // puts the wrist point at (120, 800) mm from the shoulder, sqrt(120^2 + 800^2) - 700
    // = 108.9 mm beyond the annulus (in the model's unit).
    // That position is reachable pointing up: the approach is what is impossible.
    let o = pickarm(&["ik", "--position", "300,0,1140", "--pitch", "0", "--json"]);
    assert_eq!(o.status.code(), Some(1));
    let v = json(&o);
    assert_eq!(
        (v["reachable"].clone(), v["status"].clone()),
        (Value::Bool(false), Value::from("approach_impossible"))
    );
    let d = 120f64.hypot(800.0) - 700.0;
    assert!(
        v["error"]
            .as_str()
            .unwrap()
            .contains(&format!("{d:.1} mm outside")),
        "{}",
        v["error"]
    );
    assert!(
        stderr(&o).contains("outside the reachable annulus"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn ik_approach_out_of_plane_says_by_how_much() {
    let o = pickarm(&[
        "ik",
        "--position",
        "600,0,500",
        "--approach",
        "0.9848077530122081,0.17364817766693033,0",
    ]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        stderr(&o).contains("10.0000 deg out of the arm's vertical plane"),
        "{}",
        stderr(&o)
    );
}

#[test]
fn ik_numeric_on_a_6dof_arm() {
    // Target from fk of the PUMA 560, then numeric full-pose IK back.
    let f = json(&pickarm(&[
        "fk",
        "--model",
        "puma560",
        "--joints",
        "0.3,0.5,-0.4,0.2,0.6,-0.1",
        "--json",
    ]));
    let p: Vec<String> = f["tool"]["position"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.to_string())
        .collect();
    let o = pickarm(&[
        "ik",
        "--model",
        "puma560",
        "--position",
        &p.join(","),
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["solver"], "numeric");
    // A position-only goal leaves the 6-DOF arm three joints of freedom: distinct
    // numeric solutions (at most 4 from the seeded starts, and the one from --from),
    // each at the target by FK.
    let sols = v["solutions"].as_array().unwrap();
    assert!((1..=5).contains(&sols.len()), "{v}");
    for s in sols {
        let q: Vec<String> = s["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| x.to_string())
            .collect();
        let f = json(&pickarm(&[
            "fk",
            "--model",
            "puma560",
            "--joints",
            &q.join(","),
            "--json",
        ]));
        for k in 0..3 {
            let want: f64 = p[k].parse().unwrap();
            assert!((f["tool"]["position"][k].as_f64().unwrap() - want).abs() < 1e-9);
        }
    }
}

#[test]
fn bad_arguments_exit_2_naming_the_argument() {
    let o = pickarm(&["fk", "--joints", "0,30d,abc,0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("--joints value 3 (elbow): `abc` is not a number"),
        "{}",
        stderr(&o)
    );
    let o = pickarm(&["fk", "--joints", "0,0,0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("expected 4 comma-separated values"),
        "{}",
        stderr(&o)
    );
    let o = pickarm(&["fk", "--model", "nope", "--joints", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("built-in models: eggplant"),
        "{}",
        stderr(&o)
    );
    let o = pickarm(&["frobnicate"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn broken_model_file_reports_file_line_and_column() {
    let dir = temp_dir("broken");
    let path = dir.join("arm.toml");
    let text = String::from_utf8(pickarm(&["model", "eggplant"]).stdout).unwrap();
    assert!(text.contains("[[robot.links]]"));
    // Reverse the shoulder's limits.
    let bad = text.replacen("limits = [-90, 90]", "limits = [90, -90]", 1);
    std::fs::write(&path, &bad).unwrap();
    let line = bad
        .lines()
        .position(|l| l.contains("limits = [90, -90]"))
        .unwrap()
        + 1;
    let o = pickarm(&["info", "--model", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let expected = format!(
        "{}:{line}:10: link `shoulder`: limits reversed",
        path.display()
    );
    assert!(
        stderr(&o).contains(&expected),
        "{} (expected {expected})",
        stderr(&o)
    );
    // Unknown unit.
    std::fs::write(
        &path,
        text.replace("length = \"mm\"", "length = \"furlong\""),
    )
    .unwrap();
    let o = pickarm(&["info", "--model", path.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        stderr(&o).contains("unknown length unit `furlong`"),
        "{}",
        stderr(&o)
    );
    // The printed model itself loads and matches the built-in.
    std::fs::write(&path, &text).unwrap();
    let o = pickarm(&["info", "--model", path.to_str().unwrap()]);
    assert!(o.status.success());
    assert!(stdout(&o).contains("reach (sum of link offsets from the base): 880 mm"));
}

#[test]
fn unreachable_and_unconverged_targets_are_told_apart() {
    // The PUMA 560 has a closed form: 2 m away has no real solution, so it is known to
    // be unreachable.
    let o = pickarm(&[
        "ik",
        "--model",
        "puma560",
        "--position",
        "2,0,0",
        "--rpy",
        "0,180d,0",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["solver"], "analytic");
    assert_eq!(v["reachable"], false);
    assert_eq!(v["status"], "unreachable");
    // The eggplant arm cannot hold most full poses: the numeric search finds none, and
    // the position alone is reachable, which is said without claiming a proof.
    let o = pickarm(&[
        "ik",
        "--position",
        "500,0,340",
        "--rpy",
        "0,90d,30d",
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1), "{}", stderr(&o));
    let v = json(&o);
    assert_eq!(v["solver"], "numeric");
    assert_eq!(v["reachable"], serde_json::Value::Null);
    assert_eq!(v["status"], "approach_impossible");
    assert!(
        v["error"].as_str().unwrap().contains(
            "no solution with the requested orientation was found (after 25 numeric starts)"
        ),
        "{v}"
    );
}

/// One schema: `--json` prints exactly the serialized library report.
#[test]
fn json_output_is_the_serialized_library_report() {
    let model = pickarm_core::model::builtin_model("eggplant").unwrap();
    let q = [0.1, 0.2, -0.3, 0.4];
    let o = pickarm(&["fk", "--joints", "0.1,0.2,-0.3,0.4", "--frames", "--json"]);
    let lib = pickarm_core::kinematics::fk_report(&model, &q, true).unwrap();
    assert_eq!(
        stdout(&o),
        serde_json::to_string_pretty(&lib).unwrap() + "\n"
    );

    let o = pickarm(&["verify", "--json"]);
    let loaded = pickarm_core::mbd::LoadedMechanism::load("eggplant", &Default::default()).unwrap();
    let lib = loaded.verify(&Default::default());
    assert_eq!(
        stdout(&o),
        serde_json::to_string_pretty(&lib).unwrap() + "\n"
    );

    let src = "30d*sin(90d*time)";
    let o = pickarm(&["expr", src, "--time", "0:1:0.25", "--json"]);
    let expr = pickarm_core::expr::Expr::parse(src).unwrap();
    let drive =
        pickarm_core::expr::DriveFunction::new(&expr, pickarm_core::expr::SplineTables::empty())
            .unwrap();
    let lib = pickarm_core::expr::ExprReport::evaluate(
        src,
        &expr,
        &drive,
        &[0.0, 0.25, 0.5, 0.75, 1.0],
        pickarm_core::expr::LintMode::Revolute,
    )
    .unwrap();
    assert_eq!(
        stdout(&o),
        serde_json::to_string_pretty(&lib).unwrap() + "\n"
    );
}
