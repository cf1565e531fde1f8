//! `pickarm ik`: inverse kinematics.
use std::process::ExitCode;

use anyhow::{Result, anyhow, bail};
use pickarm_core::kinematics::ik::{
    IkMethod, IkOptions, IkRequest, OrientationGoal, OrientationKind, Redundancy, Selection,
    SelectionRule, solve_ik,
};
use pickarm_core::kinematics::{describe_ik_error, ik_report};
use pickarm_core::model::Model;
use pickarm_core::spatial::rotation_from_rpy;

use super::common::{
    ModelArg, parse_joints, parse_list, parse_number, parse_position, parse_vector,
};

/// How to pick the solution to print.
#[derive(clap::ValueEnum, Debug, Clone, Copy)]
enum SelectArg {
    /// Least weighted joint travel from `--from` (big joints weigh more).
    Nearest,
    /// Least time at the joint speed limits.
    Shortest,
}

/// Which solver.
#[derive(clap::ValueEnum, Debug, Clone, Copy)]
enum MethodArg {
    /// Closed form when the arm allows it, else numeric.
    Auto,
    /// Closed form only.
    Analytic,
    /// Damped least squares.
    Numeric,
}

/// Arguments of `pickarm ik`.
#[derive(clap::Args, Debug)]
pub struct IkArgs {
    #[command(flatten)]
    model: ModelArg,
    /// Gripper centre `x,y,z` in world coordinates, in the model's length unit.
    #[arg(long, short, allow_hyphen_values = true)]
    position: String,
    /// Approach direction `ax,ay,az` (gripper z axis) in world coordinates.
    #[arg(long, allow_hyphen_values = true, conflicts_with_all = ["pitch", "rpy"])]
    approach: Option<String>,
    /// Approach pitch above the horizontal: radians or degrees with `d` (`0d` = horizontal).
    #[arg(long, allow_hyphen_values = true, conflicts_with = "rpy")]
    pitch: Option<String>,
    /// Full gripper orientation as roll,pitch,yaw (rad or `d`): every analytic solution
    /// for 6R arms with a spherical wrist or three parallel axes, else numeric.
    #[arg(long, allow_hyphen_values = true)]
    rpy: Option<String>,
    /// 7-DOF arms: hold the redundant joint at this value (rad, or degrees with `d`);
    /// default: sample it (`--redundant-samples`).
    #[arg(long, allow_hyphen_values = true)]
    redundant: Option<String>,
    /// 7-DOF arms: how many values of the redundant joint to sample over its range
    /// (default 16).
    #[arg(long, allow_negative_numbers = true, value_parser = super::common::redundant_samples, conflicts_with = "redundant")]
    redundant_samples: Option<usize>,
    /// Current configuration (joint values as for `fk`); default all zero.
    #[arg(long, allow_hyphen_values = true)]
    from: Option<String>,
    /// Print every solution, not only the chosen one.
    #[arg(long)]
    all: bool,
    /// Also list each solution's copies by whole turns of joints whose range spans more
    /// than a turn (the same configuration, other joint values); JSON `"turns"`.
    #[arg(long)]
    turns: bool,
    /// Selection rule.
    #[arg(long, value_enum, default_value = "nearest")]
    select: SelectArg,
    /// Per-joint weights for `nearest` (default n, n-1, ..., 1 from the base).
    #[arg(long, allow_hyphen_values = true)]
    weights: Option<String>,
    /// Speed for joints without `max_velocity` in the model, for `shortest` (rad/s or m/s).
    #[arg(long, default_value_t = 1.0, allow_negative_numbers = true, value_parser = super::common::positive_number)]
    default_speed: f64,
    /// Solver.
    #[arg(long, value_enum, default_value = "auto")]
    method: MethodArg,
    /// Seed of the numeric solver's restarts.
    #[arg(long, default_value_t = pickarm_core::rng::DEFAULT_SEED, allow_negative_numbers = true, value_parser = super::common::seed)]
    seed: u64,
    /// Accept any approach within this angle (degrees) of the requested one (`--approach`
    /// or `--pitch`): the cone is searched as a cone (the closed forms at the in-plane
    /// directions or rolls within it, then the numeric solver), and each solution is
    /// checked by forward kinematics to lie within it. Default 0 (the exact approach).
    #[arg(long, value_name = "DEG", default_value_t = 0.0, allow_negative_numbers = true, value_parser = super::common::tolerance_degrees)]
    approach_tolerance: f64,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm ik`.
pub fn run(args: &IkArgs) -> Result<ExitCode> {
    let model = args.model.load()?;
    let request = build_request(&model, args)?;
    let result = solve_ik(&model, &request);
    if let Err(e) = &result {
        if let Some((argument, problem)) = e.argument_problem() {
            bail!("--{argument}: {problem}");
        }
        if e.is_request_error() {
            bail!(e.clone());
        }
    }
    let report = ik_report(&model, &request, &result);
    if args.json {
        println!("{}", serde_json::to_string_pretty(&report)?);
    }
    match &result {
        Ok(answer) => {
            if !args.json {
                print!("{}", report.to_text(&model, args.all));
            }
            if answer.chosen.is_some() {
                return Ok(ExitCode::SUCCESS);
            }
            eprintln!(
                "no solution within the joint limits ({} found outside them)",
                answer.solutions.len()
            );
        }
        Err(e) => eprintln!("no solution: {}", describe_ik_error(&model, e)),
    }
    Ok(ExitCode::from(1))
}

fn build_request(model: &Model, args: &IkArgs) -> Result<IkRequest> {
    let position = parse_position(model, &args.position, "--position")?;
    let kind = OrientationKind::of(
        args.approach.is_some(),
        args.pitch.is_some(),
        args.rpy.is_some(),
    )
    .map_err(|e| anyhow!("{e}"))?;
    let orientation = match (kind, &args.approach, &args.pitch, &args.rpy) {
        (OrientationKind::Approach, Some(a), _, _) => {
            OrientationGoal::Approach(parse_vector(a, "--approach")?)
        }
        (OrientationKind::Pitch, _, Some(p), _) => {
            OrientationGoal::Pitch(parse_number(p, true, "--pitch")?)
        }
        (OrientationKind::Rotation, _, _, Some(r)) => {
            let items = parse_list(r, 3, "--rpy")?;
            let mut rpy = [0.0; 3];
            for (k, s) in items.iter().enumerate() {
                rpy[k] = parse_number(s, true, "--rpy")?;
            }
            OrientationGoal::Rotation(rotation_from_rpy(rpy))
        }
        _ => OrientationGoal::Free,
    };
    let from = match &args.from {
        Some(f) => parse_joints(model, f, "--from")?,
        None => model.zero_configuration(),
    };
    let weights = match &args.weights {
        None => None,
        Some(w) => {
            let items = parse_list(w, model.dof(), "--weights")?;
            let mut v = Vec::new();
            for s in &items {
                v.push(parse_number(s, false, "--weights")?);
            }
            Some(v)
        }
    };
    let rule = match args.select {
        SelectArg::Nearest => SelectionRule::Nearest,
        SelectArg::Shortest => SelectionRule::Shortest,
    };
    let selection = Selection::with_rule(rule, weights, args.default_speed)
        .map_err(|_| anyhow!("--weights: the weights are for `--select nearest`"))?;
    let method = match args.method {
        MethodArg::Auto => IkMethod::Auto,
        MethodArg::Analytic => IkMethod::Analytic,
        MethodArg::Numeric => IkMethod::Numeric,
    };
    let fixed = args
        .redundant
        .as_deref()
        .map(|v| parse_number(v, true, "--redundant"))
        .transpose()?;
    let redundancy = Redundancy::of(fixed, args.redundant_samples).map_err(|e| anyhow!("{e}"))?;
    Ok(IkRequest {
        tolerance: args.approach_tolerance.to_radians(),
        from,
        method,
        selection,
        options: IkOptions {
            seed: args.seed,
            ..IkOptions::default()
        },
        redundancy,
        turns: args.turns,
        ..IkRequest::new(model, position, orientation)
    })
}
