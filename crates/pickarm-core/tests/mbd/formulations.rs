//! The recursive (joint-coordinate) solver against the Cartesian one: every recorded
//! quantity of a run agrees, on the paper's mechanism (its own parts and markers) and on
//! generated mechanisms of D-H and URDF arms.
use pickarm_core::mbd::{
    Formulation, Mechanism, SimulationOptions, SimulationResults, Violation, load_mechanism,
    load_mechanism_with, simulate, with_default_drive,
};

fn run(mech: &Mechanism, formulation: Formulation, steps: usize) -> SimulationResults {
    simulate(
        mech,
        &SimulationOptions {
            steps: Some(steps),
            formulation,
            ..Default::default()
        },
    )
    .unwrap()
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= 1e-8 * scale.max(1.0)
}

fn compare(a: &SimulationResults, b: &SimulationResults) {
    assert_eq!(a.times, b.times);
    for (ja, jb) in a.joints.iter().zip(&b.joints) {
        let series = [
            (&ja.displacement, &jb.displacement),
            (&ja.velocity, &jb.velocity),
            (&ja.acceleration, &jb.acceleration),
            (&ja.torque, &jb.torque),
        ];
        for (x, y) in series {
            let scale = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for (u, v) in x.iter().zip(y) {
                assert!(close(*u, *v, scale), "{}: {u} vs {v}", ja.name);
            }
        }
        for (x, y) in [
            (&ja.reaction_force, &jb.reaction_force),
            (&ja.reaction_torque, &jb.reaction_torque),
        ] {
            let scale = x.iter().fold(0.0f64, |m, v| m.max(v.norm()));
            for (u, v) in x.iter().zip(y) {
                assert!(
                    (u - v).norm() <= 1e-8 * scale.max(1.0),
                    "{} reaction: {u} vs {v}",
                    ja.name
                );
            }
        }
    }
    for (ma, mb) in a.markers.iter().zip(&b.markers) {
        for (x, y) in [
            (&ma.position, &mb.position),
            (&ma.velocity, &mb.velocity),
            (&ma.acceleration, &mb.acceleration),
        ] {
            let scale = x.iter().fold(0.0f64, |m, v| m.max(v.norm()));
            for (u, v) in x.iter().zip(y) {
                assert!(
                    (u - v).norm() <= 1e-9 * scale.max(1.0),
                    "{}: {u} vs {v}",
                    ma.name
                );
            }
        }
    }
    for (k, (pa, pb)) in a.part_poses.iter().zip(&b.part_poses).enumerate() {
        for (i, (u, v)) in pa.iter().zip(pb).enumerate() {
            // The Cartesian solver stops at its 1e-10 residual; the recursive one is exact.
            assert!(
                (u.translation - v.translation).norm() < 1e-9
                    && (u.rotation - v.rotation).abs().max() < 1e-9,
                "step {k} part {} {u:?} vs {v:?}",
                a.part_names[i]
            );
        }
    }
    assert_eq!(a.violations.len(), b.violations.len());
    for (u, v) in a.violations.iter().zip(&b.violations) {
        let t = |x: &Violation| x.time();
        assert!((t(u) - t(v)).abs() < 1e-9, "{u:?} vs {v:?}");
    }
}

#[test]
fn recursive_and_cartesian_solvers_agree_on_the_paper_model() {
    let mech = load_mechanism("eggplant").unwrap();
    let rec = run(&mech, Formulation::Recursive, 500);
    let cart = run(&mech, Formulation::Cartesian, 500);
    assert!(
        !rec.violations.is_empty(),
        "the paper's drives leave the ranges"
    );
    compare(&rec, &cart);
}

#[test]
fn recursive_and_cartesian_solvers_agree_on_generated_mechanisms() {
    let urdf = format!(
        "{}/tests/fixtures/urdf/ur5/ur5_robot.urdf",
        env!("CARGO_MANIFEST_DIR")
    );
    let opts = pickarm_core::model::UrdfOptions {
        tip: Some("tool0".into()),
        ..Default::default()
    };
    for mech in [
        load_mechanism("puma560").unwrap(),
        load_mechanism_with(&urdf, &opts).unwrap(),
    ] {
        let (mech, _) = with_default_drive(mech);
        compare(
            &run(&mech, Formulation::Recursive, 200),
            &run(&mech, Formulation::Cartesian, 200),
        );
    }
}

#[test]
fn the_recursive_solver_refuses_what_it_cannot_do() {
    // The generated PUMA without motions has free joints.
    let mech = load_mechanism("puma560").unwrap();
    let e = simulate(
        &mech,
        &SimulationOptions {
            formulation: Formulation::Recursive,
            ..Default::default()
        },
    );
    assert!(e.is_err());
}
