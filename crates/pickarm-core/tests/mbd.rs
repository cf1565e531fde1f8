//! Multibody engine: closed-form mechanisms (four-bar, slider-crank, pendulum), the
//! paper model's verify / simulate / crosscheck, redundancy and under-driven models,
//! and the constraint Jacobian against finite differences.
use std::f64::consts::{PI, TAU};

use nalgebra::Vector3;
use pickarm_core::mbd::*;
use pickarm_core::model::{ModelError, builtin_source};

// ---------------------------------------------------------------------------------
// Fixtures

/// Crank a, coupler b, rocker c, ground d (m): a Grashof crank-rocker.
const FOUR_BAR: (f64, f64, f64, f64) = (0.1, 0.35, 0.3, 0.4);

/// The open-branch output angle theta4 of the four-bar (Freudenstein, in Norton's
/// form), measured at the ground pivot D from the ground line A -> D.
fn freudenstein_theta4(theta2: f64) -> f64 {
    let (a, b, c, d) = FOUR_BAR;
    let (k1, k2, k3) = (
        d / a,
        d / c,
        (a * a - b * b + c * c + d * d) / (2.0 * a * c),
    );
    let cap_a = theta2.cos() - k1 - k2 * theta2.cos() + k3;
    let cap_b = -2.0 * theta2.sin();
    let cap_c = k1 - (k2 + 1.0) * theta2.cos() + k3;
    2.0 * (-cap_b - (cap_b * cap_b - 4.0 * cap_a * cap_c).sqrt()).atan2(2.0 * cap_a)
}

/// A four-bar of four parallel revolute joints in 3-D (3 redundant equations), with the
/// crank driven at one turn per second from 10 deg when `driven` (the parts are
/// declared at crank angle 0, so the assembly has to turn the linkage).
fn four_bar(driven: bool) -> String {
    let (a, _, c, d) = FOUR_BAR;
    let t4 = freudenstein_theta4(0.0);
    four_bar_at(a, d, (d + c * t4.cos(), c * t4.sin()), driven)
}

/// A four-bar with crank a, ground d and the coupler-rocker pin at `c_pin` at crank
/// angle 0.
fn four_bar_at(a: f64, d: f64, c_pin: (f64, f64), driven: bool) -> String {
    let (cx, cy) = c_pin;
    let motion = if driven {
        "[[mechanism.motions]]\njoint = \"A\"\nfunction = \"360d*time + 10d\"\n"
    } else {
        ""
    };
    format!(
        r#"name = "fourbar"
[units]
length = "m"
angle = "deg"
[[mechanism.parts]]
name = "crank"
mass = 1
[[mechanism.parts]]
name = "coupler"
mass = 1
[[mechanism.parts]]
name = "rocker"
mass = 1
[[mechanism.markers]]
name = "A_g"
part = "ground"
[[mechanism.markers]]
name = "A_c"
part = "crank"
[[mechanism.markers]]
name = "B_c"
part = "crank"
position = [{a}, 0, 0]
[[mechanism.markers]]
name = "B_k"
part = "coupler"
position = [{a}, 0, 0]
[[mechanism.markers]]
name = "C_k"
part = "coupler"
position = [{cx}, {cy}, 0]
[[mechanism.markers]]
name = "C_r"
part = "rocker"
position = [{cx}, {cy}, 0]
[[mechanism.markers]]
name = "D_r"
part = "rocker"
position = [{d}, 0, 0]
[[mechanism.markers]]
name = "D_g"
part = "ground"
position = [{d}, 0, 0]
[[mechanism.joints]]
name = "A"
type = "revolute"
i = "A_c"
j = "A_g"
[[mechanism.joints]]
name = "B"
type = "revolute"
i = "B_k"
j = "B_c"
[[mechanism.joints]]
name = "C"
type = "revolute"
i = "C_k"
j = "C_r"
[[mechanism.joints]]
name = "D"
type = "revolute"
i = "D_r"
j = "D_g"
{motion}
[simulation]
end = 1
steps = 200
outputs = ["C_r"]
"#
    )
}

fn eggplant() -> Mechanism {
    load_mechanism("eggplant").unwrap()
}

// ---------------------------------------------------------------------------------
// Closed-form mechanisms

