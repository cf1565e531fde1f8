//! What `pickarm report` and `pickarm demo` ask of a study: the library request and
//! where and how to write the report.
use std::path::PathBuf;

use pickarm_core::study::StudyRequest;

use crate::animation::AnimationOptions;

/// Options of [`run_study`](crate::study::run_study): what to study (the library's
/// [`StudyRequest`]) and where and how to write it.
#[derive(Debug, Clone)]
pub struct StudyOptions {
    /// The model, zone, design study, scenario, added masses and sampling sizes.
    pub request: StudyRequest,
    /// Output folder (created; existing files other than the study's are kept).
    pub out: PathBuf,
    /// Animation settings.
    pub animation: AnimationOptions,
}

impl Default for StudyOptions {
    fn default() -> Self {
        Self {
            request: StudyRequest::default(),
            out: PathBuf::from("pickarm-out"),
            animation: AnimationOptions::default(),
        }
    }
}
