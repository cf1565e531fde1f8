//! `pickarm simulate`: kinematic simulation, results table and violation report.
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::mbd::{LoadedMechanism, SimulationResults, SimulationSummary, simulate_loaded};
use serde::Serialize;

use super::common::{ModelArg, TimeGridArg};
use crate::post::csv::results_csv;
use crate::post::write_atomic;

/// Arguments of `pickarm simulate`.
#[derive(clap::Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    model: ModelArg,
    #[command(flatten)]
    grid: TimeGridArg,
    /// Output directory for `results.csv` (created if missing).
    #[arg(long, default_value = "pickarm-out")]
    out: PathBuf,
    /// Print a JSON summary instead of text (SI units).
    #[arg(long)]
    json: bool,
}

/// `simulate --json`: the library's summary and the path of the results table.
#[derive(Serialize)]
struct SimulateOutput {
    #[serde(flatten)]
    summary: SimulationSummary,
    csv: String,
}

/// Runs `pickarm simulate`.
pub fn run(args: &SimulateArgs) -> Result<ExitCode> {
    let loaded = LoadedMechanism::load(&args.model.model, &args.model.urdf_options()?)?;
    let warnings = loaded.warnings.clone();
    let run = simulate_loaded(loaded, args.grid.options())?;
    if let Some(n) = &run.drive_note {
        eprintln!("note: {n}");
    }
    let res = &run.results;
    let csv = write_results(&args.out, res)?;
    if args.json {
        let out = SimulateOutput {
            summary: run.summary,
            csv: csv.display().to_string(),
        };
        println!("{}", serde_json::to_string_pretty(&out)?);
    } else {
        print!("{}", res.to_text(&csv, &warnings));
    }
    Ok(ExitCode::SUCCESS)
}

/// Writes `dir/results.csv` through a temporary file in the same directory and a
/// rename, so a reader never sees a partial file. Creates `dir` if missing.
pub(crate) fn write_results(dir: &Path, res: &SimulationResults) -> Result<PathBuf> {
    let path = dir.join("results.csv");
    write_atomic(&path, results_csv(res).as_bytes())?;
    Ok(path)
}