#[test]
fn four_bar_follows_freudenstein_over_a_full_crank_turn() {
    let mech = load_mechanism_str(&four_bar(true), "fourbar.toml").unwrap();
    let report = verify(&mech, &VerifyOptions::default());
    assert_eq!(
        (report.gruebler, report.dof, report.redundant.len()),
        (-3, 0, 3),
        "{report:#?}"
    );
    let res = simulate(&mech, &SimulationOptions::default()).unwrap();
    assert_eq!(res.times.len(), 201);
    let c = res.marker("C_r").unwrap();
    let (a, b, cc, d) = FOUR_BAR;
    let mut worst = 0.0f64;
    for (k, &t) in res.times.iter().enumerate() {
        let theta2 = TAU * t + 10f64.to_radians();
        let expected = freudenstein_theta4(theta2);
        // The closed form closes the loop (an independent check of the reference).
        let bp = Vector3::new(a * theta2.cos(), a * theta2.sin(), 0.0);
        let cp = Vector3::new(d + cc * expected.cos(), cc * expected.sin(), 0.0);
        assert!(((cp - bp).norm() - b).abs() < 1e-12);
        let p = c.position[k];
        let got = p.y.atan2(p.x - d);
        worst = worst.max((got - expected).sin().abs());
        assert!(p.z.abs() < 1e-10);
    }
    assert!(worst < 1e-9, "worst theta4 error {worst}");
    // The crank joint's displacement is the drive, continuous through the full turn.
    let crank = res.joint("A").unwrap();
    assert!((crank.displacement[200] - TAU - 10f64.to_radians()).abs() < 1e-9);
}

#[test]
fn slider_crank_matches_its_closed_form() {
    let (r, l) = (0.05, 0.2);
    let text = format!(
        r#"name = "slider-crank"
[units]
length = "mm"
angle = "deg"
[[mechanism.parts]]
name = "crank"
[[mechanism.parts]]
name = "rod"
[[mechanism.parts]]
name = "slider"
[[mechanism.markers]]
name = "O"
part = "ground"
[[mechanism.markers]]
name = "crank_O"
part = "crank"
[[mechanism.markers]]
name = "crank_B"
part = "crank"
position = [{r}, 0, 0]
[[mechanism.markers]]
name = "rod_B"
part = "rod"
position = [{r}, 0, 0]
[[mechanism.markers]]
name = "rod_C"
part = "rod"
position = [{c}, 0, 0]
[[mechanism.markers]]
name = "slider_C"
part = "slider"
position = [{c}, 0, 0]
[[mechanism.markers]]
name = "slider_axis"
part = "slider"
position = [{c}, 0, 0]
rpy = [0, 90, 0]
[[mechanism.markers]]
name = "guide"
part = "ground"
position = [{c}, 0, 0]
rpy = [0, 90, 0]
[[mechanism.joints]]
name = "crank"
type = "revolute"
i = "crank_O"
j = "O"
[[mechanism.joints]]
name = "pin"
type = "revolute"
i = "rod_B"
j = "crank_B"
[[mechanism.joints]]
name = "wrist_pin"
type = "revolute"
i = "rod_C"
j = "slider_C"
[[mechanism.joints]]
name = "slide"
type = "translational"
i = "slider_axis"
j = "guide"
[[mechanism.motions]]
joint = "crank"
function = "360d*time"
[simulation]
end = 1
steps = 100
outputs = ["slider_C"]
"#,
        r = r * 1e3,
        c = (r + l) * 1e3
    );
    let mech = load_mechanism_str(&text, "slider.toml").unwrap();
    let res = simulate(&mech, &SimulationOptions::default()).unwrap();
    let slide = res.joint("slide").unwrap();
    let w = TAU;
    for (k, &t) in res.times.iter().enumerate() {
        let (s, c) = (w * t).sin_cos();
        let dd = (l * l - r * r * s * s).sqrt();
        let x = r * c + dd;
        let v = -r * s * w - r * r * s * c * w / dd;
        let a = -r * c * w * w
            - r * r * w * w * ((c * c - s * s) / dd + r * r * s * s * c * c / dd.powi(3));
        assert!(
            (slide.displacement[k] - (x - r - l)).abs() < 1e-10,
            "x at {t}: {} vs {}",
            slide.displacement[k],
            x - r - l
        );
        assert!(
            (slide.velocity[k] - v).abs() < 1e-9,
            "v at {t}: {} vs {v}",
            slide.velocity[k]
        );
        assert!(
            (slide.acceleration[k] - a).abs() < 1e-8,
            "a at {t}: {} vs {a}",
            slide.acceleration[k]
        );
        let m = &res.markers[0];
        assert!((m.position[k].x - x).abs() < 1e-10 && (m.velocity[k].x - v).abs() < 1e-9);
        assert!((m.acceleration[k].x - a).abs() < 1e-8);
    }
}

