//! Tokens of the expression language.

use super::error::{ParseError, Span};

/// A token kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Tok<'a> {
    /// A number as written; `deg` when a `D` suffix follows it.
    Num {
        lit: f64,
        deg: bool,
    },
    /// A name (function, variable, constant or spline table), as written.
    Ident(&'a str),
    Plus,
    Minus,
    Star,
    Slash,
    /// `**`
    Pow,
    LParen,
    RParen,
    Comma,
    Colon,
    Eof,
}

impl Tok<'_> {
    /// How the token reads in an error message.
    pub(crate) fn describe(&self) -> String {
        match self {
            Tok::Num { .. } => "a number".to_string(),
            // A long name is cut (messages stay one readable line).
            Tok::Ident(name) => format!("name {}", super::error::short_name(name)),
            Tok::Plus => "'+'".to_string(),
            Tok::Minus => "'-'".to_string(),
            Tok::Star => "'*'".to_string(),
            Tok::Slash => "'/'".to_string(),
            Tok::Pow => "'**'".to_string(),
            Tok::LParen => "'('".to_string(),
            Tok::RParen => "')'".to_string(),
            Tok::Comma => "','".to_string(),
            Tok::Colon => "':'".to_string(),
            Tok::Eof => "end of expression".to_string(),
        }
    }
}

/// A token with its span.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Token<'a> {
    pub tok: Tok<'a>,
    pub span: Span,
}

fn is_ident_start(b: u8) -> bool {
    b.is_ascii_alphabetic() || b == b'_'
}

fn is_ident_continue(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

/// Splits `src` into tokens, ending with [`Tok::Eof`].
pub(crate) fn tokenize(src: &str) -> Result<Vec<Token<'_>>, ParseError> {
    let bytes = src.as_bytes();
    let mut toks = Vec::new();
    let mut i = 0;
    while i < bytes.len() {
        let b = bytes[i];
        if matches!(b, b' ' | b'\t' | b'\n' | b'\r') {
            i += 1;
            continue;
        }
        let start = i;
        let (tok, end) = if let Some((tok, len)) = operator(bytes, i) {
            (tok, i + len)
        } else if matches!(b, b'0'..=b'9' | b'.') {
            number(src, i)?
        } else if is_ident_start(b) {
            let end = identifier_end(bytes, i);
            (Tok::Ident(&src[start..end]), end)
        } else {
            return Err(unexpected_char(src, i));
        };
        toks.push(Token {
            tok,
            span: Span::new(start, end),
        });
        i = end;
    }
    toks.push(Token {
        tok: Tok::Eof,
        span: Span::new(src.len(), src.len()),
    });
    Ok(toks)
}

/// The operator or punctuation token at `i` with its length in bytes (`**` is one token).
fn operator(bytes: &[u8], i: usize) -> Option<(Tok<'static>, usize)> {
    let tok = match bytes[i] {
        b'+' => Tok::Plus,
        b'-' => Tok::Minus,
        b'*' if bytes.get(i + 1) == Some(&b'*') => return Some((Tok::Pow, 2)),
        b'*' => Tok::Star,
        b'/' => Tok::Slash,
        b'(' => Tok::LParen,
        b')' => Tok::RParen,
        b',' => Tok::Comma,
        b':' => Tok::Colon,
        _ => return None,
    };
    Some((tok, 1))
}

/// The end of the name starting at `start`.
fn identifier_end(bytes: &[u8], start: usize) -> usize {
    let mut i = start;
    while i < bytes.len() && is_ident_continue(bytes[i]) {
        i += 1;
    }
    i
}

/// The error for the character at `i`, which starts no token; the span covers the whole
/// UTF-8 character.
fn unexpected_char(src: &str, i: usize) -> ParseError {
    let ch = src[i..].chars().next().unwrap_or('?');
    ParseError::UnexpectedChar {
        ch,
        span: Span::new(i, i + ch.len_utf8()),
    }
}

