//! Mechanisms with closed-form solutions: four-bar, slider-crank, pendulum.
use super::*;

// ---------------------------------------------------------------------------------
// Closed-form mechanisms

#[test]
fn four_bar_follows_freudenstein_over_a_full_crank_turn() {
    let loaded = LoadedMechanism::parse(&four_bar(true), "fourbar.toml").unwrap();
    let mech = &loaded.mechanism;
    let report = verify(mech, &VerifyOptions::default());
    assert_eq!(
        (report.gruebler, report.dof, report.redundant.len()),
        (-3, 0, 3),
        "{report:#?}"
    );
    let res = simulate(mech, &loaded.simulation_options()).unwrap();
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
    let loaded = LoadedMechanism::parse(&text, "slider.toml").unwrap();
    let res = simulate(&loaded.mechanism, &loaded.simulation_options()).unwrap();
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
inertia = [0.18, 0.2, 0.05, 0, 0, 0]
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
    let loaded = LoadedMechanism::parse(text, "pendulum.toml").unwrap();
    let res = simulate(&loaded.mechanism, &loaded.simulation_options()).unwrap();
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
        let loaded = LoadedMechanism::parse(&format!("{base}{drive}"), "p.toml").unwrap();
        let res = simulate(&loaded.mechanism, &loaded.simulation_options()).unwrap();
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
    let Some(pickarm_core::shape::Shape::Cylinder { to, .. }) = res.part_shape(k, 4) else {
        panic!()
    };
    let mut data = MechanismData::new(&mech);
    assemble(&mech, &mut data, &SolverOptions::default()).unwrap();
    solve_position(&mech, &mut data, res.times[k], &SolverOptions::default()).unwrap();
    let g = get_marker_pose(&mech, &data, mech.marker_id("gripper").unwrap());
    assert!((to - g.translation).norm() < 1e-9);
}