#[test]
fn pendulum_driver_torque_is_m_g_l_sin_plus_i_theta_ddot() {
    let text = r#"name = "pendulum"
[units]
length = "m"
angle = "deg"
[mechanism]
gravity = [0, 0, -9.80665]
[[mechanism.parts]]
name = "rod"
mass = 2
cm = [0, 0, -0.5]
inertia = [0.1, 0.2, 0.05, 0, 0, 0]
[[mechanism.markers]]
name = "pivot_rod"
part = "rod"
rpy = [-90, 0, 0]
[[mechanism.markers]]
name = "pivot_ground"
part = "ground"
rpy = [-90, 0, 0]
[[mechanism.joints]]
name = "pivot"
type = "revolute"
i = "pivot_rod"
j = "pivot_ground"
[[mechanism.motions]]
joint = "pivot"
function = "30d*sin(360d*time)"
[simulation]
end = 1
steps = 100
"#;
    let mech = load_mechanism_str(text, "pendulum.toml").unwrap();
    let res = simulate(&mech, &SimulationOptions::default()).unwrap();
    let (m, l, g) = (2.0, 0.5, 9.80665);
    let pivot_inertia = 0.2 + m * l * l;
    let s = res.joint("pivot").unwrap();
    let amp = 30f64.to_radians();
    for (k, &t) in res.times.iter().enumerate() {
        let theta = amp * (TAU * t).sin();
        let theta_dd = -amp * TAU * TAU * (TAU * t).sin();
        let expected = m * g * l * theta.sin() + pivot_inertia * theta_dd;
        assert!((s.displacement[k] - theta).abs() < 1e-12);
        assert!((s.acceleration[k] - theta_dd).abs() < 1e-9);
        assert!(
            (s.torque[k] - expected).abs() < 1e-9 * (1.0 + expected.abs()),
            "t = {t}: {} vs {expected}",
            s.torque[k]
        );
        // Reaction on the rod: m (a_cm - g); the rod's centre of mass swings on a circle.
        let theta_d = amp * TAU * (TAU * t).cos();
        let (st, ct) = theta.sin_cos();
        let a_cm = Vector3::new(
            -l * (ct * theta_dd - st * theta_d * theta_d),
            0.0,
            l * (st * theta_dd + ct * theta_d * theta_d),
        );
        let f = m * (a_cm - Vector3::new(0.0, 0.0, -g));
        assert!(
            (s.reaction_force[k] - f).norm() < 1e-9,
            "{} vs {f}",
            s.reaction_force[k]
        );
    }
}

#[test]
fn velocity_and_acceleration_motions_are_integrated_from_their_initial_values() {
    let base = r#"name = "pendulum"
[units]
length = "m"
angle = "deg"
[[mechanism.parts]]
name = "rod"
mass = 1
cm = [0, 0, -0.5]
[[mechanism.markers]]
name = "pivot_rod"
part = "rod"
rpy = [-90, 0, 0]
[[mechanism.markers]]
name = "pivot_ground"
part = "ground"
rpy = [-90, 0, 0]
[[mechanism.joints]]
name = "pivot"
type = "revolute"
i = "pivot_rod"
j = "pivot_ground"
[simulation]
end = 1
steps = 50
"#;
    // theta = 30 deg sin(2 pi t) prescribed three ways (initial velocity 30 deg * 2 pi / s).
    let drives = [
        "[[mechanism.motions]]\njoint = \"pivot\"\nfunction = \"30d*sin(360d*time)\"\n",
        "[[mechanism.motions]]\njoint = \"pivot\"\ntype = \"velocity\"\ninitial = 0\nfunction = \"30d*360d*cos(360d*time)\"\n",
        "[[mechanism.motions]]\njoint = \"pivot\"\ntype = \"acceleration\"\ninitial = 0\ninitial_velocity = 188.49555921538757\n\
         function = \"-30d*360d*360d*sin(360d*time)\"\n",
    ];
    let amp = 30f64.to_radians();
    for drive in drives {
        let mech = load_mechanism_str(&format!("{base}{drive}"), "p.toml").unwrap();
        let res = simulate(&mech, &SimulationOptions::default()).unwrap();
        let s = res.joint("pivot").unwrap();
        for (k, &t) in res.times.iter().enumerate() {
            let (sn, cs) = (TAU * t).sin_cos();
            assert!(
                (s.displacement[k] - amp * sn).abs() < 1e-10,
                "{drive} at {t}"
            );
            assert!(
                (s.velocity[k] - amp * TAU * cs).abs() < 1e-9,
                "{drive} at {t}"
            );
            assert!(
                (s.acceleration[k] + amp * TAU * TAU * sn).abs() < 1e-8,
                "{drive} at {t}"
            );
        }
    }
}

