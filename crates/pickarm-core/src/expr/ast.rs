//! The syntax tree of an expression and the table of known functions.

use super::error::Span;

/// Binary operators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
    Pow,
}

/// Named constants.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Constant {
    Pi,
    Dtor,
    Rtod,
}

impl Constant {
    pub(crate) fn value(self) -> f64 {
        match self {
            Constant::Pi => std::f64::consts::PI,
            Constant::Dtor => std::f64::consts::PI / 180.0,
            Constant::Rtod => 180.0 / std::f64::consts::PI,
        }
    }

    pub(crate) fn name(self) -> &'static str {
        match self {
            Constant::Pi => "pi",
            Constant::Dtor => "dtor",
            Constant::Rtod => "rtod",
        }
    }
}

/// Which interpolation a spline call uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum SplineKind {
    /// CUBSPL: natural cubic spline.
    Cubic,
    /// AKISPL: Akima spline.
    Akima,
}

/// Every function of the language except the splines (which have their own node).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Func {
    Abs,
    Acos,
    Aint,
    Anint,
    Asin,
    Atan,
    Atan2,
    Cos,
    Cosh,
    Dim,
    Exp,
    Log,
    Log10,
    Max,
    Min,
    Mod,
    Sign,
    Sin,
    Sinh,
    Sqrt,
    Tan,
    Tanh,
    Step,
    Step5,
    Havsin,
    Shf,
    Poly,
    Cheby,
    Forcos,
    Forsin,
    If,
}

/// A function's name and argument count range.
pub(crate) struct FuncInfo {
    pub name: &'static str,
    pub min_args: usize,
    pub max_args: usize,
}

/// Most coefficients POLY, CHEBY, FORCOS and FORSIN take (a0 to a30, as in ADAMS).
pub(crate) use crate::limits::MAX_COEFFICIENTS;

impl Func {
    pub(crate) const ALL: [Func; 31] = [
        Func::Abs,
        Func::Acos,
        Func::Aint,
        Func::Anint,
        Func::Asin,
        Func::Atan,
        Func::Atan2,
        Func::Cos,
        Func::Cosh,
        Func::Dim,
        Func::Exp,
        Func::Log,
        Func::Log10,
        Func::Max,
        Func::Min,
        Func::Mod,
        Func::Sign,
        Func::Sin,
        Func::Sinh,
        Func::Sqrt,
        Func::Tan,
        Func::Tanh,
        Func::Step,
        Func::Step5,
        Func::Havsin,
        Func::Shf,
        Func::Poly,
        Func::Cheby,
        Func::Forcos,
        Func::Forsin,
        Func::If,
    ];

    pub(crate) fn info(self) -> FuncInfo {
        let (name, min_args, max_args) = match self {
            Func::Abs => ("ABS", 1, 1),
            Func::Acos => ("ACOS", 1, 1),
            Func::Aint => ("AINT", 1, 1),
            Func::Anint => ("ANINT", 1, 1),
            Func::Asin => ("ASIN", 1, 1),
            Func::Atan => ("ATAN", 1, 1),
            Func::Atan2 => ("ATAN2", 2, 2),
            Func::Cos => ("COS", 1, 1),
            Func::Cosh => ("COSH", 1, 1),
            Func::Dim => ("DIM", 2, 2),
            Func::Exp => ("EXP", 1, 1),
            Func::Log => ("LOG", 1, 1),
            Func::Log10 => ("LOG10", 1, 1),
            Func::Max => ("MAX", 2, 2),
            Func::Min => ("MIN", 2, 2),
            Func::Mod => ("MOD", 2, 2),
            Func::Sign => ("SIGN", 2, 2),
            Func::Sin => ("SIN", 1, 1),
            Func::Sinh => ("SINH", 1, 1),
            Func::Sqrt => ("SQRT", 1, 1),
            Func::Tan => ("TAN", 1, 1),
            Func::Tanh => ("TANH", 1, 1),
            Func::Step => ("STEP", 5, 5),
            Func::Step5 => ("STEP5", 5, 5),
            Func::Havsin => ("HAVSIN", 5, 5),
            Func::Shf => ("SHF", 6, 6),
            Func::Poly => ("POLY", 3, 2 + MAX_COEFFICIENTS),
            Func::Cheby => ("CHEBY", 3, 2 + MAX_COEFFICIENTS),
            Func::Forcos => ("FORCOS", 4, 3 + MAX_COEFFICIENTS),
            Func::Forsin => ("FORSIN", 4, 3 + MAX_COEFFICIENTS),
            Func::If => ("IF", 4, 4),
        };
        FuncInfo {
            name,
            min_args,
            max_args,
        }
    }

    pub(crate) fn name(self) -> &'static str {
        self.info().name
    }

    /// The function with this (upper-case) name.
    pub(crate) fn from_name(upper: &str) -> Option<Func> {
        Func::ALL.into_iter().find(|f| f.name() == upper)
    }
}

