//! The answer of a scenario study, as `pickarm optimize --json` prints it (SI).
use serde::{Serialize, Serializer};

use super::evaluate::DesignScore;
use super::hypervolume::hypervolume;
use super::metric::{DesignObjective, MetricConstraint, Sense};
use super::nsga2::{Nsga2, pareto_dominates};
use super::study::{CodesignStudy, SearchMethod};
use super::variable::Quantity;

/// Names with values, serialized as a JSON object in this order.
#[derive(Debug, Clone, PartialEq)]
pub struct NamedValues(pub Vec<(String, f64)>);

impl Serialize for NamedValues {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            if v.is_finite() {
                map.serialize_entry(k, v)?;
            } else {
                map.serialize_entry(k, &None::<f64>)?;
            }
        }
        map.end()
    }
}

impl NamedValues {
    /// The value named `name`.
    pub fn get(&self, name: &str) -> Option<f64> {
        self.0.iter().find(|(k, _)| k == name).map(|(_, v)| *v)
    }
}

/// One design as reported.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct DesignRecord {
    /// Its index among the designs evaluated (in evaluation order); `None` for the
    /// design as written.
    pub design: Option<usize>,
    /// The variables' values (SI: m, rad, factors).
    pub variables: NamedValues,
    /// The metrics (SI); null where undefined.
    pub metrics: NamedValues,
    /// Whether it compiled, ran and met every constraint.
    pub feasible: bool,
    /// Sum of the constraints' relative violations; null when it could not be measured.
    pub violation: Option<f64>,
    /// Why it is infeasible.
    pub reason: Option<String>,
    /// Whether it is on the reported front.
    pub pareto: bool,
    /// The values in the files' units, as the variant's files write them.
    #[serde(skip)]
    pub values: Vec<f64>,
}

/// A variable as reported.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VariableRecord {
    /// Name.
    pub name: String,
    /// `link`, `joint`, `base`, `speed_scale`, `acceleration_scale`, `stop_spacing`.
    pub kind: &'static str,
    /// What it is.
    pub quantity: Quantity,
    /// The SI unit of its values.
    pub unit: &'static str,
    /// Bounds (SI).
    pub bounds: [f64; 2],
    /// The listed values (SI), for a discrete variable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub values: Option<Vec<f64>>,
    /// The step (SI), for a stepped variable.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub step: Option<f64>,
}

/// The answer of a scenario study.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CodesignReport {
    /// The study file.
    pub study: String,
    /// The arm's name.
    pub model: String,
    /// The scenario as the study names it.
    pub scenario: String,
    /// The search method.
    pub method: SearchMethod,
    /// Its seed.
    pub seed: u64,
    /// Designs per generation.
    pub population: usize,
    /// Generations run after the first population.
    pub generations: usize,
    /// The variables.
    pub variables: Vec<VariableRecord>,
    /// The objectives.
    pub objectives: Vec<DesignObjective>,
    /// The constraints.
    pub constraints: Vec<MetricConstraint>,
    /// The non-dominated feasible designs of every design evaluated, by the first
    /// objective (best first); the least-violating designs when none is feasible.
    pub pareto: Vec<DesignRecord>,
    /// Index into `pareto` of the chosen design: the point nearest the ideal point with
    /// each objective scaled to the front's range (the knee); the best for one objective.
    pub chosen: Option<usize>,
    /// The design as written in the scenario and its arm.
    pub base: DesignRecord,
    /// Designs evaluated (equal designs once).
    pub evaluations: usize,
    /// Of those, how many are infeasible.
    pub infeasible: usize,
    /// Hypervolume of the feasible front against `reference_point` (the product of the
    /// objectives' units); null without a feasible design.
    pub hypervolume: Option<f64>,
    /// The reference point (SI, each objective as reported, not negated).
    pub reference_point: Vec<f64>,
    /// Where each reference value comes from: `given`, `zero` (a maximised metric) or
    /// `worst feasible + 10 %` (a minimised metric: the largest value over the feasible
    /// designs evaluated plus a tenth of their range, or of the value itself, at least 1,
    /// when they are all equal).
    pub reference_source: Vec<&'static str>,
    /// Every design evaluated, in evaluation order (`pareto.csv`).
    #[serde(skip)]
    pub designs: Vec<DesignRecord>,
}

