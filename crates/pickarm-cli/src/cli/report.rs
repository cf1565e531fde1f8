//! `pickarm report`: the full study of a model as `report.html` and `report.md`.
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;

use super::common::ModelArg;
use crate::post::study::{StudyOptions, run_study};

/// Arguments of `pickarm report`.
#[derive(clap::Args, Debug)]
pub struct ReportArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Output folder (created if missing; other files in it are kept).
    #[arg(long, short, default_value = "pickarm-out")]
    out: PathBuf,
}

/// Runs `pickarm report`.
pub fn run(args: &ReportArgs) -> Result<ExitCode> {
    let options = StudyOptions {
        model: args.model.model.clone(),
        urdf: args.model.urdf_options(),
        out: args.out.clone(),
        ..StudyOptions::default()
    };
    let bar = super::demo::progress_bar();
    let out = run_study(&options, &|stage, done, total| {
        super::demo::advance(&bar, stage, done, total)
    })?;
    bar.finish_and_clear();
    for line in &out.summary {
        println!("{line}");
    }
    println!("report: {}", out.report_html.display());
    Ok(ExitCode::SUCCESS)
}
