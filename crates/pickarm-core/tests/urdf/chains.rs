//! URDF chains against Pinocchio: FK, tips, inertials, meshes, a hand-written chain, located errors, RNEA torques.
use super::*;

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
