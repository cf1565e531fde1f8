//! Spans, parse errors, evaluation errors and their caret rendering.

use std::fmt;
use std::ops::Range;

/// A byte range `start..end` into the source text of an expression.
///
/// Derived expressions (see [`Expr::derivative`](super::Expr::derivative)) keep the
/// spans of the source nodes they come from, so an error in a derivative still points
/// at the call that caused it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Span {
    /// First byte of the span.
    pub start: usize,
    /// One past the last byte of the span.
    pub end: usize,
}

impl Span {
    /// The span `start..end`.
    pub fn new(start: usize, end: usize) -> Self {
        Self { start, end }
    }

    /// The smallest span covering both `self` and `other`.
    pub fn to(self, other: Span) -> Span {
        Span::new(self.start.min(other.start), self.end.max(other.end))
    }

    /// The span as a standard range.
    pub fn range(self) -> Range<usize> {
        self.start..self.end
    }
}

impl From<Span> for Range<usize> {
    fn from(span: Span) -> Self {
        span.range()
    }
}

impl fmt::Display for Span {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}..{}", self.start, self.end)
    }
}

/// Why an expression could not be parsed. Every variant carries the span it refers to;
/// [`ParseError::render`] shows it under the source with carets.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParseError {
    /// A character that starts no token.
    #[error("unexpected character '{ch}'")]
    UnexpectedChar {
        /// The character.
        ch: char,
        /// Where it is.
        span: Span,
    },
    /// A malformed number, such as `1e+` (an exponent without digits).
    #[error("invalid number {}", short_name(text))]
    InvalidNumber {
        /// The text of the number.
        text: String,
        /// Where it is.
        span: Span,
    },
    /// A number too large for a 64-bit float.
    #[error("number {} is out of range", short_name(text))]
    NumberOutOfRange {
        /// The text of the number.
        text: String,
        /// Where it is.
        span: Span,
    },
    /// A token that cannot stand where it is.
    #[error("expected {expected}, found {found}")]
    UnexpectedToken {
        /// What the parser was looking for.
        expected: String,
        /// What it found.
        found: String,
        /// Where it is.
        span: Span,
    },
    /// A call of a function the language does not have.
    #[error("unknown function {}{}", short_name(name), suggest(suggestion))]
    UnknownFunction {
        /// The name as written.
        name: String,
        /// The nearest known function name, if one is close.
        suggestion: Option<String>,
        /// The name's span.
        span: Span,
    },
    /// A name that is neither TIME nor a constant.
    #[error("unknown name {}{}", short_name(name), suggest(suggestion))]
    UnknownName {
        /// The name as written.
        name: String,
        /// The nearest known name, if one is close.
        suggestion: Option<String>,
        /// The name's span.
        span: Span,
    },
    /// A function called with the wrong number of arguments.
    #[error("{function} expects {expected}, found {found}")]
    WrongArgCount {
        /// The function, upper case.
        function: String,
        /// The expected count in words, e.g. "5 arguments" or "3 to 33 arguments".
        expected: String,
        /// How many were given.
        found: usize,
        /// The span of the whole call.
        span: Span,
    },
    /// A variable or constant written as a call, such as `TIME(1)`.
    #[error("{} is not a function", short_name(name))]
    NotAFunction {
        /// The name as written.
        name: String,
        /// The name's span.
        span: Span,
    },
    /// A function name used without an argument list, such as `SIN + 1`.
    #[error(
        "{} is a function: it needs its arguments in parentheses",
        short_name(name)
    )]
    MissingArguments {
        /// The name as written.
        name: String,
        /// The name's span.
        span: Span,
    },
    /// A bad argument of CUBSPL or AKISPL (table name or derivative order).
    #[error("{message}")]
    InvalidSplineArgument {
        /// What is wrong.
        message: String,
        /// The argument's span.
        span: Span,
    },
    /// More tokens than [`MAX_EXPRESSION_NODES`](crate::limits::MAX_EXPRESSION_NODES).
    #[error(
        "expression of {tokens} tokens is longer than the limit of {limit} (see the README's Limits section)"
    )]
    TooLong {
        /// Tokens in the expression.
        tokens: usize,
        /// The limit.
        limit: usize,
        /// The whole expression.
        span: Span,
    },
    /// Nesting deeper than [`MAX_DEPTH`](super::MAX_DEPTH) levels.
    #[error("expression nested more than {limit} levels deep")]
    TooDeep {
        /// The limit.
        limit: usize,
        /// Where the limit was passed.
        span: Span,
    },
}

