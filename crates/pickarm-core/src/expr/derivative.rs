//! Symbolic differentiation with respect to TIME.
//!
//! Every rule differentiates each argument at most once, so the derivative of an
//! expression of size `n` and depth `d` has size at most about `n * d` (no exponential
//! growth through MAX, ABS or STEP). Kinks follow the branch the value itself takes:
//! see the module documentation of [`crate::expr`].

use std::cell::Cell;
use std::f64::consts::{FRAC_PI_2, LN_10, PI};

use super::ast::{BinOp, Func, Kind, Node};
use super::simplify::{add, call, div, if3, is_zero, mul, neg, num, pow, sub};

thread_local! {
    /// Nodes the derivative being built may still copy ([`derivative_within`]).
    static BUDGET: Cell<usize> = const { Cell::new(usize::MAX) };
}

/// A copy of `n` for the derivative, charged to the budget; once the budget is spent,
/// a zero stands in (the result is discarded by [`derivative_within`]).
fn cl(n: &Node) -> Node {
    let left = BUDGET.with(Cell::get);
    if left == usize::MAX {
        return n.clone();
    }
    let size = n.size();
    BUDGET.with(|b| b.set(left.saturating_sub(size)));
    if size >= left {
        num(0.0, n.span)
    } else {
        n.clone()
    }
}

/// [`derivative`] copying at most about `budget` nodes: `None` when it would need more
/// (a derivative of an expression of size `n` and depth `d` can have `n * d` nodes).
pub(crate) fn derivative_within(n: &Node, budget: usize) -> Option<Node> {
    let outer = BUDGET.with(|b| b.replace(budget.min(usize::MAX - 1)));
    let d = derivative(n);
    let left = BUDGET.with(|b| b.replace(outer));
    (left > 0 && d.size() <= budget).then_some(d)
}

/// `d node / d TIME`, simplified.
pub(crate) fn derivative(n: &Node) -> Node {
    let s = n.span;
    match &n.kind {
        Kind::Num { .. } | Kind::Const(_) => num(0.0, s),
        Kind::Time => num(1.0, s),
        Kind::Neg(a) => neg(derivative(a), s),
        Kind::Binary(op, a, b) => binary(*op, a, b, n),
        Kind::Call(func, args) => function(*func, args, n),
        Kind::Spline {
            kind,
            x,
            z,
            table,
            order,
        } => {
            let dx = derivative(x);
            if is_zero(&dx) || *order >= 3 {
                return num(0.0, s);
            }
            let inner = Node::new(
                Kind::Spline {
                    kind: *kind,
                    x: Box::new(cl(x)),
                    z: Box::new(cl(z)),
                    table: table.clone(),
                    order: order + 1,
                },
                s,
            );
            mul(inner, dx, s)
        }
    }
}

/// `d * x`, without cloning `x` when `d` is zero.
fn times(d: Node, x: &Node) -> Node {
    if is_zero(&d) {
        d
    } else {
        let s = d.span;
        mul(d, cl(x), s)
    }
}

fn binary(op: BinOp, a: &Node, b: &Node, n: &Node) -> Node {
    let s = n.span;
    let da = derivative(a);
    let db = derivative(b);
    if is_zero(&da) && is_zero(&db) {
        return da;
    }
    match op {
        BinOp::Add => add(da, db, s),
        BinOp::Sub => sub(da, db, s),
        BinOp::Mul => add(times(da, b), mul(cl(a), db, s), s),
        BinOp::Div => {
            if is_zero(&db) {
                return div(da, cl(b), s);
            }
            let numerator = sub(times(da, b), mul(cl(a), db, s), s);
            div(numerator, pow(cl(b), num(2.0, s), s), s)
        }
        BinOp::Pow => match (is_zero(&da), is_zero(&db)) {
            (true, true) => num(0.0, s),
            (false, true) => {
                let lowered = sub(cl(b), num(1.0, s), s);
                let scale = mul(cl(b), pow(cl(a), lowered, s), s);
                mul(scale, da, s)
            }
            (true, false) => {
                let log = call(Func::Log, vec![cl(a)], s);
                mul(mul(cl(n), log, s), db, s)
            }
            (false, false) => {
                let log = call(Func::Log, vec![cl(a)], s);
                let inner = add(mul(db, log, s), div(mul(cl(b), da, s), cl(a), s), s);
                mul(cl(n), inner, s)
            }
        },
    }
}

fn f1(func: Func, u: &Node, s: super::error::Span) -> Node {
    call(func, vec![cl(u)], s)
}

fn square(u: &Node, s: super::error::Span) -> Node {
    pow(cl(u), num(2.0, s), s)
}

/// `IF(c: a, b, d)` with constant branches.
fn gate(c: Node, a: f64, b: f64, d: f64, s: super::error::Span) -> Node {
    if3(c, num(a, s), num(b, s), num(d, s), s)
}

