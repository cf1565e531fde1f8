//! Unit lint for drive expressions.

use std::f64::consts::TAU;

use super::ast::{BinOp, Constant, Func, Kind, Node};
use super::error::{Span, render_at};
use super::print::{FACTOR, node_text, number_text};

/// How to read an expression when linting it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum LintMode {
    /// A revolute-joint displacement drive: the value is an angle in radians. All rules.
    #[default]
    Revolute,
    /// A translational-joint displacement drive: the value is a length, so bare
    /// amplitudes are not checked; the TIME rules still apply.
    Translational,
    /// No lint.
    None,
}

/// A lint finding: likely a unit mistake, not an error.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Warning {
    /// What looks wrong, with a suggested fix.
    pub message: String,
    /// Where in the source.
    pub span: Span,
}

impl Warning {
    /// The message, then the source line with carets under the span.
    pub fn render(&self, source: &str) -> String {
        render_at(&self.message, source, self.span)
    }
}

/// Runs the lint rules of `mode` over `root`, warnings sorted by position.
pub(crate) fn lint(root: &Node, mode: LintMode) -> Vec<Warning> {
    let mut out = Vec::new();
    if mode == LintMode::None {
        return out;
    }
    time_rules(root, &mut out);
    if mode == LintMode::Revolute {
        angle_position(root, &mut out);
    }
    out.sort_by_key(|w| (w.span.start, w.span.end));
    out
}

fn is_bare_time(n: &Node) -> bool {
    match &n.kind {
        Kind::Time => true,
        Kind::Neg(x) => matches!(x.kind, Kind::Time),
        _ => false,
    }
}

/// Syntactically an angle: a degree literal or PI, possibly scaled or summed.
fn is_angle(n: &Node) -> bool {
    match &n.kind {
        Kind::Num { deg, .. } => *deg,
        Kind::Const(Constant::Pi) => true,
        Kind::Neg(x) => is_angle(x),
        Kind::Binary(BinOp::Add | BinOp::Sub, a, b) => is_angle(a) || is_angle(b),
        Kind::Binary(BinOp::Mul, a, b) => {
            is_angle(a) || is_angle(b) || is_dtor_factor(a) || is_dtor_factor(b)
        }
        Kind::Binary(BinOp::Div, a, _) => is_angle(a),
        _ => false,
    }
}

fn is_dtor_factor(n: &Node) -> bool {
    matches!(n.kind, Kind::Const(Constant::Dtor))
}

/// Rules that hold for any drive: seconds added to an angle, trig of bare TIME.
fn time_rules(n: &Node, out: &mut Vec<Warning>) {
    match &n.kind {
        Kind::Binary(BinOp::Add | BinOp::Sub, a, b) => {
            let other = if is_bare_time(b) && !is_bare_time(a) {
                Some(a)
            } else if is_bare_time(a) && !is_bare_time(b) {
                Some(b)
            } else {
                None
            };
            if let Some(angle) = other.filter(|o| is_angle(o)) {
                out.push(Warning {
                    message: format!(
                        "seconds added to an angle: did you mean {}*time?",
                        node_text(angle, FACTOR)
                    ),
                    span: n.span,
                });
            }
        }
        Kind::Call(func @ (Func::Sin | Func::Cos | Func::Tan), args)
            if args.first().is_some_and(is_bare_time) =>
        {
            let name = func.name().to_ascii_lowercase();
            out.push(Warning {
                message: format!(
                    "{name} of bare TIME reads seconds as radians (1 rad/s): \
                     give the rate, e.g. {name}(75d*time)"
                ),
                span: n.span,
            });
        }
        _ => {}
    }
    for child in children(n) {
        time_rules(child, out);
    }
}

fn children(n: &Node) -> Vec<&Node> {
    match &n.kind {
        Kind::Num { .. } | Kind::Time | Kind::Const(_) => Vec::new(),
        Kind::Neg(a) => vec![a],
        Kind::Binary(_, a, b) => vec![a, b],
        Kind::Call(_, args) => args.iter().collect(),
        Kind::Spline { x, z, .. } => vec![x, z],
    }
}

