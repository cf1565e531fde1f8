//! Errors of the design module.
use crate::model::{ModelError, SourcePos};
use crate::workspace::WorkspaceError;

/// Why a design study could not be loaded or run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
    /// The study file could not be read.
    #[error("{file}: cannot read: {message}")]
    Io {
        /// File name as given.
        file: String,
        /// The operating system's message.
        message: String,
    },
    /// The study file is not valid, with the place of the fault.
    #[error("{file}:{}:{}: {message}", pos.line, pos.column)]
    Invalid {
        /// File name as given (or `<builtin:NAME>`).
        file: String,
        /// Where in the file.
        pos: SourcePos,
        /// What is wrong, in one sentence.
        message: String,
    },
    /// Neither a built-in study nor an existing file.
    #[error("no built-in study or file named `{name}` (built-in studies: {builtins})")]
    UnknownStudy {
        /// What was asked for.
        name: String,
        /// The built-in names, comma-separated.
        builtins: String,
    },
    /// A design point does not compile into a valid model.
    #[error("design {design} is not a valid model: {source}")]
    InvalidDesign {
        /// The variable values, e.g. `x1 = 300, x2 = 250`.
        design: String,
        /// The model error.
        source: ModelError,
    },
    /// The model named by the study could not be loaded.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The zone or a workspace computation failed.
    #[error(transparent)]
    Workspace(#[from] WorkspaceError),
}
