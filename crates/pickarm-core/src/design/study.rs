//! A loaded study: the model as written, the zone, the design variables, the objective
//! and constraints, and the model at any design.
use toml::Spanned;

use super::error::DesignError;
use super::objective::Objective;
use crate::model::{FrameSpec, Model, ModelError, ModelSpec, SourcePos, compile};
use crate::rng::DEFAULT_SEED;
use crate::workspace::{WorkspaceOptions, Zone};

/// Which model number a design variable sets.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VariableField {
    /// Link length `a` of a D-H row.
    A,
    /// Link offset `d` of a D-H row.
    D,
    /// Height of the base frame (pedestal): the z of the robot's `base` translation.
    BaseZ,
}

/// A design variable.
#[derive(Debug, Clone, PartialEq)]
pub struct DesignVariable {
    /// Name used in reports (`x1`).
    pub name: String,
    /// 0-based D-H row (None for `base_z`).
    pub link: Option<usize>,
    /// The field.
    pub field: VariableField,
    /// `[lower, upper]` in the model's length unit.
    pub bounds: [f64; 2],
}

/// Solver settings of a study.
#[derive(Debug, Clone, PartialEq)]
pub struct SolverOptions {
    /// Coarse grid points per variable (0: 41, 21, 9, 5, 3 for 1, 2, 3, 4, more variables).
    pub grid: usize,
    /// Final mesh size in the model's length unit (0: 1e-5 of the widest range).
    pub min_step: f64,
    /// Evaluation budget of the whole search.
    pub max_evaluations: usize,
    /// Seed of the poll directions (and of the workspace sampling's shift).
    pub seed: u64,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            grid: 0,
            min_step: 0.0,
            max_evaluations: 5000,
            seed: DEFAULT_SEED,
        }
    }
}

/// A loaded study.
#[derive(Debug, Clone)]
pub struct Study {
    /// The study file name.
    pub file: String,
    /// The model as the file names it.
    pub model_name: String,
    /// The model as written (the starting design).
    pub base: Model,
    /// The objective.
    pub objective: Objective,
    /// The required zone.
    pub zone: Zone,
    /// The design variables.
    pub variables: Vec<DesignVariable>,
    /// Required covered fraction of the zone.
    pub min_coverage: f64,
    /// Manufacturing step (model length unit).
    pub rounding_step: Option<f64>,
    /// Solver settings.
    pub solver: SolverOptions,
    /// Sampling settings for area and volume objectives.
    pub workspace: WorkspaceOptions,
    /// The model file's spec, edited at each design.
    pub(super) spec: ModelSpec,
    /// The model file's text (D-H rows for a URDF model), for located errors.
    pub(super) model_text: String,
    /// The model file's name.
    pub(super) model_file: String,
}

impl Study {
    /// The design variables' values in the model as written (model length unit).
    pub fn initial_values(&self) -> Vec<f64> {
        let ls = self.base.display_units().length.from_si();
        let table = self
            .base
            .dh_given()
            .expect("a study's model is a D-H model file");
        self.variables
            .iter()
            .map(|v| match (v.field, v.link) {
                (VariableField::A, Some(k)) => table.rows()[k].a() * ls,
                (VariableField::D, Some(k)) => table.rows()[k].d() * ls,
                _ => table.world_from_base().translation.z * ls,
            })
            .collect()
    }

    /// `x1 = 300, x2 = 250` for reports.
    pub fn describe(&self, x: &[f64]) -> String {
        self.variables
            .iter()
            .zip(x)
            .map(|(v, x)| format!("{} = {x}", v.name))
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// The model with the design variables set to `x` (model length unit): the spec is
    /// edited and compiled again (models are immutable).
    pub fn model_at(&self, x: &[f64]) -> Result<Model, DesignError> {
        let mut spec = self.spec.clone();
        let Some(robot) = spec.robot.as_mut().map(Spanned::get_mut) else {
            return Err(DesignError::Model(ModelError::Invalid {
                file: self.file.clone(),
                pos: SourcePos { line: 1, column: 1 },
                message: "the study's model has no [robot] section".into(),
            }));
        };
        for (v, &value) in self.variables.iter().zip(x) {
            match (v.field, v.link) {
                (VariableField::BaseZ, _) => {
                    let base = robot.base.get_or_insert_with(|| {
                        Spanned::new(
                            0..0,
                            FrameSpec {
                                translation: None,
                                rpy: None,
                            },
                        )
                    });
                    let t = base
                        .get_mut()
                        .translation
                        .get_or_insert_with(|| Spanned::new(0..0, [0.0; 3]));
                    let span = t.span();
                    let mut xyz = *t.get_ref();
                    xyz[2] = value;
                    *t = Spanned::new(span, xyz);
                }
                (field, Some(k)) => {
                    let link = robot.links[k].get_mut();
                    let slot = if field == VariableField::A {
                        &mut link.a
                    } else {
                        &mut link.d
                    };
                    let span = slot.as_ref().map_or(0..0, |s| s.span());
                    *slot = Some(Spanned::new(span, value));
                }
                (_, None) => unreachable!("checked at load: a and d variables have a link"),
            }
        }
        compile(&spec, &self.model_text, &self.model_file).map_err(|source| {
            DesignError::InvalidDesign {
                design: self.describe(x),
                source,
            }
        })
    }
}
