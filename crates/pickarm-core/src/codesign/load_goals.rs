//! The goals of a scenario study: objectives and constraints on the metrics, the
//! search settings and the `volume` metric's sampling.
use toml::Spanned;

use super::metric::{DesignObjective, METRICS, Metric, MetricConstraint, Sense};
use super::spec::{CodesignSpec, ConstraintSpec, ObjectiveSpec, SearchSpec};
use super::study::{SearchMethod, SearchSettings};
use super::variable::Variable;
use crate::design::DesignError;
use crate::design::study_source::StudySource as Src;
use crate::workspace::WorkspaceOptions;

/// Default designs per generation.
pub const DEFAULT_POPULATION: usize = 40;
/// Default generations.
pub const DEFAULT_GENERATIONS: usize = 25;

/// A metric named in an objective or constraint, usable with this study's variables.
fn parse_metric(
    src: &Src,
    m: &Spanned<String>,
    spec: &CodesignSpec,
    variables: &[Variable],
) -> Result<Metric, DesignError> {
    let metric = Metric::parse(m.get_ref()).ok_or_else(|| {
        src.at(
            m.span(),
            format!(
                "unknown metric `{}` (expected one of {})",
                crate::text::excerpt(m.get_ref()),
                METRICS
                    .iter()
                    .map(|m| m.name())
                    .collect::<Vec<_>>()
                    .join(", ")
            ),
        )
    })?;
    if metric == Metric::Coverage && spec.zone.is_none() {
        return Err(src.at(
            m.span(),
            "metric `coverage` needs a [zone] in the study (the required zone, as in zone studies)"
                .into(),
        ));
    }
    if metric == Metric::ReachSum && !variables.iter().any(Variable::is_arm_length) {
        return Err(src.at(m.span(), "metric `reach_sum` is the sum of the varied arm lengths: give a variable of a D-H `a`/`d` or a URDF origin x/y/z".into()));
    }
    Ok(metric)
}

/// `[[objectives]]`: at least one, each metric once.
pub(super) fn parse_objectives(
    src: &Src,
    spec: &CodesignSpec,
    variables: &[Variable],
) -> Result<Vec<DesignObjective>, DesignError> {
    if spec.objectives.is_empty() {
        return Err(src.at(
            spec.scenario.span(),
            "a scenario study needs at least one [[objectives]] entry (metric, sense)".into(),
        ));
    }
    let mut out: Vec<DesignObjective> = Vec::new();
    for o in &spec.objectives {
        let ObjectiveSpec {
            metric,
            sense,
            reference,
        } = o.get_ref();
        let m = parse_metric(src, metric, spec, variables)?;
        if out.iter().any(|e| e.metric == m) {
            return Err(src.at(
                metric.span(),
                format!("metric `{}` is already an objective", m.name()),
            ));
        }
        let sense_value = match sense.get_ref().as_str() {
            "min" => Sense::Min,
            "max" => Sense::Max,
            other => {
                return Err(src.at(
                    sense.span(),
                    format!(
                        "unknown sense `{}` (expected \"min\" or \"max\")",
                        crate::text::excerpt(other)
                    ),
                ));
            }
        };
        out.push(DesignObjective {
            metric: m,
            sense: sense_value,
            unit: m.unit(),
            reference: reference.as_ref().map(|r| *r.get_ref()),
        });
    }
    Ok(out)
}

/// `[[constraints]]`: a metric with `min` and / or `max`.
pub(super) fn parse_constraints(
    src: &Src,
    spec: &CodesignSpec,
    variables: &[Variable],
) -> Result<Vec<MetricConstraint>, DesignError> {
    let mut out = Vec::new();
    for c in &spec.constraints {
        let ConstraintSpec { metric, min, max } = c.get_ref();
        let m = parse_metric(src, metric, spec, variables)?;
        let (lo, hi) = (
            min.as_ref().map(|v| *v.get_ref()),
            max.as_ref().map(|v| *v.get_ref()),
        );
        match (lo, hi) {
            (None, None) => {
                return Err(src.at(
                    c.span(),
                    format!("constraint on `{}` needs `min` or `max`", m.name()),
                ));
            }
            (Some(a), Some(b)) if a > b => {
                return Err(src.at(
                    c.span(),
                    format!("constraint on `{}`: min {a} is above max {b}", m.name()),
                ));
            }
            _ => {}
        }
        out.push(MetricConstraint {
            metric: m,
            min: lo,
            max: hi,
            unit: m.unit(),
        });
    }
    Ok(out)
}

/// `[search]`: method, population, generations, seed, budget.
pub(super) fn parse_search(
    src: &Src,
    s: Option<&Spanned<SearchSpec>>,
) -> Result<SearchSettings, DesignError> {
    let s = s.map(|s| s.get_ref());
    if let Some(m) = s.and_then(|s| s.method.as_ref()) {
        if m.get_ref() != "nsga2" {
            return Err(src.at(
                m.span(),
                format!(
                    "unknown search method `{}` (expected \"nsga2\")",
                    crate::text::excerpt(m.get_ref())
                ),
            ));
        }
    }
    let population = src
        .int_in(
            s.and_then(|s| s.population.as_ref()),
            4,
            crate::limits::MAX_POPULATION as i64,
            "search population",
        )?
        .map_or(DEFAULT_POPULATION, |v| v as usize);
    let generations = src
        .int_in(
            s.and_then(|s| s.generations.as_ref()),
            0,
            crate::limits::MAX_GENERATIONS as i64,
            "search generations",
        )?
        .map_or(DEFAULT_GENERATIONS, |v| v as usize);
    let seed = src
        .int_in(s.and_then(|s| s.seed.as_ref()), 0, i64::MAX, "search seed")?
        .map_or(crate::rng::DEFAULT_SEED, |v| v as u64);
    let full = population
        .saturating_mul(generations + 1)
        .min(crate::limits::MAX_DESIGN_EVALUATIONS);
    let max_evaluations = src
        .int_in(
            s.and_then(|s| s.max_evaluations.as_ref()),
            1,
            crate::limits::MAX_DESIGN_EVALUATIONS as i64,
            "search max_evaluations",
        )?
        .map_or(full, |v| v as usize);
    Ok(SearchSettings {
        method: SearchMethod::Nsga2,
        population,
        generations,
        seed,
        max_evaluations,
    })
}

/// `[workspace]`: the sampling of the `volume` metric (seeded as the search).
pub(super) fn parse_workspace(
    src: &Src,
    spec: &CodesignSpec,
    seed: u64,
) -> Result<WorkspaceOptions, DesignError> {
    let w = spec.workspace.as_ref().map(|w| w.get_ref());
    src.workspace_options(
        w.and_then(|w| w.samples.as_ref()),
        None,
        w.and_then(|w| w.voxel_cells.as_ref()),
        seed,
    )
}