/// A bare (radian) literal above 2 pi in magnitude.
fn large_bare(n: &Node) -> Option<f64> {
    match n.kind {
        Kind::Num { lit, deg: false } if lit.abs() > TAU => Some(lit),
        _ => None,
    }
}

fn unit_warning(role: &str, lit: f64, span: Span) -> Warning {
    Warning {
        message: format!("{role} of {}", angle_hint(lit)),
        span,
    }
}

fn angle_hint(lit: f64) -> String {
    let text = number_text(lit);
    format!(
        "{text} rad ({:.0} deg): did you mean {text}d?",
        lit.to_degrees()
    )
}

/// The unit lint of a bare number read as an angle in radians (a joint value on the
/// command line, a term of a drive): above 2 pi in magnitude it is more likely degrees
/// without their `d`. Returns `"30 rad (1719 deg): did you mean 30d?"`, or `None`.
pub fn bare_angle_hint(value: f64) -> Option<String> {
    (value.is_finite() && value.abs() > TAU).then(|| angle_hint(value))
}

/// Walks the parts of a revolute drive whose value is an angle: terms of sums,
/// branches of IF, MAX/MIN, the end values of STEP-like functions, the amplitude and
/// offset of SHF. A bare literal there, or as the amplitude of a SIN/COS, is radians.
fn angle_position(n: &Node, out: &mut Vec<Warning>) {
    match &n.kind {
        Kind::Num { .. } => {
            if let Some(lit) = large_bare(n) {
                out.push(unit_warning("angle", lit, n.span));
            }
        }
        Kind::Neg(a) => angle_position(a, out),
        Kind::Binary(BinOp::Add | BinOp::Sub, a, b) => {
            angle_position(a, out);
            angle_position(b, out);
        }
        Kind::Binary(BinOp::Mul | BinOp::Div, ..) => amplitude(n, out),
        Kind::Call(Func::If, args) => args.iter().skip(1).for_each(|a| angle_position(a, out)),
        Kind::Call(Func::Max | Func::Min, args) => {
            args.iter().for_each(|a| angle_position(a, out));
        }
        Kind::Call(Func::Step | Func::Step5 | Func::Havsin, args) if args.len() == 5 => {
            angle_position(&args[2], out);
            angle_position(&args[4], out);
        }
        Kind::Call(Func::Shf, args) if args.len() == 6 => {
            if let Some(lit) = large_bare(&args[2]) {
                out.push(unit_warning("amplitude", lit, args[2].span));
            }
            angle_position(&args[5], out);
        }
        _ => {}
    }
}

/// `c * sin(...)`-like products: a bare literal factor above 2 pi is an amplitude in
/// radians, unless another factor carries the unit (a degree literal, PI or DTOR).
fn amplitude(product: &Node, out: &mut Vec<Warning>) {
    let mut factors = Vec::new();
    collect_factors(product, &mut factors);
    let periodic = factors
        .iter()
        .any(|f| matches!(f.kind, Kind::Call(Func::Sin | Func::Cos, _)));
    let has_unit = factors.iter().any(|f| {
        matches!(
            f.kind,
            Kind::Num { deg: true, .. } | Kind::Const(Constant::Pi | Constant::Dtor)
        )
    });
    if !periodic || has_unit {
        return;
    }
    for f in factors {
        if let Some(lit) = large_bare(f) {
            out.push(unit_warning("amplitude", lit, f.span));
        }
    }
}

fn collect_factors<'n>(n: &'n Node, out: &mut Vec<&'n Node>) {
    match &n.kind {
        Kind::Binary(BinOp::Mul, a, b) => {
            collect_factors(a, out);
            collect_factors(b, out);
        }
        Kind::Binary(BinOp::Div, a, _) => collect_factors(a, out),
        Kind::Neg(a) => collect_factors(a, out),
        _ => out.push(n),
    }
}
