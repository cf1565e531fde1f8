//! The pretty printer: canonical lower-case ADAMS text that parses back to the same tree.

use std::fmt::{self, Write};

use super::ast::{BinOp, Func, Kind, Node, SplineKind};

/// Precedence levels, loosest first.
const ADD: u8 = 1;
const MUL: u8 = 2;
const UNARY: u8 = 3;
const POW: u8 = 4;
const ATOM: u8 = 5;

fn precedence(node: &Node) -> u8 {
    match &node.kind {
        Kind::Num { lit, .. } if lit.is_sign_negative() => UNARY,
        Kind::Neg(_) => UNARY,
        Kind::Binary(BinOp::Add | BinOp::Sub, ..) => ADD,
        Kind::Binary(BinOp::Mul | BinOp::Div, ..) => MUL,
        Kind::Binary(BinOp::Pow, ..) => POW,
        _ => ATOM,
    }
}

/// Writes `x` so that it parses back to the same bits: shortest round-trip digits,
/// in exponent form when very large or very small.
pub(crate) fn write_number(out: &mut impl Write, x: f64) -> fmt::Result {
    let a = x.abs();
    if a != 0.0 && !(1e-5..1e16).contains(&a) {
        write!(out, "{x:e}")
    } else {
        write!(out, "{x}")
    }
}

/// `x` as [`write_number`] writes it.
pub(crate) fn number_text(x: f64) -> String {
    let mut s = String::new();
    let _ = write_number(&mut s, x);
    s
}

/// Writes `node`, in parentheses when its precedence is below `min`.
pub(crate) fn write_node(out: &mut impl Write, node: &Node, min: u8) -> fmt::Result {
    let paren = precedence(node) < min;
    if paren {
        out.write_char('(')?;
    }
    match &node.kind {
        Kind::Num { lit, deg } => {
            write_number(out, *lit)?;
            if *deg {
                out.write_char('d')?;
            }
        }
        Kind::Time => out.write_str("time")?,
        Kind::Const(c) => out.write_str(c.name())?,
        Kind::Neg(x) => {
            out.write_char('-')?;
            write_node(out, x, UNARY)?;
        }
        Kind::Binary(op, l, r) => write_binary(out, node, *op, l, r)?,
        Kind::Call(func, args) => write_call(out, *func, args)?,
        Kind::Spline {
            kind,
            x,
            z,
            table,
            order,
        } => write_spline(out, *kind, x, z, table, *order)?,
    }
    if paren {
        out.write_char(')')?;
    }
    Ok(())
}

/// Writes the binary `node` (`l op r`), each side in parentheses where needed.
fn write_binary(out: &mut impl Write, node: &Node, op: BinOp, l: &Node, r: &Node) -> fmt::Result {
    let (text, mut lmin, rmin) = match op {
        BinOp::Add => (" + ", ADD, MUL),
        BinOp::Sub => (" - ", ADD, MUL),
        BinOp::Mul => ("*", MUL, UNARY),
        BinOp::Div => ("/", MUL, UNARY),
        BinOp::Pow => ("**", ATOM, UNARY),
    };
    // A join of two groups of the same level (a long chain the parser balanced,
    // or `a + b + (c + d)`) parenthesises both sides, so that the text parses
    // back to the same tree: `(a + b) + (c + d)`.
    // A left-to-right run longer than the parser keeps as written
    // (`CHAIN_RUN`) is written with its left part in parentheses for the same
    // reason.
    if lmin < ATOM
        && precedence(l) == lmin
        && (precedence(r) == lmin || run_length(node, lmin) > super::parser::CHAIN_RUN)
    {
        lmin = rmin;
    }
    write_node(out, l, lmin)?;
    out.write_str(text)?;
    write_node(out, r, rmin)
}

/// Writes a call `name(a, b, ...)`; IF separates its condition with ':'.
fn write_call(out: &mut impl Write, func: Func, args: &[Node]) -> fmt::Result {
    out.write_str(&func.name().to_ascii_lowercase())?;
    out.write_char('(')?;
    for (i, arg) in args.iter().enumerate() {
        match i {
            0 => {}
            1 if func == Func::If => out.write_str(": ")?,
            _ => out.write_str(", ")?,
        }
        write_node(out, arg, 0)?;
    }
    out.write_char(')')
}

/// Writes `cubspl(x, z, table[, order])` or its AKISPL twin; order 0 is left out.
fn write_spline(
    out: &mut impl Write,
    kind: SplineKind,
    x: &Node,
    z: &Node,
    table: &str,
    order: u8,
) -> fmt::Result {
    out.write_str(match kind {
        SplineKind::Cubic => "cubspl(",
        SplineKind::Akima => "akispl(",
    })?;
    write_node(out, x, 0)?;
    out.write_str(", ")?;
    write_node(out, z, 0)?;
    write!(out, ", {table}")?;
    if order != 0 {
        write!(out, ", {order}")?;
    }
    out.write_char(')')
}

/// The operands of the left-to-right run of level `level` (sums or products) that ends
/// at `node`, as printed without parentheses.
fn run_length(node: &Node, level: u8) -> usize {
    let mut n = 1;
    let mut at = node;
    while precedence(at) == level {
        match &at.kind {
            Kind::Binary(_, l, _) => {
                n += 1;
                at = l;
            }
            _ => break,
        }
    }
    n
}

/// `node` as text, in parentheses when its precedence is below `min`.
pub(crate) fn node_text(node: &Node, min: u8) -> String {
    let mut s = String::new();
    let _ = write_node(&mut s, node, min);
    s
}

/// Precedence a factor of a product needs (for lint suggestions such as `145d*time`).
pub(crate) const FACTOR: u8 = MUL;
