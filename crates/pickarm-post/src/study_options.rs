//! What `pickarm report` and `pickarm demo` ask of a study: the library request and
//! where and how to write the report.
use std::path::PathBuf;

use pickarm_core::study::StudyRequest;

use crate::animation::AnimationOptions;
use crate::study_mass::AddedMass;

/// Options of [`run_study`](crate::study::run_study).
#[derive(Debug, Clone)]
pub struct StudyOptions {
    /// Built-in model name or path.
    pub model: String,
    /// The chain of a URDF model (`--tip`, `--base`, `--package-path`).
    pub urdf: pickarm_core::model::UrdfOptions,
    /// Output folder (created; existing files other than the study's are kept).
    pub out: PathBuf,
    /// Animation settings.
    pub animation: AnimationOptions,
    /// Joint-space samples of the workspace map.
    pub workspace_samples: u64,
    /// Seed of every sampled part of the study.
    pub seed: u64,
    /// The required zone: a built-in zone name or a zone file. `None`: the paper's zone
    /// for the paper's arm, else no zone (coverage left out, with how to add it).
    pub zone: Option<String>,
    /// The link-length design study: a built-in study name or a study file. `None`: the
    /// paper's study for the paper's arm, else none.
    pub study: Option<String>,
    /// A picking scenario: a scenario file or a built-in scenario name (`eggplant-row`).
    /// `None`: the built-in eggplant row for the paper's arm, else no picking task.
    pub scenario: Option<String>,
    /// A payload (the fruit held) added to the arm's last part.
    pub payload: Option<AddedMass>,
    /// A gripper added to the arm's last part.
    pub gripper: Option<AddedMass>,
    /// Sample inverse-kinematics targets (gripper poses of random in-limit
    /// configurations).
    pub ik_samples: usize,
}

impl StudyOptions {
    /// The library request of these options (everything but where and how to write).
    pub fn request(&self) -> StudyRequest {
        StudyRequest {
            model: self.model.clone(),
            urdf: self.urdf.clone(),
            workspace_samples: self.workspace_samples,
            seed: self.seed,
            zone: self.zone.clone(),
            study: self.study.clone(),
            scenario: self.scenario.clone(),
            payload: self.payload.clone(),
            gripper: self.gripper.clone(),
            ik_samples: self.ik_samples,
        }
    }
}

impl Default for StudyOptions {
    fn default() -> Self {
        Self {
            model: "eggplant".into(),
            urdf: Default::default(),
            out: PathBuf::from("pickarm-out"),
            animation: AnimationOptions::default(),
            workspace_samples: 4_000_000,
            seed: pickarm_core::rng::DEFAULT_SEED,
            zone: None,
            study: None,
            scenario: None,
            payload: None,
            gripper: None,
            ik_samples: 3,
        }
    }
}