/// Lexes the number starting at `start`: `digits [. digits] [e [+-] digits] [d]`,
/// with at least one digit in the mantissa.
fn number(src: &str, start: usize) -> Result<(Tok<'_>, usize), ParseError> {
    let bytes = src.as_bytes();
    let mut i = start;
    let mut digits = 0;
    while i < bytes.len() && bytes[i].is_ascii_digit() {
        i += 1;
        digits += 1;
    }
    if i < bytes.len() && bytes[i] == b'.' {
        i += 1;
        while i < bytes.len() && bytes[i].is_ascii_digit() {
            i += 1;
            digits += 1;
        }
    }
    if digits == 0 {
        return Err(ParseError::UnexpectedChar {
            ch: '.',
            span: Span::new(start, start + 1),
        });
    }
    if i < bytes.len() && (bytes[i] == b'e' || bytes[i] == b'E') {
        let mut j = i + 1;
        let signed = j < bytes.len() && (bytes[j] == b'+' || bytes[j] == b'-');
        if signed {
            j += 1;
        }
        let exp_start = j;
        while j < bytes.len() && bytes[j].is_ascii_digit() {
            j += 1;
        }
        if j > exp_start {
            i = j;
        } else if signed {
            return Err(ParseError::InvalidNumber {
                text: src[start..j].to_string(),
                span: Span::new(start, j),
            });
        }
        // Otherwise the `e` starts a name, which the parser will reject.
    }
    let text = &src[start..i];
    let lit: f64 = text.parse().map_err(|_| ParseError::InvalidNumber {
        text: text.to_string(),
        span: Span::new(start, i),
    })?;
    if !lit.is_finite() {
        return Err(ParseError::NumberOutOfRange {
            text: text.to_string(),
            span: Span::new(start, i),
        });
    }
    let deg = i < bytes.len()
        && (bytes[i] == b'd' || bytes[i] == b'D')
        && !bytes.get(i + 1).copied().is_some_and(is_ident_continue);
    let end = if deg { i + 1 } else { i };
    Ok((Tok::Num { lit, deg }, end))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(src: &str) -> Vec<Tok<'_>> {
        tokenize(src).unwrap().into_iter().map(|t| t.tok).collect()
    }

    #[test]
    fn numbers_and_degree_suffix() {
        assert_eq!(
            kinds("90d 1.5D 1.5e-3 2E3d .5 3."),
            vec![
                Tok::Num {
                    lit: 90.0,
                    deg: true
                },
                Tok::Num {
                    lit: 1.5,
                    deg: true
                },
                Tok::Num {
                    lit: 1.5e-3,
                    deg: false
                },
                Tok::Num {
                    lit: 2e3,
                    deg: true
                },
                Tok::Num {
                    lit: 0.5,
                    deg: false
                },
                Tok::Num {
                    lit: 3.0,
                    deg: false
                },
                Tok::Eof
            ]
        );
    }

    #[test]
    fn d_followed_by_letters_is_a_name() {
        assert_eq!(
            kinds("2dtor"),
            vec![
                Tok::Num {
                    lit: 2.0,
                    deg: false
                },
                Tok::Ident("dtor"),
                Tok::Eof
            ]
        );
    }

    #[test]
    fn operators() {
        assert_eq!(
            kinds("a**b*c/(d):,"),
            vec![
                Tok::Ident("a"),
                Tok::Pow,
                Tok::Ident("b"),
                Tok::Star,
                Tok::Ident("c"),
                Tok::Slash,
                Tok::LParen,
                Tok::Ident("d"),
                Tok::RParen,
                Tok::Colon,
                Tok::Comma,
                Tok::Eof
            ]
        );
    }

    #[test]
    fn bad_input() {
        assert!(matches!(
            tokenize("1e+"),
            Err(ParseError::InvalidNumber { .. })
        ));
        assert!(matches!(
            tokenize("1e999"),
            Err(ParseError::NumberOutOfRange { .. })
        ));
        assert!(matches!(
            tokenize("time é"),
            Err(ParseError::UnexpectedChar { ch: 'é', span }) if span == Span::new(5, 7)
        ));
        assert!(matches!(
            tokenize(". 5"),
            Err(ParseError::UnexpectedChar { ch: '.', .. })
        ));
    }
}
