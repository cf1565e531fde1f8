//! `pickarm ik`: inverse kinematics.
use std::process::ExitCode;

use anyhow::{Result, bail};
use pickarm_core::kinematics::ik::{
    IkAnswer, IkError, IkMethod, IkOptions, IkRequest, OrientationGoal, Redundancy, Selection,
    SolverUsed, solve_ik, solver_for,
};
use pickarm_core::model::Model;
use pickarm_core::spatial::rotation_from_rpy;
use serde_json::{Value, json};

use super::common::{
    ModelArg, joint_display, parse_joints, parse_list, parse_number, parse_position, parse_vector,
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
    /// 7-DOF arms: how many values of the redundant joint to sample over its range.
    #[arg(long, default_value_t = 16)]
    redundant_samples: usize,
    /// Current configuration (joint values as for `fk`); default all zero.
    #[arg(long, allow_hyphen_values = true)]
    from: Option<String>,
    /// Print every solution, not only the chosen one.
    #[arg(long)]
    all: bool,
    /// Selection rule.
    #[arg(long, value_enum, default_value = "nearest")]
    select: SelectArg,
    /// Per-joint weights for `nearest` (default n, n-1, ..., 1 from the base).
    #[arg(long)]
    weights: Option<String>,
    /// Speed for joints without `max_velocity` in the model, for `shortest` (rad/s or m/s).
    #[arg(long, default_value_t = 1.0)]
    default_speed: f64,
    /// Solver.
    #[arg(long, value_enum, default_value = "auto")]
    method: MethodArg,
    /// Seed of the numeric solver's restarts.
    #[arg(long, default_value_t = pickarm_core::rng::DEFAULT_SEED)]
    seed: u64,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

/// Runs `pickarm ik`.
pub fn run(args: &IkArgs) -> Result<ExitCode> {
    let model = args.model.load()?;
    let request = build_request(&model, args)?;
    match solve_ik(&model, &request) {
        Ok(answer) => {
            let code = if answer.chosen.is_some() {
                ExitCode::SUCCESS
            } else {
                ExitCode::from(1)
            };
            if args.json {
                println!(
                    "{}",
                    serde_json::to_string_pretty(&answer_json(&model, &answer, None))?
                );
            } else {
                print_answer(&model, &answer, args.all);
            }
            if answer.chosen.is_none() {
                eprintln!(
                    "no solution within the joint limits ({} found outside them)",
                    answer.solutions.len()
                );
            }
            Ok(code)
        }
        Err(e @ IkError::WrongJointCount { .. }) | Err(e @ IkError::NotInFamily { .. }) => bail!(e),
        Err(e) => {
            if args.json {
                let empty = IkAnswer {
                    solver: solver_for(&model, &request),
                    solutions: vec![],
                    chosen: None,
                    note: None,
                };
                println!(
                    "{}",
                    serde_json::to_string_pretty(&answer_json(&model, &empty, Some(&e)))?
                );
            }
            eprintln!("no solution: {}", describe_error(&model, &e));
            Ok(ExitCode::from(1))
        }
    }
}

/// The solver's message with lengths in the model's unit (the library speaks SI).
fn describe_error(model: &Model, e: &IkError) -> String {
    match e {
        IkError::Unreachable {
            kind,
            distance_outside,
        } => {
            let (ls, lsym) = super::common::length_scale(model);
            format!(
                "target unreachable: {kind}, the wrist point is {:.3} {lsym} outside the reachable annulus",
                distance_outside * ls
            )
        }
        IkError::NotConverged {
            iterations,
            starts,
            position_error,
            orientation_error,
        } => {
            let (ls, lsym) = super::common::length_scale(model);
            format!(
                "numeric IK did not converge: best residual {:.3e} {lsym}, {orientation_error:.3e} rad after {iterations} iterations from {starts} starts",
                position_error * ls
            )
        }
        other => other.to_string(),
    }
}

fn build_request(model: &Model, args: &IkArgs) -> Result<IkRequest> {
    let position = parse_position(model, &args.position, "--position")?;
    let orientation = if let Some(a) = &args.approach {
        let v = parse_vector(a, "--approach")?;
        if v.norm().is_nan() || v.norm() <= 0.0 {
            bail!("--approach: the vector has zero length");
        }
        OrientationGoal::Approach(v)
    } else if let Some(p) = &args.pitch {
        OrientationGoal::Pitch(parse_number(p, true, "--pitch")?)
    } else if let Some(r) = &args.rpy {
        let items = parse_list(r, 3, "--rpy")?;
        let mut rpy = [0.0; 3];
        for (k, s) in items.iter().enumerate() {
            rpy[k] = parse_number(s, true, "--rpy")?;
        }
        OrientationGoal::Rotation(rotation_from_rpy(rpy))
    } else {
        OrientationGoal::Free
    };
    let from = match &args.from {
        Some(f) => parse_joints(model, f, "--from")?,
        None => model.zero_configuration(),
    };
    let selection = match args.select {
        SelectArg::Nearest => {
            let w = match &args.weights {
                None => None,
                Some(w) => {
                    let items = parse_list(w, model.dof(), "--weights")?;
                    let mut v = Vec::new();
                    for s in &items {
                        let x = parse_number(s, false, "--weights")?;
                        if x < 0.0 {
                            bail!("--weights: `{s}` is negative");
                        }
                        v.push(x);
                    }
                    Some(v)
                }
            };
            Selection::Nearest(w)
        }
        SelectArg::Shortest => {
            if args.default_speed.is_nan() || args.default_speed <= 0.0 {
                bail!("--default-speed must be positive");
            }
            Selection::Shortest(args.default_speed)
        }
    };
    let method = match args.method {
        MethodArg::Auto => IkMethod::Auto,
        MethodArg::Analytic => IkMethod::Analytic,
        MethodArg::Numeric => IkMethod::Numeric,
    };
    let options = IkOptions {
        seed: args.seed,
        ..IkOptions::default()
    };
    let redundancy = match &args.redundant {
        Some(v) => Redundancy::Fixed(parse_number(v, true, "--redundant")?),
        None => {
            if args.redundant_samples == 0 || args.redundant_samples > 4096 {
                bail!("--redundant-samples must be 1 to 4096");
            }
            Redundancy::Sampled(args.redundant_samples)
        }
    };
    Ok(IkRequest {
        position,
        orientation,
        from,
        method,
        selection,
        options,
        redundancy,
    })
}

fn branch_json(b: Option<pickarm_core::kinematics::ik::SolutionBranch>) -> Value {
    match b {
        Some(b) => serde_json::to_value(b).expect("plain values"),
        None => json!({ "numeric": true }),
    }
}

/// The JSON contract of `pickarm ik` (also used by `demo`).
pub fn answer_json(model: &Model, answer: &IkAnswer, error: Option<&IkError>) -> Value {
    let solutions: Vec<Value> = answer
        .solutions
        .iter()
        .map(|s| {
            let violations: Vec<Value> = s
                .violations
                .iter()
                .map(|v| json!({ "joint": model.joints()[v.joint].name(), "value": v.value, "excess": v.excess }))
                .collect();
            json!({
                "joints": s.joints,
                "within_limits": s.within_limits,
                "branch": branch_json(s.branch),
                "violations": violations,
                "singular": s.singular,
                "redundant": s.redundant,
                "position_error": s.position_error,
                "orientation_error": s.orientation_error,
            })
        })
        .collect();
    // `reachable` is false only when the target is known to be out of reach; a numeric
    // solver that did not converge leaves it unknown (null).
    let (reachable, status) = match error {
        None if answer.chosen.is_some() => (json!(true), "solved"),
        None => (json!(true), "outside_limits"),
        Some(e) if e.is_unreachable() => (json!(false), "unreachable"),
        Some(IkError::NotConverged { .. }) => (Value::Null, "not_converged"),
        Some(_) => (Value::Null, "failed"),
    };
    let mut out = json!({
        "reachable": reachable,
        "status": status,
        "solver": match answer.solver { SolverUsed::Analytic => "analytic", SolverUsed::Numeric => "numeric" },
        "solutions": solutions,
        "chosen": answer.chosen,
        "note": answer.note,
    });
    if let Some(e) = error {
        out["error"] = json!(describe_error(model, e));
    }
    out
}

/// Prints solutions as text.
pub fn print_answer(model: &Model, answer: &IkAnswer, all: bool) {
    let solver = match answer.solver {
        SolverUsed::Analytic => "analytic",
        SolverUsed::Numeric => "numeric",
    };
    println!("{} solution(s) ({solver})", answer.solutions.len());
    if let Some(n) = &answer.note {
        println!("  {n}");
    }
    for (i, s) in answer.solutions.iter().enumerate() {
        let chosen = answer.chosen == Some(i);
        if !all && !chosen {
            continue;
        }
        let mut branch = s.branch.map_or("numeric".to_string(), |b| b.describe());
        if let Some(sing) = s.singular {
            branch.push_str(&format!(", {sing:?} singularity").to_lowercase());
        }
        if let Some(v) = s.redundant {
            branch.push_str(&format!(", redundant joint at {v:.4} rad"));
        }
        let joints: Vec<String> = (0..s.joints.len())
            .map(|k| joint_display(model, k, s.joints[k]))
            .collect();
        let limits = if s.within_limits {
            "within limits".to_string()
        } else {
            let v: Vec<String> = s
                .violations
                .iter()
                .map(|v| {
                    format!(
                        "{} {} beyond its limit",
                        model.joints()[v.joint].name(),
                        joint_display(model, v.joint, v.excess.abs())
                    )
                })
                .collect();
            format!("OUTSIDE limits: {}", v.join(", "))
        };
        println!(
            "  #{i} [{branch}]{}: {}  ({limits})",
            if chosen { " CHOSEN" } else { "" },
            joints.join(", ")
        );
    }
}
