//! Parsing: precedence, numbers, case, structure.

use super::{ev, expr};

#[test]
fn power_binds_tighter_than_unary_minus() {
    assert_eq!(ev("-2**2", 0.0), -4.0);
    assert_eq!(ev("- 2 ** 2", 0.0), -4.0);
    assert_eq!(ev("(-2)**2", 0.0), 4.0);
    assert_eq!(ev("-time**2", 3.0), -9.0);
    assert_eq!(ev("-2**-2", 0.0), -0.25);
}

#[test]
fn power_is_right_associative() {
    assert_eq!(ev("2**3**2", 0.0), 512.0);
    assert_eq!(ev("(2**3)**2", 0.0), 64.0);
    assert_eq!(ev("2**-1", 0.0), 0.5);
    assert_eq!(ev("2*3**2", 0.0), 18.0);
}

#[test]
fn arithmetic_precedence_and_associativity() {
    assert_eq!(ev("2 + 3*4", 0.0), 14.0);
    assert_eq!(ev("(2 + 3)*4", 0.0), 20.0);
    assert_eq!(ev("10 - 4 - 3", 0.0), 3.0);
    assert_eq!(ev("64/4/2", 0.0), 8.0);
    assert_eq!(ev("-3*2", 0.0), -6.0);
    assert_eq!(ev("2*-3", 0.0), -6.0);
    assert_eq!(ev("1 - -1", 0.0), 2.0);
    assert_eq!(ev("+2 - +1", 0.0), 1.0);
    assert_eq!(ev("--2", 0.0), 2.0);
}

#[test]
fn degrees_suffix_and_constants() {
    use std::f64::consts::PI;
    assert_eq!(ev("90d", 0.0), PI / 2.0);
    assert_eq!(ev("90D", 0.0), PI / 2.0);
    assert_eq!(ev("1.5D", 0.0), 1.5f64.to_radians());
    assert_eq!(ev("-45d", 0.0), -PI / 4.0);
    assert_eq!(ev("1.8e2d", 0.0), PI);
    assert_eq!(ev("pi", 0.0), PI);
    super::close(ev("DTOR*180", 0.0), PI, 1e-15);
    super::close(ev("rtod*PI", 0.0), 180.0, 1e-15);
    assert_eq!(ev("1.5e-3", 0.0), 1.5e-3);
    assert_eq!(ev(".5 + 3.", 0.0), 3.5);
}

#[test]
fn names_are_case_insensitive() {
    assert_eq!(expr("SIN(TIME)"), expr("sin(time)"));
    assert_eq!(expr("Step(Time, 0, 0, 1, 1)"), expr("STEP(time,0,0,1,1)"));
    assert_eq!(ev("Time", 2.5), 2.5);
}

#[test]
fn whitespace_is_free() {
    assert_eq!(
        expr(" 180d * sin ( 75d*time -90d )\n+ 180d "),
        expr("180d*sin(75d*time - 90d) + 180d")
    );
}

#[test]
fn minus_folds_into_literals_only() {
    // `-45 * x` is the literal -45 times x, `-x` a negation.
    assert_eq!(expr("-45*time").to_string(), "-45*time");
    assert_eq!(expr("-(time)").to_string(), "-time");
    assert_eq!(expr("-(2*time)").to_string(), "-(2*time)");
}

#[test]
fn printer_uses_minimal_parentheses() {
    let cases = [
        (
            "180D * SIN(75D * TIME - 90D) + 180D",
            "180d*sin(75d*time - 90d) + 180d",
        ),
        ("a - (b - c)", ""),
        ("(1 - 2) - 3", "1 - 2 - 3"),
        ("1 - (2 - 3)", "1 - (2 - 3)"),
        ("(2**3)**2", "(2**3)**2"),
        ("2**(3**2)", "2**3**2"),
        ("(-2)**time", "(-2)**time"),
        ("-(2**time)", "-2**time"),
        ("time/(2*time)", "time/(2*time)"),
        ("IF(time - 1: 0, 1, 2)", "if(time - 1: 0, 1, 2)"),
        ("akispl(time, 0, Cam, 0)", "akispl(time, 0, Cam)"),
        ("cubspl(time, 0, cam, 2)", "cubspl(time, 0, cam, 2)"),
        ("1e300 + 1e-7", "1e300 + 1e-7"),
    ];
    for (src, want) in cases {
        if want.is_empty() {
            assert!(super::super::Expr::parse(src).is_err());
            continue;
        }
        let printed = expr(src).to_string();
        assert_eq!(printed, want, "{src}");
        assert_eq!(expr(&printed), expr(src));
    }
}
