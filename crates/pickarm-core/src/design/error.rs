//! Errors of the design module.
use crate::model::ModelError;
use crate::workspace::WorkspaceError;

/// Why a design study could not be loaded or run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DesignError {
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
    /// The study file could not be read or is not valid (file, line, column), or the
    /// model it names could not be loaded: the same located errors as model files.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The zone or a workspace computation failed.
    #[error(transparent)]
    Workspace(#[from] WorkspaceError),
    /// The solver settings cannot be honoured (a coarse grid beyond the evaluation
    /// budget), or an objective is not a finite number.
    #[error("{0}")]
    Solver(String),
}
