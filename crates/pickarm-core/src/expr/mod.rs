//! The ADAMS function-expression language used to drive joints.
//!
//! ```
//! use pickarm_core::expr::{DriveFunction, Expr, LintMode, SplineTables};
//!
//! let waist = Expr::parse("180d*sin(75d*time - 90d) + 180d")?;
//! assert!(waist.lint(LintMode::Revolute).is_empty());
//! let drive = DriveFunction::new(&waist, SplineTables::empty())?;
//! let s = drive.eval(2.4)?;
//! assert!((s.value - 2.0 * std::f64::consts::PI).abs() < 1e-12);
//! # Ok::<(), pickarm_core::expr::ExprError>(())
//! ```
//!
//! # Language
//!
//! * Names are case-insensitive. Numbers: `12`, `1.5`, `.5`, `1.5e-3`; a `D` or `d`
//!   right after a number means degrees (`90d`, `1.5D`), converted to radians. Bare
//!   numbers are taken as they are (radians where they are angles).
//! * `+ - * /` and `**`. `**` is right-associative and binds tighter than a unary minus
//!   on its left: `-2**2 = -4`, `2**3**2 = 512`. A unary minus binds tighter than `*`
//!   (`-a*b = (-a)*b`, the same value). Parentheses group.
//! * `TIME` (s); constants `PI`, `DTOR` (pi/180), `RTOD` (180/pi).
//! * ABS ACOS AINT ANINT ASIN ATAN ATAN2 COS COSH DIM EXP LOG LOG10 MAX MIN MOD SIGN SIN
//!   SINH SQRT TAN TANH, with Fortran 77 meanings: AINT truncates toward zero, ANINT
//!   rounds half away from zero, MOD(a, p) = a - AINT(a/p)*p (sign of a),
//!   SIGN(a, b) = |a| if b >= 0 else -|a|, DIM(a, b) = max(a - b, 0).
//! * STEP(x, x0, h0, x1, h1): h0 for x <= x0, h1 for x >= x1, `h0 + (h1-h0)*D^2*(3-2D)`
//!   between, `D = (x-x0)/(x1-x0)`. STEP5: `h0 + (h1-h0)*D^3*(10-15D+6D^2)`. HAVSIN:
//!   `(h0+h1)/2 + (h1-h0)/2*sin(pi*D - pi/2)`. SHF(x, x0, a, w, phi, b) =
//!   `a*sin(w*(x-x0) - phi) + b`. POLY(x, x0, a0, ..., a30) = `sum aj*(x-x0)^j`.
//!   CHEBY(x, x0, a0, ..., a30) = `sum aj*Tj(x-x0)`. FORCOS(x, x0, w, a0, ..., a30) =
//!   `a0 + sum aj*cos(j*w*(x-x0))` (a0 not halved); FORSIN likewise with sin.
//!   IF(e1: e2, e3, e4) = e2 if e1 < 0, e3 if e1 = 0, e4 otherwise; only the branch
//!   taken is evaluated.
//! * CUBSPL(x, z, table [, order]) and AKISPL(x, z, table [, order]): natural cubic and
//!   Akima interpolation of a named [`SplineTable`] supplied by the caller in
//!   [`SplineTables`]; `z` is ignored (ADAMS uses it for surfaces); `order` 0 to 3 gives
//!   the value or a derivative with respect to `x`.
//!
//! # Evaluation and domain errors
//!
//! [`Expr::compile`] turns an expression into a [`CompiledExpr`], a flat stack-machine
//! program with constants folded and spline tables resolved, evaluated with no
//! allocation. Evaluation fails with [`ExprError::Domain`], carrying the span of the
//! offending call or operator, on: SQRT of a negative, LOG/LOG10 of a non-positive,
//! ASIN/ACOS outside [-1, 1], STEP/STEP5/HAVSIN with x0 >= x1, division by zero, MOD by
//! zero, ATAN2(0, 0), `0**negative` and `negative**non-integer`. Other overflow follows
//! IEEE arithmetic (EXP(1000) is infinite). An unknown spline table is reported when
//! compiling ([`ExprError::UnknownTable`]).
//!
//! # Derivatives
//!
//! [`Expr::derivative`] is the exact symbolic derivative with respect to TIME, itself an
//! expression of the language (printable, compilable), simplified so that the
//! derivative of `a*sin(w*time - p) + b` is `(a*w)*cos(w*time - p)`.
//! [`DriveFunction`] bundles the compiled value, first and second derivative.
//!
//! **Kinks.** Where a function is not differentiable, the derivative is that of the
//! branch the value itself uses at that point (one-sided):
//!
//! | function | value branch at the kink | derivative there |
//! |---|---|---|
//! | STEP, STEP5, HAVSIN | h0 at x = x0, h1 at x = x1 | of the constant ends (0 for constant h) |
//! | IF(e1: ...) | e3 at e1 = 0 | derivative of e3 |
//! | ABS(u) | u at u = 0 | u' (right-hand) |
//! | MAX(a, b), MIN(a, b) | a at a = b | a' |
//! | DIM(a, b) | 0 at a = b | 0 |
//! | SIGN(a, b) | +\|a\| at b = 0; \|a\| = a at a = 0 | as the value's branch |
//! | AINT, ANINT, MOD | piecewise | 0 for AINT/ANINT; MOD(a, p)' = a' - AINT(a/p)*p' |
//! | CUBSPL, AKISPL | piece right of a knot | that piece's derivative |
//!
//! The derivative of a term that is constant in time is 0 even where that term would
//! fail to evaluate; the value expression still reports such errors.
//!
//! # Unit lint
//!
//! [`Expr::lint`] warns (it never fails) about likely unit mistakes, each with a span:
//! in [`LintMode::Revolute`] a bare number above 2 pi used as an angle (a term of the
//! drive, or the amplitude of SIN/COS: `180*sin(...)` gives "amplitude of 180 rad
//! (10313 deg): did you mean 180d?"); in both revolute and translational mode TIME
//! added to or subtracted from an angle (`145d - time`: "seconds added to an angle: did
//! you mean 145d*time?") and SIN/COS/TAN of a bare TIME.
//!
//! # Printing
//!
//! [`Expr`]'s `Display` writes canonical lower-case text (`180d*sin(75d*time - 90d) +
//! 180d`) that parses back to a structurally equal expression ([`PartialEq`] on `Expr`
//! compares trees, ignoring spans). Derivatives print the same way, but one nested
//! deeper than [`MAX_DEPTH`] is refused by the parser when read back.

