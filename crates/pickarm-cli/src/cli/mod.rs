//! Subcommands. Each module parses its arguments, calls the library and prints.
use std::process::ExitCode;

use clap::{Parser, Subcommand};

mod common;
mod demo;
mod expr;
mod fk;
mod ik;
mod info;
mod model;
mod optimize;
mod workspace;

/// pickarm: kinematic design and virtual prototyping of fruit- and vegetable-picking arms.
#[derive(Parser, Debug)]
#[command(name = "pickarm", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Run the built-in eggplant study end to end (Table 1, pose at zero, IK of a sample fruit).
    Demo(demo::DemoArgs),
    /// Print a model: D-H table, limits, DOF, reach.
    Info(info::InfoArgs),
    /// Print a built-in model (eggplant, puma560, ur5) as a model file, to start your own from.
    Model(model::ModelArgs),
    /// Forward kinematics: gripper pose (and every joint frame) at given joint values.
    Fk(fk::FkArgs),
    /// Inverse kinematics: joint values that put the gripper at a target.
    Ik(ik::IkArgs),
    /// Reachable workspace: section area, volume, dexterity map, coverage of a required zone.
    Workspace(workspace::WorkspaceArgs),
    /// Link-length design optimization against a required zone (default: the built-in eggplant study).
    Optimize(optimize::OptimizeArgs),
    /// Evaluate and lint an ADAMS function expression (value, first and second time derivative).
    Expr(expr::ExprArgs),
}

/// Parses the command line, runs the subcommand and maps errors to exit code 2.
pub fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match &cli.command {
        Command::Demo(a) => demo::run(a),
        Command::Info(a) => info::run(a),
        Command::Model(a) => model::run(a),
        Command::Fk(a) => fk::run(a),
        Command::Ik(a) => ik::run(a),
        Command::Expr(a) => expr::run(a),
        Command::Workspace(a) => workspace::run(a),
        Command::Optimize(a) => optimize::run(a),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {e:#}");
            ExitCode::from(2)
        }
    }
}
