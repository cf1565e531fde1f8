//! `pickarm crosscheck`: the multibody mechanism against D-H forward kinematics.
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::mbd::{SimulationOptions, crosscheck};

use super::common::{ModelArg, TimeGridArg};

/// Arguments of `pickarm crosscheck`.
#[derive(clap::Args, Debug)]
pub struct CrosscheckArgs {
    #[command(flatten)]
    model: ModelArg,
    #[command(flatten)]
    grid: TimeGridArg,
    /// Largest position difference accepted, as a fraction of the reach.
    #[arg(long, default_value_t = 1e-9, allow_negative_numbers = true, value_parser = super::common::non_negative_number)]
    tolerance: f64,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm crosscheck`: exit 0 when the position difference is within
/// `--tolerance` of the reach and the orientation difference within `--tolerance` rad.
pub fn run(args: &CrosscheckArgs) -> Result<ExitCode> {
    let mech = args.model.load_driven_mechanism()?;
    let options = SimulationOptions {
        check_violations: false,
        ..args.grid.options()
    };
    let r = crosscheck(&mech, &options)?;
    let verdict = r.judge(args.tolerance);
    let pass = verdict.pass;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&verdict)?);
    } else {
        print!("{}", verdict.to_text(mech.display_units()));
    }
    Ok(if pass {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
