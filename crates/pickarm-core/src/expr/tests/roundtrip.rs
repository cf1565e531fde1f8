//! Pretty-print round trip on seeded random trees and token soups (proptest, fixed
//! seed), plus no-panic checks of the whole pipeline.

use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

use super::super::Expr;
use super::super::ast::{BinOp, Constant, Func, Kind, Node, SplineKind};
use super::super::error::Span;
use super::super::{EvalContext, SplineTable, SplineTables};

fn runner(cases: u32, seed: u8) -> TestRunner {
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(
        config,
        TestRng::from_seed(RngAlgorithm::ChaCha, &[seed; 32]),
    )
}

fn node(kind: Kind) -> Node {
    Node::new(kind, Span::default())
}

fn finite() -> impl Strategy<Value = f64> {
    use proptest::num::f64 as f;
    prop_oneof![
        (-1000i32..1000).prop_map(f64::from),
        -10.0f64..10.0,
        f::POSITIVE | f::NEGATIVE | f::NORMAL | f::SUBNORMAL | f::ZERO,
    ]
}

fn leaf() -> impl Strategy<Value = Node> {
    prop_oneof![
        (finite(), any::<bool>()).prop_map(|(lit, deg)| node(Kind::Num { lit, deg })),
        Just(node(Kind::Time)),
        prop_oneof![
            Just(Constant::Pi),
            Just(Constant::Dtor),
            Just(Constant::Rtod)
        ]
        .prop_map(|c| node(Kind::Const(c))),
    ]
}

/// A negation as the parser builds it: folded into a literal.
fn negate(x: Node) -> Node {
    match x.kind {
        Kind::Num { lit, deg } => node(Kind::Num { lit: -lit, deg }),
        kind => node(Kind::Neg(Box::new(node(kind)))),
    }
}

fn tree() -> impl Strategy<Value = Node> {
    leaf().prop_recursive(8, 96, 6, |inner| {
        let ops = [BinOp::Add, BinOp::Sub, BinOp::Mul, BinOp::Div, BinOp::Pow];
        prop_oneof![
            inner.clone().prop_map(negate),
            (0..ops.len(), inner.clone(), inner.clone())
                .prop_map(move |(i, a, b)| node(Kind::Binary(ops[i], Box::new(a), Box::new(b)))),
            (
                0..Func::ALL.len(),
                proptest::collection::vec(inner.clone(), 1..7)
            )
                .prop_map(|(i, mut args)| {
                    let func = Func::ALL[i];
                    let info = func.info();
                    args.truncate(info.max_args);
                    while args.len() < info.min_args {
                        args.push(node(Kind::Time));
                    }
                    node(Kind::Call(func, args))
                }),
            (any::<bool>(), inner.clone(), inner, 0..3usize, 0u8..4).prop_map(
                |(cubic, x, z, t, order)| {
                    node(Kind::Spline {
                        kind: if cubic {
                            SplineKind::Cubic
                        } else {
                            SplineKind::Akima
                        },
                        x: Box::new(x),
                        z: Box::new(z),
                        table: ["cam", "Cam_Profile", "t1"][t].to_string(),
                        order,
                    })
                }
            ),
        ]
    })
}

fn tables() -> SplineTables {
    let mut t = SplineTables::new();
    let table = SplineTable::new(vec![0.0, 1.0, 2.5, 4.0], vec![0.0, 2.0, -1.0, 3.0]).unwrap();
    for name in ["cam", "cam_profile", "T1"] {
        t.insert(name, table.clone());
    }
    t
}

/// Print, parse, compare; then differentiate, compile and evaluate without panics.
fn check(e: &Expr, tables: &SplineTables) -> Result<(), TestCaseError> {
    let text = e.to_string();
    let back = Expr::parse(&text).map_err(|err| TestCaseError::fail(err.render(&text)))?;
    prop_assert_eq!(&back, e, "printed as {}", text);
    prop_assert_eq!(back.to_string(), text);
    let d1 = e.derivative();
    let d1_text = d1.to_string();
    let d1_back = Expr::parse(&d1_text).ok();
    prop_assert_eq!(d1_back.as_ref(), Some(&d1), "d1 printed as {}", d1_text);
    for f in [e, &d1] {
        let compiled = f
            .compile(tables)
            .map_err(|err| TestCaseError::fail(err.to_string()))?;
        for t in [0.0, 0.7, 3.0] {
            let fast = compiled.eval(t);
            let slow = f.eval(&EvalContext::new(t, tables));
            match (fast, slow) {
                (Ok(a), Ok(b)) => {
                    prop_assert!(a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan()))
                }
                (Err(a), Err(b)) => prop_assert_eq!(a, b),
                (a, b) => prop_assert!(false, "{:?} vs {:?}", a, b),
            }
        }
    }
    Ok(())
}

#[test]
fn random_trees_print_and_parse_back() {
    let tables = tables();
    runner(1000, 1)
        .run(&tree(), |root| check(&Expr { root }, &tables))
        .unwrap();
}

#[test]
fn random_token_soup_never_panics_and_round_trips() {
    let tokens = [
        "time", "TIME", "pi", "dtor", "rtod", "1", "2.5", "90d", "1e3", "0", "-", "+", "*", "/",
        "**", "(", ")", ",", ":", "sin(", "cos(", "step(", "if(", "max(", "poly(", "sqrt(", "log(",
        "akispl(", "cam", "abs(", "mod(", "sign(", "atan2(", "stpe(", " ",
    ];
    let soup = proptest::collection::vec(0..tokens.len(), 0..24)
        .prop_map(move |ix| ix.into_iter().map(|i| tokens[i]).collect::<String>());
    let tables = tables();
    runner(3000, 2)
        .run(&soup, |src| match Expr::parse(&src) {
            Ok(e) => check(&e, &tables),
            Err(err) => {
                prop_assert!(err.render(&src).contains('^'));
                Ok(())
            }
        })
        .unwrap();
}
