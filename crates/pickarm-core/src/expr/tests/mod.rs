//! Tests of the expression module, one file per concern.

mod derivatives;
mod drives;
mod errors;
mod functions;
mod hostile;
mod lint;
mod parse;
mod roundtrip;
mod splines;

use super::{EvalContext, Expr, SplineTables};

/// Parses `src` (panicking with the rendered error if it does not parse).
pub(super) fn expr(src: &str) -> Expr {
    Expr::parse(src).unwrap_or_else(|e| panic!("{}", e.render(src)))
}

/// The value of `src` at `time`.
pub(super) fn ev(src: &str, time: f64) -> f64 {
    ev_with(src, time, SplineTables::empty())
}

/// The value of `src` at `time` with spline tables.
pub(super) fn ev_with(src: &str, time: f64, tables: &SplineTables) -> f64 {
    expr(src)
        .eval(&EvalContext::new(time, tables))
        .unwrap_or_else(|e| panic!("{}", e.render(src)))
}

/// Asserts `|a - b| <= tol * max(1, |b|)`.
#[track_caller]
pub(super) fn close(a: f64, b: f64, tol: f64) {
    assert!(
        (a - b).abs() <= tol * b.abs().max(1.0),
        "{a} != {b} (diff {:e})",
        (a - b).abs()
    );
}

#[test]
fn public_types_are_send_and_sync() {
    fn check<T: Send + Sync>() {}
    check::<Expr>();
    check::<super::CompiledExpr>();
    check::<super::DriveFunction>();
    check::<SplineTables>();
    check::<super::ExprError>();
}
