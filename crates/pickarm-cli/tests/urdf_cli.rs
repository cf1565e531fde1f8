//! URDF arms on the command line: `info --json`, `fk`, `convert` both ways, `simulate`,
//! and the chain-selection errors with their exit codes.
use serde_json::Value;

use crate::run::{pickarm, stderr, stdout, temp_dir};

fn fixture(rel: &str) -> String {
    format!(
        "{}/../pickarm-core/tests/fixtures/{rel}",
        env!("CARGO_MANIFEST_DIR")
    )
}

fn ur5() -> String {
    fixture("urdf/ur5/ur5_robot.urdf")
}

#[test]
fn info_json_of_a_urdf_arm() {
    let o = pickarm(&["info", "--model", &ur5(), "--tip", "tool0", "--json"]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["model"], "ur5");
    assert_eq!(v["length_unit"], "m");
    assert_eq!(
        (v["dof"].as_u64(), v["base"].as_str(), v["tip"].as_str()),
        (Some(6), Some("world"), Some("tool0"))
    );
    let joints = v["joints"].as_array().unwrap();
    assert_eq!(joints[0]["name"], "shoulder_pan_joint");
    assert_eq!(joints[5]["name"], "wrist_3_joint");
    assert_eq!(joints[2]["type"], "revolute");
    // The file's rounded pi, as written.
    assert_eq!(
        joints[2]["limits"][1].as_f64(),
        "3.14159265359".parse().ok()
    );
    assert_eq!(joints[3]["max_velocity"].as_f64(), Some(3.2));
    assert!(v["analytic_ik"].is_boolean());
    // The URDF's inertials are the parts' mass properties.
    let masses: f64 = v["parts"]
        .as_array()
        .unwrap()
        .iter()
        .map(|p| p["mass"].as_f64().unwrap())
        .sum();
    assert!(
        (masses - (3.7 + 8.393 + 2.275 + 1.219 + 1.219 + 0.1879)).abs() < 1e-9,
        "{masses}"
    );
    assert_eq!(v["parts"][0]["origin"], "declared");
}

#[test]
fn chain_errors_exit_2_and_say_what_to_do() {
    let o = pickarm(&["fk", "--model", &ur5(), "--joints", "0,0,0,0,0,0"]);
    assert_eq!(o.status.code(), Some(2));
    let e = stderr(&o);
    assert!(
        e.contains("--tip") && e.contains("ee_link") && e.contains("tool0"),
        "{e}"
    );
    let o = pickarm(&["info", "--model", &ur5(), "--tip", "gripper9"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("no link `gripper9`"), "{}", stderr(&o));
    let o = pickarm(&["info", "--model", "eggplant", "--tip", "tool0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("TOML model"), "{}", stderr(&o));
    let dir = temp_dir("bad-urdf");
    let bad = dir.join("bad.urdf");
    std::fs::write(&bad, "<robot name=\"r\">\n<link name=\"a\">\n</robot>\n").unwrap();
    let o = pickarm(&["info", "--model", bad.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("bad.urdf:3:"), "{}", stderr(&o));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn fk_of_a_urdf_arm_names_its_joints() {
    let o = pickarm(&[
        "fk",
        "--model",
        &ur5(),
        "--tip",
        "tool0",
        "--joints",
        "0,-90d,0,-90d,0,0",
        "--json",
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["joint_names"][1], "shoulder_lift_joint");
    // Arm straight up (shoulder lift -90, wrist 1 -90): the flange 0.0823 m above the
    // wrist-2 point, the tool pointing along +y: p = (0, 0.10915 + 0.0823, 0.089159 +
    // 0.425 + 0.39225 + 0.09465).
    let p: Vec<f64> = v["tool"]["position"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_f64().unwrap())
        .collect();
    let want = [
        0.0,
        0.13585 - 0.1197 + 0.093 + 0.0823,
        0.089159 + 0.425 + 0.39225 + 0.09465,
    ];
    for k in 0..3 {
        assert!((p[k] - want[k]).abs() < 1e-10, "{p:?} vs {want:?}");
    }
}

#[test]
fn convert_goes_both_ways_and_prints_the_fk_agreement() {
    let dir = temp_dir("convert");
    let toml = dir.join("ur5.toml");
    let o = pickarm(&[
        "convert",
        &ur5(),
        "--tip",
        "tool0",
        "--to",
        "toml",
        "--convention",
        "modified",
        "--out",
        toml.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(
        stderr(&o).contains("FK agreement with the source over 1000 configurations"),
        "{}",
        stderr(&o)
    );
    let text = std::fs::read_to_string(&toml).unwrap();
    assert!(text.contains("convention = \"modified\"") && text.contains("[mechanism]"));
    let urdf = dir.join("back.urdf");
    let o = pickarm(&[
        "convert",
        toml.to_str().unwrap(),
        "--to",
        "urdf",
        "--out",
        urdf.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    // Same pose from the source URDF, the D-H file and the URDF written from it.
    let q = "0.3,-1.1,0.7,2.0,-0.4,1.3";
    let pose = |model: &str, tip: Option<&str>| {
        let mut args = vec!["fk", "--model", model, "--joints", q, "--json"];
        if let Some(t) = tip {
            args.extend(["--tip", t]);
        }
        let o = pickarm(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        v["tool"]["matrix"].clone()
    };
    let a = pose(&ur5(), Some("tool0"));
    for b in [
        pose(toml.to_str().unwrap(), None),
        pose(urdf.to_str().unwrap(), None),
    ] {
        for r in 0..3 {
            for c in 0..4 {
                let d = (a[r][c].as_f64().unwrap() - b[r][c].as_f64().unwrap()).abs();
                assert!(d < 1e-9, "{a} vs {b}");
            }
        }
    }
    // To standard output when no --out.
    let o = pickarm(&["convert", "eggplant", "--to", "urdf"]);
    assert!(o.status.success());
    assert!(stdout(&o).starts_with("<?xml") && stdout(&o).contains("<inertial>"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn simulate_a_urdf_arm_with_its_inertials() {
    let dir = temp_dir("urdf-sim");
    let o = pickarm(&[
        "simulate",
        "--model",
        &ur5(),
        "--tip",
        "tool0",
        "--steps",
        "20",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    assert!(stderr(&o).contains("no motions"), "{}", stderr(&o));
    let csv = std::fs::read_to_string(dir.join("results.csv")).unwrap();
    assert!(csv.lines().count() == 22, "{}", csv.lines().count());
    std::fs::remove_dir_all(&dir).unwrap();
}
