//! `pickarm crosscheck`: the multibody mechanism against D-H forward kinematics.
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::mbd::{SimulationOptions, crosscheck};
use serde_json::json;

use super::common::{ModelArg, TimeGridArg, trim_num};

/// Arguments of `pickarm crosscheck`.
#[derive(clap::Args, Debug)]
pub struct CrosscheckArgs {
    #[command(flatten)]
    model: ModelArg,
    #[command(flatten)]
    grid: TimeGridArg,
    /// Largest position difference accepted, as a fraction of the reach.
    #[arg(long, default_value_t = 1e-9)]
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
    let relative = r.max_position_error / r.reach.max(f64::MIN_POSITIVE);
    let pass = relative <= args.tolerance && r.max_orientation_error <= args.tolerance;
    let d = mech.display_units();
    let (ls, lsym) = (d.length.from_si(), d.length.symbol());
    if args.json {
        let out = json!({
            "model": mech.name(),
            "steps": r.steps,
            "compared": r.compared,
            "max_position_error_m": r.max_position_error,
            "max_position_error_relative": relative,
            "max_position_at": { "time": r.max_position_at.0, "marker": r.max_position_at.1 },
            "max_orientation_error_rad": r.max_orientation_error,
            "max_orientation_at": { "time": r.max_orientation_at.0, "marker": r.max_orientation_at.1 },
            "axis_offset_m": r.axis_offset,
            "axis_angle_rad": r.axis_angle,
            "reach_m": r.reach,
            "tolerance": args.tolerance,
            "pass": pass,
        });
        println!("{}", serde_json::to_string_pretty(&out)?);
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