/// A name (or number) as an error message quotes it: those longer than 40 characters are cut, with
/// their length, so that a message stays one readable line.
pub(crate) fn short_name(name: &str) -> String {
    let n = name.chars().count();
    if n > 40 {
        let head: String = name.chars().take(40).collect();
        format!("{head}... ({n} characters)")
    } else {
        name.to_string()
    }
}

fn suggest(suggestion: &Option<String>) -> String {
    match suggestion {
        Some(s) => format!(": did you mean {s}?"),
        None => String::new(),
    }
}

impl ParseError {
    /// The span the error refers to.
    pub fn span(&self) -> Span {
        match self {
            ParseError::UnexpectedChar { span, .. }
            | ParseError::InvalidNumber { span, .. }
            | ParseError::NumberOutOfRange { span, .. }
            | ParseError::UnexpectedToken { span, .. }
            | ParseError::UnknownFunction { span, .. }
            | ParseError::UnknownName { span, .. }
            | ParseError::WrongArgCount { span, .. }
            | ParseError::NotAFunction { span, .. }
            | ParseError::MissingArguments { span, .. }
            | ParseError::InvalidSplineArgument { span, .. }
            | ParseError::TooLong { span, .. }
            | ParseError::TooDeep { span, .. } => *span,
        }
    }

    /// The message, then the source line with carets under the offending columns.
    pub fn render(&self, source: &str) -> String {
        render_at(&self.to_string(), source, self.span())
    }
}

/// A domain error found while evaluating a function or operator.
#[derive(Debug, Clone, Copy, PartialEq, thiserror::Error)]
pub enum DomainError {
    /// SQRT of a negative number.
    #[error("SQRT of a negative number ({0})")]
    SqrtOfNegative(f64),
    /// LOG or LOG10 of zero or a negative number.
    #[error("{function} of a non-positive number ({arg})")]
    LogOfNonPositive {
        /// LOG or LOG10.
        function: &'static str,
        /// The argument.
        arg: f64,
    },
    /// ASIN or ACOS of a number outside [-1, 1].
    #[error("{function} of a number outside [-1, 1] ({arg})")]
    OutOfUnitRange {
        /// ASIN or ACOS.
        function: &'static str,
        /// The argument.
        arg: f64,
    },
    /// STEP, STEP5 or HAVSIN with `x0 >= x1`.
    #[error("{function} needs x0 < x1, got x0 = {x0}, x1 = {x1}")]
    EmptyStep {
        /// STEP, STEP5 or HAVSIN.
        function: &'static str,
        /// Start of the step.
        x0: f64,
        /// End of the step.
        x1: f64,
    },
    /// Division by zero.
    #[error("division by zero")]
    DivisionByZero,
    /// MOD with a zero divisor.
    #[error("MOD by zero")]
    ModByZero,
    /// ATAN2(0, 0).
    #[error("ATAN2(0, 0) is undefined")]
    Atan2AtOrigin,
    /// Zero raised to a negative power.
    #[error("0 raised to a negative power ({0})")]
    ZeroToNegativePower(f64),
    /// A negative number raised to a non-integer power.
    #[error("negative number {base} raised to a non-integer power {exponent}")]
    NegativeToFractionalPower {
        /// The base.
        base: f64,
        /// The exponent.
        exponent: f64,
    },
}

