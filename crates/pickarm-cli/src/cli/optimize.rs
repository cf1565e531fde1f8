//! `pickarm optimize`: link-length design against a required zone, or co-design of the
//! arm, its mounting and its drives on a picking task (a scenario study).
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::codesign::{
    AnyStudy, CodesignReport, CodesignStudy, load_any_study, optimize_codesign, variant_files,
};
use pickarm_core::design::{OptimizationSummary, Study, optimize_study};

use crate::post::design_plots::FrontFigure;
use crate::post::save_figure;
use crate::post::workspace_plots::ObjectiveFigure;
use crate::post::write_atomic;

/// Arguments of `pickarm optimize`.
#[derive(clap::Args, Debug)]
pub struct OptimizeArgs {
    /// Study: a built-in name (`eggplant`, the default) or a study file (TOML): a zone
    /// study, or a scenario study (`scenario = ...`) scored on a picking task.
    #[arg(default_value = "eggplant")]
    study: String,
    /// Write the figures (and, for a scenario study, pareto.csv and the chosen design's
    /// model and scenario files) into this folder.
    #[arg(long)]
    out: Option<PathBuf>,
    /// Print JSON instead of text (SI units: lengths in m).
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm optimize`.
pub fn run(args: &OptimizeArgs) -> Result<ExitCode> {
    match load_any_study(&args.study)? {
        AnyStudy::Zone(study) => run_zone_study(args, &study),
        AnyStudy::Scenario(study) => run_scenario_study(args, &study),
    }
}

fn run_zone_study(args: &OptimizeArgs, study: &Study) -> Result<ExitCode> {
    let report = optimize_study(study)?;
    let summary = OptimizationSummary::new(study, &report);
    let objective_name = &summary.objective_kind;

    if let Some(dir) = &args.out {
        let fig = ObjectiveFigure::for_study(
            study,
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
    let code = exit_code(report.optimum.feasible);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&summary)?);
        return Ok(code);
    }
    println!("{}", report.to_text(study, objective_name));
    Ok(code)
}

fn run_scenario_study(args: &OptimizeArgs, study: &CodesignStudy) -> Result<ExitCode> {
    let report = optimize_codesign(study)?;
    if let Some(dir) = &args.out {
        let written = write_outputs(study, &report, dir)?;
        if !args.json {
            for p in &written {
                eprintln!("wrote {}", p.display());
            }
        }
    }
    let code = exit_code(report.chosen.is_some());
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(code);
    }
    print!("{}", report.to_text(study));
    Ok(code)
}

/// No feasible design is "no solution" (exit 1), as for IK.
fn exit_code(found: bool) -> ExitCode {
    if found {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    }
}

/// `pareto.csv`, the front figure and the chosen design's files.
fn write_outputs(
    study: &CodesignStudy,
    report: &CodesignReport,
    dir: &Path,
) -> Result<Vec<PathBuf>> {
    std::fs::create_dir_all(dir)?;
    let mut written = Vec::new();
    let csv = dir.join("pareto.csv");
    write_atomic(&csv, report.pareto_csv().as_bytes())?;
    written.push(csv);
    written.extend(save_figure(
        &FrontFigure::new(report),
        dir,
        "front",
        (1000, 800),
    )?);
    if let Some(chosen) = report.chosen_design() {
        written.extend(write_design(study, &chosen.values, dir, "chosen")?);
    }
    // Every front point's files, so each reported design can be run with `pick`.
    let front = dir.join("front");
    std::fs::create_dir_all(&front)?;
    for point in report.pareto.iter().filter(|p| p.feasible) {
        let stem = format!("design{}", point.design.unwrap_or_default());
        written.extend(write_design(study, &point.values, &front, &stem)?);
    }
    Ok(written)
}

/// A design's model file (when its arm changes) and `{stem}_scenario.toml` in `dir`.
fn write_design(
    study: &CodesignStudy,
    values: &[f64],
    dir: &Path,
    stem: &str,
) -> Result<Vec<PathBuf>> {
    let files = variant_files(study, values, stem)?;
    let mut written = Vec::new();
    if let Some((name, text)) = &files.model {
        let p = dir.join(name);
        write_atomic(&p, text.as_bytes())?;
        written.push(p);
    }
    let p = dir.join(format!("{stem}_scenario.toml"));
    write_atomic(&p, files.scenario.as_bytes())?;
    written.push(p);
    Ok(written)
}
