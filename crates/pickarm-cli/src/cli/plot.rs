//! `pickarm plot`: the simulation figures, from a run or a saved results file.
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;

use super::common::ModelArg;
use crate::post::csv::results_from_csv;
use crate::post::study::{simulate_model, write_simulation_figures};

/// Arguments of `pickarm plot`.
#[derive(clap::Args, Debug)]
pub struct PlotArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Draw from a saved `results.csv` (from `pickarm simulate`) instead of simulating;
    /// joint-limit bands then need no model (a CSV carries none, so none are drawn).
    #[arg(long)]
    results: Option<PathBuf>,
    /// Output folder: figures go to `DIR/figures/` as SVG and PNG.
    #[arg(long, short, default_value = "pickarm-out")]
    out: PathBuf,
}

/// Runs `pickarm plot`.
pub fn run(args: &PlotArgs) -> Result<ExitCode> {
    let results = match &args.results {
        Some(path) => {
            // At most the file-size limit, UTF-8 (errors name the file).
            let text = pickarm_core::model::read_model_text(path)?;
            results_from_csv(&text, &path.display().to_string())?
        }
        None => simulate_model(&args.model.model, &args.model.urdf_options()?)?.1,
    };
    let (_, files) = write_simulation_figures(&args.out, &results)?;
    for f in files {
        println!("wrote {}", f.display());
    }
    Ok(ExitCode::SUCCESS)
}
