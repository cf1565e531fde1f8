//! Running a study: evaluate designs, search, round, find the active constraints.
use rayon::prelude::*;

use super::error::DesignError;
use super::objective::ObjectiveTerm;
use super::search::{
    Evaluation, SearchOptions, SearchResult, StopReason, coarse_grid_points, minimize,
};
use super::study::Study;
use crate::model::Model;
use crate::workspace::{
    UncoveredPart, WorkspaceOptions, compute_coverage, compute_workspace, coverage_fraction,
};

/// The seed paper's eq. 1 as written, for upper arm `x1` and forearm `x2`:
/// `f(X) = 1/4 pi (x1 + x2)^2 + 1/2 pi x2^2 - 1/2 (x1^2 + x2^2 - 2 x1 x2 cos 30 deg)`
/// (in the square of the lengths' unit).
pub fn paper_objective(x1: f64, x2: f64) -> f64 {
    use std::f64::consts::PI;
    0.25 * PI * (x1 + x2).powi(2) + 0.5 * PI * x2 * x2
        - 0.5 * (x1 * x1 + x2 * x2 - 2.0 * x1 * x2 * (PI / 6.0).cos())
}

/// The value of the study's objective for `model` at `x` (model units).
pub fn objective_value(study: &Study, model: &Model, x: &[f64]) -> Result<f64, DesignError> {
    let ls = model.display_units().length.from_si();
    let needs_area = study
        .objective
        .terms
        .iter()
        .any(|(t, _)| *t == ObjectiveTerm::Area);
    let needs_volume = study
        .objective
        .terms
        .iter()
        .any(|(t, _)| *t == ObjectiveTerm::Volume);
    let map = if needs_area || needs_volume {
        let options = WorkspaceOptions {
            voxel_cells: if needs_volume {
                study.workspace.voxel_cells
            } else {
                0
            },
            ..study.workspace.clone()
        };
        Some(compute_workspace(model, &options)?)
    } else {
        None
    };
    let mut total = 0.0;
    for &(term, w) in &study.objective.terms {
        let v = match term {
            ObjectiveTerm::Paper => paper_objective(x[0], x[1]),
            ObjectiveTerm::Area => map.as_ref().map_or(0.0, |m| m.section_area().value) * ls * ls,
            ObjectiveTerm::Volume => {
                map.as_ref()
                    .and_then(|m| m.volume())
                    .map_or(0.0, |v| v.value)
                    * ls
                    * ls
                    * ls
            }
            ObjectiveTerm::Reach => model.reach_bound() * ls,
        };
        total += w * v;
    }
    Ok(total)
}

