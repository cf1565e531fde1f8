//! Tests of the kinematic simulation and its report.
use super::*;
use crate::mbd::{ForwardOptions, LoadedMechanism, MotionId, SimulationSummary, forward};
use crate::model::UrdfOptions;
use std::f64::consts::{PI, TAU};

const PENDULUM: &str = r#"name = "pendulum"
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
outputs = ["pivot_rod"]
"#;

#[test]
fn loading_keeps_the_run_settings_out_of_the_mechanism() {
    let loaded = LoadedMechanism::parse(PENDULUM, "p.toml").unwrap();
    let rod = loaded.mechanism.marker_id("pivot_rod").unwrap();
    assert_eq!(
        loaded.settings,
        SimulationSettings {
            end: 1.0,
            steps: 100,
            outputs: vec![rod]
        }
    );
    // Without the settings a run takes the built-in grid and every marker off ground.
    let res = simulate(&loaded.mechanism, &SimulationOptions::default()).unwrap();
    assert_eq!((res.steps(), *res.times.last().unwrap()), (500, 5.0));
    assert_eq!(loaded.mechanism.default_outputs(), vec![rod]);
    // With them, the file's grid; an explicit value wins over the file.
    let res = simulate(&loaded.mechanism, &loaded.simulation_options()).unwrap();
    assert_eq!((res.steps(), *res.times.last().unwrap()), (100, 1.0));
    let o = SimulationOptions {
        steps: Some(10),
        ..Default::default()
    }
    .or_settings(&loaded.settings);
    assert_eq!((o.end, o.steps), (Some(1.0), Some(10)));
    // A generated mechanism reports its gripper; its default sweep spans the run.
    let puma = LoadedMechanism::load("puma560", &UrdfOptions::default()).unwrap();
    let g = puma.mechanism.marker_id("gripper").unwrap();
    assert_eq!(puma.settings.outputs, vec![g]);
    let mut short = puma.clone();
    short.settings.end = 2.0;
    let (driven, note) = short.with_default_drive();
    assert!(note.unwrap().contains("over 2 s"));
    let res = simulate(&driven.mechanism, &driven.simulation_options()).unwrap();
    // A rest-to-rest cosine move of 45 deg (or 90 % of the room) over the 2 s run:
    // at rest at the end, halfway at 1 s.
    let s = &res.joints[0];
    assert!(s.velocity[500].abs() < 1e-12);
    let amp = s.displacement[500];
    assert!((s.displacement[250] - amp / 2.0).abs() < 1e-12, "{amp}");
    assert!(amp.abs() <= PI / 4.0 + 1e-12 && amp.abs() > 0.1);
}

#[test]
fn forward_gives_the_pendulum_torque_by_both_formulations() {
    let mech = LoadedMechanism::parse(PENDULUM, "p.toml")
        .unwrap()
        .mechanism;
    assert!(mech.is_recursive());
    let (m, l, g) = (2.0, 0.5, 9.80665);
    let amp = 30f64.to_radians();
    for formulation in [Formulation::Auto, Formulation::Cartesian] {
        let opts = ForwardOptions {
            formulation,
            ..Default::default()
        };
        let mut data = MechanismData::new(&mech);
        for t in [0.3, 0.35, 0.35, 0.8] {
            forward(&mech, &mut data, t, &opts).unwrap();
            // M = m g l sin(theta) + (I_cm + m l^2) theta'' for theta = A sin(2 pi t).
            let theta = amp * (TAU * t).sin();
            let theta_dd = -amp * TAU * TAU * (TAU * t).sin();
            let expected = m * g * l * theta.sin() + (0.2 + m * l * l) * theta_dd;
            let got = get_driver_force(&mech, &data, MotionId(0));
            assert!(
                (got - expected).abs() < 1e-9,
                "{formulation:?} t = {t}: {got} vs {expected}"
            );
            // The centre of mass on its circle of radius l below the pivot, turned
            // about the joint's z, world +y (marker rpy -90 deg about x).
            let p = get_part_pose(&data, PartId(1)).translation;
            let want = V3::new(-l * theta.sin(), 0.0, -l * theta.cos());
            assert!((p - want).norm() < 1e-10, "{p} vs {want}");
            assert_eq!(data.time(), t);
        }
    }
    // Sizes are checked; the recursive solver is refused where it does not apply.
    let other = LoadedMechanism::load("eggplant", &Default::default()).unwrap();
    let mut wrong = MechanismData::new(&other.mechanism);
    assert!(forward(&mech, &mut wrong, 0.1, &ForwardOptions::default()).is_err());
    let velocity = PENDULUM.replace(
        "function = \"30d*sin(360d*time)\"",
        "type = \"velocity\"\ninitial = 0\nfunction = \"30d*360d*cos(360d*time)\"",
    );
    let vmech = LoadedMechanism::parse(&velocity, "v.toml")
        .unwrap()
        .mechanism;
    assert!(!vmech.is_recursive());
    let recursive = ForwardOptions {
        formulation: Formulation::Recursive,
        ..Default::default()
    };
    let mut data = MechanismData::new(&vmech);
    assert!(forward(&vmech, &mut data, 0.1, &recursive).is_err());
    forward(&vmech, &mut data, 0.1, &ForwardOptions::default()).unwrap();
    let theta = get_joint_rates(&vmech, &data, JointId(0)).unwrap();
    assert!(
        (theta.0 - amp * TAU * (TAU * 0.1f64).cos()).abs() < 1e-8,
        "{theta:?}"
    );
}

