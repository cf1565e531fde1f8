//! `pickarm fk`: forward kinematics.
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::kinematics::fk_report;

use super::common::{ModelArg, joint_warnings, parse_joints};

/// Arguments of `pickarm fk`.
#[derive(clap::Args, Debug)]
pub struct FkArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Joint values, comma-separated: radians, or degrees with a `d` suffix (`0,30d,-45d,10d`);
    /// prismatic joints in the model's length unit.
    #[arg(long, short, allow_hyphen_values = true)]
    joints: String,
    /// Also print every joint frame.
    #[arg(long)]
    frames: bool,
    /// Print JSON instead of text (SI units: rad, m).
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm fk`.
pub fn run(args: &FkArgs) -> Result<ExitCode> {
    let model = args.model.load()?;
    let q = parse_joints(&model, &args.joints, "--joints")?;
    for w in joint_warnings(&model, &args.joints, &q, "--joints") {
        eprintln!("warning: {}", pickarm_core::text::terminal(&w));
    }
    let report = fk_report(&model, &q, args.frames)?;
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else {
        print!("{}", report.to_text(&model));
    }
    Ok(ExitCode::SUCCESS)
}
