//! `pickarm fk`: forward kinematics.
use std::process::ExitCode;

use anyhow::Result;
use pickarm_core::kinematics::{
    KinematicsData, compute_forward_kinematics, fk_report, get_frame, get_gripper_pose,
};
use pickarm_core::spatial::{Pose, rpy_from_rotation};

use super::common::{ModelArg, joint_display, joint_warnings, length_scale, parse_joints};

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
    if args.json {
        let report = fk_report(&model, &q, args.frames)?;
        println!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(ExitCode::SUCCESS);
    }
    let mut data = KinematicsData::new(&model);
    compute_forward_kinematics(&model, &mut data, &q);
    let (ls, lsym) = length_scale(&model);
    let gripper = *get_gripper_pose(&data);
    let mut names: Vec<String> = vec!["base".into()];
    names.extend(model.joints().iter().map(|j| j.name().to_string()));
    println!("model: {}", model.name());
    let joints: Vec<String> = (0..q.len())
        .map(|i| {
            format!(
                "{} = {}",
                model.joints()[i].name(),
                joint_display(&model, i, q[i])
            )
        })
        .collect();
    println!("joints: {}", joints.join(", "));
    print_pose("gripper", &gripper, ls, lsym);
    if args.frames {
        for (i, name) in names.iter().enumerate() {
            print_pose(
                &format!("frame {i} ({name})"),
                get_frame(&data, i),
                ls,
                lsym,
            );
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// Prints a pose as position, n/o/a axes and roll-pitch-yaw.
pub fn print_pose(label: &str, pose: &Pose, ls: f64, lsym: &str) {
    let p = pose.translation * ls;
    let r = &pose.rotation;
    let rpy = rpy_from_rotation(r).map(f64::to_degrees);
    println!("{label}:");
    println!("  position p = [{:.4}, {:.4}, {:.4}] {lsym}", p.x, p.y, p.z);
    println!(
        "  n (x axis) = [{:.6}, {:.6}, {:.6}]",
        r[(0, 0)],
        r[(1, 0)],
        r[(2, 0)]
    );
    println!(
        "  o (y axis) = [{:.6}, {:.6}, {:.6}]",
        r[(0, 1)],
        r[(1, 1)],
        r[(2, 1)]
    );
    println!(
        "  a (z axis, approach) = [{:.6}, {:.6}, {:.6}]",
        r[(0, 2)],
        r[(1, 2)],
        r[(2, 2)]
    );
    println!("  rpy = [{:.4}, {:.4}, {:.4}] deg", rpy[0], rpy[1], rpy[2]);
}
