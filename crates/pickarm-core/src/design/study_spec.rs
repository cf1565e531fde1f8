//! A study file as written: the TOML tables with their spans, for located errors.
use serde::Deserialize;
use toml::Spanned;

use crate::workspace::ZoneSpec;

/// The whole study file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct StudySpec {
    pub(super) model: Option<Spanned<String>>,
    /// URDF models: the chain's end link.
    pub(super) tip: Option<Spanned<String>>,
    /// URDF models: the chain's base link.
    pub(super) base: Option<Spanned<String>>,
    pub(super) objective: Option<Spanned<ObjectiveSpec>>,
    pub(super) zone: Spanned<ZoneSpec>,
    #[serde(default)]
    pub(super) variables: Vec<Spanned<VariableSpec>>,
    pub(super) constraints: Option<ConstraintSpec>,
    pub(super) rounding: Option<RoundingSpec>,
    pub(super) solver: Option<SolverSpec>,
    pub(super) workspace: Option<WorkspaceSpec>,
}

/// `objective`: a term's name or a table of weights.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub(super) enum ObjectiveSpec {
    Name(String),
    Weights(std::collections::BTreeMap<String, f64>),
}

/// One `[[variables]]` entry.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct VariableSpec {
    pub(super) name: Spanned<String>,
    pub(super) link: Option<Spanned<i64>>,
    pub(super) field: Spanned<String>,
    #[serde(deserialize_with = "crate::model::numbers::array")]
    pub(super) bounds: Spanned<[f64; 2]>,
}

/// `[constraints]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ConstraintSpec {
    #[serde(default, deserialize_with = "crate::model::numbers::opt_number")]
    pub(super) coverage: Option<Spanned<f64>>,
}

/// `[rounding]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RoundingSpec {
    #[serde(deserialize_with = "crate::model::numbers::number")]
    pub(super) step: Spanned<f64>,
}

/// `[solver]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SolverSpec {
    pub(super) grid: Option<Spanned<i64>>,
    #[serde(default, deserialize_with = "crate::model::numbers::opt_number")]
    pub(super) min_step: Option<Spanned<f64>>,
    pub(super) max_evaluations: Option<Spanned<i64>>,
    pub(super) seed: Option<Spanned<i64>>,
}

/// `[workspace]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct WorkspaceSpec {
    pub(super) samples: Option<Spanned<i64>>,
    pub(super) section_cells: Option<Spanned<i64>>,
    pub(super) voxel_cells: Option<Spanned<i64>>,
}
