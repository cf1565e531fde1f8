//! Why a post-processing step failed.
use std::path::PathBuf;

/// Errors of figures, exports, the CSV reader and the study.
#[derive(Debug, thiserror::Error)]
pub enum PostError {
    /// A file or folder could not be written or read.
    #[error("{}: {message}", path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// What the operating system said.
        message: String,
    },
    /// A results CSV is malformed.
    #[error("{file}:{line}: {message}")]
    Csv {
        /// File name as given.
        file: String,
        /// 1-based line.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// Drawing a figure failed.
    #[error("drawing failed: {0}")]
    Drawing(String),
    /// Bad options (image size, frame rate, ...).
    #[error("{0}")]
    Options(String),
    /// A model could not be loaded.
    #[error(transparent)]
    Model(#[from] pickarm_core::model::ModelError),
    /// The multibody engine failed.
    #[error(transparent)]
    Mbd(#[from] pickarm_core::mbd::MbdError),
    /// The workspace could not be computed.
    #[error(transparent)]
    Workspace(#[from] pickarm_core::workspace::WorkspaceError),
    /// The design study failed.
    #[error(transparent)]
    Design(#[from] pickarm_core::design::DesignError),
    /// Inverse kinematics failed.
    #[error(transparent)]
    Ik(#[from] pickarm_core::kinematics::ik::IkError),
    /// The picking task could not run.
    #[error(transparent)]
    Pick(#[from] pickarm_core::pick::PickError),
    /// Something else, said in a sentence.
    #[error("{0}")]
    Other(String),
}

impl From<pickarm_core::study::StudyError> for PostError {
    /// The failing stage's error, as the stage itself would have given it.
    fn from(e: pickarm_core::study::StudyError) -> Self {
        use pickarm_core::study::StudyError;
        match e {
            StudyError::Model(e) => Self::Model(e),
            StudyError::Mbd(e) => Self::Mbd(e),
            StudyError::Workspace(e) => Self::Workspace(e),
            StudyError::Design(e) => Self::Design(e),
            StudyError::Pick(e) => Self::Pick(e),
            StudyError::Options(m) => Self::Options(m),
            StudyError::Other(m) => Self::Other(m),
        }
    }
}

/// Results of this crate.
pub type Result<T> = std::result::Result<T, PostError>;

impl PostError {
    /// An I/O error at `path`.
    pub fn io(path: impl Into<PathBuf>, e: impl std::fmt::Display) -> Self {
        Self::Io {
            path: path.into(),
            message: e.to_string(),
        }
    }
}