/// The error enum of the expression module: a parse error, a domain error during
/// evaluation, or a spline table problem. Each carries a span where one applies.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ExprError {
    /// The text did not parse.
    #[error(transparent)]
    Parse(#[from] ParseError),
    /// A function or operator was evaluated outside its domain.
    #[error("{error}")]
    Domain {
        /// What went wrong.
        error: DomainError,
        /// The span of the offending call or operator.
        span: Span,
    },
    /// CUBSPL or AKISPL names a table that the caller did not supply.
    #[error("unknown spline table {}", short_name(name))]
    UnknownTable {
        /// The table name as written.
        name: String,
        /// The span of the spline call.
        span: Span,
    },
    /// The points given for a spline table are unusable.
    #[error("invalid spline table: {reason}")]
    InvalidTable {
        /// Why.
        reason: String,
    },
    /// The expression (with its derivatives) has more nodes than
    /// [`MAX_EXPRESSION_NODES`](crate::limits::MAX_EXPRESSION_NODES).
    #[error(
        "the expression's derivatives would need more than {limit} nodes (the limit on expression size; see the README's Limits section)"
    )]
    TooLarge {
        /// The limit.
        limit: usize,
        /// The whole expression.
        span: Span,
    },
    /// A value that is not a finite number (an overflow such as `10**400`).
    #[error("`{expression}` is {value}: the value is beyond the floating-point range")]
    NotFinite {
        /// The value (infinite or NaN).
        value: f64,
        /// The sub-expression that first went non-finite, as text (at most 60 characters).
        expression: String,
        /// Its span.
        span: Span,
    },
}

impl ExprError {
    /// The span the error refers to, if it has one.
    pub fn span(&self) -> Option<Span> {
        match self {
            ExprError::Parse(e) => Some(e.span()),
            ExprError::Domain { span, .. }
            | ExprError::UnknownTable { span, .. }
            | ExprError::NotFinite { span, .. }
            | ExprError::TooLarge { span, .. } => Some(*span),
            ExprError::InvalidTable { .. } => None,
        }
    }

    /// The message, then (when the error has a span) the source line with carets.
    pub fn render(&self, source: &str) -> String {
        match self.span() {
            Some(span) => render_at(&self.to_string(), source, span),
            None => self.to_string(),
        }
    }
}

/// `message`, then the line of `source` holding `span`, then carets under the span.
///
/// Columns count characters, not bytes; tabs in the source are repeated in the caret
/// line so the carets line up in a terminal.
pub(crate) fn render_at(message: &str, source: &str, span: Span) -> String {
    let start = floor_char_boundary(source, span.start.min(source.len()));
    let end = floor_char_boundary(source, span.end.clamp(start, source.len()));
    let line_start = source[..start].rfind('\n').map_or(0, |i| i + 1);
    let line_end = source[start..]
        .find('\n')
        .map_or(source.len(), |i| start + i);
    let line: Vec<char> = source[line_start..line_end]
        .trim_end_matches('\r')
        .chars()
        .collect();
    let col = source[line_start..start].chars().count();
    let width = source[start..end.min(line_end).max(start)]
        .chars()
        .count()
        .max(1);
    // A long line is shown as a window around the span, marked with `...`.
    let (from, to) = if line.len() <= RENDER_WIDTH {
        (0, line.len())
    } else {
        let from = col
            .saturating_sub(RENDER_WIDTH / 4)
            .min(line.len() - RENDER_WIDTH);
        (from, from + RENDER_WIDTH)
    };
    let shown: String = line[from..to].iter().collect();
    let (head, tail) = (
        if from > 0 { "..." } else { "" },
        if to < line.len() { "..." } else { "" },
    );
    let pad: String = head
        .chars()
        .map(|_| ' ')
        .chain(
            line[from..col.clamp(from, to)]
                .iter()
                .map(|&c| if c == '\t' { '\t' } else { ' ' }),
        )
        .collect();
    let carets = width.min(to.saturating_sub(col).max(1));
    format!(
        "{message}\n  {head}{shown}{tail}\n  {pad}{}",
        "^".repeat(carets)
    )
}

/// Characters of a source line [`render_at`] shows in full; longer lines are windowed.
const RENDER_WIDTH: usize = 100;

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}
