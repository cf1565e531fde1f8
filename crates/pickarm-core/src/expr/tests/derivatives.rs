//! Symbolic derivatives of every function against central differences, and the
//! one-sided convention at kinks.

use super::super::{DriveFunction, Expr, SplineTables};
use super::expr;

/// Expressions and the interval to check them on (no kinks near the sample points).
const CASES: [(&str, f64, f64); 34] = [
    ("sin(2*time) + cos(time**2)", 0.0, 3.0),
    ("tan(0.3*time)", 0.0, 3.0),
    ("asin(0.3*time - 0.4)", 0.0, 3.0),
    ("acos(0.2*time)", 0.0, 3.0),
    ("atan(time**2 - 1)", 0.0, 3.0),
    ("atan2(sin(time), cos(2*time) + 2)", 0.0, 3.0),
    ("sinh(time/2)*cosh(time/3) - tanh(time - 1)", 0.0, 3.0),
    ("exp(-time)*log(time + 1) + log10(2 + time)", 0.0, 3.0),
    ("sqrt(1 + time**2)", 0.0, 3.0),
    ("time**time", 0.5, 3.0),
    ("2**sin(time)", 0.0, 3.0),
    ("(1 + time)**2.5 - time**-2", 0.5, 3.0),
    ("time/(1 + time**2)", 0.0, 3.0),
    ("3/time - -time", 0.5, 3.0),
    ("abs(time - 1.5)*time", 0.0, 3.0),
    ("max(sin(time), cos(time)) + min(time**2, 2*time)", 0.0, 3.0),
    ("dim(time**2, 1.2) + sign(time**2, time - 1.3)", 0.0, 3.0),
    ("mod(3*time, 2) + aint(time) + anint(time)", 0.0, 3.0),
    ("step(time, 1, -1, 2, 3)", 0.0, 3.0),
    ("step5(time, 0.5, 1, 2.5, -2)", 0.0, 3.0),
    ("havsin(time, 0.2, 0, 2.2, 4)", 0.0, 3.0),
    (
        "step(2*time, 0.1*time, sin(time), 2 + time, time**2)",
        0.0,
        3.0,
    ),
    ("step5(time, time/4, 1, 1 + time/2, 2*time)", 0.0, 3.0),
    ("havsin(time, 0.2, time, 2.2 + time/3, 4)", 0.0, 3.0),
    ("shf(time, 0.5, 2, 3, 0.5, 4)", 0.0, 3.0),
    (
        "shf(time**2, time, time, 2*time, sin(time), cos(time))",
        0.0,
        3.0,
    ),
    ("poly(time, 1, 1, 2, 3, 4)", 0.0, 3.0),
    ("poly(time, 0.5*time, time, 2, sin(time))", 0.0, 3.0),
    ("cheby(time/3, 0.2, 1, 2, 3, 4, 5)", 0.0, 3.0),
    ("cheby(time, 0, time, 1, time**2)", 0.0, 3.0),
    ("forcos(time, 0.3, 2, 1, 3, 5)", 0.0, 3.0),
    ("forsin(time, 0.3, 2*time, 1, 3*time, 5)", 0.0, 3.0),
    ("forcos(time, time/2, 1.5, time, 3, time**2)", 0.0, 3.0),
    (
        "if(time - 1.5: sin(time), 0, cos(time)) + if(2: 0, 0, time**3)",
        0.0,
        3.0,
    ),
];

