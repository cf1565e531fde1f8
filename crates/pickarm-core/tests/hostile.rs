//! Hostile inputs at the library level (issue 14): strict spec files, exact angle
//! reduction, resource limits, coarse simulation steps in both formulations, the joint
//! speed check.
use pickarm_core::kinematics::{KinematicsData, compute_forward_kinematics, get_gripper_pose};
use pickarm_core::mbd::{Formulation, SimulationOptions, Violation, load_mechanism_str, simulate};
use pickarm_core::model::{ModelError, builtin_source, load_model_str};

fn eggplant_text() -> &'static str {
    builtin_source("eggplant").unwrap()
}

fn invalid(text: &str) -> (usize, usize, String) {
    match load_mechanism_str(text, "t.toml") {
        Err(ModelError::Invalid { pos, message, .. }) => (pos.line, pos.column, message),
        other => panic!("expected a located error, got {other:?}"),
    }
}

#[test]
fn fixed_arrays_count_every_element() {
    let egg = eggplant_text();
    for (from, to, n) in [
        ("limits = [-90, 90]", "limits = [-90, 0, 90]", 2),
        (
            "gravity = [0, 0, -9.80665]",
            "gravity = [0, 0, -9.80665, 0]",
            3,
        ),
        (
            "translation = [0, 0, 340]",
            "translation = [0, 0, 340, 0]",
            3,
        ),
    ] {
        let text = egg.replacen(from, to, 1);
        let (line, col, message) = invalid(&text);
        assert_eq!(
            message,
            format!("expected an array of {n} numbers, got {}", n + 1)
        );
        let at = text.find(to).unwrap();
        assert_eq!(line, text[..at].matches('\n').count() + 1);
        let line_start = text[..at].rfind('\n').map_or(0, |i| i + 1);
        assert_eq!(col, at - line_start + to.find('[').unwrap() + 1);
    }
    let (_, _, message) = invalid(&egg.replacen("limits = [-90, 90]", "limits = [-inf, inf]", 1));
    assert!(message.contains("-inf is not a finite number"), "{message}");
    // Within the file, an infinite floor or motion start is refused as well.
    let (_, _, message) = invalid(&egg.replacen("floor = 0", "floor = -inf", 1));
    assert!(message.contains("-inf is not a finite number"), "{message}");
}

#[test]
fn angle_offsets_are_reduced_exactly() {
    let egg = eggplant_text();
    let shoulder = "theta = 0\nlimits = [-90, 90]";
    let fk = |theta: &str| {
        let text = egg.replacen(shoulder, &format!("theta = {theta}\nlimits = [-90, 90]"), 1);
        let model = load_model_str(&text, "t.toml").unwrap();
        let mut data = KinematicsData::new(&model);
        compute_forward_kinematics(&model, &mut data, &[0.3, 0.2, -0.7, 0.4]);
        *get_gripper_pose(&data)
    };
    // 1e17 deg = 280 deg modulo a full turn, exactly; 1e17 + 360 * k too.
    let (a, b) = (fk("1e17"), fk("280"));
    assert!((a.translation - b.translation).norm() < 1e-12);
    assert!((a.rotation - b.rotation).amax() < 1e-12);
    let (a, b) = (fk("-1e17"), fk("-280"));
    assert!((a.translation - b.translation).norm() < 1e-12);
    // Radians: reduced through the exact argument reduction of sin and cos.
    let rad = egg.replace("angle = \"deg\"", "angle = \"rad\"");
    let fk_rad = |theta: f64| {
        let text = rad.replacen(
            shoulder,
            &format!("theta = {theta:e}\nlimits = [-1.5, 1.5]"),
            1,
        );
        let model = load_model_str(&text, "t.toml").unwrap();
        let mut data = KinematicsData::new(&model);
        compute_forward_kinematics(&model, &mut data, &[0.3, 0.2, -0.7, 0.4]);
        (model, *get_gripper_pose(&data))
    };
    let (model, a) = fk_rad(1e17);
    let reduced = 1e17f64.sin().atan2(1e17f64.cos());
    let (_, b) = fk_rad(reduced);
    assert!((a.translation - b.translation).norm() < 1e-12);
    // The joint value survives the offset (it would vanish in 1e17 + q).
    let info = pickarm_core::info::model_info(&model, None);
    let theta = info.dh.unwrap().rows[1].theta;
    assert!(theta.abs() <= std::f64::consts::PI, "{theta}");
}