/// One node of the syntax tree, with the span of the source text it was parsed from.
#[derive(Debug, Clone)]
pub(crate) struct Node {
    pub kind: Kind,
    pub span: Span,
}

/// What a node is.
#[derive(Debug, Clone)]
pub(crate) enum Kind {
    /// A number: `lit` as written, in degrees when `deg` (`90d`), else as is.
    Num { lit: f64, deg: bool },
    /// The variable TIME.
    Time,
    /// PI, DTOR or RTOD.
    Const(Constant),
    /// Unary minus.
    Neg(Box<Node>),
    /// A binary operation.
    Binary(BinOp, Box<Node>, Box<Node>),
    /// A function call; IF keeps its four arguments in order.
    Call(Func, Vec<Node>),
    /// CUBSPL / AKISPL: `(x, z, table, order)`; `order` is the derivative order 0..=3.
    Spline {
        kind: SplineKind,
        x: Box<Node>,
        z: Box<Node>,
        table: String,
        order: u8,
    },
}

impl Node {
    pub(crate) fn new(kind: Kind, span: Span) -> Node {
        Node { kind, span }
    }

    /// A plain (radian) number.
    pub(crate) fn num(value: f64, span: Span) -> Node {
        Node::new(
            Kind::Num {
                lit: value,
                deg: false,
            },
            span,
        )
    }

    /// The value of a number node (degrees converted to radians).
    pub(crate) fn num_value(&self) -> Option<f64> {
        match self.kind {
            Kind::Num { lit, deg } => Some(if deg { lit.to_radians() } else { lit }),
            _ => None,
        }
    }

    /// Structural equality: same tree, same numbers (bit for bit), spans ignored.
    pub(crate) fn same(&self, other: &Node) -> bool {
        match (&self.kind, &other.kind) {
            (Kind::Num { lit: a, deg: da }, Kind::Num { lit: b, deg: db }) => {
                a.to_bits() == b.to_bits() && da == db
            }
            (Kind::Time, Kind::Time) => true,
            (Kind::Const(a), Kind::Const(b)) => a == b,
            (Kind::Neg(a), Kind::Neg(b)) => a.same(b),
            (Kind::Binary(oa, la, ra), Kind::Binary(ob, lb, rb)) => {
                oa == ob && la.same(lb) && ra.same(rb)
            }
            (Kind::Call(fa, aa), Kind::Call(fb, ab)) => {
                fa == fb && aa.len() == ab.len() && aa.iter().zip(ab).all(|(x, y)| x.same(y))
            }
            (
                Kind::Spline {
                    kind: ka,
                    x: xa,
                    z: za,
                    table: ta,
                    order: oa,
                },
                Kind::Spline {
                    kind: kb,
                    x: xb,
                    z: zb,
                    table: tb,
                    order: ob,
                },
            ) => ka == kb && oa == ob && ta == tb && xa.same(xb) && za.same(zb),
            _ => false,
        }
    }

    /// True when TIME occurs in the tree.
    pub(crate) fn has_time(&self) -> bool {
        match &self.kind {
            Kind::Time => true,
            Kind::Num { .. } | Kind::Const(_) => false,
            Kind::Neg(a) => a.has_time(),
            Kind::Binary(_, a, b) => a.has_time() || b.has_time(),
            Kind::Call(_, args) => args.iter().any(Node::has_time),
            Kind::Spline { x, .. } => x.has_time(),
        }
    }

    /// The deepest node of the tree whose span is `span` (derivatives keep the spans of
    /// the source nodes they come from, so several may share one).
    pub(crate) fn find_span(&self, span: Span) -> Option<&Node> {
        let children: Vec<&Node> = match &self.kind {
            Kind::Num { .. } | Kind::Time | Kind::Const(_) => Vec::new(),
            Kind::Neg(a) => vec![a],
            Kind::Binary(_, a, b) => vec![a, b],
            Kind::Call(_, args) => args.iter().collect(),
            Kind::Spline { x, z, .. } => vec![x, z],
        };
        // Only subtrees whose span covers `span` can hold it.
        let inside = children
            .into_iter()
            .filter(|c| c.span.start <= span.start && span.end <= c.span.end)
            .find_map(|c| c.find_span(span));
        inside.or_else(|| (self.span == span).then_some(self))
    }

    /// Number of nodes in the tree.
    pub(crate) fn size(&self) -> usize {
        1 + match &self.kind {
            Kind::Num { .. } | Kind::Time | Kind::Const(_) => 0,
            Kind::Neg(a) => a.size(),
            Kind::Binary(_, a, b) => a.size() + b.size(),
            Kind::Call(_, args) => args.iter().map(Node::size).sum(),
            Kind::Spline { x, z, .. } => x.size() + z.size(),
        }
    }
}