#[test]
fn results_give_part_shapes_for_animation() {
    let mech = eggplant();
    let res = simulate(
        &mech,
        &SimulationOptions {
            steps: Some(10),
            ..Default::default()
        },
    )
    .unwrap();
    assert_eq!(
        res.part_names,
        vec!["bed", "waist", "upper_arm", "forearm", "end_effector"]
    );
    // At t = 0 every part is where it was declared; later the end effector's far end is
    // where the gripper marker is.
    assert_eq!(res.part_shape(0, 4), res.part_geometry[4]);
    let k = 7;
    let Some(Geometry::Cylinder { to, .. }) = res.part_shape(k, 4) else {
        panic!()
    };
    let mut data = MechanismData::new(&mech);
    assemble(&mech, &mut data, &SolverOptions::default()).unwrap();
    solve_position(&mech, &mut data, res.times[k], &SolverOptions::default()).unwrap();
    let g = get_marker_pose(&mech, &data, mech.marker_id("gripper").unwrap());
    assert!((to - g.translation).norm() < 1e-9);
}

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
    assert!(mech.is_from_dh());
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

// ---------------------------------------------------------------------------------
// Redundant and under-driven mechanisms

#[test]
fn over_constrained_four_bar_reports_redundant_equations_and_true_dof_one() {
    let mech = load_mechanism_str(&four_bar(false), "fourbar.toml").unwrap();
    let r = verify(&mech, &VerifyOptions::default());
    assert_eq!(r.gruebler, -2);
    assert_eq!(r.dof, 1);
    assert_eq!(r.redundant.len(), 3, "{r:#?}");
    // The out-of-plane equations of the loop-closing joint are the dependent ones.
    for eq in &r.redundant {
        assert_eq!(eq.joint, "D");
    }
    let names: Vec<&str> = r.redundant.iter().map(|e| e.equation.as_str()).collect();
    assert_eq!(names, vec!["z position", "z_i . x_j", "z_i . y_j"]);
    assert!(r.assembled && !r.verified);
}

#[test]
fn under_driven_model_refuses_a_kinematic_run() {
    let text = builtin_source("eggplant").unwrap();
    let cut = text
        .find("[[mechanism.motions]]\njoint = \"wrist\"")
        .unwrap();
    let end = cut + text[cut..].find("\n\n").unwrap();
    let under = format!("{}{}", &text[..cut], &text[end..]);
    let mech = load_mechanism_str(&under, "under.toml").unwrap();
    let r = verify(&mech, &VerifyOptions::default());
    assert_eq!((r.gruebler, r.dof, r.verified), (1, 1, false));
    let err = simulate(&mech, &SimulationOptions::default()).unwrap_err();
    assert_eq!(err, MbdError::NotKinematic { dof: 1 });
    assert!(err.to_string().contains("1 degree(s) of freedom"), "{err}");
}

#[test]
fn inconsistent_constraints_are_an_error() {
    // A second ground pivot 1 cm off the crank's axis, as a spherical joint: the crank
    // cannot satisfy both.
    let text = four_bar(true).replace(
        "[simulation]",
        "[[mechanism.markers]]\nname = \"A2_c\"\npart = \"crank\"\nposition = [0.05, 0, 0]\n\
         [[mechanism.markers]]\nname = \"A2_g\"\npart = \"ground\"\nposition = [0.06, 0, 0]\n\
         [[mechanism.joints]]\nname = \"extra\"\ntype = \"spherical\"\ni = \"A2_c\"\nj = \"A2_g\"\n[simulation]",
    );
    let mech = load_mechanism_str(&text, "bad.toml").unwrap();
    let err = simulate(&mech, &SimulationOptions::default()).unwrap_err();
    assert!(
        matches!(
            err,
            MbdError::Inconsistent { .. } | MbdError::NotConverged { .. }
        ),
        "{err}"
    );
}

