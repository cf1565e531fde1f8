//! URDF import: forward kinematics of real arms against Pinocchio 4.1 (fixtures made by
//! `tools/fixtures/urdf_fk.py`), the chain options and every error case.
use std::path::{Path, PathBuf};

use pickarm_core::kinematics::gripper_pose;
use pickarm_core::model::{
    ModelError, UrdfOptions, load_model_with, load_urdf_file, load_urdf_str,
};
use serde_json::Value;

pub fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/fixtures")
}

fn fk_fixture() -> Value {
    let text = std::fs::read_to_string(fixtures().join("urdf_fk.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn options(tip: &str) -> UrdfOptions {
    UrdfOptions {
        tip: Some(tip.to_string()),
        base: None,
        package_paths: vec![fixtures().join("urdf/packages")],
        tool: None,
    }
}

fn num(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

/// UR5, Panda, z1 and SO-100: the gripper pose at 31 configurations each equals
/// Pinocchio's to 1e-9 m and 1e-9 in every rotation entry; joints in chain order.
#[test]
fn fk_of_public_arms_matches_pinocchio() {
    let fx = fk_fixture();
    for arm in fx["arms"].as_array().unwrap() {
        let path = fixtures().join(arm["urdf"].as_str().unwrap());
        let mut opts = options(arm["tip"].as_str().unwrap());
        opts.base = Some(arm["base"].as_str().unwrap().to_string());
        let (model, _) = load_urdf_file(&path, &opts).unwrap();
        let names: Vec<&str> = arm["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|j| j["name"].as_str().unwrap())
            .collect();
        let ours: Vec<&str> = model.joints().iter().map(|j| j.name()).collect();
        assert_eq!(ours, names, "{}", arm["name"]);
        for (j, fj) in model.joints().iter().zip(arm["joints"].as_array().unwrap()) {
            if fj["type"] == "revolute" || fj["type"] == "prismatic" {
                assert_eq!(j.limits(), [num(&fj["lower"]), num(&fj["upper"])]);
            }
        }
        let mut worst = (0.0f64, 0.0f64);
        for s in arm["samples"].as_array().unwrap() {
            let q: Vec<f64> = s["q"].as_array().unwrap().iter().map(num).collect();
            let pose = &s["pose"];
            for fk in [gripper_pose(&model, &q), model.gripper_pose_reference(&q)] {
                for r in 0..3 {
                    let dp = (fk.translation[r] - num(&pose[r][3])).abs();
                    worst.0 = worst.0.max(dp);
                    for c in 0..3 {
                        worst.1 = worst.1.max((fk.rotation[(r, c)] - num(&pose[r][c])).abs());
                    }
                }
            }
        }
        assert!(
            worst.0 < 1e-9 && worst.1 < 1e-9,
            "{}: {worst:?}",
            arm["name"]
        );
        assert!(model.dh().is_some(), "{} has a D-H kernel", arm["name"]);
    }
}

#[test]
fn ur5_needs_a_tip_and_lists_the_end_links() {
    let path = fixtures().join("urdf/ur5/ur5_robot.urdf");
    let e = load_urdf_file(&path, &UrdfOptions::default()).unwrap_err();
    let msg = e.to_string();
    assert!(matches!(e, ModelError::Chain { .. }), "{msg}");
    assert!(
        msg.contains("--tip") && msg.contains("ee_link") && msg.contains("tool0"),
        "{msg}"
    );
    let e = load_urdf_file(&path, &options("tool9"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("no link `tool9`") && e.contains("wrist_3_link"),
        "{e}"
    );
    // `--base` must be above the tip.
    let mut o = options("base_link");
    o.base = Some("tool0".into());
    let e = load_urdf_file(&path, &o).unwrap_err().to_string();
    assert!(e.contains("not below the base link `tool0`"), "{e}");
}

#[test]
fn ur5_bodies_carry_the_urdf_inertials_and_limits() {
    let path = fixtures().join("urdf/ur5/ur5_robot.urdf");
    let (model, _) = load_urdf_file(&path, &options("tool0")).unwrap();
    assert_eq!(model.dof(), 6);
    assert_eq!((model.base_link(), model.tip_link()), ("world", "tool0"));
    // ur5_robot.urdf: base_link 4.0 kg, shoulder 3.7, upper arm 8.393, forearm 2.275,
    // wrists 1.219 each, wrist 3 0.1879 (ee_link and tool0 have none).
    let masses: Vec<f64> = model
        .bodies()
        .iter()
        .map(|b| b.inertial.as_ref().map_or(0.0, |i| i.mass))
        .collect();
    let want = [4.0, 3.7, 8.393, 2.275, 1.219, 1.219, 0.1879];
    for (m, w) in masses.iter().zip(want) {
        assert!((m - w).abs() < 1e-12, "{masses:?}");
    }
    let v: Vec<Option<f64>> = model.joints().iter().map(|j| j.max_velocity()).collect();
    assert_eq!(v, [3.15, 3.15, 3.15, 3.2, 3.2, 3.2].map(Some));
    // The file's rounded pi, kept as written.
    let pi_as_written: f64 = "3.14159265359".parse().unwrap();
    assert_eq!(model.joints()[2].limits(), [-pi_as_written, pi_as_written]);
    assert_eq!(model.joints()[0].max_effort(), Some(150.0));
}

#[test]
fn panda_meshes_load_from_the_package_path_with_one_warning() {
    let path = fixtures().join("urdf/panda/panda.urdf");
    let (model, warnings) = load_urdf_file(&path, &options("panda_hand")).unwrap();
    assert_eq!(model.dof(), 7);
    // Visual meshes are COLLADA (not loaded: one warning); collision STLs load.
    let dae: Vec<&String> = warnings.iter().filter(|w| w.contains("mesh")).collect();
    assert_eq!(dae.len(), 1, "{warnings:?}");
    assert!(
        dae[0].contains(".dae") && dae[0].contains("stand-ins"),
        "{}",
        dae[0]
    );
    let loaded = model
        .bodies()
        .iter()
        .flat_map(|b| &b.collisions)
        .filter(|v| {
            matches!(
                &v.shape,
                pickarm_core::shape::Shape::Mesh { mesh: Some(_), .. }
            )
        })
        .count();
    assert!(loaded >= 8, "{loaded}");
    // The fingers are off the chain: held at 0, said so.
    assert!(
        warnings.iter().any(|w| w.contains("panda_finger_joint1")),
        "{warnings:?}"
    );
    // A chain through the mimic finger is refused, naming the joint.
    let e = load_urdf_file(&path, &options("panda_rightfinger"))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("panda_finger_joint2") && e.contains("mimic"),
        "{e}"
    );
    // Panda's two fingers tie for the longest chain.
    let e = load_urdf_file(&path, &UrdfOptions::default())
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("panda_leftfinger") && e.contains("panda_rightfinger"),
        "{e}"
    );
}

const TWO_LINK: &str = r#"<?xml version="1.0"?>
<robot name="two">
  <link name="base"/>
  <link name="upper"><inertial><mass value="2"/><origin xyz="0.2 0 0"/><inertia ixx="0.01" iyy="0.02" izz="0.03" ixy="0" ixz="0" iyz="0"/></inertial></link>
  <link name="tip"/>
  <joint name="shoulder" type="continuous"><parent link="base"/><child link="upper"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/></joint>
  <joint name="hand" type="fixed"><parent link="upper"/><child link="tip"/><origin xyz="0.4 0 0"/></joint>
</robot>
"#;

#[test]
fn a_hand_written_chain_has_the_closed_form_pose() {
    let (model, w) = load_urdf_str(TWO_LINK, "two.urdf", None, &UrdfOptions::default()).unwrap();
    assert!(w.is_empty(), "{w:?}");
    assert_eq!(model.dof(), 1);
    assert!(model.joints()[0].is_unlimited());
    assert_eq!(model.tip_link(), "tip");
    for q in [0.0, 0.7, -2.0] {
        // Rotation about +y by q turns x into (cos q, 0, -sin q).
        let p = gripper_pose(&model, &[q]).translation;
        let want = nalgebra::Vector3::new(0.4 * f64::cos(q), 0.0, 0.5 - 0.4 * f64::sin(q));
        assert!((p - want).norm() < 1e-15, "{q}: {p}");
    }
}

fn urdf_error(text: &str) -> String {
    load_urdf_str(text, "bad.urdf", None, &UrdfOptions::default())
        .unwrap_err()
        .to_string()
}

#[test]
fn urdf_errors_name_file_line_and_column() {
    let e = urdf_error("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
    assert!(e.starts_with("bad.urdf:3:"), "{e}");
    assert!(e.contains("malformed XML"), "{e}");
    let floating = TWO_LINK.replace("type=\"continuous\"", "type=\"floating\"");
    let e = urdf_error(&floating);
    assert!(
        e.starts_with("bad.urdf:6:") && e.contains("`shoulder`") && e.contains("floating"),
        "{e}"
    );
    let planar = TWO_LINK.replace("type=\"continuous\"", "type=\"planar\"");
    assert!(urdf_error(&planar).contains("planar"));
    let bad_axis = TWO_LINK.replace("xyz=\"0 1 0\"", "xyz=\"0 1\"");
    let e = urdf_error(&bad_axis);
    assert!(
        e.starts_with("bad.urdf:6:") && e.contains("needs 3 numbers"),
        "{e}"
    );
    let unknown = TWO_LINK.replace("<child link=\"tip\"/>", "<child link=\"nowhere\"/>");
    assert!(urdf_error(&unknown).contains("child link `nowhere` is not defined"));
    let no_limit = TWO_LINK.replace("type=\"continuous\"", "type=\"revolute\"");
    assert!(urdf_error(&no_limit).contains("needs a <limit>"));
    let nan = TWO_LINK.replace("value=\"2\"", "value=\"nan\"");
    assert!(urdf_error(&nan).contains("`nan` is not a finite number"));
    assert!(urdf_error("<robt/>").contains("<robot>"));
}

#[test]
fn tip_and_base_are_errors_for_toml_models() {
    let e = load_model_with("eggplant", &options("tool0"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("--tip") && e.contains("TOML"), "{e}");
}

/// The multibody simulation of the URDF arms driven by the default sweep gives the
/// joint torques of Pinocchio's inverse dynamics (`rnea`, fixture made by
/// `tools/fixtures/urdf_torques.py`) from the URDFs' own inertials.
#[test]
fn simulated_torques_of_urdf_arms_match_pinocchio_rnea() {
    use pickarm_core::mbd::{SimulationOptions, load_mechanism_with, simulate, with_default_drive};
    let text = std::fs::read_to_string(fixtures().join("urdf_torques.json")).unwrap();
    let fx: Value = serde_json::from_str(&text).unwrap();
    for arm in fx["arms"].as_array().unwrap() {
        let path = fixtures().join(arm["urdf"].as_str().unwrap());
        let mut opts = options(arm["tip"].as_str().unwrap());
        opts.base = Some(arm["base"].as_str().unwrap().to_string());
        let mech = load_mechanism_with(path.to_str().unwrap(), &opts).unwrap();
        let (mech, note) = with_default_drive(mech);
        assert!(note.is_some());
        let samples = arm["samples"].as_array().unwrap();
        let res = simulate(
            &mech,
            &SimulationOptions {
                end: Some(5.0),
                steps: Some(samples.len() - 1),
                ..Default::default()
            },
        )
        .unwrap();
        let names: Vec<&str> = arm["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|j| j.as_str().unwrap())
            .collect();
        let mut worst = 0.0f64;
        for (i, s) in samples.iter().enumerate() {
            assert!((res.times[i] - num(&s["time"])).abs() < 1e-12);
            for (k, name) in names.iter().enumerate() {
                let series = res.joint(name).unwrap();
                assert!(
                    (series.displacement[i] - num(&s["q"][k])).abs() < 1e-9,
                    "{name} q"
                );
                let tau = num(&s["tau"][k]);
                let scale = 1.0f64.max(tau.abs());
                worst = worst.max((series.torque[i] - tau).abs() / scale);
            }
        }
        assert!(
            worst < 1e-7,
            "{}: relative torque error {worst:e}",
            arm["name"]
        );
    }
}

/// The URDF files `pickarm convert --to urdf` wrote for the built-ins and two URDF arms
/// (committed, made by `tools/fixtures/exported_urdf_fk.py`) load in Pinocchio with the
/// source model's forward kinematics; and exporting the built-ins now and reading the
/// text back gives the same FK again.
#[test]
fn exported_urdf_has_the_source_fk_in_pinocchio() {
    use pickarm_core::convert::{fk_agreement, model_to_urdf};
    use pickarm_core::model::builtin_model;
    let text = std::fs::read_to_string(fixtures().join("exported_fk.json")).unwrap();
    let fx: Value = serde_json::from_str(&text).unwrap();
    for arm in fx["arms"].as_array().unwrap() {
        let name = arm["name"].as_str().unwrap();
        let source = match name {
            "eggplant" | "puma560" => builtin_model(name).unwrap(),
            "ur5_dh" => builtin_model("ur5").unwrap(),
            "ur5_urdf" => {
                load_urdf_file(
                    &fixtures().join("urdf/ur5/ur5_robot.urdf"),
                    &options("tool0"),
                )
                .unwrap()
                .0
            }
            "panda_urdf" => {
                load_urdf_file(
                    &fixtures().join("urdf/panda/panda.urdf"),
                    &options("panda_hand"),
                )
                .unwrap()
                .0
            }
            other => panic!("unknown fixture arm {other}"),
        };
        let exported = load_urdf_file(
            &fixtures().join(arm["urdf"].as_str().unwrap()),
            &options(arm["tip"].as_str().unwrap()),
        )
        .unwrap()
        .0;
        let mut worst = 0.0f64;
        for s in arm["samples"].as_array().unwrap() {
            let q: Vec<f64> = s["q"].as_array().unwrap().iter().map(num).collect();
            for fk in [gripper_pose(&source, &q), gripper_pose(&exported, &q)] {
                for r in 0..3 {
                    worst = worst.max((fk.translation[r] - num(&s["pose"][r][3])).abs());
                    for c in 0..3 {
                        worst = worst.max((fk.rotation[(r, c)] - num(&s["pose"][r][c])).abs());
                    }
                }
            }
        }
        assert!(worst < 1e-9, "{name}: {worst:e}");
    }
    for name in pickarm_core::model::BUILTIN_NAMES {
        let model = builtin_model(name).unwrap();
        let mech = pickarm_core::mbd::load_mechanism(name).ok();
        let e = model_to_urdf(&model, mech.as_ref());
        let back = load_urdf_str(&e.text, "x.urdf", None, &options(&e.tip_link))
            .unwrap()
            .0;
        let fk = fk_agreement(&model, &back, 500, 3);
        assert!(
            fk.max_position_error < 1e-12 && fk.max_rotation_error < 1e-12,
            "{name}: {fk:?}"
        );
        // Joint names, limits and velocities are kept (written to 12 significant
        // digits: `3.14159265359` for pi, as URDF files write it).
        let close = |x: f64, y: f64| x == y || (x - y).abs() <= 1e-12 * x.abs();
        for (a, b) in model.joints().iter().zip(back.joints()) {
            assert_eq!(a.name(), b.name());
            assert!(
                close(a.limits()[0], b.limits()[0]) && close(a.limits()[1], b.limits()[1]),
                "{name} {}: {:?} vs {:?}",
                a.name(),
                a.limits(),
                b.limits()
            );
            match (a.max_velocity(), b.max_velocity()) {
                (Some(x), Some(y)) => assert!(close(x, y), "{x} vs {y}"),
                (x, y) => assert_eq!(x, y),
            }
        }
    }
}

/// Each URDF arm -> D-H model file (both conventions) -> FK equal to 1e-9 m, and back to
/// URDF again; the written file starts with the table in the paper's form and keeps the
/// inertials as `[mechanism]` parts.
#[test]
fn urdf_arms_convert_to_dh_files_with_the_same_fk() {
    use pickarm_core::convert::{fk_agreement, model_to_toml, model_to_urdf};
    use pickarm_core::mbd::{load_mechanism_str, mass_properties_table};
    use pickarm_core::model::{Convention, load_model_str};
    let fx = fk_fixture();
    for arm in fx["arms"].as_array().unwrap() {
        let path = fixtures().join(arm["urdf"].as_str().unwrap());
        let opts = options(arm["tip"].as_str().unwrap());
        let (model, _) = load_urdf_file(&path, &opts).unwrap();
        let mech = pickarm_core::mbd::load_mechanism_with(path.to_str().unwrap(), &opts).unwrap();
        for convention in [Convention::Standard, Convention::Modified] {
            let (text, _) = model_to_toml(&model, Some(&mech), convention).unwrap();
            assert!(text.starts_with("# D-H model of the URDF chain"), "{text}");
            assert!(text.contains("| i | joint | theta | alpha |"));
            let dh = load_model_str(&text, "x.toml").unwrap();
            let fk = fk_agreement(&model, &dh, 300, 9);
            assert!(
                fk.max_position_error < 1e-9 && fk.max_rotation_error < 1e-9,
                "{}: {fk:?}",
                arm["name"]
            );
            // The parts keep the URDF's masses.
            let back = load_mechanism_str(&text, "x.toml").unwrap();
            let (m0, m1): (f64, f64) = (
                mass_properties_table(&mech)
                    .iter()
                    .filter_map(|p| p.mass)
                    .sum(),
                mass_properties_table(&back)
                    .iter()
                    .filter_map(|p| p.mass)
                    .sum(),
            );
            assert!((m0 - m1).abs() < 1e-9 * m0, "{}: {m0} vs {m1}", arm["name"]);
            // And back to URDF.
            let e = model_to_urdf(&dh, Some(&back));
            let again = load_urdf_str(&e.text, "y.urdf", None, &options(&e.tip_link))
                .unwrap()
                .0;
            let fk = fk_agreement(&model, &again, 300, 10);
            assert!(fk.max_position_error < 1e-9, "{}: {fk:?}", arm["name"]);
        }
    }
}

/// Issue 19: URDF -> model file -> URDF keeps every limit (range, velocity, effort),
/// the joint names and the base and tip link names, and the model file writes numbers
/// to the precision the URDF gave them (UR5's `1.570796327` rotations give exactly 180
/// and 90 deg, not `179.99999999971945`).
#[test]
fn urdf_to_model_file_to_urdf_is_lossless() {
    use pickarm_core::convert::{model_to_toml, model_to_urdf};
    use pickarm_core::mbd::load_mechanism_str;
    use pickarm_core::model::{Convention, load_model_str};
    let fx = fk_fixture();
    for arm in fx["arms"].as_array().unwrap() {
        let path = fixtures().join(arm["urdf"].as_str().unwrap());
        let opts = options(arm["tip"].as_str().unwrap());
        let (model, _) = load_urdf_file(&path, &opts).unwrap();
        let mech = pickarm_core::mbd::load_mechanism_with(path.to_str().unwrap(), &opts).unwrap();
        let (text, _) = model_to_toml(&model, Some(&mech), Convention::Standard).unwrap();
        // No value written beyond 12 significant digits by the conversion's arithmetic.
        for line in text
            .lines()
            .filter(|l| l.starts_with("theta = ") || l.starts_with("alpha = "))
        {
            let v = line.split(" = ").nth(1).unwrap();
            let digits = v
                .trim_start_matches('-')
                .replace('.', "")
                .trim_start_matches('0')
                .len();
            assert!(digits <= 12, "{}: {line}", arm["name"]);
        }
        let dh = load_model_str(&text, "x.toml").unwrap();
        let back_mech = load_mechanism_str(&text, "x.toml").unwrap();
        let e = model_to_urdf(&dh, Some(&back_mech));
        let again = load_urdf_str(&e.text, "y.urdf", None, &options(&e.tip_link))
            .unwrap()
            .0;
        assert_eq!(
            (again.base_link(), again.tip_link()),
            (model.base_link(), model.tip_link()),
            "{}",
            arm["name"]
        );
        let close = |x: f64, y: f64| x == y || (x - y).abs() <= 1e-12 * x.abs().max(1.0);
        for (a, b) in model.joints().iter().zip(again.joints()) {
            assert_eq!(a.name(), b.name());
            for k in 0..2 {
                assert!(
                    close(a.limits()[k], b.limits()[k]),
                    "{}: {:?} {:?}",
                    a.name(),
                    a.limits(),
                    b.limits()
                );
            }
            for (x, y) in [
                (a.max_velocity(), b.max_velocity()),
                (a.max_effort(), b.max_effort()),
            ] {
                match (x, y) {
                    (Some(x), Some(y)) => assert!(close(x, y), "{}: {x} vs {y}", a.name()),
                    (x, y) => assert_eq!(x, y, "{}", a.name()),
                }
            }
        }
    }
    // UR5's shoulder lift: the URDF's rotations 1.570796327 (9 decimals) make the D-H
    // theta 180 deg to within 3e-10 deg: written as 180.
    let path = fixtures().join("urdf/ur5/ur5_robot.urdf");
    let (ur5, _) = load_urdf_file(&path, &options("tool0")).unwrap();
    let (text, _) = model_to_toml(&ur5, None, Convention::Standard).unwrap();
    assert!(text.contains("theta = 180\n"), "{text}");
    assert!(!text.contains("179.9999"), "{text}");
    assert!(text.contains("max_effort = 150\n") && text.contains("tip_link = \"tool0\""));
}

/// Three links on two continuous joints and a fixed tool joint; line 4 holds the only
/// `<inertial>`, lines 7 to 9 the joints (each at column 3).
const THREE: &str = r#"<?xml version="1.0"?>
<robot name="three">
  <link name="base"/>
  <link name="l1"><inertial><mass value="1"/><inertia ixx="0.01" iyy="0.01" izz="0.01"/></inertial></link>
  <link name="l2"/>
  <link name="tip"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><axis xyz="0 0 1"/></joint>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.3"/><axis xyz="0 1 0"/></joint>
  <joint name="j3" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="0.2 0 0"/></joint>
</robot>
"#;

/// The error of [`THREE`] with each `(from, to)` replaced once.
fn three_error(edits: &[(&str, &str)]) -> String {
    let mut text = THREE.to_string();
    for (from, to) in edits {
        assert!(text.contains(from), "{from}");
        text = text.replacen(from, to, 1);
    }
    urdf_error(&text)
}

/// `<inertia>` gets the model file's checks of a part's inertia (finite, positive
/// semi-definite, triangle inequality), located at the element; `<mass>` must be finite
/// and not negative.
#[test]
fn urdf_inertials_a_body_cannot_have_are_located_errors() {
    let (model, _) = load_urdf_str(THREE, "ok.urdf", None, &UrdfOptions::default()).unwrap();
    assert_eq!(model.dof(), 2);
    let psd = "bad.urdf:4:46: link `l1`: inertia must be finite and positive semi-definite";
    assert_eq!(three_error(&[("izz=\"0.01\"", "izz=\"-5\"")]), psd);
    // Positive moments, but indefinite (eigenvalues 0.06 and -0.04).
    assert_eq!(
        three_error(&[("iyy=\"0.01\"", "iyy=\"0.01\" ixy=\"0.05\"")]),
        psd
    );
    assert_eq!(
        three_error(&[("izz=\"0.01\"", "izz=\"0.5\"")]),
        "bad.urdf:4:46: link `l1`: no rigid body has this inertia: its principal moments \
         1.0000e-2, 1.0000e-2, 5.0000e-1 kg m² break the triangle inequality (each must be at \
         most the sum of the other two; 10 % is allowed for rounding)"
    );
    assert_eq!(
        three_error(&[("value=\"1\"", "value=\"-1\"")]),
        "bad.urdf:4:42: link `l1`: mass must not be negative, got -1"
    );
    assert_eq!(
        three_error(&[("value=\"1\"", "value=\"inf\"")]),
        "bad.urdf:4:42: <mass value>: `inf` is not a finite number"
    );
    // 9 % over the triangle inequality is rounding: accepted, and the D-H file the
    // converter writes from it loads with its `[mechanism]`.
    use pickarm_core::convert::model_to_toml;
    use pickarm_core::mbd::{load_mechanism_str, mechanism_from_model};
    use pickarm_core::model::Convention;
    let text = THREE.replace("izz=\"0.01\"", "izz=\"0.0218\"");
    let (model, _) = load_urdf_str(&text, "ok.urdf", None, &UrdfOptions::default()).unwrap();
    let mech = mechanism_from_model(&model);
    let (toml, _) = model_to_toml(&model, Some(&mech), Convention::Standard).unwrap();
    load_mechanism_str(&toml, "x.toml").unwrap();
}

/// A joint from a link to itself, a link with two parent joints and a loop of joints are
/// errors at the joint that breaks the tree, naming the links and joints.
#[test]
fn urdf_joints_that_break_the_tree_are_located_errors() {
    assert_eq!(
        three_error(&[(
            "<parent link=\"l1\"/><child link=\"l2\"/>",
            "<parent link=\"l2\"/><child link=\"l2\"/>"
        )]),
        "bad.urdf:8:3: joint `j2`: parent and child are the same link `l2` (a joint connects two links)"
    );
    assert_eq!(
        three_error(&[("<child link=\"tip\"/>", "<child link=\"l1\"/>")]),
        "bad.urdf:9:3: link `l1` has two parent joints, `j1` and `j3` (a URDF is a tree)"
    );
    // l2 -> l1 -> l2: closed by j2.
    assert_eq!(
        three_error(&[("<parent link=\"base\"/>", "<parent link=\"l2\"/>")]),
        "bad.urdf:8:3: joint `j2` closes a cycle: the joints `j1`, `j2` form the loop \
         `l2` -> `l1` -> `l2` (a URDF is a tree)"
    );
    // tip -> l1 -> l2 -> tip: closed by the last of them in the file, j3.
    assert_eq!(
        three_error(&[("<parent link=\"base\"/>", "<parent link=\"tip\"/>")]),
        "bad.urdf:9:3: joint `j3` closes a cycle: the joints `j1`, `j2`, `j3` form the loop \
         `tip` -> `l1` -> `l2` -> `tip` (a URDF is a tree)"
    );
    // A loop of 40 000 links: found in linear time, 20 of them named.
    let n = 40_000;
    let mut big = String::from("<robot name=\"big\">\n<link name=\"base\"/>\n");
    for k in 0..n {
        big.push_str(&format!("<link name=\"l{k}\"/>\n"));
    }
    for k in 0..n {
        big.push_str(&format!(
            "<joint name=\"j{k}\" type=\"fixed\"><parent link=\"l{k}\"/><child link=\"l{}\"/></joint>\n",
            (k + 1) % n
        ));
    }
    big.push_str("</robot>\n");
    let e = urdf_error(&big);
    assert!(
        e.starts_with(&format!(
            "bad.urdf:{}:1: joint `j{}` closes a cycle: the joints `j0`, `j1`,",
            n + 2 + n,
            n - 1
        )),
        "{e}"
    );
    assert!(
        e.contains("... (40000 links in all) -> `l0` (a URDF is a tree)") && e.len() < 1000,
        "{e}"
    );
}

/// Empty names (or names only TOML's trimming would change) are errors at the name.
#[test]
fn urdf_names_that_cannot_be_converted_are_located_errors() {
    assert_eq!(
        three_error(&[("<link name=\"l2\"/>", "<link name=\"\"/>")]),
        "bad.urdf:5:15: link name is empty"
    );
    assert_eq!(
        three_error(&[("<link name=\"l2\"/>", "<link name=\" &#9;\"/>")]),
        "bad.urdf:5:15: link name is empty"
    );
    assert_eq!(
        three_error(&[("joint name=\"j2\"", "joint name=\"\"")]),
        "bad.urdf:8:16: joint name is empty"
    );
    assert_eq!(
        three_error(&[("joint name=\"j2\"", "joint name=\"j2&#10;\"")]),
        "bad.urdf:8:16: joint name `j2\\u{a}` begins or ends with whitespace"
    );
    assert_eq!(
        three_error(&[("robot name=\"three\"", "robot name=\"\"")]),
        "bad.urdf:2:14: robot name is empty"
    );
}

/// Names with quotes, backslashes and other printable characters survive URDF -> D-H
/// file -> load, in the robot links and in the `[mechanism]` parts; a name with a
/// control character (a terminal escape, a line break, C1) is refused where it stands
/// (issue 19: names are printed in terminals, CSV headers and reports).
#[test]
fn urdf_names_with_quotes_convert_to_toml_and_control_characters_are_refused() {
    use pickarm_core::convert::model_to_toml;
    use pickarm_core::mbd::{load_mechanism_str, mass_properties_table, mechanism_from_model};
    use pickarm_core::model::{Convention, load_model_str};
    for (bad, code) in [
        ("a&#10;b", "000A"),
        ("del&#127;", "007F"),
        ("c1&#155;x", "009B"),
    ] {
        assert_eq!(
            three_error(&[("<link name=\"l2\"/>", &format!("<link name=\"{bad}\"/>"))]),
            format!(
                "bad.urdf:5:15: link name contains the control character U+{code} (names may not: they are printed in terminals, CSV and reports)"
            )
        );
    }
    let link = "a\"b c\\d e é";
    let joint = "j\"2\\ x";
    let xml = |s: &str| {
        s.replace('&', "&amp;")
            .replace('"', "&quot;")
            .replace('\n', "&#10;")
            .replace('\t', "&#9;")
            .replace('\r', "&#13;")
    };
    let text = THREE
        .replace("\"l1\"", &format!("\"{}\"", xml(link)))
        .replace("name=\"j2\"", &format!("name=\"{}\"", xml(joint)));
    let (model, _) = load_urdf_str(&text, "q.urdf", None, &UrdfOptions::default()).unwrap();
    let names: Vec<&str> = model.joints().iter().map(|j| j.name()).collect();
    assert_eq!(names, ["j1", joint]);
    let mech = mechanism_from_model(&model);
    for convention in [Convention::Standard, Convention::Modified] {
        let (toml, _) = model_to_toml(&model, Some(&mech), convention).unwrap();
        let back = load_model_str(&toml, "x.toml").unwrap();
        let names: Vec<&str> = back.joints().iter().map(|j| j.name()).collect();
        assert_eq!(names, ["j1", joint], "{toml}");
        let parts: Vec<String> =
            mass_properties_table(&load_mechanism_str(&toml, "x.toml").unwrap())
                .into_iter()
                .map(|p| p.name)
                .collect();
        assert!(parts.iter().any(|p| p == link), "{parts:?}\n{toml}");
    }
}
