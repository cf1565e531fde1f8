//! `pickarm verify`: ADAMS-style model verify of the mechanism.
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::mbd::{LoadedMechanism, VerifyOptions};

use super::common::ModelArg;

/// Arguments of `pickarm verify`.
#[derive(clap::Args, Debug)]
pub struct VerifyArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Dynamic quantities (torques) are wanted: parts without mass fail the verify.
    #[arg(long)]
    dynamics: bool,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm verify`: exit 0 when verified, 1 when not.
pub fn run(args: &VerifyArgs) -> Result<ExitCode> {
    let loaded = LoadedMechanism::load(&args.model.model, &args.model.urdf_options()?)?;
    let report = loaded.verify(&VerifyOptions {
        dynamics: args.dynamics,
        ..Default::default()
    });
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{}", report.to_text_with_parts(&loaded.mechanism));
    }
    Ok(if report.verified {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
