//! A scenario study as written: the TOML tables with their spans, for located errors.
use serde::Deserialize;
use toml::Spanned;

use crate::workspace::ZoneSpec;

/// The whole study file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CodesignSpec {
    /// The picking task every design is scored on (path relative to the study, or a
    /// built-in scenario name).
    pub(super) scenario: Spanned<String>,
    /// A required zone, for the `coverage` metric (the arm's frame, as in zone studies).
    pub(super) zone: Option<Spanned<ZoneSpec>>,
    #[serde(default)]
    pub(super) variables: Vec<Spanned<VariableSpec>>,
    #[serde(default)]
    pub(super) objectives: Vec<Spanned<ObjectiveSpec>>,
    #[serde(default)]
    pub(super) constraints: Vec<Spanned<ConstraintSpec>>,
    pub(super) search: Option<Spanned<SearchSpec>>,
    pub(super) workspace: Option<Spanned<WorkspaceSpec>>,
}

/// One `[[variables]]` entry.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct VariableSpec {
    pub(super) name: Spanned<String>,
    /// `link` (a D-H field), `joint` (a URDF joint origin), `base`, `speed_scale`,
    /// `acceleration_scale`, `stop_spacing`; default `link` with `link =`, `joint` with
    /// `joint =` and a field.
    pub(super) kind: Option<Spanned<String>>,
    pub(super) link: Option<Spanned<i64>>,
    pub(super) joint: Option<Spanned<String>>,
    pub(super) field: Option<Spanned<String>>,
    #[serde(default, deserialize_with = "crate::model::numbers::opt_array")]
    pub(super) bounds: Option<Spanned<[f64; 2]>>,
    #[serde(default, deserialize_with = "crate::model::numbers::opt_number")]
    pub(super) step: Option<Spanned<f64>>,
    pub(super) values: Option<Spanned<Vec<f64>>>,
}

/// One `[[objectives]]` entry.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ObjectiveSpec {
    pub(super) metric: Spanned<String>,
    pub(super) sense: Spanned<String>,
    /// The hypervolume reference value of this objective (SI).
    #[serde(default, deserialize_with = "crate::model::numbers::opt_number")]
    pub(super) reference: Option<Spanned<f64>>,
}

/// One `[[constraints]]` entry.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ConstraintSpec {
    pub(super) metric: Spanned<String>,
    #[serde(default, deserialize_with = "crate::model::numbers::opt_number")]
    pub(super) min: Option<Spanned<f64>>,
    #[serde(default, deserialize_with = "crate::model::numbers::opt_number")]
    pub(super) max: Option<Spanned<f64>>,
}

/// `[search]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SearchSpec {
    pub(super) method: Option<Spanned<String>>,
    pub(super) population: Option<Spanned<i64>>,
    pub(super) generations: Option<Spanned<i64>>,
    pub(super) seed: Option<Spanned<i64>>,
    pub(super) max_evaluations: Option<Spanned<i64>>,
}

/// `[workspace]`: the sampling of the `volume` metric.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct WorkspaceSpec {
    pub(super) samples: Option<Spanned<i64>>,
    pub(super) voxel_cells: Option<Spanned<i64>>,
}
