//! CUBSPL and AKISPL against hand values, derivatives against differences.

use super::super::{DriveFunction, ExprError, SplineTable, SplineTables};
use super::{close, ev_with, expr};

fn tables() -> SplineTables {
    let mut t = SplineTables::new();
    // Natural cubic through (0,0) (1,1) (2,0): M1 = -3, first piece
    // y = 1.5 x - 0.5 x^3.
    t.insert(
        "hat",
        SplineTable::new(vec![0.0, 1.0, 2.0], vec![0.0, 1.0, 0.0]).unwrap(),
    );
    // Akima: chords 0, 1, 0, 0, knot slopes -0.5, 0.5, 0, 0, 0 (worked by hand).
    t.insert(
        "Cam_Profile",
        SplineTable::new(vec![0.0, 1.0, 2.0, 3.0, 4.0], vec![0.0, 0.0, 1.0, 1.0, 1.0]).unwrap(),
    );
    t.insert(
        "line",
        SplineTable::new(vec![1.0, 3.0], vec![2.0, 6.0]).unwrap(),
    );
    t
}

#[test]
fn natural_cubic_hand_values() {
    let t = tables();
    let f = "cubspl(time, 0, hat)";
    for (x, y) in [(0.0, 0.0), (1.0, 1.0), (2.0, 0.0)] {
        close(ev_with(f, x, &t), y, 1e-15);
    }
    // 1.5 * 0.5 - 0.5 * 0.125
    close(ev_with(f, 0.5, &t), 0.6875, 1e-15);
    // Symmetric second piece.
    close(ev_with(f, 1.5, &t), 0.6875, 1e-15);
    close(ev_with("cubspl(time, 0, hat, 1)", 0.0, &t), 1.5, 1e-15);
    close(ev_with("cubspl(time, 0, hat, 2)", 0.5, &t), -1.5, 1e-15);
    close(ev_with("cubspl(time, 0, hat, 2)", 1.0, &t), -3.0, 1e-15);
    close(ev_with("cubspl(time, 0, hat, 3)", 0.5, &t), -3.0, 1e-15);
    // Natural: zero curvature at the ends; straight-line extrapolation.
    close(ev_with("cubspl(time, 0, hat, 2)", 0.0, &t), 0.0, 1e-15);
    close(ev_with(f, -1.0, &t), -1.5, 1e-15);
    close(ev_with(f, 3.0, &t), -1.5, 1e-15);
}

#[test]
fn akima_hand_values() {
    let t = tables();
    let f = "akispl(time, 0, cam_profile)";
    for (x, y) in [(0.0, 0.0), (1.0, 0.0), (2.0, 1.0), (3.0, 1.0), (4.0, 1.0)] {
        close(ev_with(f, x, &t), y, 1e-15);
    }
    // First piece: -0.5 h + 0.5 h^2; second: 0.5 h + 2 h^2 - 1.5 h^3.
    close(ev_with(f, 0.5, &t), -0.125, 1e-15);
    close(ev_with(f, 1.5, &t), 0.5625, 1e-15);
    // Akima does not overshoot on the flat part; the natural cubic does.
    close(ev_with(f, 2.5, &t), 1.0, 1e-15);
    close(ev_with(f, 3.5, &t), 1.0, 1e-15);
    assert!((ev_with("cubspl(time, 0, cam_profile)", 2.5, &t) - 1.0).abs() > 1e-3);
    close(
        ev_with("akispl(time, 0, cam_profile, 1)", 1.0, &t),
        0.5,
        1e-15,
    );
    close(
        ev_with("akispl(time, 0, cam_profile, 1)", 2.0, &t),
        0.0,
        1e-15,
    );
    close(
        ev_with("akispl(time, 0, cam_profile, 2)", 1.5, &t),
        4.0 - 9.0 * 0.5,
        1e-15,
    );
    close(ev_with(f, -1.0, &t), 0.5, 1e-15);
    // Two points: a line, either way.
    close(
        ev_with("akispl(time, 0, line) + cubspl(time, 0, line)", 2.0, &t),
        8.0,
        1e-15,
    );
}

#[test]
fn spline_derivatives_match_central_differences() {
    let t = tables();
    let h = 1e-6;
    for src in [
        "cubspl(time, 0, hat)",
        "akispl(time, 0, Cam_Profile)",
        "akispl(time**2/2, 0, Cam_Profile)*sin(time)",
        "cubspl(1 + sin(time), 0, HAT, 1)",
    ] {
        let drive = DriveFunction::new(&expr(src), &t).unwrap();
        for i in 0..100 {
            let x = -0.5 + 5.0 * (f64::from(i) + 0.37) / 100.0;
            let s = drive.eval(x).unwrap();
            let (lo, hi) = (drive.eval(x - h).unwrap(), drive.eval(x + h).unwrap());
            let fd1 = (hi.value - lo.value) / (2.0 * h);
            let fd2 = (hi.d1 - lo.d1) / (2.0 * h);
            assert!((s.d1 - fd1).abs() < 1e-6, "{src} at {x}: {} vs {fd1}", s.d1);
            assert!((s.d2 - fd2).abs() < 1e-5, "{src} at {x}: {} vs {fd2}", s.d2);
        }
    }
}

#[test]
fn bad_tables_are_rejected() {
    for (x, y) in [
        (vec![0.0], vec![1.0]),
        (vec![0.0, 1.0], vec![1.0]),
        (vec![0.0, 0.0], vec![1.0, 2.0]),
        (vec![1.0, 0.0], vec![1.0, 2.0]),
        (vec![0.0, f64::NAN], vec![1.0, 2.0]),
        (vec![0.0, 1.0], vec![1.0, f64::INFINITY]),
    ] {
        assert!(matches!(
            SplineTable::new(x, y),
            Err(ExprError::InvalidTable { .. })
        ));
    }
}
