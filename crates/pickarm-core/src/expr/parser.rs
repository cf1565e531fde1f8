//! A hand-written precedence-climbing parser.
//!
//! Grammar, loosest first:
//!
//! ```text
//! expr    := term (('+' | '-') term)*
//! term    := unary (('*' | '/') unary)*
//! unary   := ('-' | '+') unary | power
//! power   := primary ('**' unary)?          right-associative, exponent may be signed
//! primary := number | name | name '(' args ')' | '(' expr ')'
//! ```
//!
//! so `-2**2 = -(2**2)`, `2**3**2 = 2**(3**2)` and `-a*b = (-a)*b`. A minus directly in
//! front of a number folds into the number (`-45` is one literal).

use super::MAX_DEPTH;
use super::ast::{Constant, Func, Kind, Node, SplineKind};
use super::error::{ParseError, Span};
use super::lexer::{Tok, Token, tokenize};

/// Names that are not functions.
const NAMES: [&str; 4] = ["TIME", "PI", "DTOR", "RTOD"];
/// Longest run of a sum or product joined left to right; longer chains are balanced.
pub(crate) const CHAIN_RUN: usize = 16;
/// Spline functions (parsed into their own node).
const SPLINES: [&str; 2] = ["CUBSPL", "AKISPL"];

/// Parses `src` into a tree.
pub(crate) fn parse(src: &str) -> Result<Node, ParseError> {
    let toks = tokenize(src)?;
    let limit = crate::limits::MAX_EXPRESSION_NODES;
    if toks.len() > limit {
        return Err(ParseError::TooLong {
            tokens: toks.len(),
            limit,
            span: Span::new(0, src.len()),
        });
    }
    let mut parser = Parser {
        toks,
        pos: 0,
        nest: 0,
    };
    let (node, _) = parser.expr()?;
    let next = parser.peek();
    if next.tok != Tok::Eof {
        return Err(unexpected("an operator or the end of the expression", next));
    }
    Ok(node)
}

type Parsed = Result<(Node, usize), ParseError>;

struct Parser<'a> {
    toks: Vec<Token<'a>>,
    pos: usize,
    /// Current recursion depth of the parser.
    nest: usize,
}

fn unexpected(expected: &str, found: Token<'_>) -> ParseError {
    ParseError::UnexpectedToken {
        expected: expected.to_string(),
        found: found.tok.describe(),
        span: found.span,
    }
}

fn check_depth(depth: usize, span: Span) -> Result<(), ParseError> {
    if depth > MAX_DEPTH {
        Err(ParseError::TooDeep {
            limit: MAX_DEPTH,
            span,
        })
    } else {
        Ok(())
    }
}