#[test]
fn sizes_beyond_the_limits_are_located_errors() {
    let egg = eggplant_text();
    let (_, _, m) =
        invalid(&egg.replacen("translation = [0, 0, 340]", "translation = [0, 0, 1e20]", 1));
    assert!(m.contains("more than the limit of 1e9 mm (1000 km)"), "{m}");
    let (_, _, m) = invalid(&egg.replacen("a = 350 ", "a = 1e200 ", 1));
    assert!(
        m.starts_with("link `shoulder`: a is 1e200 mm, more than the limit"),
        "{m}"
    );
    let (_, _, m) = invalid(&egg.replacen("steps = 500", "steps = 10000001", 1));
    assert!(
        m.starts_with("steps is 10000001, more than the limit of 1000000"),
        "{m}"
    );
    let (_, _, m) = invalid(&egg.replacen("limits = [-90, 90]", "limits = [-1e300, 1e300]", 1));
    assert!(m.contains("more than the limit of 1e6 rad"), "{m}");
    let mut many =
        String::from("name = \"m\"\n[units]\nlength = \"m\"\nangle = \"rad\"\n[robot]\n");
    for k in 0..300 {
        many.push_str(&format!("[[robot.links]]\nname = \"j{k}\"\na = 0.1\n"));
    }
    let (line, _, m) = invalid(&many);
    assert_eq!(
        m,
        "the number of [[robot.links]] is 300, more than the limit of 256 (see the README's Limits section)"
    );
    assert_eq!(line, 6 + 3 * 256);
}

fn run(text: &str, steps: usize, formulation: Formulation) -> pickarm_core::mbd::SimulationResults {
    let mech = load_mechanism_str(text, "t.toml").unwrap();
    let mech = pickarm_core::mbd::with_default_drive(mech).0;
    simulate(
        &mech,
        &SimulationOptions {
            steps: Some(steps),
            formulation,
            ..Default::default()
        },
    )
    .unwrap_or_else(|e| panic!("{steps} steps, {formulation:?}: {e}"))
}

#[test]
fn coarse_steps_solve_and_find_the_same_violations() {
    let egg = eggplant_text();
    let fine = run(egg, 500, Formulation::Cartesian);
    let names = |r: &pickarm_core::mbd::SimulationResults| {
        let mut v: Vec<(String, &'static str)> = r
            .violations
            .iter()
            .map(|v| (v.name().to_string(), v.kind()))
            .collect();
        v.sort();
        v
    };
    for formulation in [Formulation::Cartesian, Formulation::Auto] {
        for steps in [1, 2, 3, 5] {
            let coarse = run(egg, steps, formulation);
            assert_eq!(
                names(&coarse),
                names(&fine),
                "{steps} steps, {formulation:?}"
            );
            for v in &coarse.violations {
                let f = fine
                    .violations
                    .iter()
                    .find(|w| w.name() == v.name() && w.kind() == v.kind())
                    .unwrap();
                assert!(
                    (v.time() - f.time()).abs() < 1e-6,
                    "{steps} steps, {formulation:?}: {v:?} vs {f:?}"
                );
            }
            // The final state is the fine run's.
            let (a, b) = (
                coarse.markers[0].position.last(),
                fine.markers[0].position.last(),
            );
            assert!((a.unwrap() - b.unwrap()).norm() < 1e-9);
        }
    }
}

#[test]
fn joint_speeds_are_checked_against_max_velocity() {
    // The paper's waist drive peaks at 180 * 75 * pi / 180 = 235.6 deg/s at 1.2 s.
    let egg = eggplant_text().replacen(
        "limits = [-180, 180]",
        "limits = [-180, 180]\nmax_velocity = 100",
        1,
    );
    for formulation in [Formulation::Cartesian, Formulation::Auto] {
        for steps in [5, 500] {
            let res = run(&egg, steps, formulation);
            let speed: Vec<&Violation> = res
                .violations
                .iter()
                .filter(|v| v.kind() == "speed")
                .collect();
            assert_eq!(speed.len(), 1, "{:?}", res.violations);
            let Violation::Speed {
                joint,
                time,
                limit,
                peak,
                peak_time,
            } = speed[0]
            else {
                unreachable!()
            };
            assert_eq!(joint, "waist");
            assert!((limit.to_degrees() - 100.0).abs() < 1e-9);
            // First time: 235.6 sin(75 deg/s * t) = 100.
            let first = (100.0f64 / (180.0 * 75.0f64.to_radians()))
                .asin()
                .to_degrees()
                / 75.0;
            assert!((time - first).abs() < 1e-9, "{time} vs {first}");
            assert!(
                (peak.to_degrees() - 180.0 * 75.0f64.to_radians()).abs() < 1e-6,
                "{peak}"
            );
            assert!(
                (peak_time - 1.2).abs() < 1e-4 || (peak_time - 3.6).abs() < 1e-4,
                "{peak_time}"
            );
        }
    }
    // Without max_velocity nothing is reported.
    let res = run(eggplant_text(), 50, Formulation::Auto);
    assert!(res.violations.iter().all(|v| v.kind() != "speed"));
}

/// The README's Limits table is the one place the limits are documented: every row of
/// `limits::TABLE` has its value in a row of that table (thousands separators aside).
#[test]
fn readme_limits_table_lists_every_limit_constant() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/../../README.md"))
        .expect("README.md");
    let section = readme
        .split("## Limits")
        .nth(1)
        .and_then(|s| s.split("\n## ").next())
        .expect("a Limits section");
    let limit_cells: Vec<String> = section
        .lines()
        .filter(|l| l.starts_with('|') && !l.starts_with("|---"))
        .filter_map(|l| l.split('|').nth(2))
        .map(|cell| cell.replace(',', ""))
        .collect();
    assert!(limit_cells.len() > 20, "{limit_cells:?}");
    for limit in pickarm_core::limits::TABLE {
        assert!(
            limit_cells.iter().any(|c| c.contains(limit.value)),
            "README Limits table has no row with {} = {}",
            limit.what,
            limit.value
        );
    }
}

