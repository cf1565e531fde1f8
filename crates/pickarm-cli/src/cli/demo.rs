//! `pickarm demo`: the built-in eggplant study, end to end.
use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Result;
use nalgebra::Vector3;
use pickarm_core::kinematics::ik::{IkRequest, OrientationGoal, solve_ik};
use pickarm_core::kinematics::{PoseReport, gripper_pose, ik_report};
use pickarm_core::model::builtin_model;

use super::progress::{advance, progress_bar};
use super::report::StudyArgs;
use crate::post::study::run_study;

/// Arguments of `pickarm demo`.
#[derive(clap::Args, Debug)]
pub struct DemoArgs {
    /// Output folder (created if missing; other files in it are kept).
    #[arg(long, short, default_value = "pickarm-out")]
    out: PathBuf,
    /// Zone, study, scenario and added masses of the study (default: the paper's zone
    /// and design study).
    #[command(flatten)]
    study: StudyArgs,
}

/// Runs `pickarm demo`.
pub fn run(args: &DemoArgs) -> Result<ExitCode> {
    let model = builtin_model("eggplant").expect("built-in eggplant model");
    let units = model.display_units();
    println!("== pickarm demo: the eggplant picking arm of the seed paper ==\n");
    println!("-- Structure and D-H parameters (Table 1) --");
    let mech = pickarm_core::mbd::load_mechanism("eggplant")?;
    let info = pickarm_core::info::model_info(&model, Some(&mech));
    print!("{}", info.to_text());
    println!("\n-- Forward kinematics at the zero configuration (eq. 4, corrected a_y sign) --");
    let q0 = model.zero_configuration();
    let pose = PoseReport::new(&gripper_pose(&model, &q0));
    print!("{}", pose.to_text("gripper", units));

    // A fruit 600 mm from the waist axis at 30 deg azimuth, 500 mm above the floor,
    // picked with a horizontal approach (the paper's theta4 = -(theta2 + theta3) case).
    let (r, azimuth, z) = (0.600, 30f64.to_radians(), 0.500);
    let position = Vector3::new(r * azimuth.cos(), r * azimuth.sin(), z);
    println!(
        "\n-- Inverse kinematics: fruit at {} {}, horizontal approach --",
        units.point_to([position.x, position.y, position.z], 1),
        units.length.symbol()
    );
    let request = IkRequest {
        from: q0,
        ..IkRequest::new(&model, position, OrientationGoal::Pitch(0.0))
    };
    match solve_ik(&model, &request) {
        Ok(answer) => {
            print!(
                "{}",
                ik_report(&model, &request, &Ok(answer)).to_text(&model, true)
            );
            println!(
                "  (the paper claims 8 solution sets; there are at most 4: 2 waist x 2 elbow branches)"
            );
        }
        Err(e) => println!("  no solution: {e}"),
    }

    println!(
        "\n-- Full study: workspace, design, verify, simulation, figures, animation, report --"
    );
    let eggplant = super::common::ModelArg {
        model: "eggplant".into(),
        tip: None,
        base: None,
        package_path: Vec::new(),
        tool: None,
    };
    let options = args.study.options(&eggplant, args.out.clone())?;
    let bar = progress_bar();
    let started = std::time::Instant::now();
    let out = run_study(&options, &|stage, done, total| {
        advance(&bar, stage, done, total)
    })?;
    bar.finish_and_clear();
    for line in &out.summary {
        println!("  {line}");
    }
    println!(
        "  {} files in {} ({:.1} s)",
        out.files.len(),
        args.out.display(),
        started.elapsed().as_secs_f64()
    );
    println!("\nreport: {}", out.report_html.display());
    Ok(ExitCode::SUCCESS)
}
