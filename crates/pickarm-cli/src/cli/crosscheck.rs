//! `pickarm crosscheck`: the multibody mechanism against D-H forward kinematics.
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::mbd::{SimulationOptions, crosscheck};

use super::common::{ModelArg, TimeGridArg, trim_num};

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
    let (relative, pass) = (verdict.max_position_error_relative, verdict.pass);
    let d = mech.display_units();
    let (ls, lsym) = (d.length.from_si(), d.length.symbol());
    if args.json {
        println!("{}", serde_json::to_string_pretty(&verdict)?);
    } else {
        println!(
            "model: {}: multibody mechanism vs D-H forward kinematics, {} steps",
            mech.name(),
            r.steps
        );
        println!("compared markers: {}", r.compared.join(", "));
        println!(
            "joint axes at assembly: largest offset {:.3e} {lsym}, largest angle {:.3e} rad",
            r.axis_offset * ls,
            r.axis_angle
        );
        println!(
            "largest position difference:    {:.3e} m ({:.2e} of the reach {} {lsym}) at t = {} s ({})",
            r.max_position_error,
            relative,
            trim_num(r.reach * ls),
            trim_num(r.max_position_at.0),
            r.max_position_at.1
        );
        println!(
            "largest orientation difference: {:.3e} rad at t = {} s ({})",
            r.max_orientation_error,
            trim_num(r.max_orientation_at.0),
            r.max_orientation_at.1
        );
        println!(
            "{}",
            if pass {
                format!("agree within {:e} of the reach", args.tolerance)
            } else {
                format!(
                    "DISAGREE: more than {:e} of the reach (or rad)",
                    args.tolerance
                )
            }
        );
    }
    Ok(if pass {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