impl<'a> Parser<'a> {
    fn peek(&self) -> Token<'a> {
        self.toks[self.pos.min(self.toks.len() - 1)]
    }

    fn advance(&mut self) -> Token<'a> {
        let t = self.peek();
        if self.pos < self.toks.len() - 1 {
            self.pos += 1;
        }
        t
    }

    fn enter(&mut self, span: Span) -> Result<(), ParseError> {
        self.nest += 1;
        check_depth(self.nest, span)
    }

    fn binary(op: super::ast::BinOp, lhs: (Node, usize), rhs: (Node, usize)) -> Parsed {
        let span = lhs.0.span.to(rhs.0.span);
        let depth = 1 + lhs.1.max(rhs.1);
        check_depth(depth, span)?;
        let kind = Kind::Binary(op, Box::new(lhs.0), Box::new(rhs.0));
        Ok((Node::new(kind, span), depth))
    }

    fn expr(&mut self) -> Parsed {
        use super::ast::BinOp;
        let mut items = vec![(BinOp::Add, Some(self.term()?))];
        loop {
            let op = match self.peek().tok {
                Tok::Plus => BinOp::Add,
                Tok::Minus => BinOp::Sub,
                _ => return Self::chain(&mut items),
            };
            self.advance();
            items.push((op, Some(self.term()?)));
        }
    }

    fn term(&mut self) -> Parsed {
        use super::ast::BinOp;
        let mut items = vec![(BinOp::Mul, Some(self.unary()?))];
        loop {
            let op = match self.peek().tok {
                Tok::Star => BinOp::Mul,
                Tok::Slash => BinOp::Div,
                _ => return Self::chain(&mut items),
            };
            self.advance();
            items.push((op, Some(self.unary()?)));
        }
    }

    /// Joins a flat chain of sums or of products: up to [`CHAIN_RUN`] operands left to
    /// right as written (`a - b + c = (a - b) + c`), a longer chain as a balanced tree of
    /// such runs, so its depth grows with the logarithm of its length (a sum of 20,000
    /// terms is about 15 levels deep, not 20,000). `items[0].0` is ignored; each other
    /// operator applies to its operand. A group that starts with `-` (`/`) has the
    /// operators inside it inverted: `a - b + c - d = (a - b) - (c - d)`.
    fn chain(items: &mut [(super::ast::BinOp, Option<(Node, usize)>)]) -> Parsed {
        use super::ast::BinOp;
        let positive = |op: BinOp| matches!(op, BinOp::Add | BinOp::Mul);
        // The operator of item `i` relative to the first item of its group.
        let relative = |first: BinOp, op: BinOp| {
            if positive(first) == positive(op) {
                if matches!(op, BinOp::Add | BinOp::Sub) {
                    BinOp::Add
                } else {
                    BinOp::Mul
                }
            } else if matches!(op, BinOp::Add | BinOp::Sub) {
                BinOp::Sub
            } else {
                BinOp::Div
            }
        };
        let take = |item: &mut (BinOp, Option<(Node, usize)>)| {
            item.1.take().expect("each operand is joined once")
        };
        if items.len() <= CHAIN_RUN {
            let first = items[0].0;
            let mut lhs = take(&mut items[0]);
            for item in items[1..].iter_mut() {
                let op = relative(first, item.0);
                lhs = Self::binary(op, lhs, take(item))?;
            }
            return Ok(lhs);
        }
        let first = items[0].0;
        let mid = items.len() / 2;
        let op = relative(first, items[mid].0);
        let (left, right) = items.split_at_mut(mid);
        let lhs = Self::chain(left)?;
        let rhs = Self::chain(right)?;
        Self::binary(op, lhs, rhs)
    }

    fn unary(&mut self) -> Parsed {
        let t = self.peek();
        match t.tok {
            Tok::Minus | Tok::Plus => {
                self.enter(t.span)?;
                self.advance();
                let (operand, depth) = self.unary()?;
                self.nest -= 1;
                if t.tok == Tok::Plus {
                    return Ok((operand, depth));
                }
                let span = t.span.to(operand.span);
                match operand.kind {
                    Kind::Num { lit, deg } => {
                        Ok((Node::new(Kind::Num { lit: -lit, deg }, span), depth))
                    }
                    _ => {
                        check_depth(depth + 1, span)?;
                        Ok((Node::new(Kind::Neg(Box::new(operand)), span), depth + 1))
                    }
                }
            }
            _ => self.power(),
        }
    }

    fn power(&mut self) -> Parsed {
        let base = self.primary()?;
        if self.peek().tok != Tok::Pow {
            return Ok(base);
        }
        let t = self.advance();
        self.enter(t.span)?;
        let exponent = self.unary()?;
        self.nest -= 1;
        Self::binary(super::ast::BinOp::Pow, base, exponent)
    }

    fn primary(&mut self) -> Parsed {
        let t = self.advance();
        match t.tok {
            Tok::Num { lit, deg } => Ok((Node::new(Kind::Num { lit, deg }, t.span), 1)),
            Tok::LParen => {
                self.enter(t.span)?;
                let (mut inner, depth) = self.expr()?;
                self.nest -= 1;
                let close = self.advance();
                if close.tok != Tok::RParen {
                    return Err(unexpected("')'", close));
                }
                // The parentheses belong to the span (for carets and lint spans).
                inner.span = t.span.to(close.span);
                Ok((inner, depth))
            }
            Tok::Ident(name) => {
                if self.peek().tok == Tok::LParen {
                    self.call(name, t.span)
                } else {
                    self.name(name, t.span)
                }
            }
            _ => Err(unexpected("an expression", t)),
        }
    }

    fn name(&mut self, name: &str, span: Span) -> Parsed {
        let upper = name.to_ascii_uppercase();
        let kind = match upper.as_str() {
            "TIME" => Kind::Time,
            "PI" => Kind::Const(Constant::Pi),
            "DTOR" => Kind::Const(Constant::Dtor),
            "RTOD" => Kind::Const(Constant::Rtod),
            _ if Func::from_name(&upper).is_some() || SPLINES.contains(&upper.as_str()) => {
                return Err(ParseError::MissingArguments {
                    name: name.to_string(),
                    span,
                });
            }
            _ => {
                return Err(ParseError::UnknownName {
                    name: name.to_string(),
                    suggestion: nearest(&upper, NAMES.iter().copied()),
                    span,
                });
            }
        };
        Ok((Node::new(kind, span), 1))
    }

    fn call(&mut self, name: &str, name_span: Span) -> Parsed {
        let upper = name.to_ascii_uppercase();
        let open = self.advance();
        self.enter(open.span)?;
        let spline = match upper.as_str() {
            "CUBSPL" => Some(SplineKind::Cubic),
            "AKISPL" => Some(SplineKind::Akima),
            _ => None,
        };
        let result = if let Some(kind) = spline {
            self.spline(kind, &upper, name_span)
        } else if let Some(func) = Func::from_name(&upper) {
            self.function(func, name_span)
        } else if NAMES.contains(&upper.as_str()) {
            Err(ParseError::NotAFunction {
                name: name.to_string(),
                span: name_span,
            })
        } else {
            let known = Func::ALL.iter().map(|f| f.name()).chain(SPLINES);
            Err(ParseError::UnknownFunction {
                name: name.to_string(),
                suggestion: nearest(&upper, known),
                span: name_span,
            })
        };
        self.nest -= 1;
        result
    }

    /// Parses the arguments of a regular function after its '('.
    fn function(&mut self, func: Func, name_span: Span) -> Parsed {
        let mut args = Vec::new();
        let mut depth = 0;
        let close = if self.peek().tok == Tok::RParen {
            self.advance()
        } else {
            loop {
                let (arg, d) = self.expr()?;
                depth = depth.max(d);
                args.push(arg);
                let sep = self.advance();
                match sep.tok {
                    Tok::RParen => break sep,
                    Tok::Colon if func == Func::If && args.len() == 1 => {}
                    Tok::Comma if func != Func::If || args.len() > 1 => {}
                    _ if func == Func::If && args.len() == 1 => {
                        return Err(unexpected(
                            "':' after the condition of IF(e1: e2, e3, e4)",
                            sep,
                        ));
                    }
                    _ => return Err(unexpected("',' or ')'", sep)),
                }
            }
        };
        let span = name_span.to(close.span);
        let info = func.info();
        if args.len() < info.min_args || args.len() > info.max_args {
            return Err(ParseError::WrongArgCount {
                function: info.name.to_string(),
                expected: count_words(info.min_args, info.max_args),
                found: args.len(),
                span,
            });
        }
        check_depth(depth + 1, span)?;
        Ok((Node::new(Kind::Call(func, args), span), depth + 1))
    }

    /// Parses `(x, z, table [, order])` after the '(' of CUBSPL or AKISPL.
    fn spline(&mut self, kind: SplineKind, upper: &str, name_span: Span) -> Parsed {
        let (x, x_depth) = self.spline_input(upper, name_span, 0)?;
        let (z, z_depth) = self.spline_input(upper, name_span, 1)?;
        let depth = x_depth.max(z_depth);
        let table = self.spline_table(upper)?;
        let order = self.spline_order(upper, name_span)?;
        let span = name_span.to(self.toks[self.pos.saturating_sub(1)].span);
        check_depth(depth + 1, span)?;
        let node = Kind::Spline {
            kind,
            x: Box::new(x),
            z: Box::new(z),
            table,
            order,
        };
        Ok((Node::new(node, span), depth + 1))
    }

    /// Parses the spline's input expression after `before` others, with the ',' after it.
    fn spline_input(&mut self, upper: &str, name_span: Span, before: usize) -> Parsed {
        if self.peek().tok == Tok::RParen {
            return Err(spline_arity_error(
                upper,
                name_span,
                before,
                self.peek().span,
            ));
        }
        let parsed = self.expr()?;
        let sep = self.advance();
        match sep.tok {
            Tok::Comma => Ok(parsed),
            Tok::RParen => Err(spline_arity_error(upper, name_span, before + 1, sep.span)),
            _ => Err(unexpected("',' or ')'", sep)),
        }
    }

    /// Parses the spline table name, the third argument.
    fn spline_table(&mut self, upper: &str) -> Result<String, ParseError> {
        let table_tok = self.advance();
        match (table_tok.tok, self.peek().tok) {
            (Tok::Ident(name), Tok::Comma | Tok::RParen) => Ok(name.to_string()),
            _ => Err(ParseError::InvalidSplineArgument {
                message: format!("the third argument of {upper} must be a spline table name"),
                span: table_tok.span,
            }),
        }
    }

    /// Parses the optional derivative order (a plain integer 0 to 3, default 0) and the
    /// closing ')'.
    fn spline_order(&mut self, upper: &str, name_span: Span) -> Result<u8, ParseError> {
        if self.advance().tok != Tok::Comma {
            return Ok(0);
        }
        let t = self.advance();
        let order = match t.tok {
            Tok::Num { lit, deg: false } if lit == lit.trunc() && (0.0..=3.0).contains(&lit) => {
                lit as u8
            }
            _ => {
                return Err(ParseError::InvalidSplineArgument {
                    message: format!("the derivative order of {upper} must be 0, 1, 2 or 3"),
                    span: t.span,
                });
            }
        };
        let close = self.advance();
        match close.tok {
            Tok::RParen => Ok(order),
            Tok::Comma => Err(self.excess_spline_args(upper, name_span)),
            _ => Err(unexpected("')'", close)),
        }
    }

    /// Parses the arguments after a fourth to the closing ')', for the error counting them.
    fn excess_spline_args(&mut self, upper: &str, name_span: Span) -> ParseError {
        let mut found = 4;
        loop {
            if let Err(e) = self.expr() {
                return e;
            }
            found += 1;
            let sep = self.advance();
            match sep.tok {
                Tok::Comma => {}
                Tok::RParen => return spline_arity_error(upper, name_span, found, sep.span),
                _ => return unexpected("',' or ')'", sep),
            }
        }
    }
}

