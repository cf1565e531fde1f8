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
//! zero, ATAN2(0, 0), `0**negative` and `negative**non-integer`. A result that is not a
//! finite number (an overflow: `10**400`, EXP(1000)) is [`ExprError::NotFinite`],
//! naming the first sub-expression that overflowed; an overflow that the result does
//! not depend on (`1/EXP(1000)` is 0) is not an error. An unknown spline table is reported when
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
//! # Reports
//!
//! [`ExprReport::evaluate`] samples a drive and its derivatives on a time grid, with
//! the lint warnings: the JSON of `pickarm expr --json`.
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
mod samples;
mod simplify;
mod spline;

#[cfg(test)]
mod tests;

use std::fmt;

pub use self::error::{DomainError, ExprError, ParseError, Span};
pub use self::eval::{CompiledExpr, EvalContext};
pub use self::lint::{LintMode, Warning, bare_angle_hint};
pub use self::samples::{TimeGridError, TooManySamples, check_sample_count, grid_times};
pub use self::spline::{SplineTable, SplineTables};

/// Deepest nesting the parser accepts: [`crate::limits::MAX_EXPRESSION_DEPTH`].
pub use crate::limits::MAX_EXPRESSION_DEPTH as MAX_DEPTH;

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

    /// [`Expr::derivative`] when it has at most
    /// [`MAX_EXPRESSION_NODES`](crate::limits::MAX_EXPRESSION_NODES) nodes, else
    /// [`ExprError::TooLarge`] (derivatives of long, deeply nested expressions grow with
    /// size times depth).
    pub fn try_derivative(&self) -> Result<Expr, ExprError> {
        let limit = crate::limits::MAX_EXPRESSION_NODES;
        derivative::derivative_within(&self.root, limit)
            .map(|root| Expr { root })
            .ok_or(ExprError::TooLarge {
                limit,
                span: self.root.span,
            })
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
    ///
    /// An expression whose derivatives would need more than
    /// [`MAX_EXPRESSION_NODES`](crate::limits::MAX_EXPRESSION_NODES) nodes is
    /// [`ExprError::TooLarge`].
    pub fn new(expr: &Expr, tables: &SplineTables) -> Result<DriveFunction, ExprError> {
        let d1 = expr.try_derivative()?;
        let d2 = d1.try_derivative()?;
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

/// One sample of [`ExprReport`]: the value and its exact first and second time
/// derivatives (raw values: rad for angles, per s, per s^2).
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct ExprSample {
    /// Time (s).
    pub time: f64,
    /// The value.
    pub value: f64,
    /// First time derivative.
    pub d1: f64,
    /// Second time derivative.
    pub d2: f64,
}

/// A lint [`Warning`] in report form: the message and its byte range in the source.
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct WarningReport {
    /// What looks wrong, with a suggested fix.
    pub message: String,
    /// First byte of the span.
    pub start: usize,
    /// One past its last byte.
    pub end: usize,
}

impl From<&Warning> for WarningReport {
    fn from(w: &Warning) -> Self {
        Self {
            message: w.message.clone(),
            start: w.span.start,
            end: w.span.end,
        }
    }
}

/// Which of a drive's three functions failed in [`ExprReport::evaluate`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SampleStage {
    /// The value.
    Value,
    /// The first time derivative.
    FirstDerivative,
    /// The second time derivative.
    SecondDerivative,
}

impl SampleStage {
    /// `value`, `first derivative`, `second derivative`.
    pub fn name(self) -> &'static str {
        match self {
            Self::Value => "value",
            Self::FirstDerivative => "first derivative",
            Self::SecondDerivative => "second derivative",
        }
    }
}

/// A sample that failed: when, which function, and the evaluation error.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("at time {time} s, the {}: {error}", stage.name())]
pub struct SampleError {
    /// The time (s).
    pub time: f64,
    /// Value, first or second derivative.
    pub stage: SampleStage,
    /// The evaluation error (its span points into the source).
    pub error: ExprError,
}

impl SampleError {
    /// The message with the error rendered under `source` with carets.
    pub fn render(&self, source: &str) -> String {
        format!(
            "at time {} s, the {}: {}",
            self.time,
            self.stage.name(),
            self.error.render(source)
        )
    }
}