impl CodesignReport {
    /// The report of a finished search and the written design's score.
    pub fn new(study: &CodesignStudy, search: &Nsga2, base: &DesignScore) -> Self {
        let archive = search.archive();
        let front = front_indices(study, archive);
        let mut designs: Vec<DesignRecord> = archive
            .iter()
            .enumerate()
            .map(|(i, s)| record(study, Some(i), s, front.contains(&i)))
            .collect();
        let pareto: Vec<DesignRecord> = front.iter().map(|&i| designs[i].clone()).collect();
        let (reference_point, reference_source) = reference_point(study, archive);
        let feasible_front: Vec<Vec<f64>> = front
            .iter()
            .filter(|&&i| archive[i].feasible)
            .map(|&i| archive[i].minimised(study))
            .collect();
        let minimised_reference: Vec<f64> = study
            .objectives
            .iter()
            .zip(&reference_point)
            .map(|(o, r)| o.sense.minimised(*r))
            .collect();
        let hv = (!feasible_front.is_empty())
            .then(|| hypervolume(&feasible_front, &minimised_reference));
        let chosen = knee(&feasible_front);
        for d in &mut designs {
            d.pareto = d.design.is_some_and(|i| front.contains(&i));
        }
        Self {
            study: study.file.clone(),
            model: study.model_name.clone(),
            scenario: study.scenario_name.clone(),
            method: study.search.method,
            seed: study.search.seed,
            population: study.search.population,
            generations: search.generations_done(),
            variables: variable_records(study),
            objectives: study.objectives.clone(),
            constraints: study.constraints.clone(),
            pareto,
            chosen,
            base: record(study, None, base, false),
            evaluations: archive.len(),
            infeasible: archive.iter().filter(|s| !s.feasible).count(),
            hypervolume: hv,
            reference_point,
            reference_source,
            designs,
        }
    }

    /// The chosen design, if any is feasible.
    pub fn chosen_design(&self) -> Option<&DesignRecord> {
        self.chosen.map(|k| &self.pareto[k])
    }

    /// `pareto.csv`: every design evaluated (SI), its metrics, feasibility and whether it
    /// is on the front.
    pub fn pareto_csv(&self) -> String {
        use crate::text::csv_text;
        let mut out = String::from("design");
        for v in &self.variables {
            out.push_str(&format!(
                ",{}",
                csv_text(&format!("{} [{}]", v.name, v.unit))
            ));
        }
        let metric_names: Vec<String> = self
            .designs
            .first()
            .map(|d| d.metrics.0.iter().map(|(k, _)| k.clone()).collect())
            .unwrap_or_default();
        for m in &metric_names {
            let unit = super::metric::Metric::parse(m).map_or("1", |m| m.unit());
            out.push_str(&format!(",{}", csv_text(&format!("{m} [{unit}]"))));
        }
        out.push_str(",feasible,violation,pareto,reason\n");
        for d in &self.designs {
            out.push_str(&d.design.map_or(String::new(), |i| i.to_string()));
            for (_, v) in &d.variables.0 {
                out.push_str(&format!(",{v}"));
            }
            for (_, v) in &d.metrics.0 {
                out.push_str(&format!(",{v}"));
            }
            out.push_str(&format!(
                ",{},{},{},{}\n",
                d.feasible,
                d.violation.map_or("inf".to_string(), |v| v.to_string()),
                d.pareto,
                csv_text(d.reason.as_deref().unwrap_or(""))
            ));
        }
        out
    }
}

/// A score as reported: values in SI, metrics by name.
pub fn record(
    study: &CodesignStudy,
    design: Option<usize>,
    s: &DesignScore,
    pareto: bool,
) -> DesignRecord {
    DesignRecord {
        design,
        variables: NamedValues(
            study
                .variables
                .iter()
                .zip(&s.values)
                .map(|(v, x)| (v.name.clone(), x * v.to_si))
                .collect(),
        ),
        metrics: NamedValues(
            study
                .metrics
                .iter()
                .zip(&s.metrics)
                .map(|(m, x)| (m.name().to_string(), *x))
                .collect(),
        ),
        feasible: s.feasible,
        violation: s.violation.is_finite().then_some(s.violation),
        reason: s.reason.clone(),
        pareto,
        values: s.values.clone(),
    }
}

