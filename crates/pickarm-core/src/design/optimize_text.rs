//! An optimization as text: what `pickarm optimize` prints; the report quotes its design
//! values and objectives.
use crate::model::fixed;
use crate::workspace::uncovered_text;

use super::optimize::OptimizationReport;
use super::study::Study;

/// Design values by name in the study's length unit to 0.1 mm: `x1 = 464.6 mm, x2 =
/// 266.5 mm` (study variables are in the model's length unit).
pub fn design_values(study: &Study, x: &[f64]) -> String {
    let unit = study.base.display_units().length;
    study
        .variables
        .iter()
        .zip(x)
        .map(|(v, x)| {
            format!(
                "{} = {} {}",
                v.name,
                fixed(*x, unit.decimals()),
                unit.symbol()
            )
        })
        .collect::<Vec<_>>()
        .join(", ")
}

/// An objective value with its unit, the study's length unit to the objective's power
/// (none for a weighted sum of terms of different dimensions): `4.9513e5 mm²`.
pub fn objective_text(study: &Study, v: f64) -> String {
    let lsym = study.base.display_units().length.symbol();
    let unit = match study.objective.length_dimension() {
        Some(1) => format!(" {lsym}"),
        Some(2) => format!(" {lsym}²"),
        Some(3) => format!(" {lsym}³"),
        _ => String::new(),
    };
    format!("{v:.4e}{unit}")
}

/// `objective ..., coverage ... %` of one evaluated design.
fn evaluation_text(study: &Study, objective: f64, coverage: f64) -> String {
    format!(
        "objective {}, coverage {:.2} %",
        objective_text(study, objective),
        coverage * 100.0
    )
}

impl OptimizationReport {
    /// What `pickarm optimize` prints: the zone, the design as written, the optimum,
    /// the search, the active constraints with the zone points that bind, the rounded
    /// design and every rounding candidate; no final line break. `objective_name` as in
    /// [`OptimizationSummary::objective_kind`](super::OptimizationSummary).
    pub fn to_text(&self, study: &Study, objective_name: &str) -> String {
        let mut out = study_lines(study, objective_name);
        out.extend(evaluated_design_lines(study, self));
        out.push(search_line(study, self));
        out.extend(constraint_lines(study, self));
        out.extend(rounding_lines(study, self));
        out.join("\n")
    }
}

/// The study, its zone (when a section rectangle) and the required coverage.
fn study_lines(study: &Study, objective_name: &str) -> Vec<String> {
    use crate::workspace::ZoneShape;
    let unit = study.base.display_units().length;
    let lsym = unit.symbol();
    let mut out = vec![format!(
        "study: {} (model {}, objective {objective_name})",
        study.file,
        study.base.name()
    )];
    if let ZoneShape::Rectangle { r, z } = &study.zone.shape {
        out.push(format!(
            "zone: r {}..{}, z {}..{} {lsym}, check spacing {}",
            unit.number(r[0]),
            unit.number(r[1]),
            unit.number(z[0]),
            unit.number(z[1]),
            unit.format(study.zone.spacing)
        ));
    }
    out.push(format!(
        "required coverage: {} %",
        study.min_coverage * 100.0
    ));
    out
}

/// The design as written and the optimum, each with its evaluation.
fn evaluated_design_lines(study: &Study, report: &OptimizationReport) -> [String; 2] {
    let i = &report.initial;
    let o = &report.optimum;
    [
        format!(
            "as written: {} -> {}",
            design_values(study, &i.x),
            evaluation_text(study, i.objective, i.coverage)
        ),
        format!(
            "optimum: {} -> {}{}",
            design_values(study, &o.x),
            evaluation_text(study, o.objective, o.coverage),
            if o.feasible {
                ""
            } else {
                " (INFEASIBLE: no design the search evaluated meets the coverage; a finer [solver] grid or narrower bounds may find one)"
            }
        ),
    ]
}

/// The search: evaluations, grid, why it stopped and its final mesh.
fn search_line(study: &Study, report: &OptimizationReport) -> String {
    use crate::design::StopReason;
    let lsym = study.base.display_units().length.symbol();
    format!(
        "search: {} evaluations ({}^{} grid, then mesh-adaptive polling), stopped: {}, final mesh {} {lsym}",
        report.search.evaluations,
        report.search.grid_points,
        report.variables.len(),
        match report.search.stop {
            StopReason::MeshConverged => "mesh converged",
            StopReason::EvaluationBudget => "evaluation budget spent",
        },
        report
            .search
            .final_step
            .iter()
            .map(|s| format!("{s:.2e}"))
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// The active constraints, then what a neighbouring design loses at each binding one.
fn constraint_lines(study: &Study, report: &OptimizationReport) -> Vec<String> {
    use crate::workspace::ZoneShape;
    let unit = study.base.display_units().length;
    let mut out = Vec::new();
    if report.active.is_empty() {
        out.push("active constraints: none".into());
    } else {
        out.push(format!("active constraints: {}", report.active.join("; ")));
    }
    let rectangle = matches!(study.zone.shape, ZoneShape::Rectangle { .. });
    for b in &report.binding {
        out.push(format!(
            "  binding, a neighbouring design loses: {}",
            uncovered_text(b, rectangle, unit)
        ));
    }
    out
}

/// The rounded design and every rounding candidate, when the study rounds.
fn rounding_lines(study: &Study, report: &OptimizationReport) -> Vec<String> {
    let unit = study.base.display_units().length;
    let lsym = unit.symbol();
    let mut out = Vec::new();
    if let (Some(r), Some(step)) = (&report.rounded, study.rounding_step) {
        out.push(format!(
            "rounded to {} {lsym}: {} -> {}{}",
            crate::model::fixed_trimmed(step, unit.decimals()),
            design_values(study, &r.x),
            evaluation_text(study, r.objective, r.coverage),
            if r.feasible {
                ""
            } else {
                " (no rounded candidate meets the coverage)"
            }
        ));
        for c in &report.rounding_candidates {
            out.push(format!(
                "  candidate {}: {}",
                design_values(study, &c.x),
                evaluation_text(study, c.objective, c.coverage)
            ));
        }
    }
    out
}
