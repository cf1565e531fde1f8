//! Co-design on the picking task: which arm, mounted where, with which drives, picks
//! the most fruit per hour on this crop, at what size.
//!
//! A scenario study ([`load_codesign_study`], [`CodesignStudy`]) names a picking task
//! (a scenario file), the design variables ([`Variable`]: D-H fields or URDF joint
//! origins of the arm, its mounting, its drives' speed and acceleration scales, the
//! platform's step; continuous, stepped or listed), the objectives and the constraints
//! on the metrics of every analysis ([`Metric`]: fruit per hour, harvest rate, cycle and
//! total time, picked, zone coverage, volume, reach sum, arm mass). Every design is a
//! variant compiled from the edited specs ([`CodesignStudy::variant`]: models stay
//! immutable and no file text is edited), scored on the whole task
//! ([`evaluate_design`]: infeasible with the reason when it does not compile or run).
//! [`optimize_codesign`] runs NSGA-II ([`Nsga2`], ask / tell, seeded) and reports the
//! front, its hypervolume and the chosen design ([`CodesignReport`]);
//! [`variant_files`] writes a design's model and scenario for `pickarm pick`.

mod arm;
mod evaluate;
mod hypervolume;
mod load;
mod load_goals;
mod load_variables;
mod metric;
mod nsga2;
mod report;
mod report_text;
mod run;
mod spec;
mod study;
mod task;
mod variable;
mod write;

pub use evaluate::{DesignScore, evaluate_design, evaluate_written};
pub use hypervolume::hypervolume;
pub use load::{
    AnyStudy, DEFAULT_GENERATIONS, DEFAULT_POPULATION, is_scenario_study, load_any_study,
    load_codesign_study, parse_codesign_str,
};
pub use metric::{DesignObjective, METRICS, Metric, MetricConstraint, Sense, labelled};
pub use nsga2::{MUTATION_ETA, Nsga2, Problem, SBX_ETA, SBX_PROBABILITY, pareto_dominates};
pub use report::{
    CodesignReport, DesignRecord, NamedValues, VariableRecord, front_indices, record,
    variable_records,
};
pub use run::{optimize_codesign, run_search};
pub use study::{CodesignStudy, SearchMethod, SearchSettings};
pub use variable::{BaseField, DhField, Domain, OriginField, Quantity, Variable, VariableTarget};
pub use write::{VariantFiles, variant_files};
