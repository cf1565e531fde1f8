//! Design optimization: choose link lengths (and the pedestal height) so a crop's
//! required zone lies inside the reachable workspace, as compactly as possible.
//!
//! A study file ([`load_study`], [`Study`]) names the model, the zone, the design
//! variables with bounds, the objective ([`ObjectiveTerm`]: the seed paper's eq. 1
//! ([`paper_objective`]), the section area or volume from the workspace code, the total
//! reach, or a weighted sum) and the required coverage (default 100 %).
//! [`optimize_study`] runs a deterministic derivative-free search ([`minimize`]: coarse
//! grid, then a mesh-adaptive direct search with seeded poll bases, extreme barrier for
//! the coverage constraint), rounds the optimum to the manufacturing step and re-checks
//! every rounded candidate. Each design is a new [`Model`](crate::model::Model) compiled
//! from the edited spec ([`Study::model_at`]): models stay immutable.
//!
//! Lengths in studies are in the model's length unit, and so are the numbers of
//! [`OptimizationReport`]; its report form [`OptimizationSummary`] (the JSON of
//! `pickarm optimize`) is SI.

mod error;
mod objective;
mod optimize;
mod optimize_text;
mod search;
mod study;
mod study_file;
pub(crate) mod study_source;
mod study_spec;

pub use error::DesignError;
pub use objective::{Objective, ObjectiveTerm};
pub use optimize::{
    EvaluationReport, ObjectiveMap, OptimizationReport, OptimizationSummary, evaluate_design,
    objective_value, optimize_study, paper_objective,
};
pub use optimize_text::{design_values, objective_text};
pub use search::{
    Evaluation, SearchOptions, SearchResult, StopReason, coarse_grid_points, minimize,
};
pub use study::{DesignVariable, SolverOptions, Study, VariableField};
pub use study_file::{BUILTIN_STUDIES, builtin_study_source, load_study, parse_study_str};