#[test]
fn a_linkage_driven_past_its_toggle_fails_with_time_and_equation() {
    // Crank 0.3, coupler 0.35, rocker 0.3, ground 0.4: not Grashof, the crank cannot
    // turn all the way round.
    let (a, b, c, d) = (0.3f64, 0.35f64, 0.3f64, 0.4f64);
    // Pin C at crank angle 0: circles |C - (a, 0)| = b and |C - (d, 0)| = c.
    let cx = (b * b - c * c + d * d - a * a) / (2.0 * (d - a));
    let cy = (b * b - (cx - a).powi(2)).sqrt();
    let text = four_bar_at(a, d, (cx, cy), true).replace("360d*time + 10d", "360d*time");
    let mech = load_mechanism_str(&text, "toggle.toml").unwrap();
    match simulate(&mech, &SimulationOptions::default()) {
        Err(MbdError::NotConverged { time, equation, .. })
        | Err(MbdError::LockUp { time, equation }) => {
            assert!(time > 0.0 && time < 1.0, "{time}");
            assert!(
                equation.contains("joint `") || equation.contains("motion `"),
                "{equation}"
            );
        }
        other => panic!("expected a lock-up, got {other:?}"),
    }
}

#[test]
fn the_issue_section_order_parses() {
    // `[mechanism]` after the arrays of tables, as in the issue's example.
    let text = four_bar(true).replace(
        "[simulation]",
        "[mechanism]\ngravity = [0, 0, -9.80665]\nfloor = -1\n[simulation]",
    );
    let mech = load_mechanism_str(&text, "order.toml").unwrap();
    assert_eq!(mech.floor(), Some(-1.0));
}

// ---------------------------------------------------------------------------------
// Derivatives and files

#[test]
fn constraint_jacobian_matches_finite_differences() {
    let mech = eggplant();
    let mut base = MechanismData::new(&mech);
    // A generic configuration: every part moved and turned off its assembly.
    let nc = base.coordinates();
    let dx: Vec<f64> = (0..nc).map(|k| 0.05 * ((k as f64 * 1.7).sin())).collect();
    displace(&mut base, &dx);
    let m = mech.equation_count();
    let jac = compute_constraint_jacobian(&mech, &mut base.clone()).to_vec();
    let h = 1e-6;
    let mut worst = 0.0f64;
    for c in 0..nc {
        let mut e = vec![0.0; nc];
        e[c] = h;
        let mut plus = base.clone();
        displace(&mut plus, &e);
        compute_residuals(&mech, &mut plus);
        e[c] = -h;
        let mut minus = base.clone();
        displace(&mut minus, &e);
        compute_residuals(&mech, &mut minus);
        for k in 0..m {
            let fd = (get_residuals(&plus)[k] - get_residuals(&minus)[k]) / (2.0 * h);
            worst = worst.max((fd - jac[k * nc + c]).abs());
        }
    }
    assert!(worst < 1e-8, "worst Jacobian error {worst}");
}

#[test]
fn mechanism_errors_name_file_line_and_column() {
    let text = four_bar(true).replace("j = \"D_g\"", "j = \"D_gg\"");
    match load_mechanism_str(&text, "fb.toml") {
        Err(e @ ModelError::Invalid { .. }) => {
            let msg = e.to_string();
            let line = text.lines().position(|l| l.contains("D_gg")).unwrap() + 1;
            assert!(msg.starts_with(&format!("fb.toml:{line}:")), "{msg}");
            assert!(msg.contains("unknown marker `D_gg`"), "{msg}");
        }
        other => panic!("{other:?}"),
    }
    let text = four_bar(true).replace("360d*time", "360d*tiem");
    assert!(text.contains("tiem"));
    let e = load_mechanism_str(&text, "fb.toml").unwrap_err();
    assert!(e.to_string().contains("motion `A_motion`"), "{e}");
    let _ = PI;
}

#[test]
fn mechanism_is_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<Mechanism>();
    check::<MechanismData>();
}
