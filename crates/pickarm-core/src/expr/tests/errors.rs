//! Parse errors with carets, and domain errors with spans.

use super::super::{DomainError, EvalContext, Expr, ExprError, ParseError, Span, SplineTables};

fn parse_err(src: &str) -> ParseError {
    match Expr::parse(src) {
        Ok(e) => panic!("{src} parsed as {e}"),
        Err(e) => e,
    }
}

fn domain_err(src: &str, time: f64) -> (DomainError, Span) {
    match super::expr(src).eval(&EvalContext::at(time)) {
        Err(ExprError::Domain { error, span }) => (error, span),
        other => panic!("{src}: expected a domain error, got {other:?}"),
    }
}

#[test]
fn unknown_function_suggests_nearest() {
    let e = parse_err("STPE(time, 0, 0, 1, 1)");
    assert_eq!(e.to_string(), "unknown function STPE: did you mean STEP?");
    assert_eq!(e.span(), Span::new(0, 4));
    assert_eq!(
        e.render("STPE(time, 0, 0, 1, 1)"),
        "unknown function STPE: did you mean STEP?\n  STPE(time, 0, 0, 1, 1)\n  ^^^^"
    );
    let e = parse_err("1 + akispline(time, 0, cam)");
    assert!(matches!(
        e,
        ParseError::UnknownFunction {
            suggestion: None,
            ..
        }
    ));
    assert!(
        parse_err("sinn(time)")
            .to_string()
            .ends_with("did you mean SIN?")
    );
    assert!(
        parse_err("tme*2")
            .to_string()
            .ends_with("did you mean TIME?")
    );
}

#[test]
fn wrong_argument_count_says_expected_count() {
    let src = "1 + step(time, 0, 0, 1)";
    let e = parse_err(src);
    assert_eq!(e.to_string(), "STEP expects 5 arguments, found 4");
    assert_eq!(e.span(), Span::new(4, src.len()));
    assert_eq!(
        parse_err("sin()").to_string(),
        "SIN expects 1 argument, found 0"
    );
    assert_eq!(
        parse_err("poly(time)").to_string(),
        "POLY expects 3 to 33 arguments, found 1"
    );
    assert_eq!(
        parse_err("akispl(time, 0)").to_string(),
        "AKISPL expects 3 or 4 arguments, found 2"
    );
    assert_eq!(
        parse_err("atan2(1, 2, 3)").to_string(),
        "ATAN2 expects 2 arguments, found 3"
    );
}

#[test]
fn caret_points_at_the_offending_column() {
    let src = "180d*sin(75d*time - ) + 180d";
    let e = parse_err(src);
    assert_eq!(e.span(), Span::new(20, 21));
    assert_eq!(
        e.render(src),
        "expected an expression, found ')'\n  180d*sin(75d*time - ) + 180d\n                      ^"
    );
    // Columns count characters, not bytes.
    let src = "1 + 2 é";
    assert_eq!(
        parse_err(src).render(src),
        "unexpected character 'é'\n  1 + 2 é\n        ^"
    );
    // End of input: caret just past the text.
    let src = "sin(time";
    assert_eq!(
        parse_err(src).render(src),
        "expected ',' or ')', found end of expression\n  sin(time\n          ^"
    );
}

#[test]
fn other_parse_errors() {
    assert!(matches!(parse_err(""), ParseError::UnexpectedToken { .. }));
    assert!(matches!(
        parse_err("(1 + 2"),
        ParseError::UnexpectedToken { .. }
    ));
    assert!(matches!(
        parse_err("1 + 2)"),
        ParseError::UnexpectedToken { .. }
    ));
    assert!(matches!(
        parse_err("2 time"),
        ParseError::UnexpectedToken { .. }
    ));
    assert!(matches!(
        parse_err("time(1)"),
        ParseError::NotAFunction { .. }
    ));
    assert!(matches!(
        parse_err("sin + 1"),
        ParseError::MissingArguments { .. }
    ));
    assert!(matches!(parse_err("1e+"), ParseError::InvalidNumber { .. }));
    assert!(matches!(
        parse_err("1e400"),
        ParseError::NumberOutOfRange { .. }
    ));
    assert!(parse_err("if(time, 1, 2, 3)").to_string().contains("':'"));
    assert!(parse_err("max(1: 2)").to_string().contains("',' or ')'"));
    assert!(matches!(
        parse_err("akispl(time, 0, 1 + cam)"),
        ParseError::InvalidSplineArgument { .. }
    ));
    assert!(matches!(
        parse_err("akispl(time, 0, cam, 4)"),
        ParseError::InvalidSplineArgument { .. }
    ));
    assert!(matches!(
        parse_err("akispl(time, 0, cam, 1, 2)"),
        ParseError::WrongArgCount { found: 5, .. }
    ));
}

