//! Every function against values computed by hand.

use std::f64::consts::{E, FRAC_1_SQRT_2, PI};

use super::{close, ev};

#[test]
fn step_inside_and_at_both_ends() {
    let f = "step(time, 1, 2, 3, 6)";
    assert_eq!(ev(f, 0.0), 2.0);
    assert_eq!(ev(f, 1.0), 2.0); // x = x0
    assert_eq!(ev(f, 3.0), 6.0); // x = x1
    assert_eq!(ev(f, 4.0), 6.0);
    // D = 0.5: 2 + 4 * 0.25 * (3 - 1) = 4
    assert_eq!(ev(f, 2.0), 4.0);
    // D = 0.25: 2 + 4 * 0.0625 * 2.5 = 2.625
    assert_eq!(ev(f, 1.5), 2.625);
    // Falling step.
    assert_eq!(ev("step(time, 0, 1, 2, -1)", 1.0), 0.0);
}

#[test]
fn step5_quintic() {
    let f = "step5(time, 0, 0, 1, 1)";
    assert_eq!(ev(f, 0.0), 0.0);
    assert_eq!(ev(f, 1.0), 1.0);
    // 0.125 * (10 - 7.5 + 1.5) = 0.5
    assert_eq!(ev(f, 0.5), 0.5);
    // 0.015625 * (10 - 3.75 + 0.375) = 0.103515625
    close(ev(f, 0.25), 0.103515625, 1e-15);
    close(
        ev("step5(time, 2, 1, 4, 3)", 2.5),
        1.0 + 2.0 * 0.103515625,
        1e-15,
    );
}

#[test]
fn havsin() {
    let f = "havsin(time, 0, 1, 2, 3)";
    assert_eq!(ev(f, -1.0), 1.0);
    assert_eq!(ev(f, 2.0), 3.0);
    close(ev(f, 1.0), 2.0, 1e-15);
    // D = 0.25: 2 + sin(pi/4 - pi/2) = 2 - 1/sqrt(2)
    close(ev(f, 0.5), 2.0 - FRAC_1_SQRT_2, 1e-15);
}

#[test]
fn shf() {
    // 2*sin(3*(2 - 1) - 0.5) + 4, sin(2.5) = 0.5984721441039564
    close(
        ev("shf(time, 1, 2, 3, 0.5, 4)", 2.0),
        2.0 * 0.5984721441039564 + 4.0,
        1e-15,
    );
    close(ev("shf(time, 0, 1, 90d, 0, 0)", 1.0), 1.0, 1e-15);
}

#[test]
fn poly() {
    // u = 2: 1 + 2*2 + 3*4 = 17
    assert_eq!(ev("poly(time, 1, 1, 2, 3)", 3.0), 17.0);
    assert_eq!(ev("poly(time, 0, 5)", 3.0), 5.0);
    // u = -1: 1 - 1 + 1 - 1 = 0
    assert_eq!(ev("poly(time, 1, 1, 1, 1, 1)", 0.0), 0.0);
}

#[test]
fn cheby() {
    // u = 0.5: T0 = 1, T1 = 0.5, T2 = -0.5 -> 1 + 1 - 1.5 = 0.5
    close(ev("cheby(time, 1, 1, 2, 3)", 1.5), 0.5, 1e-15);
    // T3(0.5) = 4/8 - 3/2 = -1
    close(ev("cheby(time, 0, 0, 0, 0, 2)", 0.5), -2.0, 1e-15);
    // T4(2) = 8*16 - 8*4 + 1 = 97
    close(ev("cheby(time, -1, 0, 0, 0, 0, 1)", 1.0), 97.0, 1e-15);
    assert_eq!(ev("cheby(time, 0, 4)", 9.0), 4.0);
}

#[test]
fn forcos_and_forsin_do_not_halve_a0() {
    assert_eq!(ev("forcos(time, 0, 2, 1, 3, 5)", 0.0), 9.0);
    // 1 + 3 cos(pi/2) + 5 cos(pi) = -4
    close(ev("forcos(time, 0, 2, 1, 3, 5)", PI / 4.0), -4.0, 1e-15);
    // 1 + 3 sin(pi/2) + 5 sin(pi) = 4
    close(ev("forsin(time, 0, 2, 1, 3, 5)", PI / 4.0), 4.0, 1e-15);
    assert_eq!(ev("forsin(time, 1, 2, 7, 3)", 1.0), 7.0);
}