/// The error for a spline call with `found` arguments (it takes 3 or 4).
fn spline_arity_error(upper: &str, name_span: Span, found: usize, end: Span) -> ParseError {
    ParseError::WrongArgCount {
        function: upper.to_string(),
        expected: count_words(3, 4),
        found,
        span: name_span.to(end),
    }
}

fn count_words(min: usize, max: usize) -> String {
    match (min, max) {
        (1, 1) => "1 argument".to_string(),
        (a, b) if a == b => format!("{a} arguments"),
        (a, b) if b == a + 1 => format!("{a} or {b} arguments"),
        (a, b) => format!("{a} to {b} arguments"),
    }
}

/// The candidate closest to `name` by optimal-string-alignment distance (a swap of two
/// neighbours counts 1), if it is close enough to be a likely typo.
pub(crate) fn nearest<'n>(name: &str, candidates: impl Iterator<Item = &'n str>) -> Option<String> {
    let limit = match name.len() {
        0..=1 => 0,
        2..=4 => 1,
        _ => 2,
    };
    candidates
        .map(|c| (osa_distance(name, c), c))
        .filter(|&(d, _)| d <= limit)
        .min_by_key(|&(d, c)| (d, std::cmp::Reverse(common_prefix(name, c))))
        .map(|(_, c)| c.to_string())
}

