//! Hostile expressions (issue 14): long flat chains, overflow, oversized derivatives.
use super::expr;
use crate::expr::{DriveFunction, EvalContext, Expr, ExprError, ParseError, SplineTables};

fn drive(src: &str) -> DriveFunction {
    DriveFunction::new(&expr(src), SplineTables::empty())
        .unwrap_or_else(|e| panic!("{}", e.render(src)))
}

#[test]
fn long_sums_and_products_are_balanced_and_keep_their_meaning() {
    // Sizes around the run length of the parser, signs in every position.
    for n in [1, 2, 15, 16, 17, 31, 32, 33, 100, 1000, 20_000] {
        let terms: Vec<String> = (0..n).map(|k| format!("{}", k % 7 + 1)).collect();
        let mut src = terms[0].clone();
        let mut want = 1.0_f64;
        for (k, t) in terms.iter().enumerate().skip(1) {
            if k % 3 == 1 {
                src.push_str(" - ");
                want -= (k % 7 + 1) as f64;
            } else {
                src.push_str(" + ");
                want += (k % 7 + 1) as f64;
            }
            src.push_str(t);
        }
        let e = expr(&src);
        assert_eq!(e.eval(&EvalContext::at(0.0)).unwrap(), want, "n = {n}");
        // The text it prints parses back to the same tree.
        let printed = e.to_string();
        assert_eq!(expr(&printed), e, "n = {n}: {printed:.200}");
    }
    for n in [17, 40, 1000] {
        let src: Vec<&str> = (0..n)
            .map(|k| if k % 4 == 3 { "/2" } else { "*2" })
            .collect();
        let src = format!("1{}", src.join(""));
        let ones = (0..n).filter(|k| k % 4 != 3).count() as i32;
        let want = 2f64.powi(ones - (n - ones));
        let e = expr(&src);
        assert_eq!(e.eval(&EvalContext::at(0.0)).unwrap(), want, "n = {n}");
        assert_eq!(expr(&e.to_string()), e);
    }
}

#[test]
fn left_nested_parentheses_print_back_to_the_same_tree() {
    // ((((a + b) + c) + ...) a left-deep chain longer than the parser's run.
    let mut src = "time".to_string();
    for k in 0..40 {
        src = format!("({src} + {k})");
    }
    let e = expr(&src);
    assert_eq!(expr(&e.to_string()), e, "{e}");
    // Balanced joins of groups: `(a + b) + (c + d)`.
    let e = expr("time + 1 + (time - 2)");
    assert_eq!(e.to_string(), "(time + 1) + (time - 2)");
    assert_eq!(expr(&e.to_string()), e);
}

#[test]
fn derivatives_of_20000_term_chains() {
    let sum = vec!["sin(time)"; 20_000].join(" + ");
    let d = drive(&sum).eval(0.5).unwrap();
    assert!((d.value - 20_000.0 * 0.5f64.sin()).abs() < 1e-8);
    assert!((d.d1 - 20_000.0 * 0.5f64.cos()).abs() < 1e-8);
    assert!((d.d2 + 20_000.0 * 0.5f64.sin()).abs() < 1e-8);
    let product = vec!["time"; 20_000].join("*");
    let e = expr(&product);
    let d1 = e.try_derivative().unwrap();
    let d2 = d1.try_derivative().unwrap();
    eprintln!("sizes: {} {} {}", e.size(), d1.size(), d2.size());
    let f = drive(&product).eval(1.0).unwrap();
    assert_eq!(f.value, 1.0);
    assert!((f.d1 - 20_000.0).abs() < 1e-6, "{}", f.d1);
    assert!(
        (f.d2 / (20_000.0 * 19_999.0) - 1.0).abs() < 1e-9,
        "{}",
        f.d2
    );
}

#[test]
fn derivatives_beyond_the_size_limit_are_errors() {
    // 500 terms nested 100 deep: the second derivative would have about 1e8 nodes.
    let mut term = "time".to_string();
    for _ in 0..100 {
        term = format!("sin({term})");
    }
    let src = vec![term; 500].join(" + ");
    let e = expr(&src);
    match DriveFunction::new(&e, SplineTables::empty()) {
        Err(ExprError::TooLarge { limit, .. }) => {
            assert_eq!(limit, crate::limits::MAX_EXPRESSION_NODES);
        }
        other => panic!("expected TooLarge, got {:?}", other.map(|_| ())),
    }
}

#[test]
fn non_finite_values_name_their_sub_expression() {
    let at = |src: &str, t: f64| expr(src).eval(&EvalContext::at(t)).unwrap_err();
    match at("1 + 10**400", 0.0) {
        ExprError::NotFinite {
            value,
            expression,
            span,
        } => {
            assert_eq!(value, f64::INFINITY);
            assert_eq!(expression, "10**400");
            assert_eq!(span.range(), 4..11);
        }
        e => panic!("{e}"),
    }
    let e = at("2*exp(1000*time) - 1", 1.0);
    assert_eq!(
        e.to_string(),
        "`exp(1000*time)` is inf: the value is beyond the floating-point range"
    );
    assert!(at("-(1e300*time)*1e300", 1.0).to_string().starts_with("`"));
    // A drive's derivative too.
    let d = drive("1/exp(1000*time)");
    assert!(matches!(d.eval(1.0), Err(ExprError::NotFinite { .. })));
    // Overflow the result does not depend on is not an error.
    assert_eq!(
        expr("1/exp(1000)").eval(&EvalContext::at(0.0)).unwrap(),
        0.0
    );
    // Deep nesting still refused with its own error; long text too.
    let deep = format!("{}1{}", "(".repeat(300), ")".repeat(300));
    assert!(matches!(
        Expr::parse(&deep),
        Err(ParseError::TooDeep { .. })
    ));
}

#[test]
fn carets_under_long_lines_and_odd_line_ends() {
    // A lone carriage return: the caret line stays within the (empty) line.
    let e = Expr::parse("\r").unwrap_err();
    assert!(e.render("\r").contains('^'));
    // A long line is windowed around the span.
    let src = format!("{} + foo(1)", vec!["1"; 500].join(" + "));
    let e = Expr::parse(&src).unwrap_err();
    let rendered = e.render(&src);
    assert!(
        rendered.lines().all(|l| l.chars().count() < 120),
        "{rendered}"
    );
    assert!(
        rendered.contains("  ...+ 1 + 1") && rendered.contains("+ 1 + foo(1)"),
        "{rendered}"
    );
}
