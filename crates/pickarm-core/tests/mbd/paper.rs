//! The seed paper's mechanism: verify, limit violations, D-H agreement.
use super::*;

// ---------------------------------------------------------------------------------
// The paper model

#[test]
fn paper_model_verifies_with_zero_dof() {
    let r = verify(
        &eggplant(),
        &VerifyOptions {
            dynamics: true,
            ..Default::default()
        },
    );
    assert_eq!(r.gruebler, 0);
    assert_eq!(r.dof, 0);
    assert_eq!(r.moving_parts, 5);
    assert_eq!(
        r.joints,
        vec![(JointType::Fixed, 1), (JointType::Revolute, 4)]
    );
    assert_eq!(r.motions, 4);
    assert!(
        r.redundant.is_empty() && r.unconnected_parts.is_empty() && r.massless_parts.is_empty()
    );
    assert!(r.assembled && r.verified && r.warnings.is_empty(), "{r:#?}");
}

#[test]
fn paper_drives_break_the_waist_and_wrist_limits_when_the_paper_says() {
    let res = simulate(&eggplant(), &SimulationOptions::default()).unwrap();
    let limit = |name: &str| {
        res.violations.iter().find_map(|v| match v {
            Violation::JointLimit {
                joint,
                time,
                extreme,
                ..
            } if joint == name => Some((*time, *extreme)),
            _ => None,
        })
    };
    let (waist_t, waist_max) = limit("waist").expect("waist violation");
    let (wrist_t, wrist_max) = limit("wrist").expect("wrist violation");
    assert!((waist_t - 1.2).abs() < 1e-6, "{waist_t}");
    assert!((wrist_t - 120.0 / 145.0).abs() < 1e-6, "{wrist_t}");
    assert!((waist_max - TAU).abs() < 1e-9 && (wrist_max - 160f64.to_radians()).abs() < 1e-6);
    // The shoulder only reaches its -90 deg limit; the elbow stays inside.
    assert!(
        limit("shoulder").is_none() && limit("elbow").is_none(),
        "{:#?}",
        res.violations
    );
    // At 5 s the arm points down past the floor: the gripper marker is reported.
    assert!(
        res.violations
            .iter()
            .any(|v| matches!(v, Violation::Floor { name, .. } if name == "mark_21"))
    );
    // The output marker starts at the end effector's centre of mass.
    let m = res.marker("mark_21").unwrap();
    assert!((m.position[0] - Vector3::new(0.79, 0.0, 0.34)).norm() < 1e-12);
    assert_eq!(res.times.len(), 501);
    assert_eq!(res.part_poses.len(), 501);
    assert_eq!(res.part_poses[0].len(), 5);
}

#[test]
fn paper_mechanism_matches_dh_forward_kinematics() {
    let c = crosscheck(&eggplant(), &SimulationOptions::default()).unwrap();
    assert!(c.max_position_error <= 1e-9, "{c:#?}");
    assert!(c.max_orientation_error <= 1e-9, "{c:#?}");
    assert!(c.axis_offset < 1e-12 && c.axis_angle < 1e-12);
    assert!(c.compared.iter().any(|m| m == "gripper") && c.compared.iter().any(|m| m == "mark_21"));
}

#[test]
fn a_dh_robot_gets_a_mechanism_automatically() {
    // A D-H robot with motions but no parts: the mechanism is generated.
    let robot = builtin_source("eggplant").unwrap();
    let robot = &robot[..robot.find("# -----").unwrap()];
    let text = format!(
        "{robot}\n[[mechanism.motions]]\njoint = \"shoulder\"\nfunction = \"30d*sin(90d*time)\"\n\
         [[mechanism.motions]]\njoint = \"waist\"\nfunction = \"45d*time\"\n\
         [[mechanism.motions]]\njoint = \"elbow\"\nfunction = \"-20d*time\"\n\
         [[mechanism.motions]]\njoint = \"wrist\"\nfunction = \"10d*time\"\n"
    );
    let mech = load_mechanism_str(&text, "auto.toml").unwrap();
    assert!(mech.is_generated());
    assert_eq!(verify(&mech, &VerifyOptions::default()).dof, 0);
    let c = crosscheck(
        &mech,
        &SimulationOptions {
            steps: Some(100),
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        c.max_position_error <= 1e-9 && c.max_orientation_error <= 1e-9,
        "{c:#?}"
    );
    // Without motions every joint is free.
    let puma = load_mechanism("puma560").unwrap();
    assert_eq!(verify(&puma, &VerifyOptions::default()).dof, 6);
    // Holding still, the zero pose needs the static gravity torques only.
    let held = hold_still(&puma);
    let res = simulate(
        &held,
        &SimulationOptions {
            end: Some(0.1),
            steps: Some(2),
            ..Default::default()
        },
    )
    .unwrap();
    assert!(
        res.joints
            .iter()
            .all(|j| j.velocity.iter().all(|v| v.abs() < 1e-12))
    );
}