fn function(func: Func, args: &[Node], n: &Node) -> Node {
    let s = n.span;
    if args.len() < func.info().min_args {
        return num(0.0, s);
    }
    match func {
        Func::Atan2 | Func::Dim | Func::Max | Func::Min | Func::Mod | Func::Sign => {
            return binary_function(func, &args[0], &args[1], n);
        }
        Func::Step | Func::Step5 | Func::Havsin => return step(func, args, n),
        Func::Shf => return shf(args, n),
        Func::Poly | Func::Cheby => return series(func, args, n),
        Func::Forcos | Func::Forsin => return fourier(func, args, n),
        Func::If => {
            let d: Vec<Node> = args[1..].iter().map(derivative).collect();
            let mut d = d.into_iter();
            let (e2, e3, e4) = match (d.next(), d.next(), d.next()) {
                (Some(a), Some(b), Some(c)) => (a, b, c),
                _ => return num(0.0, s),
            };
            return if3(cl(&args[0]), e2, e3, e4, s);
        }
        _ => {}
    }
    let u = &args[0];
    let du = derivative(u);
    if is_zero(&du) {
        return du;
    }
    match func {
        Func::Sin => mul(f1(Func::Cos, u, s), du, s),
        Func::Cos => neg(mul(f1(Func::Sin, u, s), du, s), s),
        Func::Tan => div(du, square(&f1(Func::Cos, u, s), s), s),
        Func::Asin | Func::Acos => {
            let root = f1(Func::Sqrt, &sub(num(1.0, s), square(u, s), s), s);
            let d = div(du, root, s);
            if func == Func::Acos { neg(d, s) } else { d }
        }
        Func::Atan => div(du, add(num(1.0, s), square(u, s), s), s),
        Func::Sinh => mul(f1(Func::Cosh, u, s), du, s),
        Func::Cosh => mul(f1(Func::Sinh, u, s), du, s),
        Func::Tanh => div(du, square(&f1(Func::Cosh, u, s), s), s),
        Func::Exp => mul(cl(n), du, s),
        Func::Log => div(du, cl(u), s),
        Func::Log10 => div(du, mul(num(LN_10, s), cl(u), s), s),
        Func::Sqrt => div(du, mul(num(2.0, s), cl(n), s), s),
        Func::Abs => mul(du, gate(cl(u), -1.0, 1.0, 1.0, s), s),
        // AINT and ANINT are piecewise constant.
        _ => num(0.0, s),
    }
}

fn binary_function(func: Func, a: &Node, b: &Node, n: &Node) -> Node {
    let s = n.span;
    let da = derivative(a);
    let db = derivative(b);
    if is_zero(&da) && is_zero(&db) {
        return da;
    }
    let diff = || sub(cl(a), cl(b), s);
    match func {
        Func::Atan2 => {
            // a = y, b = x: (x*y' - y*x') / (x^2 + y^2)
            let numerator = sub(mul(cl(b), da, s), mul(cl(a), db, s), s);
            div(numerator, add(square(b, s), square(a, s), s), s)
        }
        Func::Dim => mul(sub(da, db, s), gate(diff(), 0.0, 0.0, 1.0, s), s),
        Func::Max => add(
            times(da, &gate(diff(), 0.0, 1.0, 1.0, s)),
            times(db, &gate(diff(), 1.0, 0.0, 0.0, s)),
            s,
        ),
        Func::Min => add(
            times(da, &gate(diff(), 1.0, 1.0, 0.0, s)),
            times(db, &gate(diff(), 0.0, 0.0, 1.0, s)),
            s,
        ),
        Func::Mod => {
            let whole = call(Func::Aint, vec![div(cl(a), cl(b), s)], s);
            sub(da, times(db, &whole), s)
        }
        Func::Sign => {
            let d = times(da, &gate(cl(a), -1.0, 1.0, 1.0, s));
            times(d, &gate(cl(b), -1.0, 1.0, 1.0, s))
        }
        _ => num(0.0, s),
    }
}

