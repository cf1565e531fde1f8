//! `pickarm workspace` and `pickarm optimize` end to end (issue 6).
use std::process::Command;

use crate::run::temp_dir;

fn pickarm(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_pickarm"))
        .args(args)
        .output()
        .expect("run pickarm");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn workspace_json_has_the_documented_keys_and_writes_figures() {
    // Removed when the test ends, passed or failed.
    let dir = temp_dir("ws-cli");
    let d = dir.to_str().unwrap();
    let (code, out, err) = pickarm(&[
        "workspace",
        "--samples",
        "100000",
        "--section-cells",
        "96",
        "--voxel-cells",
        "32",
        "--dexterity-cells",
        "48",
        "--cloud",
        "500",
        "--zone",
        "eggplant",
        "--out",
        d,
        "--json",
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["length_unit"], "mm");
    assert_eq!(v["samples"], 100000);
    for key in [
        "reach",
        "section_area",
        "approach_area",
        "volume",
        "coverage",
    ] {
        assert!(
            v[key].as_f64().is_some_and(|x| x > 0.0),
            "{key}: {}",
            v[key]
        );
    }
    // SI: 880 mm of reach, a section of some 0.1 m^2 (not mm^2).
    assert!((v["reach"].as_f64().unwrap() - 0.880).abs() < 0.005);
    assert!(v["section_area"].as_f64().unwrap() < 10.0);
    assert_eq!(
        v["estimates"]["section_area"]["value"], v["section_area"],
        "{}",
        v["estimates"]
    );
    assert_eq!(v["coverage_detail"]["fraction"], v["coverage"]);
    for f in [
        "section.svg",
        "section.png",
        "manipulability.svg",
        "manipulability.png",
        "cloud.csv",
        "cloud.ply",
    ] {
        assert!(dir.join(f).metadata().is_ok_and(|m| m.len() > 100), "{f}");
    }
    let png = std::fs::read(dir.join("section.png")).unwrap();
    assert_eq!(&png[..8], b"\x89PNG\r\n\x1a\n");
}

#[test]
fn workspace_reports_a_bad_zone_file_with_its_position() {
    let dir = temp_dir("zone-cli");
    let zone = dir.join("zone.toml");
    std::fs::write(
        &zone,
        "[zone]\nrectangle = { r = [450, 650], z = [200, 900] }\napproach = \"sideways\"\n",
    )
    .unwrap();
    let (code, _, err) = pickarm(&[
        "workspace",
        "--samples",
        "1000",
        "--zone",
        zone.to_str().unwrap(),
    ]);
    assert_eq!(code, 2);
    assert!(
        err.contains("zone.toml:3:12:") && err.contains("unknown approach"),
        "{err}"
    );
}

#[test]
fn optimize_runs_a_study_file_and_prints_json() {
    let dir = temp_dir("opt-cli");
    let study = dir.join("study.toml");
    std::fs::write(
        &study,
        "model = \"eggplant\"\nobjective = \"reach\"\n[zone]\nunit = \"mm\"\nbox = { min = [800, 0, 340], max = [800, 0, 340] }\n\
         [[variables]]\nname = \"x1\"\nlink = 2\nfield = \"a\"\nbounds = [200, 500]\n[rounding]\nstep = 50\n[solver]\nmin_step = 0.001\n",
    )
    .unwrap();
    let (code, out, err) = pickarm(&[
        "optimize",
        study.to_str().unwrap(),
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert_eq!(code, 0, "{err}");
    let v: serde_json::Value = serde_json::from_str(&out).unwrap();
    // The wrist point is 620 mm out; with a forearm of 350 mm the upper arm needs 270 mm
    // (SI: 0.27 m).
    assert!(
        (v["optimum"]["x1"].as_f64().unwrap() - 0.270).abs() < 1e-5,
        "{}",
        v["optimum"]
    );
    assert_eq!(v["coverage"], 1.0);
    assert_eq!(v["rounded"]["x1"], 0.3);
    assert_eq!(v["rounded_coverage"], 1.0);
    assert_eq!(v["rounding_step"], 0.05);
    assert_eq!(v["objective_unit"], "m");
    assert!((v["objective"].as_f64().unwrap() - (0.270 + 0.350 + 0.180)).abs() < 1e-5);
    assert!(dir.join("objective.png").exists());
}

#[test]
fn optimize_unknown_study_is_an_error() {
    let (code, _, err) = pickarm(&["optimize", "no-such-study.toml"]);
    assert_eq!(code, 2);
    assert!(err.starts_with("error: no built-in study"), "{err}");
}
