//! `pickarm optimize`: link-length design against a required zone.
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::design::{OptimizationSummary, StopReason, load_study, optimize_study};
use pickarm_core::workspace::ZoneShape;

use crate::post::save_figure;
use crate::post::workspace_plots::ObjectiveFigure;

/// Arguments of `pickarm optimize`.
#[derive(clap::Args, Debug)]
pub struct OptimizeArgs {
    /// Study: a built-in name (`eggplant`, the default) or a study file (TOML).
    #[arg(default_value = "eggplant")]
    study: String,
    /// Write the objective figure (objective.svg/png) into this folder.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print JSON instead of text (SI units: lengths in m).
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm optimize`.
pub fn run(args: &OptimizeArgs) -> Result<ExitCode> {
    let study = load_study(&args.study)?;
    let report = optimize_study(&study)?;
    let unit = study.base.display_units().length.symbol();
    let names = &report.variables;
    let summary = OptimizationSummary::new(&study, &report);
    let objective_name = &summary.objective_kind;

    if let Some(dir) = &args.out {
        let o = &report.optimum.x;
        let fig = ObjectiveFigure {
            title: format!(
                "{}: objective {objective_name} over {}",
                study.base.name(),
                names.iter().take(2).cloned().collect::<Vec<_>>().join(", ")
            ),
            map: &report.map,
            optimum: (o[0], o.get(1).copied().unwrap_or(0.5)),
            rounded: report
                .rounded
                .as_ref()
                .map(|r| (r.x[0], r.x.get(1).copied().unwrap_or(0.5))),
            unit,
        };
        let written = save_figure(&fig, dir, "objective", (900, 800))?;
        if !args.json {
            for p in &written {
                eprintln!("wrote {}", p.display());
            }
        }
    }

    // No design found that meets the coverage is "no solution" (exit 1), as for IK.
    let code = if report.optimum.feasible {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
        return Ok(code);
    }
    let show = |x: &[f64]| {
        names
            .iter()
            .zip(x)
            .map(|(n, v)| format!("{n} = {v:.3} {unit}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    println!(
        "study: {} (model {}, objective {objective_name})",
        study.file,
        study.base.name()
    );
    if let ZoneShape::Rectangle { r, z } = &study.zone.shape {
        let s = study.base.display_units().length.from_si();
        println!(
            "zone: r {:.1}..{:.1}, z {:.1}..{:.1} {unit}, check spacing {:.2} {unit}",
            r[0] * s,
            r[1] * s,
            z[0] * s,
            z[1] * s,
            study.zone.spacing * s
        );
    }
    println!("required coverage: {} %", study.min_coverage * 100.0);
    println!(
        "as written: {} -> objective {:.6e}, coverage {:.2} %",
        show(&report.initial.x),
        report.initial.objective,
        report.initial.coverage * 100.0
    );
    println!(
        "optimum: {} -> objective {:.6e}, coverage {:.2} %{}",
        show(&report.optimum.x),
        report.optimum.objective,
        report.optimum.coverage * 100.0,
        if report.optimum.feasible {
            ""
        } else {
            " (INFEASIBLE: no design the search evaluated meets the coverage; a finer [solver] grid or narrower bounds may find one)"
        }
    );
    println!(
        "search: {} evaluations ({}^{} grid, then mesh-adaptive polling), stopped: {}, final mesh {}",
        report.search.evaluations,
        report.search.grid_points,
        names.len(),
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
    );
    if report.active.is_empty() {
        println!("active constraints: none");
    } else {
        println!("active constraints: {}", report.active.join("; "));
    }
    let s = study.base.display_units().length.from_si();
    for b in &report.binding {
        println!(
            "  binding zone points ({}): up to {} points near r/x {:.1}..{:.1}, z/y {:.1}..{:.1} {unit}",
            b.reason.name(),
            b.count,
            b.min.x * s,
            b.max.x * s,
            b.min.y * s,
            b.max.y * s
        );
    }
    if let (Some(r), Some(step)) = (&report.rounded, study.rounding_step) {
        println!(
            "rounded to {step} {unit}: {} -> objective {:.6e}, coverage {:.2} %{}",
            show(&r.x),
            r.objective,
            r.coverage * 100.0,
            if r.feasible {
                ""
            } else {
                " (no rounded candidate meets the coverage)"
            }
        );
        for c in &report.rounding_candidates {
            println!(
                "  candidate {}: objective {:.6e}, coverage {:.2} %",
                show(&c.x),
                c.objective,
                c.coverage * 100.0
            );
        }
    }
    Ok(code)
}
