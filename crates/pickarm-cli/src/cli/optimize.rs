//! `pickarm optimize`: link-length design against a required zone.
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::design::{OptimizationSummary, load_study, optimize_study};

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
    let summary = OptimizationSummary::new(&study, &report);
    let objective_name = &summary.objective_kind;

    if let Some(dir) = &args.out {
        let fig = ObjectiveFigure::for_study(
            &study,
            &report,
            format!("{}: design objective", study.base.name()),
        );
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
    println!("{}", report.to_text(&study, objective_name));
    Ok(code)
}