#[test]
fn forward_is_what_simulate_records() {
    let loaded = LoadedMechanism::load("eggplant", &Default::default()).unwrap();
    let mech = &loaded.mechanism;
    let options = SimulationOptions {
        steps: Some(50),
        ..loaded.simulation_options()
    };
    let res = simulate(mech, &options).unwrap();
    let mut data = MechanismData::new(mech);
    let opts = options.forward_options();
    for k in [0, 17, 50] {
        forward(mech, &mut data, res.times[k], &opts).unwrap();
        for (j, s) in res.joints.iter().enumerate() {
            let Some(m) = mech.motion_of(JointId(j)) else {
                continue;
            };
            assert_eq!(get_driver_force(mech, &data, m), s.torque[k]);
        }
        let mark = mech.marker_id("mark_21").unwrap();
        assert_eq!(
            get_marker_pose(mech, &data, mark).translation,
            res.marker("mark_21").unwrap().position[k]
        );
    }
}

#[test]
fn simulation_summary_of_the_paper_run_by_hand() {
    let loaded = LoadedMechanism::load("eggplant", &Default::default()).unwrap();
    let options = SimulationOptions {
        steps: Some(100),
        ..loaded.simulation_options()
    };
    let res = simulate(&loaded.mechanism, &options).unwrap();
    let load_warnings = vec!["a load warning".to_string()];
    let s = SimulationSummary::new(&res, &load_warnings);
    assert_eq!(
        (s.model.as_str(), s.steps, s.end_time),
        ("eggplant", 100, Some(5.0))
    );
    // The end effector's centre of mass: 350 + 350 + 90 mm out, 340 mm up (SI).
    let m0 = &s.start.markers["mark_21"];
    assert!((m0.position[0] - 0.79).abs() < 1e-12 && (m0.position[2] - 0.34).abs() < 1e-12);
    assert_eq!((s.start.length_unit, s.start.angle_unit), ("mm", "deg"));
    assert_eq!(s.end.time, 5.0);
    // Waist 180d sin(75d t - 90d) + 180d: past 180 deg at 75 t = 90 (t = 1.2 s), its
    // extreme 360 deg at 75 t - 90 = 90 (t = 2.4 s).
    let waist = s
        .violations
        .iter()
        .find(|v| v.kind == "joint_limit" && v.joint.as_deref() == Some("waist"))
        .unwrap();
    assert_eq!((waist.kind, waist.unit), ("joint_limit", "rad"));
    assert!((waist.time - 1.2).abs() < 1e-6);
    assert!((waist.value - TAU).abs() < 1e-9 && (waist.limit.unwrap() - PI).abs() < 1e-12);
    assert!((waist.extreme_time.unwrap() - 2.4).abs() < 1e-9);
    // Wrist 80d sin(145d t - 90d) + 80d: past 120 deg at 145 t - 90 = 30.
    let wrist = s
        .violations
        .iter()
        .find(|v| v.kind == "joint_limit" && v.joint.as_deref() == Some("wrist"))
        .unwrap();
    assert!((wrist.time - 120.0 / 145.0).abs() < 1e-6);
    // Its extreme: at most the drive's 160 deg, at least the largest recorded value.
    let recorded = res.joint("wrist").unwrap().displacement.iter().copied();
    assert!(wrist.value <= 160f64.to_radians() + 1e-9);
    assert!(wrist.value >= recorded.fold(f64::MIN, f64::max) - 1e-12);
    let floor = s.violations.iter().find(|v| v.kind == "floor").unwrap();
    assert_eq!((floor.unit, floor.limit), ("m", None));
    assert!(
        floor.value > 0.0 && floor.value < 1.0,
        "depth in m: {}",
        floor.value
    );
    assert_eq!(s.peak_drivers.len(), 4);
    assert!(s.peak_drivers.iter().all(|p| p.unit == "N m"));
    assert_eq!(s.warnings[0], "a load warning");
    assert_eq!(s.warnings.len(), 1 + res.warnings.len());
    let v = serde_json::to_value(&s).unwrap();
    let all = v["violations"].as_array().unwrap();
    let joint = all.iter().find(|x| x["kind"] == "joint_limit").unwrap();
    assert!(joint.get("deepest_time").is_none() && joint.get("marker").is_none());
    let floor = all.iter().find(|x| x["kind"] == "floor").unwrap();
    assert!(floor.get("limit").is_none() && floor.get("joint").is_none());
    assert!(v["start"]["markers"]["mark_21"]["rpy"].is_array());
}