/// The study's variables as reported (SI).
pub fn variable_records(study: &CodesignStudy) -> Vec<VariableRecord> {
    use super::variable::Domain;
    study
        .variables
        .iter()
        .map(|v| VariableRecord {
            name: v.name.clone(),
            kind: v.target.kind(),
            quantity: v.quantity,
            unit: v.quantity.si_unit(),
            bounds: v.bounds.map(|b| b * v.to_si),
            values: match &v.domain {
                Domain::Values(list) => Some(list.iter().map(|x| x * v.to_si).collect()),
                _ => None,
            },
            step: match v.domain {
                Domain::Step(s) => Some(s * v.to_si),
                _ => None,
            },
        })
        .collect()
}

/// The archive indices of the front: the non-dominated feasible designs by the first
/// objective (then the others, then evaluation order); without a feasible design, the
/// designs of least violation.
pub fn front_indices(study: &CodesignStudy, archive: &[DesignScore]) -> Vec<usize> {
    let feasible: Vec<usize> = (0..archive.len())
        .filter(|&i| archive[i].feasible)
        .collect();
    if feasible.is_empty() {
        let least = archive
            .iter()
            .map(|s| s.violation)
            .fold(f64::INFINITY, f64::min);
        return (0..archive.len())
            .filter(|&i| archive[i].violation == least)
            .collect();
    }
    let values: Vec<Vec<f64>> = feasible
        .iter()
        .map(|&i| archive[i].minimised(study))
        .collect();
    let mut front: Vec<usize> = (0..feasible.len())
        .filter(|&a| !(0..feasible.len()).any(|b| pareto_dominates(&values[b], &values[a])))
        .collect();
    front.sort_by(|&a, &b| {
        values[a]
            .iter()
            .zip(&values[b])
            .map(|(x, y)| x.total_cmp(y))
            .find(|o| o.is_ne())
            .unwrap_or(std::cmp::Ordering::Equal)
            .then(feasible[a].cmp(&feasible[b]))
    });
    front.into_iter().map(|k| feasible[k]).collect()
}

/// The reference point (each objective as reported) and where each value comes from.
fn reference_point(
    study: &CodesignStudy,
    archive: &[DesignScore],
) -> (Vec<f64>, Vec<&'static str>) {
    study
        .objectives
        .iter()
        .map(|o| match (o.reference, o.sense) {
            (Some(r), _) => (r, "given"),
            (None, Sense::Max) => (0.0, "zero"),
            (None, Sense::Min) => {
                let (best, worst) = archive
                    .iter()
                    .filter(|s| s.feasible)
                    .map(|s| s.metric(study, o.metric))
                    .fold((f64::INFINITY, f64::NEG_INFINITY), |(b, w), v| {
                        (b.min(v), w.max(v))
                    });
                if !worst.is_finite() {
                    return (0.0, "worst feasible + 10 %");
                }
                // A margin, so the worst designs add volume too (a constant metric
                // would otherwise give none).
                let span = if worst > best {
                    worst - best
                } else {
                    worst.abs().max(1.0)
                };
                (worst + 0.1 * span, "worst feasible + 10 %")
            }
        })
        .unzip()
}

/// The front point nearest the ideal point, each objective scaled to the front's range.
fn knee(front: &[Vec<f64>]) -> Option<usize> {
    let first = front.first()?;
    let d = first.len();
    let lo: Vec<f64> = (0..d)
        .map(|k| front.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min))
        .collect();
    let hi: Vec<f64> = (0..d)
        .map(|k| front.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max))
        .collect();
    let distance = |p: &Vec<f64>| -> f64 {
        (0..d)
            .map(|k| {
                let w = hi[k] - lo[k];
                let t = if w > 0.0 { (p[k] - lo[k]) / w } else { 0.0 };
                t * t
            })
            .sum()
    };
    let mut best = 0;
    for (i, p) in front.iter().enumerate() {
        if distance(p) < distance(&front[best]) {
            best = i;
        }
    }
    Some(best)
}