/// An expression sampled on a time grid with its lint warnings: what `pickarm expr
/// --json` prints.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct ExprReport {
    /// The source text.
    pub expression: String,
    /// One sample per time, in order.
    pub samples: Vec<ExprSample>,
    /// Lint warnings, by position (byte offsets into `expression`).
    pub warnings: Vec<WarningReport>,
}

impl ExprReport {
    /// Samples `drive` (compiled from `expr`, parsed from `source`) at every time of
    /// `times` and lints `expr` in `mode`. Each of value, first and second derivative
    /// can fail on its own (SQRT(TIME) at 0 has a value but no finite derivative): the
    /// error says which, and when.
    pub fn evaluate(
        source: &str,
        expr: &Expr,
        drive: &DriveFunction,
        times: &[f64],
        mode: LintMode,
    ) -> Result<Self, SampleError> {
        let mut samples = Vec::with_capacity(times.len());
        for &time in times {
            let at = |stage: SampleStage, f: &CompiledExpr| {
                f.eval(time)
                    .map_err(|error| SampleError { time, stage, error })
            };
            samples.push(ExprSample {
                time,
                value: at(SampleStage::Value, drive.value())?,
                d1: at(SampleStage::FirstDerivative, drive.d1())?,
                d2: at(SampleStage::SecondDerivative, drive.d2())?,
            });
        }
        Ok(Self {
            expression: source.to_string(),
            samples,
            warnings: expr.lint(mode).iter().map(WarningReport::from).collect(),
        })
    }
}

#[cfg(test)]
mod report_tests {
    use super::*;
    use std::f64::consts::PI;

    fn report(src: &str, times: &[f64], mode: LintMode) -> Result<ExprReport, SampleError> {
        let expr = Expr::parse(src).unwrap();
        let drive = DriveFunction::new(&expr, SplineTables::empty()).unwrap();
        ExprReport::evaluate(src, &expr, &drive, times, mode)
    }

    #[test]
    fn expr_report_samples_the_paper_drive_by_hand() {
        // f = pi sin(w t - pi/2) + pi with w = 75 deg/s; at t = 1.2 s the sine's argument
        // is 0: f = pi, f' = pi w, f'' = 0; at t = 0: f = 0, f' = 0, f'' = pi w^2.
        let src = "180d*sin(75d*time - 90d) + 180d";
        let w = 75f64.to_radians();
        let r = report(src, &[0.0, 1.2], LintMode::Revolute).unwrap();
        assert_eq!(r.expression, src);
        let (s0, s1) = (r.samples[0], r.samples[1]);
        assert_eq!(s0.time, 0.0);
        assert!(s0.value.abs() < 1e-12 && s0.d1.abs() < 1e-12);
        assert!((s0.d2 - PI * w * w).abs() < 1e-12);
        assert!((s1.value - PI).abs() < 1e-12 && (s1.d1 - PI * w).abs() < 1e-12);
        assert!(s1.d2.abs() < 1e-12);
        assert!(r.warnings.is_empty());
        // The printed drive's bare 180: one warning over those three bytes.
        let r = report("180*sin(75d*time - 90d) + 180d", &[0.0], LintMode::Revolute).unwrap();
        assert_eq!(
            (r.warnings.len(), r.warnings[0].start, r.warnings[0].end),
            (1, 0, 3)
        );
        assert!(r.warnings[0].message.contains("did you mean 180d?"));
        let v = serde_json::to_value(&r).unwrap();
        assert_eq!(v["warnings"][0]["end"], 3);
        assert_eq!(v["samples"][0]["time"], 0.0);
    }

    #[test]
    fn expr_report_says_which_derivative_failed() {
        let e = report("sqrt(time)", &[1.0, 0.0], LintMode::None).unwrap_err();
        assert_eq!((e.time, e.stage), (0.0, SampleStage::FirstDerivative));
        assert!(
            e.render("sqrt(time)")
                .starts_with("at time 0 s, the first derivative: division by zero"),
            "{}",
            e.render("sqrt(time)")
        );
    }
}
