//! Simplifying node constructors used by the symbolic derivative.
//!
//! They fold constant arithmetic (when the result is finite), drop additive zeros and
//! multiplicative ones, collect constant factors to the front of a product
//! (`2*(3*x) -> 6*x`) and push negation into constant factors, so that the derivative
//! of `a*sin(w*time - p) + b` is `(a*w)*cos(w*time - p)`, not a tree of zeros.
//!
//! A product with a literal zero factor is zero even when the other factor would fail
//! to evaluate: derivatives may lose a domain error of a term that does not contribute;
//! the value expression still reports it.

use super::ast::{BinOp, Func, Kind, Node};
use super::error::Span;
use super::functions;

fn finite(v: f64, span: Span) -> Option<Node> {
    v.is_finite().then(|| Node::num(v, span))
}

fn binary(op: BinOp, a: Node, b: Node, span: Span) -> Node {
    Node::new(Kind::Binary(op, Box::new(a), Box::new(b)), span)
}

pub(crate) fn is_zero(n: &Node) -> bool {
    n.num_value() == Some(0.0)
}

fn is_one(n: &Node) -> bool {
    n.num_value() == Some(1.0)
}

pub(crate) fn num(v: f64, span: Span) -> Node {
    Node::num(v, span)
}

pub(crate) fn neg(a: Node, span: Span) -> Node {
    match a.kind {
        Kind::Num { lit, deg } => Node::new(Kind::Num { lit: -lit, deg }, a.span),
        Kind::Neg(inner) => *inner,
        Kind::Binary(BinOp::Mul, l, r) if l.num_value().is_some() => {
            let l = neg(*l, span);
            Node::new(Kind::Binary(BinOp::Mul, Box::new(l), r), a.span)
        }
        kind => Node::new(Kind::Neg(Box::new(Node::new(kind, a.span))), span),
    }
}

/// True for a negative literal, a negation, or a product with a negative constant
/// factor in front: such a term reads better subtracted.
fn leading_negative(n: &Node) -> bool {
    match &n.kind {
        Kind::Neg(_) => true,
        Kind::Num { lit, .. } => *lit < 0.0,
        Kind::Binary(BinOp::Mul, l, _) => l.num_value().is_some_and(|c| c < 0.0),
        _ => false,
    }
}

pub(crate) fn add(a: Node, b: Node, span: Span) -> Node {
    if is_zero(&b) {
        return a;
    }
    if is_zero(&a) {
        return b;
    }
    if let (Some(x), Some(y)) = (a.num_value(), b.num_value()) {
        if let Some(n) = finite(x + y, span) {
            return n;
        }
    }
    if leading_negative(&b) {
        return sub(a, neg(b, span), span);
    }
    binary(BinOp::Add, a, b, span)
}

pub(crate) fn sub(a: Node, b: Node, span: Span) -> Node {
    if is_zero(&b) {
        return a;
    }
    if is_zero(&a) {
        return neg(b, span);
    }
    if let (Some(x), Some(y)) = (a.num_value(), b.num_value()) {
        if let Some(n) = finite(x - y, span) {
            return n;
        }
    }
    if leading_negative(&b) {
        return add(a, neg(b, span), span);
    }
    binary(BinOp::Sub, a, b, span)
}

/// Splits `n` into a constant factor and the rest: `c*x -> (c, x)`, `-x -> (-1, x)`,
/// `c -> (c, None)`.
fn factor(n: Node) -> (f64, Option<Node>) {
    if let Some(v) = n.num_value() {
        return (v, None);
    }
    match n.kind {
        Kind::Neg(inner) => {
            let (c, rest) = factor(*inner);
            (-c, rest)
        }
        Kind::Binary(BinOp::Mul, l, r) if l.num_value().is_some() => {
            (l.num_value().unwrap_or(1.0), Some(*r))
        }
        kind => (1.0, Some(Node::new(kind, n.span))),
    }
}

pub(crate) fn mul(a: Node, b: Node, span: Span) -> Node {
    if is_zero(&a) || is_zero(&b) {
        return num(0.0, span);
    }
    let (ca, ra) = factor(a);
    let (cb, rb) = factor(b);
    let c = ca * cb;
    let rest = match (ra, rb) {
        (None, None) => {
            return finite(c, span)
                .unwrap_or_else(|| binary(BinOp::Mul, num(ca, span), num(cb, span), span));
        }
        (Some(r), None) | (None, Some(r)) => r,
        (Some(x), Some(y)) => binary(BinOp::Mul, x, y, span),
    };
    if c.is_finite() {
        scale(c, rest, span)
    } else {
        let inner = binary(BinOp::Mul, num(cb, span), rest, span);
        binary(BinOp::Mul, num(ca, span), inner, span)
    }
}

/// `c * x` for a finite constant `c` and a non-constant `x` with no constant factor.
fn scale(c: f64, x: Node, span: Span) -> Node {
    if c == 0.0 {
        num(0.0, span)
    } else if c == 1.0 {
        x
    } else if c == -1.0 {
        neg(x, span)
    } else {
        binary(BinOp::Mul, num(c, span), x, span)
    }
}

pub(crate) fn div(a: Node, b: Node, span: Span) -> Node {
    if is_one(&b) {
        return a;
    }
    match (a.num_value(), b.num_value()) {
        (Some(x), Some(y)) if y != 0.0 => {
            if let Some(n) = finite(x / y, span) {
                return n;
            }
        }
        (Some(0.0), None) => return num(0.0, span),
        _ => {}
    }
    binary(BinOp::Div, a, b, span)
}

pub(crate) fn pow(a: Node, b: Node, span: Span) -> Node {
    if is_one(&b) {
        return a;
    }
    if is_zero(&b) {
        return num(1.0, span);
    }
    if let (Some(x), Some(y)) = (a.num_value(), b.num_value()) {
        if let Some(n) = functions::pow(x, y).ok().and_then(|v| finite(v, span)) {
            return n;
        }
    }
    binary(BinOp::Pow, a, b, span)
}

pub(crate) fn call(func: Func, args: Vec<Node>, span: Span) -> Node {
    let coefficient_start = match func {
        Func::Poly | Func::Cheby => Some(2),
        Func::Forcos | Func::Forsin => Some(3),
        _ => None,
    };
    if let Some(start) = coefficient_start {
        if args.len() <= start || args[start..].iter().all(is_zero) {
            return num(0.0, span);
        }
    }
    if matches!(func, Func::Step | Func::Step5 | Func::Havsin)
        && args.len() == 5
        && is_zero(&args[2])
        && is_zero(&args[4])
    {
        return num(0.0, span);
    }
    if func == Func::If && args.len() == 4 && args[1].same(&args[2]) && args[1].same(&args[3]) {
        return args.into_iter().nth(1).unwrap_or_else(|| num(0.0, span));
    }
    if func == Func::If && args.len() == 4 {
        if let Some(c) = args[0].num_value() {
            let pick = if c < 0.0 {
                1
            } else if c == 0.0 {
                2
            } else {
                3
            };
            return args.into_iter().nth(pick).unwrap_or_else(|| num(0.0, span));
        }
    }
    let values: Option<Vec<f64>> = args.iter().map(Node::num_value).collect();
    if let Some(values) = values {
        if let Some(n) = functions::call(func, &values)
            .ok()
            .and_then(|v| finite(v, span))
        {
            return n;
        }
    }
    Node::new(Kind::Call(func, args), span)
}

/// `IF(c: neg, zero, pos)`.
pub(crate) fn if3(c: Node, neg: Node, zero: Node, pos: Node, span: Span) -> Node {
    call(Func::If, vec![c, neg, zero, pos], span)
}
