use std::fmt;

/// A 1-based line and column (in characters) in a source file.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SourcePos {
    /// Line, from 1.
    pub line: usize,
    /// Column in characters, from 1.
    pub column: usize,
}

impl SourcePos {
    /// The position of byte `offset` in `text`.
    pub fn from_offset(text: &str, offset: usize) -> Self {
        let offset = offset.min(text.len());
        let before = &text[..floor_char_boundary(text, offset)];
        let line = before.matches('\n').count() + 1;
        let line_start = before.rfind('\n').map_or(0, |i| i + 1);
        let column = before[line_start..].chars().count() + 1;
        Self { line, column }
    }
}

fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// Why a model could not be loaded.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ModelError {
    /// The file could not be read.
    #[error("{file}: cannot read: {message}")]
    Io {
        /// File name as given.
        file: String,
        /// The operating system's message.
        message: String,
    },
    /// The file is not valid TOML or does not match the schema, or a value is wrong.
    #[error("{file}:{}:{}: {message}", pos.line, pos.column)]
    Invalid {
        /// File name as given (or `<builtin:NAME>`).
        file: String,
        /// Where in the file.
        pos: SourcePos,
        /// What is wrong, in one sentence.
        message: String,
    },
    /// The chain asked for does not exist in the file (unknown link, several end links,
    /// no movable joint).
    #[error("{file}: {message}")]
    Chain {
        /// File name as given.
        file: String,
        /// What is wrong, and the choices there are.
        message: String,
    },
    /// An option does not apply to this kind of model file (`--tip` for a TOML model).
    #[error("{message}")]
    Options {
        /// What is wrong.
        message: String,
    },
    /// `--model NAME` named neither a built-in model nor an existing file.
    #[error("no built-in model or file named `{name}` (built-in models: {builtins})")]
    UnknownModel {
        /// What was asked for.
        name: String,
        /// The built-in names, comma-separated.
        builtins: String,
    },
}

impl ModelError {
    /// The source position, when the error has one.
    pub fn pos(&self) -> Option<SourcePos> {
        match self {
            Self::Invalid { pos, .. } => Some(*pos),
            _ => None,
        }
    }
}

/// Collects a located error (used while checking a spec).
pub(crate) struct Locator<'a> {
    pub file: &'a str,
    pub text: &'a str,
}

impl Locator<'_> {
    pub fn at(&self, span: std::ops::Range<usize>, message: impl fmt::Display) -> ModelError {
        self.at_offset(span.start, message)
    }

    pub fn at_offset(&self, offset: usize, message: impl fmt::Display) -> ModelError {
        ModelError::Invalid {
            file: self.file.to_string(),
            pos: SourcePos::from_offset(self.text, offset),
            message: message.to_string(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn positions_are_one_based_characters() {
        let text = "ab\ncdé f\n";
        assert_eq!(
            SourcePos::from_offset(text, 0),
            SourcePos { line: 1, column: 1 }
        );
        assert_eq!(
            SourcePos::from_offset(text, 4),
            SourcePos { line: 2, column: 2 }
        );
        // 'f' is after a two-byte character: byte 8, character column 5.
        assert_eq!(
            SourcePos::from_offset(text, 8),
            SourcePos { line: 2, column: 5 }
        );
    }
}