/// `[simulation] end` and `steps` beyond their limits are refused when the file loads,
/// at the key's line and column (the same limits as `simulate --end` / `--steps`).
#[test]
fn simulation_end_and_steps_limits_are_located_in_the_file() {
    let base = eggplant_text();
    let at = base
        .find("[simulation]")
        .expect("the eggplant model has [simulation]");
    let line = base[..at].lines().count() + 1;
    for (old, new, below, needle) in [
        (
            "end = 5 ",
            "end = 2e6",
            1,
            "the end time is 2e6 s, more than the limit of 1e6 s",
        ),
        (
            "steps = 500",
            "steps = 1000001",
            2,
            "steps is 1000001, more than the limit of 1000000",
        ),
    ] {
        let text = format!("{}{}", &base[..at], base[at..].replacen(old, new, 1));
        let (l, col, message) = invalid(&text);
        let column = old.find('=').unwrap() + 3;
        assert_eq!((l, col), (line + below, column), "{message}");
        assert!(message.contains(needle), "{message}");
    }
}

/// Steps of 2000 s over a 1e6 s run: a step could converge onto a spurious assembly (a
/// revolute joint's axes anti-parallel), reported as "the mechanism locks up" although
/// every joint of the serial chain is driven. The step is retried in halves instead, and
/// the run ends with the drives' own values at the end time.
#[test]
fn very_coarse_steps_never_report_a_spurious_lock_up() {
    let text = eggplant_text().replacen("end = 5 ", "end = 1e6 ", 1);
    let mech = load_mechanism_str(&text, "t.toml").unwrap();
    let options = SimulationOptions {
        end: Some(1e6),
        steps: Some(500),
        ..Default::default()
    };
    let res = simulate(&mech, &options).unwrap_or_else(|e| panic!("{e}"));
    let last = res.steps();
    assert_eq!(res.times[last], 1e6);
    for m in mech.motions() {
        let name = mech.joint(m.joint()).name();
        let j = res.joints.iter().find(|j| j.name == name).expect(name);
        let want = m.function().value(1e6).unwrap();
        let got = j.displacement[last];
        // Angles compare modulo a turn.
        let d = (got - want).rem_euclid(std::f64::consts::TAU);
        assert!(
            d.min(std::f64::consts::TAU - d) < 1e-6,
            "{}: {got} vs {want}",
            j.name
        );
    }
}
