//! URDF export and D-H conversion keep the forward kinematics (Pinocchio) and every limit.
use super::*;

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
