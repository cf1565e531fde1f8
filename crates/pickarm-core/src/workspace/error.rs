//! Errors of the workspace module.
use crate::model::{ModelError, SourcePos};

/// Why a workspace analysis, a zone file or a coverage check failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum WorkspaceError {
    /// `--zone NAME` named neither a built-in zone nor an existing file.
    #[error("no built-in zone or file named `{name}` (built-in zones: {builtins})")]
    UnknownZone {
        /// What was asked for.
        name: String,
        /// The built-in names, comma-separated.
        builtins: String,
    },
    /// A prismatic joint without limits has an unbounded workspace.
    #[error(
        "joint `{joint}` is prismatic without limits: its workspace is unbounded (give it limits)"
    )]
    UnboundedJoint {
        /// The joint's name.
        joint: String,
    },
    /// An option is out of its range.
    #[error("invalid workspace option: {0}")]
    InvalidOption(String),
    /// The caller's progress callback asked to stop (a Python `KeyboardInterrupt`).
    #[error("the workspace sampling was interrupted")]
    Interrupted,
    /// A file could not be read or is not valid (file, line, column), or the model
    /// could not be loaded: the same located errors as model files.
    #[error(transparent)]
    Model(#[from] ModelError),
}

/// A located error at byte `offset` of `text`.
pub(crate) fn located(
    file: &str,
    text: &str,
    offset: usize,
    message: impl std::fmt::Display,
) -> WorkspaceError {
    WorkspaceError::Model(ModelError::Invalid {
        file: file.to_string(),
        pos: SourcePos::from_offset(text, offset),
        message: message.to_string(),
    })
}