#[test]
fn nesting_is_limited() {
    let deep = format!("{}1{}", "(".repeat(200), ")".repeat(200));
    assert!(matches!(parse_err(&deep), ParseError::TooDeep { .. }));
    // Sums and products are flat: long chains are not nesting (issue 14).
    let long = format!("1{}", "+1".repeat(200));
    assert_eq!(super::ev(&long, 0.0), 201.0);
    let minus = format!("{}1", "-".repeat(1000));
    assert!(matches!(parse_err(&minus), ParseError::TooDeep { .. }));
    // Within the limit is fine.
    let ok = format!("1{}", "+1".repeat(100));
    assert_eq!(super::ev(&ok, 0.0), 101.0);
}

#[test]
fn domain_errors_carry_the_call_span() {
    let src = "1 + sqrt(time - 2)";
    assert_eq!(
        domain_err(src, 0.0),
        (DomainError::SqrtOfNegative(-2.0), Span::new(4, 18))
    );
    let (e, span) = domain_err("log(time)", 0.0);
    assert_eq!(
        e,
        DomainError::LogOfNonPositive {
            function: "LOG",
            arg: 0.0
        }
    );
    assert_eq!(span, Span::new(0, 9));
    assert!(matches!(
        domain_err("log10(-time)", 1.0).0,
        DomainError::LogOfNonPositive { .. }
    ));
    assert!(matches!(
        domain_err("acos(time)", 1.5).0,
        DomainError::OutOfUnitRange {
            function: "ACOS",
            ..
        }
    ));
    assert!(matches!(
        domain_err("asin(-time)", 1.5).0,
        DomainError::OutOfUnitRange {
            function: "ASIN",
            ..
        }
    ));
    let src = "2*step(time, 1, 0, 1, 5)";
    let (e, span) = domain_err(src, 0.0);
    assert_eq!(
        e,
        DomainError::EmptyStep {
            function: "STEP",
            x0: 1.0,
            x1: 1.0
        }
    );
    assert_eq!(span, Span::new(2, src.len()));
    assert!(matches!(
        domain_err("havsin(time, 2, 0, 1, 5)", 0.0).0,
        DomainError::EmptyStep { .. }
    ));
    assert_eq!(
        domain_err("1/(time - 1)", 1.0),
        (DomainError::DivisionByZero, Span::new(0, 12))
    );
    assert_eq!(domain_err("mod(1, time)", 0.0).0, DomainError::ModByZero);
    assert_eq!(
        domain_err("atan2(time, 0)", 0.0).0,
        DomainError::Atan2AtOrigin
    );
    assert!(matches!(
        domain_err("time**-1", 0.0).0,
        DomainError::ZeroToNegativePower(_)
    ));
    assert!(matches!(
        domain_err("(time - 1)**0.5", 0.0).0,
        DomainError::NegativeToFractionalPower { .. }
    ));
    // Constant subexpressions fail at evaluation too, with their span.
    assert_eq!(domain_err("1 + sqrt(-1)", 0.0).1, Span::new(4, 12));
    let src = "sqrt(time - 2)";
    let err = super::expr(src).eval(&EvalContext::at(0.0)).unwrap_err();
    assert_eq!(
        err.render(src),
        "SQRT of a negative number (-2)\n  sqrt(time - 2)\n  ^^^^^^^^^^^^^^"
    );
}

#[test]
fn untaken_if_branches_are_not_evaluated() {
    assert_eq!(super::ev("if(time: sqrt(-time), 0, sqrt(time))", 4.0), 2.0);
    assert_eq!(super::ev("if(1: log(0), log(0), 7)", 4.0), 7.0);
}

#[test]
fn unknown_spline_table_is_a_compile_error_with_span() {
    let e = super::expr("1 + akispl(time, 0, cam)")
        .compile(&SplineTables::new())
        .unwrap_err();
    assert_eq!(
        e,
        ExprError::UnknownTable {
            name: "cam".into(),
            span: Span::new(4, 24)
        }
    );
}