/// STEP, STEP5, HAVSIN: `h0 + (h1 - h0) * S(D)` inside `(x0, x1)`, constant outside.
///
/// Derivative: the same function of `(h0', h1')` (which is `h0'` left of the step and
/// `h1'` right of it) plus `(h1 - h0) * S'(D) * D'` gated to the open interval.
fn step(func: Func, args: &[Node], n: &Node) -> Node {
    let s = n.span;
    let (x, x0, h0, x1, h1) = (&args[0], &args[1], &args[2], &args[3], &args[4]);
    let (dx, dx0, dh0, dx1, dh1) = (
        derivative(x),
        derivative(x0),
        derivative(h0),
        derivative(x1),
        derivative(h1),
    );
    let ends = call(func, vec![cl(x), cl(x0), dh0, cl(x1), dh1], s);
    let q = sub(cl(x1), cl(x0), s);
    let d = div(sub(cl(x), cl(x0), s), cl(&q), s);
    // D' = (x' - x1' D - x0' (1 - D)) / (x1 - x0): each derivative used once.
    let rate = sub(
        sub(dx, times(dx1, &d), s),
        times(dx0, &sub(num(1.0, s), cl(&d), s)),
        s,
    );
    if is_zero(&rate) {
        return ends;
    }
    let rate = div(rate, q, s);
    let shape = match func {
        Func::Step => mul(num(6.0, s), mul(cl(&d), sub(num(1.0, s), cl(&d), s), s), s),
        Func::Step5 => mul(
            num(30.0, s),
            square(&mul(cl(&d), sub(num(1.0, s), cl(&d), s), s), s),
            s,
        ),
        _ => mul(
            num(FRAC_PI_2, s),
            f1(Func::Sin, &mul(num(PI, s), cl(&d), s), s),
            s,
        ),
    };
    let middle = mul(sub(cl(h1), cl(h0), s), mul(shape, rate, s), s);
    let inner = if3(sub(cl(x), cl(x1), s), middle, num(0.0, s), num(0.0, s), s);
    let gated = if3(sub(cl(x), cl(x0), s), num(0.0, s), num(0.0, s), inner, s);
    add(ends, gated, s)
}

/// SHF(x, x0, a, w, phi, b) = a*sin(w*(x - x0) - phi) + b.
fn shf(args: &[Node], n: &Node) -> Node {
    let s = n.span;
    let (x, x0, a, w, phi, b) = (&args[0], &args[1], &args[2], &args[3], &args[4], &args[5]);
    let u = sub(cl(x), cl(x0), s);
    let angle = sub(mul(cl(w), cl(&u), s), cl(phi), s);
    let du = sub(derivative(x), derivative(x0), s);
    let dangle = sub(
        add(times(derivative(w), &u), mul(cl(w), du, s), s),
        derivative(phi),
        s,
    );
    let sin = f1(Func::Sin, &angle, s);
    let cos = f1(Func::Cos, &angle, s);
    let amplitude = add(
        times(derivative(a), &sin),
        mul(cl(a), mul(cos, dangle, s), s),
        s,
    );
    add(amplitude, derivative(b), s)
}

/// POLY and CHEBY: derivative coefficients times `(x - x0)'`, plus the series of the
/// coefficients' own derivatives.
fn series(func: Func, args: &[Node], n: &Node) -> Node {
    let s = n.span;
    let (x, x0, coeffs) = (&args[0], &args[1], &args[2..]);
    let du = sub(derivative(x), derivative(x0), s);
    let head = || vec![cl(x), cl(x0)];
    let mut own = head();
    own.extend(coeffs.iter().map(derivative));
    let own = call(func, own, s);
    if is_zero(&du) || coeffs.len() < 2 {
        return own;
    }
    let m = coeffs.len() - 1; // highest degree
    let lowered: Vec<Node> = match func {
        Func::Poly => (1..=m)
            .map(|j| mul(num(j as f64, s), cl(&coeffs[j]), s))
            .collect(),
        _ => {
            // Chebyshev derivative recurrence: c[k-1] = c[k+1] + 2k a[k], c[0] halved.
            let mut c = vec![num(0.0, s); m + 2];
            for k in (1..=m).rev() {
                let twice = mul(num(2.0 * k as f64, s), cl(&coeffs[k]), s);
                c[k - 1] = add(cl(&c[k + 1]), twice, s);
            }
            c[0] = mul(num(0.5, s), cl(&c[0]), s);
            c.truncate(m);
            c
        }
    };
    let mut args = head();
    args.extend(lowered);
    add(mul(call(func, args, s), du, s), own, s)
}

/// FORCOS and FORSIN: `a0 + sum aj*cos(j*w*(x - x0))` (sin for FORSIN).
fn fourier(func: Func, args: &[Node], n: &Node) -> Node {
    let s = n.span;
    let (x, x0, w, coeffs) = (&args[0], &args[1], &args[2], &args[3..]);
    let head = || vec![cl(x), cl(x0), cl(w)];
    let mut own = head();
    own.extend(coeffs.iter().map(derivative));
    let own = call(func, own, s);
    // d(w*(x - x0)) / dt
    let u = sub(cl(x), cl(x0), s);
    let du = sub(derivative(x), derivative(x0), s);
    let dphase = add(times(derivative(w), &u), mul(cl(w), du, s), s);
    if is_zero(&dphase) || coeffs.len() < 2 {
        return own;
    }
    let other = if func == Func::Forcos {
        Func::Forsin
    } else {
        Func::Forcos
    };
    let mut args = head();
    args.push(num(0.0, s));
    args.extend(
        coeffs[1..]
            .iter()
            .enumerate()
            .map(|(j, c)| mul(num((j + 1) as f64, s), cl(c), s)),
    );
    let swing = mul(call(other, args, s), dphase, s);
    if func == Func::Forcos {
        sub(own, swing, s)
    } else {
        add(own, swing, s)
    }
}