#[test]
fn if_branches() {
    let f = "if(time - 1: 10, 20, 30)";
    assert_eq!(ev(f, 0.0), 10.0);
    assert_eq!(ev(f, 1.0), 20.0);
    assert_eq!(ev(f, 2.0), 30.0);
}

#[test]
fn fortran_intrinsics_on_negative_arguments() {
    assert_eq!(ev("mod(-7, 3)", 0.0), -1.0);
    assert_eq!(ev("mod(7, -3)", 0.0), 1.0);
    assert_eq!(ev("mod(-7.5, 2)", 0.0), -1.5);
    assert_eq!(ev("mod(-time, 3)", 7.0), -1.0);
    assert_eq!(ev("sign(3, -2)", 0.0), -3.0);
    assert_eq!(ev("sign(-3, 2)", 0.0), 3.0);
    assert_eq!(ev("sign(-3, 0)", 0.0), 3.0);
    assert_eq!(ev("sign(-3, -time)", 1.0), -3.0);
    assert_eq!(ev("aint(-2.7)", 0.0), -2.0);
    assert_eq!(ev("aint(2.7)", 0.0), 2.0);
    assert_eq!(ev("aint(-time)", 0.5), 0.0);
    assert_eq!(ev("anint(-2.5)", 0.0), -3.0);
    assert_eq!(ev("anint(-2.4)", 0.0), -2.0);
    assert_eq!(ev("anint(2.5)", 0.0), 3.0);
    assert_eq!(ev("anint(-time)", 1.5), -2.0);
    assert_eq!(ev("dim(5, 3)", 0.0), 2.0);
    assert_eq!(ev("dim(3, 5)", 0.0), 0.0);
    assert_eq!(ev("dim(-1, -time)", 3.0), 2.0);
    assert_eq!(ev("abs(-time)", 2.0), 2.0);
    assert_eq!(ev("max(time, -3)", 2.0), 2.0);
    assert_eq!(ev("min(time, -3)", 2.0), -3.0);
}

#[test]
fn elementary_functions() {
    close(ev("atan2(1, -1)", 0.0), 3.0 * PI / 4.0, 1e-15);
    close(ev("atan2(-time, 0)", 1.0), -PI / 2.0, 1e-15);
    close(ev("acos(0)", 0.0), PI / 2.0, 1e-15);
    close(ev("acos(-time)", 1.0), PI, 1e-15);
    close(ev("asin(time)", 1.0), PI / 2.0, 1e-15);
    close(ev("atan(time)", 1.0), PI / 4.0, 1e-15);
    close(ev("cos(time)", PI), -1.0, 1e-15);
    close(ev("sin(time)", PI / 6.0), 0.5, 1e-15);
    close(ev("tan(time)", PI / 4.0), 1.0, 1e-15);
    close(ev("cosh(time)", 0.0), 1.0, 1e-15);
    // (e - 1/e) / 2
    close(ev("sinh(time)", 1.0), (E - 1.0 / E) / 2.0, 1e-15);
    close(ev("tanh(time)", 1.0), (E * E - 1.0) / (E * E + 1.0), 1e-15);
    close(ev("exp(time)", 1.0), E, 1e-15);
    close(ev("log(time)", E), 1.0, 1e-15);
    close(ev("log10(time)", 1000.0), 3.0, 1e-15);
    assert_eq!(ev("sqrt(time)", 16.0), 4.0);
    assert_eq!(ev("time**3", 2.0), 8.0);
    assert_eq!(ev("time**0.5", 9.0), 3.0);
    assert_eq!(ev("(-time)**3", 2.0), -8.0);
    assert_eq!(ev("2**time", 3.0), 8.0);
}

#[test]
fn deep_stacks_spill_to_the_heap() {
    // Right-nested sums of non-constants keep one value per level on the stack.
    let mut src = "time".to_string();
    for _ in 0..40 {
        src = format!("time + ({src})");
    }
    assert_eq!(ev(&src, 2.0), 82.0);
    // POLY with 31 time-dependent coefficients: 33 arguments on the stack at once.
    let coeffs = vec!["time"; 31].join(", ");
    let poly = format!("poly(2, 1, {coeffs})");
    assert_eq!(ev(&poly, 1.5), 1.5 * 31.0);
}
