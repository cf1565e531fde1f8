//! `pickarm verify`, `simulate` and `crosscheck` end to end (issue 4).
use crate::run::{pickarm, stderr, stdout, temp_dir};

fn json(out: &std::process::Output) -> serde_json::Value {
    serde_json::from_str(&stdout(out)).unwrap_or_else(|e| panic!("bad JSON ({e}): {}", stdout(out)))
}

/// The built-in eggplant model without its wrist motion (1 degree of freedom left).
fn under_driven(dir: &std::path::Path) -> String {
    let text = stdout(&pickarm(&["model", "eggplant"]));
    let cut = text
        .find("[[mechanism.motions]]\njoint = \"wrist\"")
        .expect("wrist motion in the model");
    let end = cut + text[cut..].find("\n\n").unwrap();
    let path = dir.join("under.toml");
    std::fs::write(&path, format!("{}{}", &text[..cut], &text[end..])).unwrap();
    path.to_str().unwrap().to_string()
}

#[test]
fn verify_paper_model_succeeds_with_zero_dof() {
    let out = pickarm(&["verify"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let text = stdout(&out);
    assert!(
        text.trim_end().ends_with("Model verified successfully"),
        "{text}"
    );
    assert!(text.contains("Gruebler count:      0"), "{text}");
    let out = pickarm(&["verify", "--json"]);
    let v = json(&out);
    assert_eq!(v["gruebler"], 0);
    assert_eq!(v["dof"], 0);
    assert_eq!(v["moving_parts"], 5);
    assert_eq!(v["joints"]["fixed"], 1);
    assert_eq!(v["joints"]["revolute"], 4);
    assert_eq!(v["motions"], 4);
    assert_eq!(v["redundant"].as_array().unwrap().len(), 0);
    assert_eq!(v["verified"], true);
    assert_eq!(v["model"], "eggplant");
    assert_eq!(v["assembly_error"], serde_json::Value::Null);
}

/// `verify` prints and serializes every part's mass properties, the same as `info`,
/// and says when they were made up (the apple5 example declares none).
#[test]
fn verify_lists_mass_properties_and_the_default_caveat() {
    let v = json(&pickarm(&["verify", "--json"]));
    let i = json(&pickarm(&["info", "--json"]));
    assert_eq!(v["mass_properties"], i["parts"]);
    assert_eq!(v["default_masses"], false);
    assert_eq!(v["mass_properties"][0]["origin"], "density");
    let apple = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../pickarm-core/models/examples/apple5.toml"
    );
    let o = pickarm(&["verify", "--model", apple]);
    let text = stdout(&o);
    assert!(
        text.contains("mass properties (world axes at q = 0; CoM in mm"),
        "{text}"
    );
    assert!(
        text.contains("default") && text.contains("torques are estimates"),
        "{text}"
    );
    let v = json(&pickarm(&["verify", "--model", apple, "--json"]));
    assert_eq!(v["default_masses"], true);
    assert_eq!(v["mass_properties"].as_array().unwrap().len(), 5);
}

#[test]
fn verify_under_driven_model_fails_with_exit_1() {
    let dir = temp_dir("mbd-under");
    let model = under_driven(&dir);
    let out = pickarm(&["verify", "--model", &model, "--json"]);
    assert_eq!(out.status.code(), Some(1));
    let v = json(&out);
    assert_eq!(
        (
            v["dof"].as_i64(),
            v["gruebler"].as_i64(),
            v["verified"].as_bool()
        ),
        (Some(1), Some(1), Some(false))
    );
    let out = pickarm(&["verify", "--model", &model]);
    assert!(
        stdout(&out).contains("Model verification failed"),
        "{}",
        stdout(&out)
    );
    // And a kinematic run is refused with a clear message (exit 2).
    let out = pickarm(&[
        "simulate",
        "--model",
        &model,
        "--out",
        dir.join("o").to_str().unwrap(),
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).starts_with("error: the mechanism has 1 degree(s) of freedom"),
        "{}",
        stderr(&out)
    );
    assert!(!dir.join("o").join("results.csv").exists());
}

#[test]
fn simulate_writes_results_and_reports_the_paper_violations() {
    let dir = temp_dir("mbd-sim");
    let out_dir = dir.join("nested").join("out");
    std::fs::create_dir_all(&out_dir).unwrap();
    std::fs::write(out_dir.join("notes.txt"), "mine").unwrap();
    let out = pickarm(&["simulate", "--out", out_dir.to_str().unwrap(), "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v = json(&out);
    assert_eq!(v["steps"], 500);
    let violations = v["violations"].as_array().unwrap();
    let joint_time = |name: &str| {
        violations
            .iter()
            .find(|x| x["kind"] == "joint_limit" && x["joint"] == name)
            .map(|x| x["time"].as_f64().unwrap())
    };
    assert!((joint_time("waist").unwrap() - 1.2).abs() < 1e-6);
    assert!((joint_time("wrist").unwrap() - 120.0 / 145.0).abs() < 1e-6);
    assert!(
        violations
            .iter()
            .any(|x| x["kind"] == "floor" && x["part"] == "end_effector")
    );
    // SI: the marker starts at the end effector's centre of mass, 790 mm out, 340 mm up.
    let start = &v["start"]["markers"]["mark_21"]["position"];
    assert!(
        (start[0].as_f64().unwrap() - 0.790).abs() < 1e-12
            && (start[2].as_f64().unwrap() - 0.340).abs() < 1e-12
    );
    assert!(
        v["end"]["markers"]["mark_21"]["position"][2]
            .as_f64()
            .unwrap()
            < -0.449
    );
    // Violations in SI: the waist reaches 2 pi rad (360 deg) against its 180 deg limit.
    let waist = violations
        .iter()
        .find(|x| x["kind"] == "joint_limit" && x["joint"] == "waist")
        .unwrap();
    assert_eq!(waist["unit"], "rad");
    assert!((waist["value"].as_f64().unwrap() - std::f64::consts::TAU).abs() < 1e-9);
    assert!((waist["limit"].as_f64().unwrap() - std::f64::consts::PI).abs() < 1e-9);
    let floor = violations.iter().find(|x| x["kind"] == "floor").unwrap();
    assert_eq!(floor["unit"], "m");
    assert_eq!(v["end_time"], 5.0);
    assert_eq!(v["peak_drivers"].as_array().unwrap().len(), 4);

    let csv = std::fs::read_to_string(out_dir.join("results.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for col in [
        "time [s]",
        "waist.displacement [deg]",
        "shoulder.torque [N*m]",
        "mark_21.x [mm]",
        "mark_21.vz [mm/s]",
        "mark_21.yaw [deg]",
    ] {
        assert!(header.contains(&col), "missing column {col}: {header:?}");
    }
    let rows: Vec<&str> = lines.collect();
    assert_eq!(rows.len(), 501);
    assert!(rows.iter().all(|r| r.split(',').count() == header.len()));
    let last: Vec<f64> = rows[500].split(',').map(|x| x.parse().unwrap()).collect();
    assert_eq!(last[0], 5.0);
    // No temporary file left; the user's file untouched.
    let names: Vec<String> = std::fs::read_dir(&out_dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
    assert_eq!(
        std::fs::read_to_string(out_dir.join("notes.txt")).unwrap(),
        "mine"
    );

    // The text report names the violations and the marker readings.
    let out = pickarm(&[
        "simulate",
        "--out",
        out_dir.to_str().unwrap(),
        "--steps",
        "100",
    ]);
    let text = stdout(&out);
    assert!(
        text.contains("waist: passes its limit 180 deg at t = 1.200000 s"),
        "{text}"
    );
    assert!(
        text.contains("wrist: passes its limit 120 deg at t = 0.827586 s"),
        "{text}"
    );
    assert!(
        text.contains("mark_21 at t = 0 s (start)") && text.contains("mark_21 at t = 5 s (end)"),
        "{text}"
    );
}

#[test]
fn crosscheck_paper_model_agrees_to_a_nanometre() {
    let out = pickarm(&["crosscheck", "--json"]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let v = json(&out);
    assert!(v["max_position_error_m"].as_f64().unwrap() <= 1e-9, "{v}");
    assert!(
        v["max_orientation_error_rad"].as_f64().unwrap() <= 1e-9,
        "{v}"
    );
    assert_eq!(v["pass"], true);
    assert_eq!(v["model"], "eggplant");
    assert_eq!(v["tolerance"], 1e-9);
    let relative = v["max_position_error_m"].as_f64().unwrap() / v["reach_m"].as_f64().unwrap();
    let got = v["max_position_error_relative"].as_f64().unwrap();
    assert!(
        (got - relative).abs() <= 1e-12 * relative.abs(),
        "{got} vs {relative}"
    );
    // The reach bound in m: 350 + 350 + 180 mm of links and tool.
    assert!(
        (v["reach_m"].as_f64().unwrap() - 0.880).abs() < 1e-12,
        "{v}"
    );
    assert!(v["max_position_at"]["marker"].is_string() && v["max_position_at"]["time"].is_number());
    let out = pickarm(&["crosscheck"]);
    assert!(
        stdout(&out).contains("largest position difference"),
        "{}",
        stdout(&out)
    );
}

#[test]
fn mechanism_file_errors_are_located_and_exit_2() {
    let dir = temp_dir("mbd-bad");
    let text = stdout(&pickarm(&["model", "eggplant"]))
        .replace("j = \"forearm_at_wrist\"", "j = \"forearm_at_wirst\"");
    let path = dir.join("bad.toml");
    std::fs::write(&path, &text).unwrap();
    let line = text
        .lines()
        .position(|l| l.contains("forearm_at_wirst"))
        .unwrap()
        + 1;
    let out = pickarm(&["verify", "--model", path.to_str().unwrap()]);
    assert_eq!(out.status.code(), Some(2));
    let err = stderr(&out);
    assert!(
        err.starts_with(&format!("error: {}:{line}:", path.display())),
        "{err}"
    );
    assert!(err.contains("unknown marker `forearm_at_wirst`"), "{err}");
}