/// Relative-or-absolute comparison.
fn near(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn derivatives_match_central_differences() {
    let h = 1e-6;
    for (src, a, b) in CASES {
        let drive = DriveFunction::new(&expr(src), SplineTables::empty()).unwrap();
        for i in 0..100 {
            // Offset 0.37 keeps the sample points off the kinks at round numbers.
            let t = a + (b - a) * (f64::from(i) + 0.37) / 100.0;
            let s = drive.eval(t).unwrap();
            let (lo, hi) = (drive.eval(t - h).unwrap(), drive.eval(t + h).unwrap());
            let fd1 = (hi.value - lo.value) / (2.0 * h);
            let fd2 = (hi.d1 - lo.d1) / (2.0 * h);
            assert!(
                near(s.d1, fd1, 1e-6),
                "d1 of {src} at {t}: {} vs {fd1}",
                s.d1
            );
            assert!(
                near(s.d2, fd2, 1e-6),
                "d2 of {src} at {t}: {} vs {fd2}",
                s.d2
            );
        }
    }
}

#[test]
fn derivatives_print_and_parse_back() {
    for (src, ..) in CASES {
        let d1 = expr(src).derivative();
        let d2 = d1.derivative();
        for d in [d1, d2] {
            let text = d.to_string();
            let back = Expr::parse(&text).unwrap_or_else(|e| panic!("{}", e.render(&text)));
            assert_eq!(back, d, "{text}");
        }
    }
}

fn d1_at(src: &str, t: f64) -> f64 {
    DriveFunction::new(&expr(src), SplineTables::empty())
        .unwrap()
        .eval(t)
        .unwrap()
        .d1
}

fn d2_at(src: &str, t: f64) -> f64 {
    DriveFunction::new(&expr(src), SplineTables::empty())
        .unwrap()
        .eval(t)
        .unwrap()
        .d2
}

#[test]
fn kinks_take_the_branch_of_the_value() {
    // STEP: constant ends own x0 and x1.
    let step = "step(time, 0, 0, 1, 1)";
    assert_eq!(d1_at(step, 0.0), 0.0);
    assert_eq!(d2_at(step, 0.0), 0.0);
    assert_eq!(d2_at(step, 1.0), 0.0);
    assert_eq!(d1_at(step, 0.5), 1.5); // 6 D (1 - D)
    assert_eq!(d2_at(step, 0.25), 3.0); // 6 - 12 D
    // STEP with moving end values: h0' left of the step, h1' right of it.
    assert_eq!(d1_at("step(time, 1, 2*time, 2, 3*time)", 0.5), 2.0);
    assert_eq!(d1_at("step(time, 1, 2*time, 2, 3*time)", 2.5), 3.0);
    // IF: e3 at e1 = 0.
    assert_eq!(d1_at("if(time - 1: time, 5*time, -time)", 1.0), 5.0);
    // ABS: right-hand derivative at 0.
    assert_eq!(d1_at("abs(time - 1)", 1.0), 1.0);
    assert_eq!(d1_at("abs(1 - time)", 1.0), -1.0);
    // MAX / MIN: the first argument at a tie.
    assert_eq!(d1_at("max(time, 2 - time)", 1.0), 1.0);
    assert_eq!(d1_at("min(time, 2 - time)", 1.0), 1.0);
    assert_eq!(d1_at("max(2 - time, time)", 1.0), -1.0);
    // DIM: 0 at a tie.
    assert_eq!(d1_at("dim(time, 1)", 1.0), 0.0);
    assert_eq!(d1_at("dim(time, 1)", 1.5), 1.0);
    // SIGN(a, b): +|a| at b = 0.
    assert_eq!(d1_at("sign(time, time - 1)", 1.0), 1.0);
    assert_eq!(d1_at("sign(time, time - 1)", 0.5), -1.0);
    // Piecewise constant functions.
    assert_eq!(d1_at("aint(time) + anint(time)", 1.0), 0.0);
    assert_eq!(d1_at("mod(time, 1)", 1.0), 1.0);
}

#[test]
fn constants_have_zero_derivative() {
    let d = expr("pi*dtor + 90d - sqrt(2)**3").derivative();
    assert_eq!(d.to_string(), "0");
    assert!(expr("pi*dtor + 90d").is_constant());
    assert!(!expr("sin(time)").is_constant());
}

#[test]
fn derivative_size_stays_polynomial() {
    // A rule that differentiates an argument twice (MAX as IF(a - b: b', a', a'))
    // would double the derivative at every level.
    let mut nested = "time".to_string();
    for _ in 0..40 {
        nested = format!("max(abs({nested} - 1), step({nested}, 0, 0, 1, 1))");
        if nested.len() > 2000 {
            break;
        }
    }
    let mut chain = "time".to_string();
    for _ in 0..40 {
        chain = format!("max(abs({chain} - 1), sin(time))");
    }
    for src in [nested, chain] {
        let e = expr(&src);
        let d2 = e.derivative().derivative();
        assert!(d2.size() < 400 * e.size(), "{} vs {}", d2.size(), e.size());
    }
}
