//! The study of one arm in one call: the composed pipeline behind `pickarm report` and
//! `pickarm demo` (as MuJoCo's `mj_forward` composes its stages). [`run`] loads the
//! model and its mechanism, plans the picking task, solves sample IK targets, maps the
//! workspace and the zone's coverage, optimises the link lengths, adds the payload and
//! gripper, verifies and simulates, and returns every result in [`StudyResults`]; the
//! report (`pickarm-post`) only renders them.
mod error;
mod ik_samples;
mod masses;
mod paper;
mod report;
mod request;
mod run;

pub use error::StudyError;
pub use ik_samples::{IkSample, full_pose_targets, ik_samples};
pub use masses::{AddedMass, AddedMasses, gripper_part, with_added_masses};
pub use paper::is_paper_model;
pub use report::{IkSampleReport, StudyReport, StudyWorkspaceReport};
pub use request::{MissingSource, StudyRequest};
pub use run::{STUDY_STAGES, StudyCodesign, StudyDesign, StudyResults, StudyWorkspace, run};
