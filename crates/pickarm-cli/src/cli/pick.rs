//! `pickarm pick`: will this arm pick the fruit in this scenario, and how fast?
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::pick::{load_pick_task_named, plan_picks};

use super::common::positive_seconds;
use crate::post::PostError;
use crate::post::study_picking::write_pick_outputs;

/// Arguments of `pickarm pick`.
#[derive(clap::Args, Debug)]
pub struct PickArgs {
    /// The scenario file (TOML): arm, fruit, approach, times, bin, home, obstacles,
    /// order, platform stops (see the README); or `eggplant-row`, the built-in example.
    scenario: String,
    /// Write picks.csv, summary.json, trajectory.csv and the figures into DIR.
    #[arg(long, value_name = "DIR")]
    out: Option<PathBuf>,
    /// Sample step of trajectory.csv (s).
    #[arg(long, default_value_t = 0.02, allow_negative_numbers = true, value_parser = positive_seconds, value_name = "S")]
    dt: f64,
    /// Print the report as JSON (SI units) instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm pick`.
pub fn run(args: &PickArgs) -> Result<ExitCode> {
    let task = load_pick_task_named(&args.scenario)?;
    // The arm's load warnings are the report's first warnings (printed with it).
    let plan = plan_picks(&task)?;
    let written = match &args.out {
        Some(dir) => {
            write_pick_outputs(dir, &task, &plan, args.dt)
                .map_err(|e| match e {
                    // The step is the flag at fault; a file error names its file.
                    PostError::Options(_) => {
                        anyhow::Error::new(e).context(format!("--dt {}", args.dt))
                    }
                    e => anyhow::Error::new(e).context(format!("--out {}", dir.display())),
                })?
                .files
        }
        None => Vec::new(),
    };
    if args.json {
        println!("{}", serde_json::to_string_pretty(&plan.report)?);
    } else {
        print!("{}", plan.report.to_text(&task));
        for p in &written {
            println!("wrote {}", p.display());
        }
    }
    Ok(ExitCode::SUCCESS)
}
