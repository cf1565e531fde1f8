//! `pickarm info`: joints, D-H table, limits, DOF, reach and mass properties of a model.
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::info::model_info;

use super::common::ModelArg;

/// Arguments of `pickarm info`.
#[derive(clap::Args, Debug)]
pub struct InfoArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Print JSON (SI units) instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm info`.
pub fn run(args: &InfoArgs) -> Result<ExitCode> {
    let model = args.model.load()?;
    let mech = args.model.load_mechanism().ok();
    let info = model_info(&model, mech.as_ref());
    if args.json {
        println!("{}", serde_json::to_string_pretty(&info)?);
    } else {
        print!("{}", info.to_text());
    }
    Ok(ExitCode::SUCCESS)
}
