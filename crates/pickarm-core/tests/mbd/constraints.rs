//! Redundant, inconsistent and under-driven mechanisms; derivatives; file order.
use super::*;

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
    let loaded = LoadedMechanism::parse(&text, "toggle.toml").unwrap();
    match simulate(&loaded.mechanism, &loaded.simulation_options()) {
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
