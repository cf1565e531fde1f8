//! Why a study could not run: the error of the stage that failed, unchanged.
use crate::design::DesignError;
use crate::mbd::MbdError;
use crate::model::ModelError;
use crate::pick::PickError;
use crate::workspace::WorkspaceError;

/// Errors of [`run`](super::run), each the failing stage's own error.
#[derive(Debug, thiserror::Error)]
pub enum StudyError {
    /// The model could not be loaded.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// The multibody mechanism could not be built.
    #[error(transparent)]
    Mbd(#[from] MbdError),
    /// The workspace or the zone failed.
    #[error(transparent)]
    Workspace(#[from] WorkspaceError),
    /// The link-length design study failed.
    #[error(transparent)]
    Design(#[from] DesignError),
    /// The picking task could not be loaded or planned.
    #[error(transparent)]
    Pick(#[from] PickError),
    /// A bad request value (an added mass that is not finite, ...).
    #[error("{0}")]
    Options(String),
    /// The model cannot be studied, said in a sentence.
    #[error("{0}")]
    Other(String),
}