mod ast;
mod derivative;
mod error;
mod eval;
mod functions;
mod lexer;
mod lint;
mod parser;
mod print;
mod simplify;
mod spline;

#[cfg(test)]
mod tests;

use std::fmt;

pub use self::error::{DomainError, ExprError, ParseError, Span};
pub use self::eval::{CompiledExpr, EvalContext};
pub use self::lint::{LintMode, Warning};
pub use self::spline::{SplineTable, SplineTables};

/// Deepest nesting the parser accepts (parentheses, calls, operator chains). Keeps
/// every recursive pass over a tree, and over its derivatives, within a small stack.
pub const MAX_DEPTH: usize = 128;

/// A parsed expression. Immutable; cheap to clone for small expressions.
#[derive(Debug, Clone)]
pub struct Expr {
    root: ast::Node,
}

impl Expr {
    /// Parses ADAMS expression text.
    pub fn parse(source: &str) -> Result<Expr, ParseError> {
        parser::parse(source).map(|root| Expr { root })
    }

    /// Compiles for repeated evaluation, resolving spline tables in `tables`.
    pub fn compile(&self, tables: &SplineTables) -> Result<CompiledExpr, ExprError> {
        eval::compile(&self.root, tables)
    }

    /// Evaluates once (compiles, then runs: for repeated evaluation use
    /// [`Expr::compile`]).
    pub fn eval(&self, ctx: &EvalContext<'_>) -> Result<f64, ExprError> {
        self.compile(ctx.tables)?.eval(ctx.time)
    }

    /// The exact derivative with respect to TIME, simplified. See the module docs for
    /// the convention at kinks.
    pub fn derivative(&self) -> Expr {
        Expr {
            root: derivative::derivative(&self.root),
        }
    }

    /// Unit lint warnings, sorted by position.
    pub fn lint(&self, mode: LintMode) -> Vec<Warning> {
        lint::lint(&self.root, mode)
    }

    /// The span of the whole expression in its source.
    pub fn span(&self) -> Span {
        self.root.span
    }

    /// Number of nodes in the tree.
    pub fn size(&self) -> usize {
        self.root.size()
    }

    /// True when the expression does not depend on TIME.
    pub fn is_constant(&self) -> bool {
        !self.root.has_time()
    }
}

/// Structural equality: same tree and numbers, spans ignored.
impl PartialEq for Expr {
    fn eq(&self, other: &Expr) -> bool {
        self.root.same(&other.root)
    }
}

impl fmt::Display for Expr {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        print::write_node(f, &self.root, 0)
    }
}

impl std::str::FromStr for Expr {
    type Err = ParseError;

    fn from_str(s: &str) -> Result<Expr, ParseError> {
        Expr::parse(s)
    }
}

/// A drive function compiled together with its first and second time derivatives, for
/// the position, velocity and acceleration stages of a kinematic solve.
#[derive(Debug, Clone)]
pub struct DriveFunction {
    value: CompiledExpr,
    d1: CompiledExpr,
    d2: CompiledExpr,
}

/// Value and time derivatives of a drive at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveSample {
    /// The value (rad for a revolute drive, m for a translational one).
    pub value: f64,
    /// First time derivative (per s).
    pub d1: f64,
    /// Second time derivative (per s^2).
    pub d2: f64,
}

impl DriveFunction {
    /// Differentiates `expr` twice and compiles all three against `tables`.
    pub fn new(expr: &Expr, tables: &SplineTables) -> Result<DriveFunction, ExprError> {
        let d1 = expr.derivative();
        let d2 = d1.derivative();
        Ok(DriveFunction {
            value: expr.compile(tables)?,
            d1: d1.compile(tables)?,
            d2: d2.compile(tables)?,
        })
    }

    /// Value, first and second derivative at `time` (the value is evaluated first, so
    /// its domain errors come first).
    pub fn eval(&self, time: f64) -> Result<DriveSample, ExprError> {
        Ok(DriveSample {
            value: self.value.eval(time)?,
            d1: self.d1.eval(time)?,
            d2: self.d2.eval(time)?,
        })
    }

    /// The compiled value.
    pub fn value(&self) -> &CompiledExpr {
        &self.value
    }

    /// The compiled first time derivative.
    pub fn d1(&self) -> &CompiledExpr {
        &self.d1
    }

    /// The compiled second time derivative.
    pub fn d2(&self) -> &CompiledExpr {
        &self.d2
    }
}