/// Objective and coverage of design `x` (model length unit).
pub fn evaluate_design(study: &Study, x: &[f64]) -> Result<Evaluation, DesignError> {
    let model = study.model_at(x)?;
    let coverage = coverage_fraction(&model, &study.zone);
    let objective = objective_value(study, &model, x)?;
    if !objective.is_finite() {
        return Err(DesignError::Solver(format!(
            "the objective is {objective} at design {}: lower the objective weights",
            x.iter()
                .zip(&study.variables)
                .map(|(v, d)| format!("{} = {v}", d.name))
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    Ok(Evaluation {
        x: x.to_vec(),
        objective,
        coverage,
        feasible: coverage >= study.min_coverage - 1e-12,
    })
}

/// The objective over the first two variables (others at the optimum), for the figure.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectiveMap {
    /// Name of the horizontal variable.
    pub x_name: String,
    /// Name of the vertical variable (None with a single variable).
    pub y_name: Option<String>,
    /// Horizontal values (model length unit).
    pub xs: Vec<f64>,
    /// Vertical values (empty with a single variable).
    pub ys: Vec<f64>,
    /// Evaluations, `xs` fastest.
    pub values: Vec<Evaluation>,
}

/// What [`optimize_study`] found.
#[derive(Debug, Clone, PartialEq)]
pub struct OptimizationReport {
    /// Variable names, in order.
    pub variables: Vec<String>,
    /// The design as written in the model file.
    pub initial: Evaluation,
    /// The optimum.
    pub optimum: Evaluation,
    /// Active constraints at the optimum, in words (`coverage >= 100 %`, `x1 <= 500 (upper bound)`).
    pub active: Vec<String>,
    /// Zone points lost by the infeasible poll points next to the optimum: where the
    /// coverage constraint binds.
    pub binding: Vec<UncoveredPart>,
    /// The rounded design (None without a rounding step).
    pub rounded: Option<Evaluation>,
    /// Every rounding candidate evaluated (floor / ceil combinations).
    pub rounding_candidates: Vec<Evaluation>,
    /// The search record (coarse grid, evaluations, stop reason, final mesh).
    pub search: SearchResult,
    /// The objective over the two main variables.
    pub map: ObjectiveMap,
}

/// Runs `study`: coarse grid and mesh-adaptive search ([`super::minimize`]), rounding to
/// the manufacturing step with every rounded candidate re-checked, active constraints.
pub fn optimize_study(study: &Study) -> Result<OptimizationReport, DesignError> {
    let bounds: Vec<[f64; 2]> = study.variables.iter().map(|v| v.bounds).collect();
    let options = search_options(study, &bounds)?;
    let eval = |x: &[f64]| evaluate_design(study, x);
    let search = minimize(&bounds, &options, &eval)?;
    let initial = evaluate_design(study, &study.initial_values())?;
    let optimum = search.best.clone();

    let mut active = active_bounds(study, &search);
    let lost = coverage_losing_polls(&search);
    if !lost.is_empty() {
        active.push(format!("coverage >= {} %", study.min_coverage * 100.0));
    }
    let binding = binding_coverage(study, &lost)?;

    let (rounding_candidates, rounded) = match study.rounding_step {
        Some(step) => round_to_step(study, &optimum.x, step)?,
        None => (Vec::new(), None),
    };

    let map = objective_map(study, &optimum.x, &bounds)?;

    Ok(OptimizationReport {
        variables: study.variables.iter().map(|v| v.name.clone()).collect(),
        initial,
        optimum,
        active,
        binding,
        rounded,
        rounding_candidates,
        search,
        map,
    })
}

/// The search settings of `study` over `bounds`: its coarse grid within the budget,
/// a final mesh of 1e-5 of the widest range unless the study gives one.
fn search_options(study: &Study, bounds: &[[f64; 2]]) -> Result<SearchOptions, DesignError> {
    let widest = bounds.iter().map(|b| b[1] - b[0]).fold(0.0, f64::max);
    let grid_points = coarse_grid_points(
        study.solver.grid,
        bounds.len(),
        study.solver.max_evaluations,
    )
    .map_err(DesignError::Solver)?;
    Ok(SearchOptions {
        grid_points,
        min_step: if study.solver.min_step > 0.0 {
            study.solver.min_step
        } else {
            1e-5 * widest
        },
        max_evaluations: study.solver.max_evaluations,
        seed: study.solver.seed,
    })
}

/// The bounds the optimum lies on, within two final mesh steps, in words.
fn active_bounds(study: &Study, search: &SearchResult) -> Vec<String> {
    let optimum = &search.best;
    let mut active = Vec::new();
    for (i, v) in study.variables.iter().enumerate() {
        let tol = 2.0 * search.final_step[i].max(1e-12);
        if optimum.x[i] - v.bounds[0] <= tol {
            active.push(format!("{} >= {} (lower bound)", v.name, v.bounds[0]));
        }
        if v.bounds[1] - optimum.x[i] <= tol {
            active.push(format!("{} <= {} (upper bound)", v.name, v.bounds[1]));
        }
    }
    active
}

/// The infeasible points of the last failed poll around a feasible, converged optimum:
/// the coverage constraint binds when there are any.
fn coverage_losing_polls(search: &SearchResult) -> Vec<&Evaluation> {
    if search.best.feasible && search.stop == StopReason::MeshConverged {
        search.last_poll.iter().filter(|e| !e.feasible).collect()
    } else {
        Vec::new()
    }
}

/// The zone points `lost` poll points miss, merged per reason (largest count, union of
/// the extents).
fn binding_coverage(
    study: &Study,
    lost: &[&Evaluation],
) -> Result<Vec<UncoveredPart>, DesignError> {
    let mut binding: Vec<UncoveredPart> = Vec::new();
    for e in lost {
        let report = compute_coverage(&study.model_at(&e.x)?, &study.zone);
        for part in report.uncovered {
            match binding.iter_mut().find(|b| b.reason == part.reason) {
                Some(b) => {
                    b.count = b.count.max(part.count);
                    b.min = b.min.inf(&part.min);
                    b.max = b.max.sup(&part.max);
                }
                None => binding.push(part),
            }
        }
    }
    Ok(binding)
}

/// Rounding of `optimum` to multiples of `step`: every floor / ceil combination (of the
/// first 10 variables), re-checked; the candidates and the best of them.
fn round_to_step(
    study: &Study,
    optimum: &[f64],
    step: f64,
) -> Result<(Vec<Evaluation>, Option<Evaluation>), DesignError> {
    let k = optimum.len();
    let combos = 1usize << k.min(10);
    let xs: Vec<Vec<f64>> = (0..combos)
        .map(|mask| {
            (0..k)
                .map(|i| {
                    let x = optimum[i] / step;
                    let up = i < 10 && mask & (1 << i) != 0;
                    step * if up { x.ceil() } else { x.floor() }
                })
                .collect()
        })
        .collect();
    let mut unique: Vec<Vec<f64>> = Vec::new();
    for x in xs {
        if !unique.contains(&x) {
            unique.push(x);
        }
    }
    let rounding_candidates = unique
        .par_iter()
        .map(|x| evaluate_design(study, x))
        .collect::<Result<Vec<_>, _>>()?;
    let mut best: Option<&Evaluation> = None;
    for c in &rounding_candidates {
        if best.is_none_or(|b| c.better_than(b)) {
            best = Some(c);
        }
    }
    let rounded = best.cloned();
    Ok((rounding_candidates, rounded))
}

/// Cells per axis of the objective map.
const MAP_CELLS: usize = 21;

/// The objective over the first two variables, the others held at the optimum: a grid of
/// [`MAP_CELLS`] per axis (81 with one variable) placed so that the optimum is a cell
/// centre, so the optimum's cell shows the optimum's own evaluation (feasible when the
/// optimum is) rather than a neighbouring grid point's.
fn objective_map(
    study: &Study,
    optimum: &[f64],
    bounds: &[[f64; 2]],
) -> Result<ObjectiveMap, DesignError> {
    let k = bounds.len();
    let n = if k == 1 { 81 } else { MAP_CELLS };
    let axis = |i: usize| -> Vec<f64> { map_axis(bounds[i], optimum[i], n) };
    let xs = axis(0);
    let ys = if k == 1 { Vec::new() } else { axis(1) };
    let pts: Vec<Vec<f64>> = if k == 1 {
        xs.iter().map(|&a| vec![a]).collect()
    } else {
        ys.iter()
            .flat_map(|&b| {
                xs.iter().map(move |&a| {
                    let mut x = optimum.to_vec();
                    x[0] = a;
                    x[1] = b;
                    x
                })
            })
            .collect()
    };
    let values = pts
        .par_iter()
        .map(|x| evaluate_design(study, x))
        .collect::<Result<Vec<_>, _>>()?;
    Ok(ObjectiveMap {
        x_name: study.variables[0].name.clone(),
        y_name: study.variables.get(1).map(|v| v.name.clone()),
        xs,
        ys,
        values,
    })
}

/// Cell centres spaced `(hi - lo) / (n - 1)` within `[lo, hi]`, one of them exactly at
/// `centre` (which lies in the bounds).
fn map_axis([lo, hi]: [f64; 2], centre: f64, n: usize) -> Vec<f64> {
    let h = (hi - lo) / (n - 1) as f64;
    if h <= 0.0 {
        return vec![centre];
    }
    let below = ((centre - lo) / h + 1e-9).floor() as i64;
    let above = ((hi - centre) / h + 1e-9).floor() as i64;
    (-below..=above).map(|j| centre + j as f64 * h).collect()
}

/// One evaluated design in report form, SI: the variable values by name (m), the
/// objective (in [`OptimizationSummary::objective_unit`]), the coverage.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct EvaluationReport {
    /// Variable values by name (m).
    pub values: std::collections::BTreeMap<String, f64>,
    /// The objective.
    pub objective: f64,
    /// Covered fraction of the zone.
    pub coverage: f64,
    /// Whether the coverage meets the requirement.
    pub feasible: bool,
}

/// The result of [`optimize_study`] in report form: what `pickarm optimize --json`
/// prints. SI: lengths in m; the objective in `objective_unit` (`m`, `m^2`, `m^3`), or,
/// for a weighted sum of terms of different dimensions (which has no SI value), in the
/// study's own units with `objective_unit` `null`. Constraint texts
/// (`active_constraints`) quote the study file's numbers.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct OptimizationSummary {
    /// The study file.
    pub study: String,
    /// The model's name.
    pub model: String,
    /// The model's length unit (a display hint: the numbers are SI).
    pub length_unit: &'static str,
    /// The objective (`paper`, `area`, `2*reach + volume`).
    pub objective_kind: String,
    /// Unit of every objective value (`null`: mixed dimensions, study units).
    pub objective_unit: Option<String>,
    /// The optimum's variable values by name (m).
    pub optimum: std::collections::BTreeMap<String, f64>,
    /// The optimum's objective.
    pub objective: f64,
    /// The optimum's covered fraction of the zone.
    pub coverage: f64,
    /// Whether the optimum meets the required coverage.
    pub feasible: bool,
    /// Required covered fraction.
    pub required_coverage: f64,
    /// Active constraints at the optimum, in words.
    pub active_constraints: Vec<String>,
    /// The rounded design's values (m; `null` without a rounding step).
    pub rounded: Option<std::collections::BTreeMap<String, f64>>,
    /// Its objective.
    pub rounded_objective: Option<f64>,
    /// Its coverage.
    pub rounded_coverage: Option<f64>,
    /// The manufacturing step (m).
    pub rounding_step: Option<f64>,
    /// Every rounding candidate evaluated.
    pub rounding_candidates: Vec<EvaluationReport>,
    /// The design as written in the model file.
    pub initial: EvaluationReport,
    /// Evaluations of the search.
    pub evaluations: usize,
    /// `mesh converged` or `evaluation budget`.
    pub stop: &'static str,
    /// Final mesh size per variable (m).
    pub final_step: Vec<f64>,
}

impl OptimizationSummary {
    /// The summary of `report`, the result of [`optimize_study`] on `study`.
    pub fn new(study: &Study, report: &OptimizationReport) -> Self {
        let per_m = study.base.display_units().length.from_si();
        let si = |x: f64| x / per_m;
        let dim = study.objective.length_dimension();
        let objective_si = |v: f64| dim.map_or(v, |k| v / per_m.powi(k));
        let values = |x: &[f64]| {
            report
                .variables
                .iter()
                .cloned()
                .zip(x.iter().map(|v| si(*v)))
                .collect::<std::collections::BTreeMap<_, _>>()
        };
        let eval = |e: &Evaluation| EvaluationReport {
            values: values(&e.x),
            objective: objective_si(e.objective),
            coverage: e.coverage,
            feasible: e.feasible,
        };
        let objective_kind = study.objective.formula();
        Self {
            study: study.file.clone(),
            model: study.base.name().to_string(),
            length_unit: study.base.display_units().length.symbol(),
            objective_kind,
            objective_unit: dim.map(|k| if k == 1 { "m".into() } else { format!("m^{k}") }),
            optimum: values(&report.optimum.x),
            objective: objective_si(report.optimum.objective),
            coverage: report.optimum.coverage,
            feasible: report.optimum.feasible,
            required_coverage: study.min_coverage,
            active_constraints: report.active.clone(),
            rounded: report.rounded.as_ref().map(|r| values(&r.x)),
            rounded_objective: report.rounded.as_ref().map(|r| objective_si(r.objective)),
            rounded_coverage: report.rounded.as_ref().map(|r| r.coverage),
            rounding_step: study.rounding_step.map(si),
            rounding_candidates: report.rounding_candidates.iter().map(eval).collect(),
            initial: eval(&report.initial),
            evaluations: report.search.evaluations,
            stop: match report.search.stop {
                StopReason::MeshConverged => "mesh converged",
                StopReason::EvaluationBudget => "evaluation budget",
            },
            final_step: report.search.final_step.iter().map(|s| si(*s)).collect(),
        }
    }
}

#[cfg(test)]
mod report_tests {
    use super::*;
    use crate::design::parse_study_str;

    fn study(objective: &str) -> Study {
        parse_study_str(
            &format!(
                "model = \"eggplant\"\nobjective = {objective}\n[zone]\nunit = \"mm\"\n\
                 box = {{ min = [800, 0, 340], max = [800, 0, 340] }}\n\
                 [[variables]]\nname = \"x1\"\nlink = 2\nfield = \"a\"\nbounds = [200, 500]\n\
                 [[variables]]\nname = \"x2\"\nlink = 3\nfield = \"a\"\nbounds = [200, 500]\n\
                 [rounding]\nstep = 50\n"
            ),
            "s.toml",
            None,
        )
        .unwrap()
    }

    fn eval(x: [f64; 2], objective: f64) -> Evaluation {
        Evaluation {
            x: x.to_vec(),
            objective,
            coverage: 1.0,
            feasible: true,
        }
    }

    fn report(optimum: Evaluation, rounded: Evaluation) -> OptimizationReport {
        OptimizationReport {
            variables: vec!["x1".into(), "x2".into()],
            initial: eval([350.0, 350.0], paper_objective(350.0, 350.0)),
            optimum: optimum.clone(),
            active: vec!["coverage >= 100 %".into()],
            binding: Vec::new(),
            rounded: Some(rounded.clone()),
            rounding_candidates: vec![rounded],
            search: SearchResult {
                best: optimum,
                grid: Vec::new(),
                grid_points: 21,
                evaluations: 123,
                final_step: vec![0.004, 0.008],
                stop: StopReason::MeshConverged,
                last_poll: Vec::new(),
            },
            map: ObjectiveMap {
                x_name: "x1".into(),
                y_name: Some("x2".into()),
                xs: Vec::new(),
                ys: Vec::new(),
                values: Vec::new(),
            },
        }
    }

    #[test]
    fn optimization_summary_is_si() {
        let s = study("\"paper\"");
        let (x1, x2) = (312.0, 335.0);
        let r = report(
            eval([x1, x2], paper_objective(x1, x2)),
            eval([350.0, 350.0], paper_objective(350.0, 350.0)),
        );
        let sum = OptimizationSummary::new(&s, &r);
        // Lengths in m.
        assert_eq!(sum.optimum["x1"], 0.312);
        assert_eq!(sum.optimum["x2"], 0.335);
        assert_eq!(sum.rounded.as_ref().unwrap()["x1"], 0.35);
        assert_eq!(sum.rounding_step, Some(0.05));
        assert!(
            (sum.final_step[0] - 4e-6).abs() < 1e-20 && (sum.final_step[1] - 8e-6).abs() < 1e-20
        );
        // Eq. 1 is quadratic in the lengths: evaluated in m directly (second route).
        let direct = paper_objective(0.312, 0.335);
        assert!(
            (sum.objective - direct).abs() < 1e-15 * direct,
            "{} vs {direct}",
            sum.objective
        );
        assert_eq!(sum.objective_unit.as_deref(), Some("m^2"));
        assert!((sum.initial.objective - paper_objective(0.35, 0.35)).abs() < 1e-15);
        assert_eq!((sum.evaluations, sum.stop), (123, "mesh converged"));
        assert_eq!((sum.model.as_str(), sum.length_unit), ("eggplant", "mm"));
        let v = serde_json::to_value(&sum).unwrap();
        assert_eq!(v["rounded"]["x2"], 0.35);
        assert_eq!(v["objective_kind"], "paper");

        // A sum of terms of different dimensions has no SI value: kept, unit null.
        let s = study("{ reach = 2.0, area = 1.0 }");
        let r = report(eval([300.0, 300.0], 1234.5), eval([300.0, 300.0], 1234.5));
        let sum = OptimizationSummary::new(&s, &r);
        assert_eq!((sum.objective, sum.objective_unit), (1234.5, None));
        assert!(
            sum.objective_kind.contains("2*reach"),
            "{}",
            sum.objective_kind
        );
    }

    #[test]
    fn map_axis_has_the_optimum_as_a_cell_centre() {
        // 0..100 in 21 cells: spacing 5; the optimum 37.5 is a centre, the others step
        // by 5 and stay within the bounds.
        let xs = map_axis([0.0, 100.0], 37.5, 21);
        assert!(xs.contains(&37.5));
        assert_eq!(xs.len(), 20);
        assert!((xs[0] - 2.5).abs() < 1e-12 && (xs[19] - 97.5).abs() < 1e-12);
        assert!(xs.windows(2).all(|w| (w[1] - w[0] - 5.0).abs() < 1e-12));
        // An optimum on a bound keeps the full 21.
        let xs = map_axis([0.0, 100.0], 100.0, 21);
        assert_eq!((xs.len(), xs[0], xs[20]), (21, 0.0, 100.0));
    }
}
