//! Fuzz target for the expression language: parse arbitrary text, then (for whatever
//! parses) print and re-parse (must be structurally equal), lint, differentiate twice,
//! compile and evaluate. Nothing may panic.
#![no_main]

use std::sync::OnceLock;

use libfuzzer_sys::fuzz_target;
use pickarm_core::expr::{
    DriveFunction, EvalContext, Expr, LintMode, ParseError, SplineTable, SplineTables,
};

fn tables() -> &'static SplineTables {
    static TABLES: OnceLock<SplineTables> = OnceLock::new();
    TABLES.get_or_init(|| {
        let mut t = SplineTables::new();
        let table = SplineTable::new(vec![0.0, 1.0, 2.5, 4.0], vec![0.0, 2.0, -1.0, 3.0])
            .expect("valid table");
        for name in ["cam", "cam_profile", "t1"] {
            t.insert(name, table.clone());
        }
        t
    })
}

/// Second derivatives of long inputs can grow large (polynomially); keep runs fast.
const MAX_LEN_FOR_D2: usize = 256;

fuzz_target!(|data: &[u8]| {
    let src = String::from_utf8_lossy(data);
    let expr = match Expr::parse(&src) {
        Ok(e) => e,
        Err(e) => {
            let rendered = e.render(&src);
            assert!(rendered.contains('^'));
            // Carets stay short for long lines (a window around the span).
            assert!(rendered.lines().all(|l| l.chars().count() < 200 + 8));
            return;
        }
    };
    let text = expr.to_string();
    let back = match Expr::parse(&text) {
        Ok(b) => b,
        Err(e) => panic!("printed form does not parse: {}", e.render(&text)),
    };
    assert!(
        back == expr,
        "round trip changed the tree: {src:?} -> {text:?}"
    );
    assert_eq!(back.to_string(), text);
    for mode in [LintMode::Revolute, LintMode::Translational, LintMode::None] {
        for w in expr.lint(mode) {
            let _ = w.render(&src);
        }
    }
    let tables = tables();
    let d1 = expr.derivative();
    let d1_text = d1.to_string();
    match Expr::parse(&d1_text) {
        Ok(back) => assert!(back == d1, "derivative does not round trip: {d1_text:?}"),
        // A derivative may nest deeper than the parser accepts from users.
        Err(ParseError::TooDeep { .. }) => {}
        Err(e) => panic!("printed derivative does not parse: {}", e.render(&d1_text)),
    }
    for t in [0.0, 0.5, 2.4, -1.0] {
        // A value is finite, or an error (NotFinite names the sub-expression).
        match expr.eval(&EvalContext::new(t, tables)) {
            Ok(v) => assert!(v.is_finite(), "{src:?} at {t}: {v}"),
            Err(e) => {
                let _ = e.render(&src);
            }
        }
        if let Ok(v) = d1.eval(&EvalContext::new(t, tables)) {
            assert!(v.is_finite());
        }
    }
    if src.len() <= MAX_LEN_FOR_D2 {
        if let Ok(drive) = DriveFunction::new(&expr, tables) {
            for t in [0.0, 1.0, 3.0] {
                if let Err(e) = drive.eval(t) {
                    let _ = e.render(&src);
                }
            }
        }
    }
});