fn common_prefix(a: &str, b: &str) -> usize {
    a.bytes().zip(b.bytes()).take_while(|(x, y)| x == y).count()
}

fn osa_distance(a: &str, b: &str) -> usize {
    let a = a.as_bytes();
    let b = b.as_bytes();
    if a.len() > 64 {
        return usize::MAX;
    }
    let w = b.len() + 1;
    let mut d = vec![0usize; (a.len() + 1) * w];
    for i in 0..=a.len() {
        d[i * w] = i;
    }
    for (j, cell) in d.iter_mut().take(w).enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut v = (d[(i - 1) * w + j] + 1)
                .min(d[i * w + j - 1] + 1)
                .min(d[(i - 1) * w + j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                v = v.min(d[(i - 2) * w + j - 2] + 1);
            }
            d[i * w + j] = v;
        }
    }
    d[a.len() * w + b.len()]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance() {
        assert_eq!(osa_distance("STPE", "STEP"), 1);
        assert_eq!(osa_distance("SINE", "SIN"), 1);
        assert_eq!(osa_distance("ABC", "ABC"), 0);
        assert_eq!(
            nearest("STPE", Func::ALL.iter().map(|f| f.name())),
            Some("STEP".into())
        );
        assert_eq!(nearest("XYZZY", Func::ALL.iter().map(|f| f.name())), None);
    }

    /// Every message that quotes a name or number written by the user stays one short
    /// line however long the name (found by the `parse` fuzz target).
    #[test]
    fn long_names_are_cut_in_every_message() {
        let long = "Q".repeat(500);
        for src in [
            format!("{long}(1)"),
            format!("2 * {long}"),
            format!("1e99999{}", "9".repeat(400)),
            format!("time {long}"),
        ] {
            let err = crate::expr::Expr::parse(&src).expect_err(&src[..20]);
            let message = err.to_string();
            assert!(message.chars().count() < 160, "{message}");
            assert!(message.contains("characters)"), "{message}");
        }
    }

    #[test]
    fn counts_in_words() {
        assert_eq!(count_words(5, 5), "5 arguments");
        assert_eq!(count_words(1, 1), "1 argument");
        assert_eq!(count_words(3, 4), "3 or 4 arguments");
        assert_eq!(count_words(3, 33), "3 to 33 arguments");
    }
}
