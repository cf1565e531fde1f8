//! What a study is asked to cover: the model, the crop's zone, a design study, a picking
//! scenario, added masses and the sampling sizes.
use super::error::StudyError;
use super::masses::AddedMass;
use crate::model::UrdfOptions;

/// The request of [`run`](super::run): every analysis of one arm.
#[derive(Debug, Clone)]
pub struct StudyRequest {
    /// Built-in model name or path.
    pub model: String,
    /// The chain of a URDF model (`--tip`, `--base`, `--package-path`).
    pub urdf: UrdfOptions,
    /// Joint-space samples of the workspace map.
    pub workspace_samples: u64,
    /// Seed of every sampled part of the study.
    pub seed: u64,
    /// The required zone: a built-in zone name or a zone file. `None`: the paper's zone
    /// for the paper's arm, else no zone (coverage left out).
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

impl Default for StudyRequest {
    fn default() -> Self {
        Self {
            model: "eggplant".into(),
            urdf: UrdfOptions::default(),
            workspace_samples: 4_000_000,
            seed: crate::rng::DEFAULT_SEED,
            zone: None,
            study: None,
            scenario: None,
            payload: None,
            gripper: None,
            ik_samples: 3,
        }
    }
}

impl StudyRequest {
    /// The added masses, named (`gripper` first, then `payload`), each checked finite and
    /// not negative. The workspace sampling sizes are checked by the workspace request.
    pub fn added_masses(&self) -> Result<Vec<(&'static str, &AddedMass)>, StudyError> {
        let added: Vec<(&'static str, &AddedMass)> =
            [("gripper", &self.gripper), ("payload", &self.payload)]
                .into_iter()
                .filter_map(|(n, m)| m.as_ref().map(|m| (n, m)))
                .collect();
        for (what, m) in &added {
            m.check(what)?;
        }
        Ok(added)
    }
}
